// Steps per second of single N x N cloths: the cost of one step, all stages included.
// (The seed scenes are measured by scene_bench.cpp, which loads them from scenes/.)
//
// Run: build/release/bench/drape_bench --benchmark_counters_tabular=true
//      (add --benchmark_format=csv for CSV)

#include <benchmark/benchmark.h>

#include "benchmark_main.h"
#include "drape/drape.h"

namespace {

// A curtain pinned at its two top corners, 10 iterations, dt = 1/60, structural + shear + bend,
// settled for one second first so the benchmark measures a hanging cloth, not a falling one.
void hangingCloth(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  drape::WorldDef def;
  def.solver.iterations = 10;
  def.solver.tolerance = 0.0f;  // always 10 sweeps: the cost per projection is what is measured
  drape::World world(def);
  drape::ClothDef cloth;
  cloth.origin = {-1.0f, 2.0f, 0.0f};
  cloth.sizeU = cloth.sizeV = 2.0f;
  cloth.resolutionU = cloth.resolutionV = n;
  cloth.pinned = drape::pinnedParticles(drape::PinPattern::FirstRowEnds, n, n);
  const drape::ClothId id = world.addCloth(cloth);
  for (int step = 0; step < 60; ++step) world.step();

  for (auto _ : state) benchmark::DoNotOptimize(world.step());

  const drape::ClothCounts counts = world.clothCounts(id);
  const double constraints = counts.constraints[0] + counts.constraints[1] + counts.constraints[2];
  state.counters["particles"] = counts.particles;
  state.counters["constraints"] = constraints;
  state.counters["steps_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_projection"] =
      benchmark::Counter(1e-9 * constraints * def.solver.iterations,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(hangingCloth)->Arg(32)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) { return runBenchmarks(argc, argv); }
