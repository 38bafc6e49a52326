/// \file collider_shapes.cpp
/// Scene colliders to renderer shapes.

#include "collider_shapes.h"

namespace drape_demo {

std::vector<drape::ColliderShape> colliderShapes(const drape_scene::Scene& scene) {
  std::vector<drape::ColliderShape> shapes;
  shapes.reserve(scene.colliders.size());
  for (const drape_scene::NamedCollider& collider : scene.colliders) shapes.push_back(collider.collider.shape);
  return shapes;
}

}  // namespace drape_demo
