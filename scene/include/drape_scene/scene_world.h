#pragma once
/// \file scene_world.h
/// Building a drape::World from a validated Scene, and stepping it with the scene's scripted motion.

#include <vector>

#include "drape/ids.h"
#include "drape/world.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_motion.h"

namespace drape_scene {

/// A world made from a scene, with the handle of every object in scene order.
struct SceneWorld {
  drape::World world;                        ///< the simulation
  std::vector<drape::ClothId> cloths;        ///< cloths[i] is scene.cloths[i]
  std::vector<drape::SphereId> spheres;      ///< spheres[i] is scene.spheres[i]
  std::vector<drape::CannonId> cannons;      ///< cannons[i] is scene.cannons[i]
  std::vector<drape::ColliderId> colliders;  ///< colliders[i] is scene.colliders[i]
  std::vector<ScriptedCollider> scripted;    ///< the colliders the scene moves ("oscillation")
};

/// Makes the world of a scene: its settings, then cloths, spheres, cannons and colliders in file order.
/// Then each cloth with "attach_to" is attached by its pinned particles to that collider.
/// The scene must come from loadSceneFile or parseScene (the library asserts valid definitions).
SceneWorld buildWorld(const Scene& scene);

/// Advances the scene by one time step: moves its scripted colliders (stepScripted), then steps the
/// world. Whatever steps a scene steps it with this, never with World::step alone.
drape::StepResult stepScene(SceneWorld& scene);

}  // namespace drape_scene
