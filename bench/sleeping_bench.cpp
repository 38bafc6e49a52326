// Sleeping (issue 12 item 7), part of drape_curtain_bench: an N x N sheet lying on the ground,
// 2 m x 2 m as the curtain, with the curtain's solver (one substep of exactly 10 sweeps), stepped
//   mode 0: with sleeping off (every step integrates, bounds and sweeps it),
//   mode 1: with sleeping on but never long enough to sleep (SleepDef::seconds = 10^4): what the
//           stillness test adds to an awake cloth,
//   mode 2: asleep (sleeping on with the defaults, stepped until it sleeps).
// The target: asleep costs at most 5 % of awake (mode 2 / mode 0).

#include <benchmark/benchmark.h>

#include "curtain.h"
#include "drape/drape.h"

namespace {

constexpr int kSettleSteps = 120;  // 2 s: the sheet lands (5 cm) and stops
constexpr int kMostSteps = 1200;   // it falls asleep well within 20 s

void sleepingSheet(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  drape::WorldDef def = curtain::worldDef(1);
  def.ground = drape::GroundDef{0.0f, 0.5f};
  def.sleep.enabled = mode != 0;
  if (mode == 1) def.sleep.seconds = drape::kMaxSleepSeconds;
  drape::World world(def);
  drape::ClothDef sheet = curtain::clothDef(n, false);
  sheet.origin = {-0.5f * curtain::kSize, 0.05f, -0.5f * curtain::kSize};
  sheet.axisV = {0.0f, 0.0f, 1.0f};
  sheet.pinned.clear();
  const drape::ClothId cloth = world.addCloth(sheet);
  for (int step = 0; step < kSettleSteps; ++step) world.step();
  for (int step = 0; mode == 2 && !world.isSleeping(cloth) && step < kMostSteps; ++step) world.step();
  if (world.isSleeping(cloth) != (mode == 2)) {
    state.SkipWithError(mode == 2 ? "the sheet never fell asleep" : "the sheet fell asleep");
    return;
  }
  for (auto _ : state) world.step();
  state.counters["asleep"] = world.isSleeping(cloth) ? 1.0 : 0.0;
}

BENCHMARK(sleepingSheet)
    ->Name("sleeping_sheet")
    ->ArgNames({"n", "mode"})
    ->ArgsProduct({{64, 256}, {0, 1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
