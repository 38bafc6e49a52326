#include "drape_scene/scene_motion.h"

#include <cmath>
#include <numbers>

#include "drape/limits.h"

namespace drape_scene {

drape::Transform scriptedPose(const ScriptedCollider& collider, double seconds) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Phases are reduced in double: the sine of a float phase of minutes of swings loses digits.
  const double phase = std::fmod(seconds / double{collider.oscillation.period}, 1.0);
  const auto swing = static_cast<float>(std::sin(kTwoPi * phase));
  const float speed = drape::length(collider.angularVelocity);
  const auto angle = static_cast<float>(std::fmod(double{speed} * seconds, kTwoPi));
  return {collider.start.position + collider.oscillation.amplitude * swing,
          drape::normalize(drape::axisAngle(collider.angularVelocity, angle) * collider.start.rotation)};
}

std::vector<ScriptedCollider> scriptedColliders(const Scene& scene, const std::vector<drape::ColliderId>& ids) {
  std::vector<ScriptedCollider> scripted;
  for (std::size_t i = 0; i < scene.colliders.size() && i < ids.size(); ++i) {
    const NamedCollider& collider = scene.colliders[i];
    if (!collider.oscillation) continue;
    scripted.push_back({ids[i], collider.collider.transform, collider.collider.angularVelocity, *collider.oscillation});
  }
  return scripted;
}

drape::StepResult stepScripted(drape::World& world, const std::vector<ScriptedCollider>& scripted) {
  const float timestep = world.def().timestep;
  const double next = static_cast<double>(world.stepCount() + 1) * double{timestep};
  for (const ScriptedCollider& collider : scripted) {
    // World::moveCollider's velocity to the next pose, from where the collider is now (so rounding does
    // not add up over the steps), but held within kMaxSpeed where rounding would put a swing at the
    // limit a hair beyond it (the library asserts there). It turns at its own constant rate, which the
    // library integrates exactly as scriptedPose gives it, up to rounding; moveCollider's turn from one
    // pose to the next would take the short way round for a turn of more than half a revolution a step.
    const drape::Vec3 now = world.collider(collider.id).transform.position;
    drape::Vec3 velocity = (scriptedPose(collider, next).position - now) / timestep;
    if (!(drape::length(velocity) <= drape::kMaxSpeed))
      velocity = velocity * (drape::kMaxSpeed * 0.999999f / drape::length(velocity));
    world.setColliderVelocity(collider.id, velocity, collider.angularVelocity);
  }
  return world.step();
}

}  // namespace drape_scene
