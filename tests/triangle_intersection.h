#pragma once
// Counting the pairs of a world's triangles that pass through each other: the check that
// self-collision keeps cloth from interpenetrating (tests/self_collision_test.cpp, the bench).
//
// Two triangles that are not coplanar intersect exactly when an edge of one crosses the other: the
// segment of their intersection ends on such edges. An edge crosses a triangle when its ends lie
// strictly on opposite sides of the triangle's plane and it passes strictly inside the three edges'
// planes: five orientation signs, computed in double from float coordinates (the differences are
// exact, the determinants good to about 1e-16 relative), so touching counts as not crossing and
// nothing is decided by a tolerance. Triangles that share a corner are not counted (they meet there
// by construction; two that share an edge can meet only along it).

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "drape/world.h"

namespace drape::testing {

struct TriangleCorners {
  std::array<std::array<double, 3>, 3> p;
  std::array<std::uint64_t, 3> key;  // cloth << 32 | particle, to tell shared corners
  double minX, maxX, minY, maxY, minZ, maxZ;
};

inline double orient(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                     const std::array<double, 3>& d) {
  const double bx = b[0] - a[0], by = b[1] - a[1], bz = b[2] - a[2];
  const double cx = c[0] - a[0], cy = c[1] - a[1], cz = c[2] - a[2];
  const double dx = d[0] - a[0], dy = d[1] - a[1], dz = d[2] - a[2];
  return bx * (cy * dz - cz * dy) - by * (cx * dz - cz * dx) + bz * (cx * dy - cy * dx);
}

inline bool edgeCrosses(const std::array<double, 3>& p, const std::array<double, 3>& q, const TriangleCorners& t) {
  const double sp = orient(t.p[0], t.p[1], t.p[2], p), sq = orient(t.p[0], t.p[1], t.p[2], q);
  if (!((sp > 0 && sq < 0) || (sp < 0 && sq > 0))) return false;
  const double e0 = orient(p, q, t.p[0], t.p[1]), e1 = orient(p, q, t.p[1], t.p[2]), e2 = orient(p, q, t.p[2], t.p[0]);
  return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
}

inline bool sharesCorner(const TriangleCorners& a, const TriangleCorners& b) {
  for (std::uint64_t ka : a.key) {
    for (std::uint64_t kb : b.key) {
      if (ka == kb) return true;
    }
  }
  return false;
}

inline bool trianglesIntersect(const TriangleCorners& a, const TriangleCorners& b) {
  for (int e = 0; e < 3; ++e) {
    if (edgeCrosses(a.p[e], a.p[(e + 1) % 3], b) || edgeCrosses(b.p[e], b.p[(e + 1) % 3], a)) return true;
  }
  return false;
}

inline std::vector<TriangleCorners> worldTriangles(const World& world) {
  std::vector<TriangleCorners> all;
  for (int c = 0; c < world.clothCount(); ++c) {
    const ClothView view = world.cloth(world.clothId(c));
    for (std::size_t t = 0; t + 2 < view.triangles.size(); t += 3) {
      TriangleCorners tc{};
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = view.triangles[t + k];
        tc.p[k] = {view.x[i], view.y[i], view.z[i]};
        tc.key[k] = (static_cast<std::uint64_t>(c) << 32) | i;
      }
      tc.minX = std::min({tc.p[0][0], tc.p[1][0], tc.p[2][0]});
      tc.maxX = std::max({tc.p[0][0], tc.p[1][0], tc.p[2][0]});
      tc.minY = std::min({tc.p[0][1], tc.p[1][1], tc.p[2][1]});
      tc.maxY = std::max({tc.p[0][1], tc.p[1][1], tc.p[2][1]});
      tc.minZ = std::min({tc.p[0][2], tc.p[1][2], tc.p[2][2]});
      tc.maxZ = std::max({tc.p[0][2], tc.p[1][2], tc.p[2][2]});
      all.push_back(tc);
    }
  }
  return all;
}

/// Pairs of the world's triangles (of every cloth, against each other and themselves) that pass
/// through each other. All pairs are checked, after a sweep along x over their boxes.
inline int intersectingTrianglePairs(const World& world) {
  std::vector<TriangleCorners> all = worldTriangles(world);
  std::sort(all.begin(), all.end(), [](const TriangleCorners& a, const TriangleCorners& b) { return a.minX < b.minX; });
  int count = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size() && all[j].minX <= all[i].maxX; ++j) {
      const TriangleCorners &a = all[i], &b = all[j];
      if (a.maxY < b.minY || b.maxY < a.minY || a.maxZ < b.minZ || b.maxZ < a.minZ) continue;
      if (sharesCorner(a, b)) continue;
      if (trianglesIntersect(a, b)) ++count;
    }
  }
  return count;
}

}  // namespace drape::testing
