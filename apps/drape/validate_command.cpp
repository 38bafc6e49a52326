/// \file validate_command.cpp
/// `drape validate`: loads a scene, builds its world and prints what it holds.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace drape_cli {
namespace {

struct Totals {
  std::int64_t particles = 0;
  std::int64_t constraints = 0;
  std::int64_t scriptedShots = 0;
};

/// Counts come from the built world: it knows which constraints it really made.
Totals countObjects(const drape_scene::Scene& scene, const drape_scene::SceneWorld& sceneWorld) {
  Totals totals;
  for (const drape::ClothId cloth : sceneWorld.cloths) {
    const drape::ClothCounts counts = sceneWorld.world.clothCounts(cloth);
    totals.particles += counts.particles;
    for (const int constraints : counts.constraints) totals.constraints += constraints;
  }
  for (const drape_scene::NamedCannon& cannon : scene.cannons)
    totals.scriptedShots += static_cast<std::int64_t>(cannon.cannon.fireTimes.size());
  return totals;
}

int validateScene(const std::string& path) {
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(path);
  if (!loaded.ok()) {
    printError(loaded.error);
    return kExitBadInput;
  }
  const drape_scene::Scene& scene = *loaded.scene;
  const drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  const Totals totals = countObjects(scene, sceneWorld);
  std::printf("%s: valid\n", path.c_str());
  std::printf("  cloths: %zu (%lld particles, %lld constraints)\n", scene.cloths.size(),
              static_cast<long long>(totals.particles), static_cast<long long>(totals.constraints));
  std::printf("  spheres: %zu\n", scene.spheres.size());
  std::printf("  cannons: %zu (%lld scripted shots)\n", scene.cannons.size(),
              static_cast<long long>(totals.scriptedShots));
  std::printf("  colliders: %zu (%zu moved by the scene)\n", scene.colliders.size(), sceneWorld.scripted.size());
  return kExitOk;
}

}  // namespace

Command addValidateCommand(CLI::App& program) {
  auto path = std::make_shared<std::string>();
  CLI::App* parser = program.add_subcommand("validate", "Check a scene file and print what it holds");
  parser->add_option("scene", *path, "Scene file (JSON)")->required();
  return {parser, [path] { return validateScene(*path); }};
}

}  // namespace drape_cli
