#pragma once
// A collider in a world: its geometry (in its own frame), where it is and how it moves. It moves by
// its velocities only (kinematic): nothing that touches it pushes it.

#include <memory>

#include "collider_geometry.h"
#include "drape/collider_def.h"

namespace drape {

struct Collider {
  std::shared_ptr<const ColliderGeometry> geometry;
  Aabb localBounds;  // geometry->bounds(), kept
  Transform pose;    // now: at the start of the next step
  Vec3 linearVelocity, angularVelocity;
  float friction = 0.0f, staticFriction = 0.0f, restitution = 0.0f;

  // Where it is `seconds` after pose, moving with its velocities: the origin along a line, the
  // frame turning at a constant rate about it.
  Transform poseAfter(float seconds) const;
  // Sets the velocities that take it from pose to `target` in `seconds` (the short way round).
  void moveTowards(const Transform& target, float seconds);
};

// A collider from a definition that passed checkColliderDef.
Collider makeCollider(const ColliderDef& def);

// The world box of a local box placed by pose (its rotated corners' box).
Aabb placedBounds(const Aabb& local, const Transform& pose);

}  // namespace drape
