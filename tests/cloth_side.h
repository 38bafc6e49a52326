#pragma once
// Which side of a cloth's surface a point is on: how the tests and drape_holding_bench decide that a
// sphere went through a cloth.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "drape/drape.h"

namespace drape::test {

// The point of triangle (a, b, c) closest to p, with its barycentric weights (Ericson, Real-Time
// Collision Detection, 5.1.5).
inline Vec3 closestPointOnTriangle(Vec3 a, Vec3 b, Vec3 c, Vec3 p, float w[3]) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
  const float d1 = dot(ab, ap), d2 = dot(ac, ap), d3 = dot(ab, bp), d4 = dot(ac, bp), d5 = dot(ab, cp),
              d6 = dot(ac, cp);
  const float vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  auto set = [&](float x, float y, float z) {
    w[0] = x;
    w[1] = y;
    w[2] = z;
    return a * x + b * y + c * z;
  };
  if (d1 <= 0.0f && d2 <= 0.0f) return set(1, 0, 0);
  if (d3 >= 0.0f && d4 <= d3) return set(0, 1, 0);
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
    const float s = d1 / (d1 - d3);
    return set(1 - s, s, 0);
  }
  if (d6 >= 0.0f && d5 <= d6) return set(0, 0, 1);
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
    const float s = d2 / (d2 - d6);
    return set(1 - s, 0, s);
  }
  if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) {
    const float s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return set(0, 1 - s, s);
  }
  const float denominator = 1.0f / (va + vb + vc);
  return set(1 - (vb + vc) * denominator, vb * denominator, vc * denominator);
}

// The side of the cloth surface a point is on: +1 or -1 by the sign of (point - q) . n, where q is
// the closest point of the surface and n the angle-weighted pseudo-normal there (Baerentzen and
// Aanaes 2005: at a vertex or an edge it gives the sign that the inside/outside test of a closed
// surface would). 0 when q lies on the border of the sheet: the point may have gone around the edge,
// which is not through.
inline int clothSide(const ClothView& view, Vec3 point) {
  const std::size_t count = view.x.size();
  const auto corner = [&](std::uint32_t k) { return Vec3{view.x[k], view.y[k], view.z[k]}; };
  std::vector<Vec3> normals(count);
  for (std::size_t t = 0; t + 2 < view.triangles.size(); t += 3) {
    const std::uint32_t v[3] = {view.triangles[t], view.triangles[t + 1], view.triangles[t + 2]};
    const Vec3 face = cross(corner(v[1]) - corner(v[0]), corner(v[2]) - corner(v[0]));
    if (lengthSquared(face) <= 0.0f) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = normalize(corner(v[(k + 1) % 3]) - corner(v[k]));
      const Vec3 b = normalize(corner(v[(k + 2) % 3]) - corner(v[k]));
      normals[v[k]] += normalize(face) * std::acos(std::clamp(dot(a, b), -1.0f, 1.0f));
    }
  }
  const int nu = view.resolutionU, nv = view.resolutionV;
  const auto onBorder = [&](std::uint32_t k) {
    const int i = static_cast<int>(k) % nu, j = static_cast<int>(k) / nu;
    return i == 0 || j == 0 || i == nu - 1 || j == nv - 1;
  };
  float best = INFINITY;
  int side = 0;
  for (std::size_t t = 0; t + 2 < view.triangles.size(); t += 3) {
    const std::uint32_t v[3] = {view.triangles[t], view.triangles[t + 1], view.triangles[t + 2]};
    float w[3];
    const Vec3 q = closestPointOnTriangle(corner(v[0]), corner(v[1]), corner(v[2]), point, w);
    const float distance = length(point - q);
    if (distance >= best) continue;
    best = distance;
    bool border = true;
    for (int k = 0; k < 3; ++k) border = border && (w[k] <= 1e-6f || onBorder(v[k]));
    const Vec3 n = normals[v[0]] * w[0] + normals[v[1]] * w[1] + normals[v[2]] * w[2];
    side = border ? 0 : (dot(point - q, n) >= 0.0f ? 1 : -1);
  }
  return side;
}

// Whether the segment a-b meets one of the cloth's triangles (Moeller and Trumbore's test).
inline bool segmentCrossesCloth(const ClothView& view, Vec3 a, Vec3 b) {
  const Vec3 d = b - a;
  for (std::size_t t = 0; t + 2 < view.triangles.size(); t += 3) {
    const Vec3 p0{view.x[view.triangles[t]], view.y[view.triangles[t]], view.z[view.triangles[t]]};
    const Vec3 p1{view.x[view.triangles[t + 1]], view.y[view.triangles[t + 1]], view.z[view.triangles[t + 1]]};
    const Vec3 p2{view.x[view.triangles[t + 2]], view.y[view.triangles[t + 2]], view.z[view.triangles[t + 2]]};
    const Vec3 e1 = p1 - p0, e2 = p2 - p0, h = cross(d, e2);
    const float det = dot(e1, h);
    if (std::fabs(det) < 1e-12f) continue;
    const Vec3 s = a - p0;
    const float u = dot(s, h) / det;
    if (u < 0.0f || u > 1.0f) continue;
    const Vec3 q = cross(s, e1);
    const float v = dot(d, q) / det;
    if (v < 0.0f || u + v > 1.0f) continue;
    const float along = dot(e2, q) / det;
    if (along >= 0.0f && along <= 1.0f) return true;
  }
  return false;
}

// Watches a sphere against a cloth step by step: `through` once the sphere has ended a step on the
// far side of the surface it was on and its path in that step crossed the cloth. A sphere that went
// around the border (seen on the border, or changing sides without crossing the cloth: around the
// edge within one step) takes the side it is then on as its side.
struct SideWatch {
  int side = 0;
  bool through = false;
  Vec3 last;
  void start(const ClothView& view, Vec3 position) {
    side = clothSide(view, position);
    last = position;
  }
  void observe(const ClothView& view, Vec3 position) {
    const int now = clothSide(view, position);
    if (now != 0 && side != 0 && now != side && segmentCrossesCloth(view, last, position)) through = true;
    side = now;
    last = position;
  }
};

}  // namespace drape::test
