#pragma once
/// \file collider_def.h
/// Colliders: static or kinematic shapes that cloth and spheres cannot enter (a table, a character's
/// capsule, a pole, a statue from a mesh file). A collider is moved by the user, never by what touches
/// it: it keeps its velocities from step to step, or World::moveCollider sets them so that it reaches
/// a placement at the end of the next step. Each shape is one alternative of ColliderShape and one
/// file of the library (docs/architecture.md, "Colliders").

#include <cstdint>
#include <variant>
#include <vector>

#include "drape/math.h"

namespace drape {

/// The half-space below the plane y = 0 of the collider's frame (its normal is the local +y axis).
struct PlaneShape {};

/// A ball of the given radius about the collider's origin.
struct SphereShape {
  float radius = 0.5f;  ///< metres (> 0)
};

/// The points within `radius` of the segment from (0, -halfHeight, 0) to (0, halfHeight, 0) of the
/// collider's frame: a cylinder along local y with round ends.
struct CapsuleShape {
  float radius = 0.25f;     ///< metres (> 0)
  float halfHeight = 0.5f;  ///< half the length of the segment, metres (>= 0; 0 is a ball)
};

/// A box centred on the collider's origin, along its axes.
struct BoxShape {
  Vec3 halfExtents{0.5f, 0.5f, 0.5f};  ///< half the side along each local axis, metres (each > 0)
};

/// Any triangle soup, as a shell `thickness` thick on both sides of its triangles: a closed mesh
/// (a statue) or an open, thin one (a sail, a sheet of paper) alike. Cloth and spheres stay on the
/// side of each triangle they come from, so a thin mesh is not crossed by fast motion either.
struct TriangleMeshShape {
  std::vector<Vec3> vertices;            ///< in the collider's frame, metres
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  float thickness = 0.005f;              ///< half-thickness of the shell, metres (>= 0)
};

/// The shape of a collider, in its own frame.
using ColliderShape = std::variant<PlaneShape, SphereShape, CapsuleShape, BoxShape, TriangleMeshShape>;

/// Definition of a collider.
struct ColliderDef {
  ColliderShape shape;  ///< what it is, in its frame
  Transform transform;  ///< where its frame is (rotation a unit quaternion)
  /// Velocity of its origin, m/s, kept from step to step (0 for a static collider).
  Vec3 linearVelocity;
  /// Angular velocity about its origin, rad/s (a rotation vector per second).
  Vec3 angularVelocity;
  /// Coulomb coefficient of sliding (kinetic) friction against cloth and spheres (>= 0).
  float friction = 0.5f;
  /// Coulomb coefficient of static friction (>= 0): what touches it does not slide while the
  /// tangential push is below this times the normal one. Negative: the same as friction.
  float staticFriction = -1.0f;
  /// Coefficient of restitution (0 to 1) of spheres bouncing on it (the larger of the collider's
  /// and the sphere's applies).
  float restitution = 0.0f;
};

/// Empty string when def is usable, otherwise what is wrong with it.
const char* checkColliderDef(const ColliderDef& def);

}  // namespace drape
