#pragma once
/// \file collider_shapes.h
/// The shapes of a scene's colliders, which the world does not show, for the renderer
/// (Renderer::setColliderShapes). Used by the demo and by `drape render`.

#include <vector>

#include "drape/collider_def.h"
#include "drape_scene/scene_file.h"

namespace drape_demo {

/// The shapes of the scene's colliders in scene order, which is the world's (ColliderId{i} is
/// scene.colliders[i], scene_world.h).
std::vector<drape::ColliderShape> colliderShapes(const drape_scene::Scene& scene);

}  // namespace drape_demo
