#include "drape_scene/scene_world.h"

namespace drape_scene {

SceneWorld buildWorld(const Scene& scene) {
  SceneWorld built{drape::World(scene.world), {}, {}, {}, {}, {}};
  for (const NamedCloth& cloth : scene.cloths)
    built.cloths.push_back(cloth.mesh ? built.world.addCloth(cloth.mesh->def) : built.world.addCloth(cloth.cloth));
  for (const NamedSphere& sphere : scene.spheres) built.spheres.push_back(built.world.addSphere(sphere.sphere));
  for (const NamedCannon& cannon : scene.cannons) built.cannons.push_back(built.world.addCannon(cannon.cannon));
  for (const NamedCollider& collider : scene.colliders)
    built.colliders.push_back(built.world.addCollider(collider.collider));
  built.scripted = scriptedColliders(scene, built.colliders);
  return built;
}

drape::StepResult stepScene(SceneWorld& scene) { return stepScripted(scene.world, scene.scripted); }

}  // namespace drape_scene
