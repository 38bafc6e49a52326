// A ball about the collider's origin.
#include <cmath>

#include "collider_geometry.h"
#include "drape/limits.h"

namespace drape {

SurfacePoint surfaceOfBall(Vec3 centre, float radius, Vec3 query) {
  const Vec3 offset = query - centre;
  const float distance = length(offset);
  // At the centre every direction is nearest; up is as good as any and keeps the answer fixed.
  const Vec3 normal = distance > 0.0f ? offset / distance : Vec3{0.0f, 1.0f, 0.0f};
  return {centre + normal * radius, normal, distance - radius};
}

namespace {

class SphereGeometry final : public ColliderGeometry {
 public:
  explicit SphereGeometry(float radius) : radius_(radius) {}
  Aabb bounds() const override { return {{-radius_, -radius_, -radius_}, {radius_, radius_, radius_}}; }
  bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const override {
    out = surfaceOfBall({}, radius_, query);
    return out.distance < reach;
  }

 private:
  float radius_;
};

}  // namespace

const char* checkShape(const SphereShape& shape) {
  if (!(shape.radius > 0.0f && shape.radius <= kMaxColliderSize))
    return "sphere radius must be in (0, kMaxColliderSize]";
  return "";
}

std::unique_ptr<const ColliderGeometry> makeGeometry(const SphereShape& shape) {
  return std::make_unique<SphereGeometry>(shape.radius);
}

}  // namespace drape
