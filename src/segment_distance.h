#pragma once
// Distances from a segment, for swept tests: where a point moving along a segment may pass near a
// triangle (self-collision's candidates, self_collision.cpp), and between two segments.

#include "drape/math.h"

namespace drape {

// The squared distance between segments p0-p1 and q0-q1 (either may be a point).
float segmentsDistanceSquared(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1);

// The squared distance between segment p0-p1 and triangle abc: zero where the segment passes through
// the triangle; otherwise the least of its ends' distances to the triangle and its distances to the
// triangle's edges (two convex sets apart are nearest at a feature of one of them). A collapsed
// triangle counts as its edges.
float segmentTriangleDistanceSquared(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1);

// Whether segmentTriangleDistanceSquared(a, b, c, p0, p1) <= within2, told by its parts in turn and
// stopping at the first that is near enough (the same answer: the least of them is within exactly
// when one is). startDistance2: p0's squared distance to the triangle, as the caller found it.
bool isSegmentWithin(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1, float within2, float startDistance2);

}  // namespace drape
