#pragma once
// What every collider shape answers, in its own frame: the box that holds it, and the nearest point
// of its surface to a point. The solver asks nothing else (src/colliders/collider_contacts.h turns
// the answers into contact planes), so a shape is one file: a ColliderGeometry for it and a
// makeGeometry overload, registered as an alternative of drape::ColliderShape (collider_def.h).

#include <memory>

#include "drape/collider_def.h"
#include "drape/math.h"

namespace drape {

// The nearest point of a shape's surface to a query point, in the shape's frame.
struct SurfacePoint {
  Vec3 point;             // on the surface
  Vec3 normal;            // unit, out of the shape through the query point (from inside: out of the nearest face)
  float distance = 0.0f;  // from the surface to the query point along normal: negative inside
};

class ColliderGeometry {
 public:
  virtual ~ColliderGeometry() = default;
  // A box of the shape's frame that holds the shape (a plane's is a half-space of 1e30 m sides).
  virtual Aabb bounds() const = 0;
  // Whether it is the half-space below the plane y = 0 of its frame (its bounds are then not a box
  // that fits in a float, and the gathers test the plane instead).
  virtual bool isHalfSpace() const { return false; }
  // The nearest surface point to `query` if it is closer than `reach` (distance < reach), in out.
  virtual bool nearestSurface(Vec3 query, float reach, SurfacePoint& out) const = 0;
};

// One per shape, each in its shape's file (plane_shape.cpp, sphere_shape.cpp, ...). The definition
// passed checkColliderDef.
std::unique_ptr<const ColliderGeometry> makeGeometry(const PlaneShape& shape);
std::unique_ptr<const ColliderGeometry> makeGeometry(const SphereShape& shape);
std::unique_ptr<const ColliderGeometry> makeGeometry(const CapsuleShape& shape);
std::unique_ptr<const ColliderGeometry> makeGeometry(const BoxShape& shape);
std::unique_ptr<const ColliderGeometry> makeGeometry(const TriangleMeshShape& shape);

// The shape's checks, each in its shape's file: empty when usable, otherwise what is wrong.
const char* checkShape(const PlaneShape& shape);
const char* checkShape(const SphereShape& shape);
const char* checkShape(const CapsuleShape& shape);
const char* checkShape(const BoxShape& shape);
const char* checkShape(const TriangleMeshShape& shape);

// A ball of `radius` about `centre` as a surface point for `query` (spheres and capsules share it).
SurfacePoint surfaceOfBall(Vec3 centre, float radius, Vec3 query);

}  // namespace drape
