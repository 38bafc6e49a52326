// Frames of the seed scenes drawn offscreen (EGL, Mesa llvmpipe when there is no GPU) at 1280x720:
// one simulation step and one Renderer::draw per iteration, waited for with glFinish. The demo's own
// frame rate under Xvfb, which adds ImGui and the swap, is measured by bench/demo_fps.sh.
//   build/release/bench/drape_render_bench [--benchmark_filter=net]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "drape_render/offscreen.h"
#include "drape_render/renderer.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

void renderScene(benchmark::State& state, const char* name) {
  const int samples = static_cast<int>(state.range(0));
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
  drape_render::OffscreenTarget target(kWidth, kHeight, samples);
  if (!loaded.ok() || !target.error().empty()) {
    state.SkipWithError((loaded.error + target.error()).c_str());
    return;
  }
  drape_render::Renderer renderer;
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(*loaded.scene);
  const drape_render::Camera camera{loaded.scene->camera->position, loaded.scene->camera->target,
                                    loaded.scene->camera->fov};
  // Past the first shots, with the driver's shaders compiled.
  for (int i = 0; i < 90; ++i) {
    sceneWorld.world.step();
    renderer.draw(sceneWorld.world, camera, kWidth, kHeight);
  }
  target.finish();
  for (auto _ : state) {
    sceneWorld.world.step();
    target.bind();
    renderer.draw(sceneWorld.world, camera, kWidth, kHeight);
    target.finish();
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(drape_render::Renderer::rendererName() + (samples > 0 ? ", MSAA " + std::to_string(samples) : ""));
}

void BM_RenderHanging(benchmark::State& state) { renderScene(state, "hanging.json"); }
void BM_RenderNet(benchmark::State& state) { renderScene(state, "net.json"); }

BENCHMARK(BM_RenderHanging)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderNet)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
