#include "drape_scene/scene_world.h"

#include <vector>

namespace drape_scene {
namespace {

/// The particles of a cloth that its definition pins (inverse mass 0 once built).
std::vector<int> pinnedParticles(const drape::World& world, drape::ClothId cloth) {
  const drape::ClothView view = world.cloth(cloth);
  std::vector<int> pinned;
  for (std::size_t k = 0; k < view.inverseMass.size(); ++k)
    if (view.inverseMass[k] == 0.0f) pinned.push_back(static_cast<int>(k));
  return pinned;
}

/// Attaches each cloth with "attach_to" by its pins to its collider, so that they follow it.
void attachCloths(const Scene& scene, SceneWorld& built) {
  for (std::size_t i = 0; i < scene.cloths.size(); ++i) {
    const int collider = scene.cloths[i].attachedTo;
    if (collider < 0) continue;
    const std::vector<int> pinned = pinnedParticles(built.world, built.cloths[i]);
    // A mesh pin on a vertex of no triangle pins no particle; the library asserts on an empty list.
    if (!pinned.empty())
      built.world.attach(built.cloths[i], pinned, built.colliders[static_cast<std::size_t>(collider)]);
  }
}

}  // namespace

SceneWorld buildWorld(const Scene& scene) {
  SceneWorld built{drape::World(scene.world), {}, {}, {}, {}, {}};
  for (const NamedCloth& cloth : scene.cloths)
    built.cloths.push_back(cloth.mesh ? built.world.addCloth(cloth.mesh->def) : built.world.addCloth(cloth.cloth));
  for (const NamedSphere& sphere : scene.spheres) built.spheres.push_back(built.world.addSphere(sphere.sphere));
  for (const NamedCannon& cannon : scene.cannons) built.cannons.push_back(built.world.addCannon(cannon.cannon));
  for (const NamedCollider& collider : scene.colliders)
    built.colliders.push_back(built.world.addCollider(collider.collider));
  attachCloths(scene, built);
  built.scripted = scriptedColliders(scene, built.colliders);
  return built;
}

drape::StepResult stepScene(SceneWorld& scene) { return stepScripted(scene.world, scene.scripted); }

}  // namespace drape_scene
