#include "segment_distance.h"

#include <algorithm>

#include "sphere_cloth.h"

namespace drape {

// Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9): minimise over
// s, t in [0, 1] |p0 + s d1 - q0 - t d2|^2, clamping s, then t from s, then s again from t.
float segmentsDistanceSquared(Vec3 p0, Vec3 p1, Vec3 q0, Vec3 q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const float a = lengthSquared(d1), e = lengthSquared(d2), f = dot(d2, r);
  float s = 0.0f, t = 0.0f;
  if (!(a > 0.0f) && !(e > 0.0f)) return lengthSquared(r);
  if (!(a > 0.0f)) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = dot(d1, r);
    if (!(e > 0.0f)) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = dot(d1, d2);
      const float denominator = a * e - b * b;  // >= 0; 0 when parallel, then any s will do
      s = denominator > 0.0f ? std::clamp((b * f - c * e) / denominator, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0.0f) {
        t = 0.0f;
        s = std::clamp(-c / a, 0.0f, 1.0f);
      } else if (t > 1.0f) {
        t = 1.0f;
        s = std::clamp((b - c) / a, 0.0f, 1.0f);
      }
    }
  }
  return lengthSquared(p0 + d1 * s - (q0 + d2 * t));
}

namespace {

// Whether the segment p0-p1 passes through the triangle's face: its ends on opposite sides of the
// plane (or on it) and the crossing point's weights all non-negative.
bool passesThrough(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1) {
  const Vec3 n = cross(b - a, c - a);
  const float h0 = dot(p0 - a, n), h1 = dot(p1 - a, n);
  if (h0 * h1 > 0.0f || h0 == h1) return false;
  const Vec3 x = p0 + (p1 - p0) * (h0 / (h0 - h1));
  return dot(cross(b - x, c - x), n) >= 0.0f && dot(cross(c - x, a - x), n) >= 0.0f &&
         dot(cross(a - x, b - x), n) >= 0.0f;
}

}  // namespace

float segmentTriangleDistanceSquared(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1) {
  if (passesThrough(a, b, c, p0, p1)) return 0.0f;
  const float ends = std::min(lengthSquared(closestOnTriangle(a, b, c, p0).point - p0),
                              lengthSquared(closestOnTriangle(a, b, c, p1).point - p1));
  return std::min({ends, segmentsDistanceSquared(p0, p1, a, b), segmentsDistanceSquared(p0, p1, b, c),
                   segmentsDistanceSquared(p0, p1, c, a)});
}

bool isSegmentWithin(Vec3 a, Vec3 b, Vec3 c, Vec3 p0, Vec3 p1, float within2, float startDistance2) {
  if (startDistance2 <= within2 || passesThrough(a, b, c, p0, p1)) return true;
  if (lengthSquared(closestOnTriangle(a, b, c, p1).point - p1) <= within2) return true;
  return segmentsDistanceSquared(p0, p1, a, b) <= within2 || segmentsDistanceSquared(p0, p1, b, c) <= within2 ||
         segmentsDistanceSquared(p0, p1, c, a) <= within2;
}

}  // namespace drape
