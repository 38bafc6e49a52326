// libFuzzer target: any bytes as a scene file, and a scene that loads is built and stepped, so that
// extreme but valid parameters reach the engine. Capped so that one input stays fast: at most 4,096
// particles and 16 spheres and cannons, 8 steps, and substeps x iterations of at most 400 a step.
// The engine may report a non-finite state (StepResult::flags); it must not crash, hang or reach
// undefined behaviour.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

bool smallEnough(const drape_scene::Scene& scene) {
  std::int64_t particles = 0;
  for (const auto& cloth : scene.cloths) {
    particles += cloth.mesh ? static_cast<std::int64_t>(cloth.mesh->def.positions.size())
                            : std::int64_t{cloth.cloth.resolutionU} * cloth.cloth.resolutionV;
  }
  const drape::SolverSettings& solver = scene.world.solver;
  return particles <= 4096 && scene.spheres.size() + scene.cannons.size() <= 16 &&
         solver.substeps * solver.iterations <= 400 && scene.world.maxSpheres <= 4096 &&
         scene.world.maxContacts <= (1 << 20);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const drape_scene::SceneResult result = drape_scene::parseScene(text, "fuzz.json");
  if (!result.ok() || !smallEnough(*result.scene)) return 0;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  for (int step = 0; step < 8; ++step) built.world.step();
  return 0;
}
