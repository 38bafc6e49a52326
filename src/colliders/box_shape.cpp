// A box along the collider's axes: a table, a step, a crate.
#include <algorithm>
#include <cmath>

#include "collider_geometry.h"
#include "drape/limits.h"

namespace drape {
namespace {

float component(Vec3 v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
Vec3 unitAxis(int axis, float sign) {
  return {axis == 0 ? sign : 0.0f, axis == 1 ? sign : 0.0f, axis == 2 ? sign : 0.0f};
}

class BoxGeometry final : public ColliderGeometry {
 public:
  explicit BoxGeometry(Vec3 halfExtents) : half_(halfExtents) {}
  Aabb bounds() const override { return {-half_, half_}; }
  bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const override {
    const Vec3 clamped{std::clamp(query.x, -half_.x, half_.x), std::clamp(query.y, -half_.y, half_.y),
                       std::clamp(query.z, -half_.z, half_.z)};
    const Vec3 offset = query - clamped;
    const float outside = length(offset);
    if (outside > 0.0f) {
      if (!(outside < reach)) return false;
      out = {clamped, offset / outside, outside};
      return true;
    }
    // Inside (or on the surface): out through the nearest face; the lowest axis wins a tie, so the
    // answer is fixed.
    int face = 0;
    float least = half_.x - std::fabs(query.x);
    for (int axis = 1; axis < 3; ++axis) {
      const float gap = component(half_, axis) - std::fabs(component(query, axis));
      if (gap < least) least = gap, face = axis;
    }
    const float sign = component(query, face) < 0.0f ? -1.0f : 1.0f;
    const Vec3 normal = unitAxis(face, sign);
    out = {query + normal * least, normal, -least};
    return true;
  }

 private:
  Vec3 half_;
};

}  // namespace

const char* checkShape(const BoxShape& shape) {
  const Vec3 h = shape.halfExtents;
  const auto valid = [](float v) { return v > 0.0f && v <= kMaxColliderSize; };
  if (!(valid(h.x) && valid(h.y) && valid(h.z))) return "box halfExtents must each be in (0, kMaxColliderSize]";
  return "";
}

std::unique_ptr<const ColliderGeometry> makeGeometry(const BoxShape& shape) {
  return std::make_unique<BoxGeometry>(shape.halfExtents);
}

}  // namespace drape
