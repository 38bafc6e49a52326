// drape_curtain_bench: the curtain of issue 4 ("Performance: measured side by side against Bullet")
// at N = 30 .. 1024 on 1 and 2 threads, with and without bend links, and the net scene catching 500
// projectiles (net_bench.cpp, when the scene loader is built). The curtain is defined in curtain.h;
// the method is in bench/README.md.
//
// Each curtain benchmark settles its cloth for one second (60 steps, untimed), then times a fixed
// number of steps (more for small N, so that every size runs for about half a second) in wall
// time, since the step may use several threads. Counters: particles, constraints (distance
// constraints, tethers not counted), threads (as the world reports them), ms_per_step, steps_per_s,
// ns_per_constraint_iteration (step time / (constraints x 10 sweeps): it includes integration,
// tethers and bounds), bytes_per_particle (the library's ClothCounts::bytes over the particles) and
// heap_bytes_per_particle (heap bytes the cloth added, measured with glibc's mallinfo2, as a check).
//
// Run:  build/release/bench/drape_curtain_bench --benchmark_counters_tabular=true
// CSV:  build/release/bench/drape_curtain_bench --benchmark_out=FILE.csv --benchmark_out_format=csv
//       (the table still goes to the terminal); bench/run_benchmarks.sh DIR writes all the CSVs.
// Also: --simd=scalar|avx2|avx512 forces a kernel, as in drape_bench; --benchmark_filter=REGEX picks
// benchmarks by name (curtain/..., curtain_bend/..., curtain_busy/..., net_500_projectiles/...).
//
// curtain_busy/n:N/threads:T is the curtain while threads of the benchmark spin on every core but
// one, as other programs on a loaded machine: more threads must never be slower than one there.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "benchmark_main.h"
#if defined(DRAPE_BENCH_MESH_DIR)
#include "drape_mesh/mesh_file.h"
#endif
#include "curtain.h"
#include "drape/drape.h"
#include "mesh_shapes.h"
#include "step_counters.h"

namespace {

constexpr int kSizes[] = {30, 64, 128, 256, 512, 1024};
constexpr int kThreadCounts[] = {1, 2};

// About 8 million particle-steps per benchmark (about half a second at any N), at least 20 steps
// so that the 1024 x 1024 cloth (4 million constraints, ~0.1 s a step) is timed over two seconds.
std::int64_t timedSteps(int n) { return std::max<std::int64_t>(20, 8'000'000 / (std::int64_t{n} * n)); }

// Threads that keep every core but one busy while they live, as other programs on a loaded machine:
// the curtain_busy cases check that more threads are never slower than one there.
class BusyCores {
 public:
  BusyCores() {
    const int others = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
    for (int k = 0; k < others; ++k) {
      spinners_.emplace_back([this] {
        while (!stop_.load(std::memory_order_relaxed)) {
        }
      });
    }
  }
  ~BusyCores() {
    stop_.store(true);
    for (std::thread& spinner : spinners_) spinner.join();
  }
  BusyCores(const BusyCores&) = delete;
  BusyCores& operator=(const BusyCores&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> spinners_;
};

// Times the steps of a world with one cloth, built by addCloth, after it has settled for a second:
// the counters of step_counters.h, with the heap bytes the cloth added. air: the world's, if any.
template <class Def>
void clothBenchmark(benchmark::State& state, const Def& def, int threads,
                    const std::optional<drape::AirDef>& air = std::nullopt) {
  drape::WorldDef worldDef = curtain::worldDef(threads);
  worldDef.air = air;
  drape::World world(worldDef);
  const std::int64_t heapBefore = curtain::heapBytesInUse();
  const drape::ClothId id = world.addCloth(def);
  for (int step = 0; step < curtain::kSettleSteps; ++step) world.step();
  const std::int64_t heapAfter = curtain::heapBytesInUse();

  const double start = curtain::nowSeconds();
  for (auto _ : state) benchmark::DoNotOptimize(world.step());
  const double seconds = curtain::nowSeconds() - start;

  StepFigures figures = clothStepFigures(world, id, seconds, curtain::kIterations);
  if (heapBefore >= 0) figures.heapBytesPerParticle = static_cast<double>(heapAfter - heapBefore) / figures.particles;
  setStepCounters(state, figures);
}

void curtainBenchmark(benchmark::State& state, int n, int threads, bool bend) {
  clothBenchmark(state, curtain::clothDef(n, bend), threads);
}

#if defined(DRAPE_BENCH_MESH_DIR)
// A mesh file of scripts/make_meshes.py --bench (written into the build tree), read as any OBJ file
// is: the same file drape_peers gives every engine. Fails the benchmark if it cannot be read.
std::optional<drape::MeshClothDef> benchMesh(benchmark::State& state, const char* file) {
  const drape_mesh::MeshLoad load = drape_mesh::loadMeshFile(std::string(DRAPE_BENCH_MESH_DIR) + "/" + file);
  if (!load.ok()) {
    state.SkipWithError(load.error.c_str());
    return std::nullopt;
  }
  drape::MeshClothDef def;
  def.positions = load.mesh->positions;
  def.triangles = load.mesh->triangles;
  def.mass = curtain::kMass;
  return def;
}
#endif

// The curtain as a triangle mesh (the grid triangulated as the library triangulates its own, what
// an OBJ export of it holds): the same particles, pins and size, the mesh's three families, or
// without bend (curtain_mesh_links: then exactly the built-in curtain's links, its edges and both
// diagonals of every cell, so only the representation differs). N = 256 is read from grid_256.obj
// where the bench meshes are built, other sizes are made in memory.
void curtainMeshBenchmark(benchmark::State& state, int n, int threads, bool bend) {
  drape::MeshClothDef def = mesh_shapes::gridMesh(n, curtain::kSize, curtain::kTop);
#if defined(DRAPE_BENCH_MESH_DIR)
  if (n == 256) {
    std::optional<drape::MeshClothDef> file = benchMesh(state, "grid_256.obj");
    if (!file) return;
    file->pinned = def.pinned;  // the file's vertices are the grid's, in its order: (0, 0) and (N-1, 0)
    def = std::move(*file);
  }
#endif
  def.bend.enabled = bend;
  clothBenchmark(state, def, threads);
}

#if defined(DRAPE_BENCH_MESH_DIR)
// An irregular mesh: disc_50k.obj, 50,311 vertices in 129 jittered concentric rings, 2 m across at
// y = 2, pinned along its rim (the last 774 vertices of the file, its outer ring), sagging under
// gravity; the mesh's default families.
void discMeshBenchmark(benchmark::State& state, int threads) {
  constexpr int kRings = 129;
  std::optional<drape::MeshClothDef> def = benchMesh(state, "disc_50k.obj");
  if (!def) return;
  def->pinned = mesh_shapes::discRim(kRings);
  clothBenchmark(state, *def, threads);
}
#endif

// The curtain in a 5 m/s wind blowing through it (along z) with gusts of 30 % of it, a metre and a
// second apart: drag and lift on every triangle, every substep. Against curtain/n:N in the same run,
// the cost of the air.
void airCurtainBenchmark(benchmark::State& state, int n, int threads) {
  drape::AirDef air;
  air.wind = {0.0f, 0.0f, 5.0f};
  air.gust = {0.3f, 1.0f, 1.0f, 1};
  clothBenchmark(state, curtain::clothDef(n, false), threads, air);
}

void busyCurtainBenchmark(benchmark::State& state, int n, int threads) {
  const BusyCores busy;
  curtainBenchmark(state, n, threads, false);
}

void registerCurtains() {
  for (const bool bend : {false, true}) {
    for (const int n : kSizes) {
      for (const int threads : kThreadCounts) {
        const std::string name = std::string(bend ? "curtain_bend" : "curtain") + "/n:" + std::to_string(n) +
                                 "/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), curtainBenchmark, n, threads, bend)
            ->Iterations(timedSteps(n))
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  for (const bool bend : {true, false}) {
    for (const int n : {30, 256}) {
      for (const int threads : kThreadCounts) {
        const std::string name = std::string(bend ? "curtain_mesh" : "curtain_mesh_links") + "/n:" + std::to_string(n) +
                                 "/threads:" + std::to_string(threads);
        benchmark::RegisterBenchmark(name.c_str(), curtainMeshBenchmark, n, threads, bend)
            ->Iterations(timedSteps(n))
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
#if defined(DRAPE_BENCH_MESH_DIR)
  for (const int threads : kThreadCounts) {
    const std::string name = "disc_mesh/vertices:50311/threads:" + std::to_string(threads);
    benchmark::RegisterBenchmark(name.c_str(), discMeshBenchmark, threads)
        ->Iterations(timedSteps(224))
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
#endif
  for (const int n : {30, 256}) {
    for (const int threads : kThreadCounts) {
      const std::string name = "curtain_air/n:" + std::to_string(n) + "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), airCurtainBenchmark, n, threads)
          ->Iterations(timedSteps(n))
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (const int n : {256, 1024}) {
    for (const int threads : kThreadCounts) {
      const std::string name = "curtain_busy/n:" + std::to_string(n) + "/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(name.c_str(), busyCurtainBenchmark, n, threads)
          ->Iterations(timedSteps(n))
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) { return runBenchmarks(argc, argv, registerCurtains); }
