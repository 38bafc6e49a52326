// Self-collision (issue 12), part of drape_curtain_bench: what ClothDef::selfCollision costs a step,
// next to the same cloth without it, on the two cases of the issue.
// - pile: a 64 x 64 cloth, 1 m square, dropped flat from 0.8 m onto a ball of radius 0.2 m on the
//   ground (tests/self_collision_test.cpp's ClothPile): the 180 timed steps are the whole drop, its
//   fall, the impact and the settling into folds, so the figure is the mean over all of it.
// - curtain: the seed scenes' N x N curtain, 2 m square, hung by its top corners in a gusting
//   breeze: after kSettleSteps, kTimedSteps are timed. It has no bending links, so at 256 x 256 its
//   slack top crumples into folds finer than its 1 cm thickness and about 8,000 pairs touch.
// - bending_curtain: the same with its skip-one bending links, which hang it in smooth folds: little
//   touches itself (the case of "little touching").
// The settings are the scenes' (4 substeps of 4 sweeps) and curtain::worldDef's for the curtain; the
// pile on 1 thread and on 2 (the machine's cores: WorldDef::threads = 0 takes them all).

#include <benchmark/benchmark.h>

#include "curtain.h"
#include "drape/drape.h"
#include "step_counters.h"

namespace {

constexpr int kPileSteps = 180;   // 3 s: the drop, from start to rest
constexpr int kSettleSteps = 60;  // 1 s: the curtain finds its swing in the breeze
constexpr int kTimedSteps = 60;

void pile(benchmark::State& state) {
  const bool on = state.range(1) != 0;
  drape::WorldDef def = curtain::worldDef(static_cast<int>(state.range(2)));
  def.solver.substeps = 4;
  def.solver.iterations = 4;
  def.ground = drape::GroundDef{};
  drape::World world(def);
  drape::ColliderDef ball;
  ball.shape = drape::SphereShape{0.2f};
  ball.transform.position = {0.0f, 0.2f, 0.0f};
  world.addCollider(ball);
  drape::ClothDef cloth;
  cloth.origin = {-0.5f, 0.8f, -0.5f};
  cloth.axisU = {1.0f, 0.0f, 0.0f};
  cloth.axisV = {0.0f, 0.0f, 1.0f};
  cloth.resolutionU = cloth.resolutionV = static_cast<int>(state.range(0));
  cloth.mass = 0.5f;
  cloth.bend.compliance = 1e-3f;
  cloth.selfCollision = on;
  const drape::ClothId id = world.addCloth(cloth);
  const double start = curtain::nowSeconds();
  for (auto _ : state) world.step();
  setStepCounters(state, clothStepFigures(world, id, curtain::nowSeconds() - start, 4));
}

void hangCurtain(benchmark::State& state, bool bend) {
  const int n = static_cast<int>(state.range(0));
  drape::WorldDef def = curtain::worldDef(1);
  drape::AirDef air;
  air.wind = {0.0f, 0.0f, 2.0f};
  air.gust.amplitude = 0.5f;
  def.air = air;
  drape::World world(def);
  drape::ClothDef cloth = curtain::clothDef(n, bend);
  cloth.selfCollision = state.range(1) != 0;
  const drape::ClothId id = world.addCloth(cloth);
  for (int step = 0; step < kSettleSteps; ++step) world.step();
  const double start = curtain::nowSeconds();
  for (auto _ : state) world.step();
  setStepCounters(state, clothStepFigures(world, id, curtain::nowSeconds() - start, curtain::kIterations));
}

void hangingCurtain(benchmark::State& state) { hangCurtain(state, false); }
void bendingCurtain(benchmark::State& state) { hangCurtain(state, true); }

BENCHMARK(pile)
    ->Name("self_collision/pile")
    ->ArgNames({"n", "on", "threads"})
    ->ArgsProduct({{64}, {0, 1}, {1, 2}})
    ->Iterations(kPileSteps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(hangingCurtain)
    ->Name("self_collision/curtain")
    ->ArgNames({"n", "on"})
    ->ArgsProduct({{64, 256}, {0, 1}})
    ->Iterations(kTimedSteps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(bendingCurtain)
    ->Name("self_collision/bending_curtain")
    ->ArgNames({"n", "on"})
    ->ArgsProduct({{64, 256}, {0, 1}})
    ->Iterations(kTimedSteps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
