// The wavefront sweep (src/wavefront.h) reorders a sweep's projections tile by tile and splits it
// between threads; it must give exactly the bytes of the literal order, batch after batch over the
// whole cloth. A white-box test: it builds cloths with chosen tile heights, which the library
// otherwise picks from the resolution.

#include "wavefront.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "cloth.h"
#include "distance_solver.h"
#include "drape/simd.h"
#include "test_support.h"
#include "thread_pool.h"

namespace drape {
namespace {

// A ragged cloth big enough to be split between three threads, with every family (bend links reach
// two rows down), compliant shear links, a softer bend family and tethers.
ClothDef raggedCloth() {
  ClothDef def = test::makeCurtain(211, 4.0f, 4.2f, PinPattern::FirstRowEnds);
  def.resolutionV = 187;
  def.shear.compliance = 1e-6f;
  def.bend.stiffness = 0.7f;
  return def;
}

// The cloth's positions after `sweeps` sweeps from a jittered start (so every link is violated),
// solved with tiles of tileRows rows (0: the library's choice) on `threads` threads.
std::vector<float> sweptPositions(const ClothDef& def, int tileRows, int threads, bool sqrtApproximation,
                                  int sweeps = 6) {
  Cloth cloth = makeCloth(def);
  cloth.topology = std::make_shared<const ClothTopology>(buildGridTopology(def, tileRows));
  std::mt19937 random(7);
  std::uniform_real_distribution<float> jitter(-0.004f, 0.004f);
  ParticleArrays& p = cloth.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.inverseMass[k] == 0.0f) continue;
    p.x[k] += jitter(random);
    p.y[k] += jitter(random) - 0.002f;  // and a little down, so that tethers pull too
    p.z[k] += jitter(random);
  }
  ThreadPool pool(threads);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    resetMultipliers(cloth);
    solveClothConstraints(cloth, 1.0f / 60.0f, sqrtApproximation, pool);
  }
  std::vector<float> state(p.x.data(), p.x.data() + p.size());
  state.insert(state.end(), p.y.data(), p.y.data() + p.size());
  state.insert(state.end(), p.z.data(), p.z.data() + p.size());
  return state;
}

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// At the scalar level too: the thread sanitizer (scripts/test.sh) sees plain loads and stores, not
// the vector kernels' gathers and scatters, so only there does it check the seams between workers.
TEST(Wavefront, EveryTileHeightAndThreadCountGivesTheBytesOfTheLiteralOrder) {
  const ClothDef def = raggedCloth();
  ASSERT_TRUE(worthSplitting(static_cast<std::size_t>(def.resolutionU) * def.resolutionV, ThreadPool(3)));
  const SimdLevel detected = detectedSimdLevel();
  for (const SimdLevel level : {SimdLevel::Scalar, detected}) {
    setSimdLevel(level);
    for (const bool sqrtApproximation : {false, true}) {
      // One tile as tall as the cloth: stage k of tile 0 in step k, i.e. batch after batch.
      const std::vector<float> literal = sweptPositions(def, def.resolutionV, 1, sqrtApproximation);
      for (const int tileRows : {2, 3, 7, 0}) {
        for (const int threads : {1, 2, 3}) {
          EXPECT_TRUE(sameBytes(sweptPositions(def, tileRows, threads, sqrtApproximation), literal))
              << "tiles of " << tileRows << " rows, " << threads << " threads, sqrt approximation " << sqrtApproximation
              << ", " << simdLevelName(level);
        }
      }
    }
  }
  setSimdLevel(detected);
}

TEST(Wavefront, RegionsCoverTheTilesInOrderAndDifferByAtMostOneTile) {
  for (const std::uint32_t tiles : {1u, 2u, 5u, 16u, 95u}) {
    for (int workers = 1; workers <= 5 && static_cast<std::uint32_t>(workers) <= tiles; ++workers) {
      std::uint32_t next = 0;
      for (int w = 0; w < workers; ++w) {
        const TileRegion region = tileRegionOf(tiles, w, workers);
        EXPECT_EQ(region.begin, next);
        EXPECT_GE(region.size(), tiles / workers);
        EXPECT_LE(region.size(), tiles / workers + 1);
        EXPECT_EQ(region.upward, w % 2 == 0);
        EXPECT_EQ(region.hasAbove, w > 0);
        EXPECT_EQ(region.hasBelow, w + 1 < workers);
        next = region.end;
      }
      EXPECT_EQ(next, tiles);
    }
  }
}

// What the sweep must guarantee, checked on its trace: stage k of a tile runs once, and after stage
// k - 1 of that tile and of both its neighbours has finished, whichever worker ran them. The stages
// take uneven times, so that workers drift apart unless the waits at the seams hold them.
TEST(Wavefront, EachStageOfATileFollowsThePreviousStageOfItAndItsNeighbours) {
  constexpr std::uint32_t kStages = 9;
  for (const std::uint32_t tiles : {1u, 4u, 13u}) {
    for (const int workers : {1, 2, 3}) {
      if (static_cast<std::uint32_t>(workers) > tiles) continue;
      std::atomic<int> clock{0};
      std::vector<std::atomic<int>> started(kStages * tiles), finished(kStages * tiles);
      for (auto& t : started) t = -1;
      for (auto& t : finished) t = -1;
      ThreadPool pool(workers);
      SweepProgress progress;
      auto stage = [&](std::uint32_t k, std::uint32_t tile) {
        EXPECT_EQ(started[k * tiles + tile].exchange(clock++), -1) << "stage " << k << " of tile " << tile << " twice";
        volatile float sink = 0.0f;
        for (std::uint32_t spin = 0; spin < 2000 * ((k * 7 + tile * 3) % 5); ++spin) sink = sink + 1.0f;
        finished[k * tiles + tile] = clock++;
        return 0.0f;
      };
      auto sweep = [&](int worker) {
        sweepRegion(tileRegionOf(tiles, worker, workers), worker, kStages, workers > 1 ? &progress : nullptr, stage);
      };
      pool.forEachWorker(sweep);
      for (std::uint32_t k = 0; k < kStages; ++k) {
        for (std::uint32_t tile = 0; tile < tiles; ++tile) {
          const int start = started[k * tiles + tile];
          ASSERT_GE(start, 0) << "stage " << k << " of tile " << tile << " never ran";
          if (k == 0) continue;
          for (std::uint32_t before = tile == 0 ? 0 : tile - 1; before <= tile + 1 && before < tiles; ++before) {
            EXPECT_LT(finished[(k - 1) * tiles + before], start)
                << tiles << " tiles, " << workers << " workers: stage " << k << " of tile " << tile
                << " began before stage " << k - 1 << " of tile " << before << " ended";
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace drape
