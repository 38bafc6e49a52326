// Any triangle soup as a shell of a thickness about its triangles, found through a BVH.
#include <cmath>

#include "collider_geometry.h"
#include "drape/limits.h"
#include "triangle_bvh.h"

namespace drape {
namespace {

class TriangleMeshGeometry final : public ColliderGeometry {
 public:
  explicit TriangleMeshGeometry(const TriangleMeshShape& shape)
      : bvh_(shape.vertices, shape.triangles), thickness_(shape.thickness) {}
  Aabb bounds() const override {
    const Aabb box = bvh_.bounds();
    const Vec3 t{thickness_, thickness_, thickness_};
    return {box.min - t, box.max + t};
  }
  bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const override {
    Vec3 point, faceNormal;
    const float distance = bvh_.nearest(query, reach + thickness_, point, faceNormal);
    if (distance < 0.0f) return false;
    // Out of the shell on the query's side of the triangle: the direction to the query, or where
    // the query lies on the triangle itself, its face normal (nothing tells the sides apart there).
    const Vec3 normal = distance > 0.0f ? (query - point) / distance : faceNormal;
    out = {point + normal * thickness_, normal, distance - thickness_};
    return true;
  }

 private:
  TriangleBvh bvh_;
  float thickness_;
};

}  // namespace

const char* checkShape(const TriangleMeshShape& shape) {
  if (shape.triangles.empty() || shape.triangles.size() % 3 != 0)
    return "mesh triangles must be a non-empty list of three vertex indices each";
  if (shape.triangles.size() / 3 > static_cast<std::size_t>(kMaxColliderTriangles))
    return "mesh has more than kMaxColliderTriangles triangles";
  for (Vec3 v : shape.vertices) {
    if (!isFinite(v) || std::fabs(v.x) > kMaxColliderSize || std::fabs(v.y) > kMaxColliderSize ||
        std::fabs(v.z) > kMaxColliderSize)
      return "mesh vertices must be finite and within kMaxColliderSize of the collider's origin";
  }
  for (std::uint32_t index : shape.triangles) {
    if (index >= shape.vertices.size()) return "mesh triangle index out of range of its vertices";
  }
  if (!(shape.thickness >= 0.0f && shape.thickness <= kMaxColliderSize))
    return "mesh thickness must be from 0 to kMaxColliderSize";
  return "";
}

std::unique_ptr<const ColliderGeometry> makeGeometry(const TriangleMeshShape& shape) {
  return std::make_unique<TriangleMeshGeometry>(shape);
}

}  // namespace drape
