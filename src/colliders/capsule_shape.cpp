// The points within a radius of a segment along the collider's y axis: a limb, a pole, a character.
#include <algorithm>

#include "collider_geometry.h"
#include "drape/limits.h"

namespace drape {
namespace {

class CapsuleGeometry final : public ColliderGeometry {
 public:
  CapsuleGeometry(float radius, float halfHeight) : radius_(radius), halfHeight_(halfHeight) {}
  Aabb bounds() const override {
    return {{-radius_, -halfHeight_ - radius_, -radius_}, {radius_, halfHeight_ + radius_, radius_}};
  }
  bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const override {
    const Vec3 axisPoint{0.0f, std::clamp(query.y, -halfHeight_, halfHeight_), 0.0f};
    out = surfaceOfBall(axisPoint, radius_, query);
    return out.distance < reach;
  }

 private:
  float radius_, halfHeight_;
};

}  // namespace

const char* checkShape(const CapsuleShape& shape) {
  if (!(shape.radius > 0.0f && shape.radius <= kMaxColliderSize))
    return "capsule radius must be in (0, kMaxColliderSize]";
  if (!(shape.halfHeight >= 0.0f && shape.halfHeight <= kMaxColliderSize))
    return "capsule halfHeight must be from 0 to kMaxColliderSize";
  return "";
}

std::unique_ptr<const ColliderGeometry> makeGeometry(const CapsuleShape& shape) {
  return std::make_unique<CapsuleGeometry>(shape.radius, shape.halfHeight);
}

}  // namespace drape
