#pragma once
// Axis-aligned box helpers that the broad phases share (self-collision, its quiet patches).

#include <algorithm>

#include "drape/math.h"

namespace drape {

// The empty box: the union with it leaves a box unchanged.
inline constexpr Aabb kEmptyBox{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};

// The box of two points, grown by `grow` on every side.
inline Aabb boxOf(Vec3 a, Vec3 b, float grow) {
  return {{std::min(a.x, b.x) - grow, std::min(a.y, b.y) - grow, std::min(a.z, b.z) - grow},
          {std::max(a.x, b.x) + grow, std::max(a.y, b.y) + grow, std::max(a.z, b.z) + grow}};
}

inline Aabb unionOf(const Aabb& a, const Aabb& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y), std::min(a.min.z, b.min.z)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y), std::max(a.max.z, b.max.z)}};
}

inline float largestSide(const Aabb& box) {
  return std::max({box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z});
}

}  // namespace drape
