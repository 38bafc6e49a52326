#pragma once
// Which patches of the self-colliding cloths cannot hold a self-contact in the coming step, so that
// self-collision does not look for contacts on their triangles (self_collision.h). A flat or gently
// curved cloth hanging by itself is quiet everywhere, and costs a pass over its triangles' normals.
//
// The patches are self-collision's own, small ones: the triangles whose centre at rest lies in one
// cube, 3 thicknesses and 2 mean rest edges wide (quiet_patches.cpp). Small, so that a fold or a
// wrinkle leaves most of the cloth round it quiet; wider than the reach of a resting particle on
// either side, so that two patches that are not neighbours lie apart at rest. A patch's neighbours
// are those that share a particle with it, and those of theirs that lie within two thicknesses of it
// at rest: two patches meeting at a corner where the triangles' diagonals run the other way share
// no particle, yet touch (before they counted as neighbours, a lattice of such corners kept 15 % of a
// smooth 256 x 256 curtain's patches from being quiet).
//
// A patch P is quiet when
// - its *neighbourhood* (P and its neighbours) is smooth: every triangle
//   normal there, at the step's start and where the step is heading, lies within 60 degrees of P's
//   mean normal; and
// - no other patch's particles may come within the thickness of P's in the step. Boxes of where the
//   particles may reach (sorted and swept along one axis to find the pairs) say so for most; a pair
//   of patches whose boxes overlap is looked at again in the frame moving with P: a cloth that
//   swings, or two patches that slide along together, sweep wide boxes but come no nearer.
// A smooth neighbourhood is a height field over the plane normal to P's mean normal (Volino and
// Magnenat-Thalmann 1994; Provot 1997: a surface whose normals lie within a cone of less than 90
// degrees, and small enough that it cannot wind round, does not meet itself). A particle there
// within the thickness of a triangle of P is near it along the cloth too, within the pairs left out
// at rest (self_collision.h). Particles of patches farther along the cloth, or of other cloths,
// cannot reach P without their boxes overlapping P's.

#include <cstdint>
#include <span>
#include <vector>

#include "aligned_array.h"
#include "cloth.h"

namespace drape {

struct QuietPatches {
  // Per cloth: its first triangle in the per-triangle arrays (UINT32_MAX when it does not collide
  // with itself).
  std::vector<std::uint32_t> triangleFirst;
  std::vector<std::uint32_t> patchFirst;  // per cloth: its first patch (its patches are consecutive)
  std::uint32_t patchCount = 0;
  // The triangles of patch p: patchTriangles[patchStart[p] .. patchStart[p + 1]), numbered per cloth
  // and ascending. A triangle's place in patchTriangles is its slot (SelfContact::slot).
  AlignedArray<std::uint32_t> patchStart, patchTriangles;
  AlignedArray<std::uint32_t> patchCloth;  // per patch: its cloth
  // The particles of patch p (its triangles' corners): patchParticles[particleStart[p] ..
  // particleStart[p + 1]), numbered per cloth and ascending.
  AlignedArray<std::uint32_t> particleStart, patchParticles;
  // Patch p's neighbours (itself not included; the header says which): neighbours[neighbourStart[p]
  // .. neighbourStart[p + 1]), ascending.
  std::vector<std::uint32_t> neighbourStart, neighbours;
  // Per slot (a triangle's place in patchTriangles): its corners, numbered per cloth, and, refreshed
  // every step, its unit normals at the step's start and where it is heading (zero for a collapsed
  // triangle), by side (triangle_normals.h). The corners' arrays are followed by 16 zeros.
  AlignedArray<std::uint32_t> cornerA, cornerB, cornerC;
  AlignedArray<float> nowX, nowY, nowZ, headingX, headingY, headingZ;
  // Per patch, refreshed every step.
  AlignedArray<Vec3> axis, centre;
  // cos(60 degrees - its half angle): a patch whose axis is at least this close to a neighbour's
  // keeps that neighbour's normals within 60 degrees of it; 2 when the patch is not smooth itself.
  AlignedArray<float> neighbourCos;
  AlignedArray<Aabb> box;       // where its particles may reach in the step (their reach boxes)
  AlignedArray<Aabb> sweep;     // where they may go (their sweep boxes)
  AlignedArray<Vec3> meanMove;  // the mean of its particles' moves (SelfCollision::move)
  AlignedArray<Aabb> drift;     // where its particles may go in the frame moving by meanMove
  float meanSweepSide = 0.0f;   // the mean over the patches of their sweep's largest side
  AlignedArray<std::uint8_t> quiet;
  // The patches by the low ends of their boxes along the widest axis (sorted every step from the
  // last step's order).
  AlignedArray<std::uint32_t> order;
  // Scratch of the sweep: the boxes in that order, by side (sortedLow: their low ends along the
  // sweep's axis), whether each overlaps the box swept, and the places of those that do.
  AlignedArray<float> sortedLow, sortedMinX, sortedMinY, sortedMinZ, sortedMaxX, sortedMaxY, sortedMaxZ;
  AlignedArray<std::uint8_t> overlaps;
  AlignedArray<std::uint32_t> hits;
  // Per patch, refreshed every step: 1 when a particle of it may be met by a search of the patches
  // that are not quiet (it is one of them, or its box overlaps one's), so that the search's hash
  // holds these particles alone.
  AlignedArray<std::uint8_t> reached;
  struct Pair {
    std::uint32_t p = 0, q = 0;
  };
  AlignedArray<Pair> overlapping;  // scratch: pairs of patches whose boxes overlap
};

// Makes the patches of the cloths whose clothFirst is set, and finds each one's neighbours.
void reserveQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths,
                         std::span<const std::uint32_t> clothFirst);

// What findQuietPatches reads of the particles, per key (clothFirst[c] + k).
struct ParticleBounds {
  const Vec3* position;  // at the step's start
  const Vec3* move;      // predicted over the step, in a frame common to all
  const float* slack;    // how far it may stray from that path: its sweep is its start and end grown by it
  const float *headingX, *headingY, *headingZ;  // where it is heading by the step's end
  float thickest = 0.0f;  // the thickest self-colliding cloth's thickness: a reach box is the sweep grown by it
};

// Marks the quiet patches of the step and bounds every patch.
void findQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths, std::span<const std::uint32_t> clothFirst,
                      const ParticleBounds& particles);

}  // namespace drape
