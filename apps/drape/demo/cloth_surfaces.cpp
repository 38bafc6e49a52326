/// \file cloth_surfaces.cpp
/// Scene cloths to renderer surfaces.

#include "cloth_surfaces.h"

namespace drape_demo {

std::vector<drape_render::ClothSurface> clothSurfaces(const drape_scene::Scene& scene) {
  std::vector<drape_render::ClothSurface> surfaces(scene.cloths.size());
  for (std::size_t i = 0; i < scene.cloths.size(); ++i) {
    const drape_scene::NamedCloth& cloth = scene.cloths[i];
    surfaces[i].checkerSquares = cloth.checkerSquares;
    if (cloth.checkerSquares > 0 && cloth.mesh) {
      surfaces[i].triangles = cloth.mesh->def.triangles;
      surfaces[i].cornerUvs = cloth.mesh->cornerUvs;
    }
  }
  return surfaces;
}

}  // namespace drape_demo
