// The half-space y <= 0 of the collider's frame: the ground, a wall, a ramp.
#include "collider_geometry.h"

namespace drape {
namespace {

// Its box, for what asks for one (the gathers test the plane itself: isHalfSpace).
constexpr float kHalfSpaceSide = 1e30f;

class PlaneGeometry final : public ColliderGeometry {
 public:
  Aabb bounds() const override {
    return {{-kHalfSpaceSide, -kHalfSpaceSide, -kHalfSpaceSide}, {kHalfSpaceSide, 0.0f, kHalfSpaceSide}};
  }
  bool isHalfSpace() const override { return true; }
  bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const override {
    if (!(query.y < reach)) return false;
    out = {{query.x, 0.0f, query.z}, {0.0f, 1.0f, 0.0f}, query.y};
    return true;
  }
};

}  // namespace

const char* checkShape(const PlaneShape&) { return ""; }

std::unique_ptr<const ColliderGeometry> makeGeometry(const PlaneShape&) { return std::make_unique<PlaneGeometry>(); }

}  // namespace drape
