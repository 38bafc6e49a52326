#pragma once
/// \file scene_motion.h
/// The scripted motion of a scene's kinematic colliders ("oscillation" in the scene file), which the
/// library does not know. Everything that steps a scene (drape run, render, export and the demo)
/// steps it with stepScene, so that colliders move the same way, to the same bytes, in all of them.

#include <cstdint>
#include <vector>

#include "drape/ids.h"
#include "drape/math.h"
#include "drape/world.h"
#include "drape_scene/scene_file.h"

namespace drape_scene {

/// One collider that the scene moves, and how.
struct ScriptedCollider {
  drape::ColliderId id;             ///< the collider in the world
  drape::Transform start;           ///< where it is at t = 0
  drape::Vec3 angularVelocity;      ///< rad/s: it turns at this constant rate while it swings
  ColliderOscillation oscillation;  ///< the swing of its origin
};

/// Where a scripted collider is at `seconds`: start.position + amplitude * sin(2 pi t / period),
/// turned from start.rotation by angularVelocity * t.
drape::Transform scriptedPose(const ScriptedCollider& collider, double seconds);

/// The colliders of a scene that move by script, with the ids the world gave them (ids[i] is
/// scene.colliders[i]).
std::vector<ScriptedCollider> scriptedColliders(const Scene& scene, const std::vector<drape::ColliderId>& ids);

/// Gives each scripted collider the velocities that take it to its scripted pose at the end of the next
/// step (as World::moveCollider does), then steps the world.
drape::StepResult stepScripted(drape::World& world, const std::vector<ScriptedCollider>& scripted);

}  // namespace drape_scene
