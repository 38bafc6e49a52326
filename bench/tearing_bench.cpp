// Tearing (src/tearing.h), in drape_curtain_bench: what a cloth that can tear costs per step.
//
// tearing_hanging/n:N/tears:T is the curtain of curtain.h hanging, with (T = 1) or without (T = 0)
// a tear threshold it never reaches: the cost of the check after each step's relaxation (one pass
// over the links), which is all a cloth that can tear pays while it does not tear.
// tearing_shot/n:N/tears:T is the same curtain, pinned along its top, hit by a 0.5 kg ball at
// 25 m/s, timed over the 30 steps of the hit (its world built anew, untimed, for each run of 30):
// with T = 1 its links tear at 10 % stretch and the steps that tear rebuild the cloth; with T = 0
// it holds the ball. ms_per_step is over those steps; torn_links the links broken in them.
//
// Run: build/release/bench/drape_curtain_bench --benchmark_filter=tearing --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include "curtain.h"
#include "drape/drape.h"
#include "step_counters.h"

namespace {

constexpr int kHangingSteps = 200;
constexpr int kShotSteps = 30;

drape::ClothDef tearingCurtain(int n, bool tears, float strain) {
  drape::ClothDef cloth = curtain::clothDef(n, false);
  if (tears) cloth.structural.tearStrain = cloth.shear.tearStrain = strain;
  return cloth;
}

void tearingHanging(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool tears = state.range(1) != 0;
  drape::World world(curtain::worldDef(1));
  // A threshold far above what a hanging curtain stretches (well under 1 %): it never tears.
  const drape::ClothId cloth = world.addCloth(tearingCurtain(n, tears, 10.0f));
  for (int step = 0; step < curtain::kSettleSteps; ++step) world.step();
  const double start = curtain::nowSeconds();
  for (auto _ : state) world.step();
  setStepCounters(state, clothStepFigures(world, cloth, curtain::nowSeconds() - start, curtain::kIterations));
  if (world.clothCounts(cloth).tornLinks != 0) state.SkipWithError("the hanging curtain tore");
}

BENCHMARK(tearingHanging)
    ->Name("tearing_hanging")
    ->ArgNames({"n", "tears"})
    ->ArgsProduct({{64, 256}, {0, 1}})
    ->Iterations(kHangingSteps)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void tearingShot(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool tears = state.range(1) != 0;
  double seconds = 0.0;
  std::int64_t steps = 0, torn = 0;
  for (auto _ : state) {
    state.PauseTiming();
    drape::WorldDef def = curtain::worldDef(1);
    def.solver.substeps = 2;
    drape::World world(def);
    drape::ClothDef cloth = tearingCurtain(n, tears, 0.1f);
    cloth.pinned = drape::pinnedParticles(drape::PinPattern::FirstRow, n, n);
    world.addCloth(cloth);
    world.addSphere({{0.05f, 1.0f, 1.5f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
    state.ResumeTiming();
    const double start = curtain::nowSeconds();
    for (int step = 0; step < kShotSteps; ++step) torn += world.step().tornLinks;
    seconds += curtain::nowSeconds() - start;
    steps += kShotSteps;
  }
  state.counters["ms_per_step"] = 1000.0 * seconds / static_cast<double>(steps);
  state.counters["torn_links"] = static_cast<double>(torn) / static_cast<double>(state.iterations());
  if (tears && torn == 0) state.SkipWithError("the ball tore nothing");
}

BENCHMARK(tearingShot)
    ->Name("tearing_shot")
    ->ArgNames({"n", "tears"})
    ->ArgsProduct({{64, 128}, {0, 1}})
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
