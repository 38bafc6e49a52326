// Steps per second of the two seed scenes, loaded from scenes/, headless: all stages of the step
// included (cannon fire, integration, contacts, relaxation, culling). Each benchmark iteration is one
// step; the scene restarts from its file every 600 steps so the measured work stays the scene's own.

#include <benchmark/benchmark.h>

#include <optional>
#include <string>

#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

void seedScene(benchmark::State& state, const std::string& file) {
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + file);
  if (!loaded.ok()) {
    state.SkipWithError(loaded.error.c_str());
    return;
  }
  std::optional<drape_scene::SceneWorld> scene(drape_scene::buildWorld(*loaded.scene));
  int steps = 0;
  for (auto _ : state) {
    if (steps++ == 600) {
      state.PauseTiming();
      scene.emplace(drape_scene::buildWorld(*loaded.scene));
      steps = 1;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(scene->world.step());
  }
  state.counters["steps_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(seedScene, hanging, "hanging.json")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(seedScene, net, "net.json")->Unit(benchmark::kMicrosecond);

}  // namespace
