#pragma once
/// \file cloth_surfaces.h
/// What the renderer needs from a scene beyond the world: how each cloth is painted and, for a mesh
/// cloth, its UVs. Used by the demo and by `drape render`.

#include <vector>

#include "drape_render/renderer.h"
#include "drape_scene/scene_file.h"

namespace drape_demo {

/// The surfaces of the scene's cloths, in scene order (which is the world's, scene_world.h), for
/// Renderer::setClothSurfaces: a checker (NamedCloth::checkerSquares) over a grid's own UVs or a
/// mesh's corner UVs (ClothMesh::cornerUvs with its definition's triangles).
std::vector<drape_render::ClothSurface> clothSurfaces(const drape_scene::Scene& scene);

}  // namespace drape_demo
