#pragma once
/// \file scene_world.h
/// Building a drape::World from a validated Scene.

#include <vector>

#include "drape/ids.h"
#include "drape/world.h"
#include "drape_scene/scene_file.h"

namespace drape_scene {

/// A world made from a scene, with the handle of every object in scene order.
struct SceneWorld {
  drape::World world;                    ///< the simulation
  std::vector<drape::ClothId> cloths;    ///< cloths[i] is scene.cloths[i]
  std::vector<drape::SphereId> spheres;  ///< spheres[i] is scene.spheres[i]
  std::vector<drape::CannonId> cannons;  ///< cannons[i] is scene.cannons[i]
};

/// Makes the world of a scene: its settings, then cloths, spheres and cannons in file order.
/// The scene must come from loadSceneFile or parseScene (the library asserts valid definitions).
SceneWorld buildWorld(const Scene& scene);

}  // namespace drape_scene
