// libFuzzer target: any bytes as a mesh file (the first byte picks OBJ, glTF or GLB), read in memory,
// and a mesh that loads is checked as a cloth and, when small, built and stepped. It must not crash,
// hang, read outside a buffer or reach undefined behaviour; a bad mesh is an error message.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drape/drape.h"
#include "drape_mesh/mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto format = static_cast<drape_mesh::MeshFormat>(data[0] % 3);
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshBytes(bytes, format, "fuzz");
  if (!load.ok()) return 0;
  drape::MeshClothDef def;
  def.positions = load.mesh->positions;
  def.triangles = load.mesh->triangles;
  for (std::uint32_t v = 0; v < load.mesh->pinWeights.size(); ++v)
    if (load.mesh->pinWeights[v] >= 0.5f) def.pinned.push_back(v);
  if (def.positions.size() > 4096 || *drape::checkMeshClothDef(def) != '\0') return 0;
  drape::World world{drape::WorldDef{}};
  world.addCloth(def);
  for (int step = 0; step < 4; ++step) world.step();
  return 0;
}
