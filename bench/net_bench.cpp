// "Net, 500 projectiles" (issue 4), part of drape_curtain_bench: scenes/net.json (a 900-particle net
// pinned at its corners, 4 substeps x 2 sweeps, ground, damping 0.5), its cannon firing 500 balls
// into the net, one every kShotEvery steps, aimed along a golden-angle spiral so that they land all
// over the net instead of on one another; then kRestSteps more steps while they lie on the net and on
// the ground. Every step of that scenario is timed (one benchmark iteration is one step), so the
// figure is the mean step of a net that fills up, spills balls onto the ground (where resting balls
// are culled after 2 s) and holds the rest. The scene's own four scripted shots are dropped.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "curtain.h"
#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "step_counters.h"

namespace {

constexpr int kShots = 500;
constexpr int kShotEvery = 4;          // 1/15 s apart: at kMuzzleSpeed a ball is > 2 radii from the last one
constexpr int kRestSteps = 240;        // 4 s after the last shot: the pile settles, grounded balls are culled
constexpr float kMuzzleSpeed = 6.0f;   // m/s (the scene's 3 m/s would spawn balls inside each other)
constexpr float kNetHeight = 1.5f;     // y of the net in scenes/net.json, metres
constexpr float kSpiralRadius = 1.3f;  // aim points within this distance of the net's centre, metres

// Where shot k is aimed: a point of a sunflower spiral on the net (golden angle, even density).
drape::Vec3 aimFor(const drape::CannonDef& cannon, int shot) {
  const float radius = kSpiralRadius * std::sqrt((static_cast<float>(shot) + 0.5f) / kShots);
  const float angle = 2.39996323f * static_cast<float>(shot);
  const drape::Vec3 target{radius * std::cos(angle), kNetHeight, radius * std::sin(angle)};
  return {target.x - cannon.position.x, target.y - cannon.position.y, target.z - cannon.position.z};
}

// Heap bytes of the scene's cloth (and its cannon) per particle: the built world less an empty world
// of the same settings, whose sphere pool and contact buffers do not grow with the cloth. -1 where
// unknown.
double clothHeapBytesPerParticle(const drape_scene::Scene& scene) {
  const std::int64_t start = curtain::heapBytesInUse();
  std::int64_t empty = 0;
  {
    const drape::World world(scene.world);
    empty = curtain::heapBytesInUse() - start;
  }
  const std::int64_t before = curtain::heapBytesInUse();
  const drape_scene::SceneWorld built = drape_scene::buildWorld(scene);
  const std::int64_t full = curtain::heapBytesInUse() - before;
  const drape::ClothDef& cloth = scene.cloths[0].cloth;
  return start < 0 ? -1.0 : static_cast<double>(full - empty) / (cloth.resolutionU * cloth.resolutionV);
}

void netProjectiles(benchmark::State& state) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/net.json");
  if (!loaded.ok() || loaded.scene->cannons.empty() || loaded.scene->cloths.empty()) {
    state.SkipWithError(loaded.ok() ? "scenes/net.json has no cannon or no cloth" : loaded.error.c_str());
    return;
  }
  drape_scene::Scene scene = *loaded.scene;
  scene.world.threads = static_cast<int>(state.range(0));
  scene.world.maxSpheres = kShots + 100;  // never refuse a shot, whatever is still live
  scene.cannons[0].cannon.fireTimes.clear();
  scene.cannons[0].cannon.launch.speed = kMuzzleSpeed;
  const double heapBytesPerParticle = clothHeapBytesPerParticle(scene);
  drape_scene::SceneWorld built = drape_scene::buildWorld(scene);
  drape::World& world = built.world;
  const drape::CannonId cannon = built.cannons[0];
  const drape::CannonDef cannonDef = world.cannon(cannon);

  int step = 0, fired = 0, liveMost = 0;
  double liveSum = 0.0, contactSum = 0.0;
  const double start = curtain::nowSeconds();
  for (auto _ : state) {
    if (step % kShotEvery == 0 && fired < kShots) {
      world.aimCannon(cannon, aimFor(cannonDef, fired));
      if (world.fire(cannon).isValid()) ++fired;
    }
    const drape::StepResult result = world.step();
    liveMost = std::max(liveMost, result.liveSpheres);
    liveSum += result.liveSpheres;
    contactSum += result.contacts;
    ++step;
  }
  const double seconds = curtain::nowSeconds() - start;

  // Per sweep of the links; the contacts, which dominate once hundreds of balls lie on the net, are in
  // the step time too, so ns_per_constraint_iteration is not comparable with the curtain's.
  StepFigures figures =
      clothStepFigures(world, built.cloths[0], seconds, scene.world.solver.substeps * scene.world.solver.iterations);
  figures.heapBytesPerParticle = heapBytesPerParticle;
  figures.spheresFired = fired;
  figures.spheresLiveMax = liveMost;
  figures.spheresLiveMean = liveSum / static_cast<double>(state.iterations());
  figures.spheresLiveEnd = world.liveSphereCount();
  figures.contactsMean = contactSum / static_cast<double>(state.iterations());
  setStepCounters(state, figures);
}

BENCHMARK(netProjectiles)
    ->Name("net_500_projectiles")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(kShots* kShotEvery + kRestSteps)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
