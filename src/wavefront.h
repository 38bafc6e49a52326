#pragma once
// The order of one relaxation sweep over a large cloth: a wavefront over tiles (bands of rows), so
// that the cloth is read from memory once per sweep instead of once per batch.
//
// A sweep projects the stages 0 .. K-1 of a cloth (its constraint batches, then its tethers) one
// after another. Done literally, each stage streams the whole cloth through the caches: for a
// million particles that is 9 trips to memory per sweep, and the sweep runs at memory speed. The
// wavefront takes stage k of tile t in step t + k instead, stages in order within a step: stage k
// works one tile behind stage k - 1, on rows that are still in cache. A constraint reaches at most
// one tile down (tiles are at least as tall as the longest link), so stage k of tile t touches only
// what stage k - 1 of tiles t - 1, t and t + 1 touch, and all of those come earlier. The order of
// every pair of projections that share a particle is therefore that of the literal order, and the
// result is the same bytes.
//
// Threads take contiguous regions of tiles and run the same wavefront within them, mirrored in
// turn: worker 0 sweeps up from the seam it shares with worker 1, which sweeps down from it; worker
// 2 sweeps up towards worker 1 from its seam with worker 3, and so on. Projections of two workers
// share particles only in the two tiles at a seam, and there the numbering of steps puts them in the
// literal order too (where two workers sweep towards each other, because their regions differ by at
// most one tile). A worker about to work on a seam tile waits until its neighbour has finished every
// step-and-stage numbered before, so the bytes do not depend on the thread count either.

#include <atomic>
#include <cstdint>
#include <thread>

#include "drape/world_def.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace drape {

// The tiles [begin, end) one worker sweeps, and which way.
struct TileRegion {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool upward = false;    // from end - 1 towards begin
  bool hasAbove = false;  // tile begin - 1 belongs to worker - 1
  bool hasBelow = false;  // tile end belongs to worker + 1

  std::uint32_t size() const { return end - begin; }
  // The tile a worker reaches d tiles into its sweep.
  std::uint32_t tile(std::uint32_t d) const { return upward ? end - 1 - d : begin + d; }
};

// Worker `worker` of `workers` (workers <= tiles): regions of tiles / workers or one more tiles, in
// order; even workers sweep up, odd ones down.
inline TileRegion tileRegionOf(std::uint32_t tiles, int worker, int workers) {
  const auto w = static_cast<std::uint32_t>(worker);
  const auto n = static_cast<std::uint32_t>(workers);
  const std::uint32_t base = tiles / n, extra = tiles % n;
  TileRegion region;
  region.begin = w * base + (w < extra ? w : extra);
  region.end = region.begin + base + (w < extra ? 1 : 0);
  region.upward = (w % 2) == 0;
  region.hasAbove = w > 0;
  region.hasBelow = w + 1 < n;
  return region;
}

// How far each worker of one sweep has come: every slot (step * stages + stage) below the count it
// published is finished. One cache line per worker.
class SweepProgress {
 public:
  void reset(int workers) {
    for (int w = 0; w < workers; ++w) done_[w].value.store(0, std::memory_order_relaxed);
  }
  void publish(int worker, std::uint32_t slots) { done_[worker].value.store(slots, std::memory_order_release); }
  // Returns once worker has finished `slots` slots. Spins briefly (a neighbour is usually a few
  // microseconds behind), then yields, for when there are more workers than cores: 3 threads on 2
  // cores ran a large scene at 28 steps/s with 4,096 spins, 61 with 256 (2 threads: 125 either way).
  void waitFor(int worker, std::uint32_t slots) const {
    const std::atomic<std::uint32_t>& done = done_[worker].value;
    for (int spin = 0; done.load(std::memory_order_acquire) < slots; ++spin) {
      if (spin < 256) {
        pause();
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }
  struct alignas(64) Counter {
    std::atomic<std::uint32_t> value{0};
  };
  Counter done_[kMaxThreads];
};

// Sweeps one worker's region: stage(stage, tile) for every stage of every tile, in wavefront order,
// waiting on neighbours at seam tiles. Returns the largest value stage returned.
template <class Stage>
float sweepRegion(const TileRegion& region, int worker, std::uint32_t stages, SweepProgress* progress, Stage&& stage) {
  float largest = 0.0f;
  const std::uint32_t depth = region.size();
  std::uint32_t slot = 0;  // step * stages + k
  for (std::uint32_t step = 0; step + 1 < depth + stages; ++step) {
    for (std::uint32_t k = 0; k < stages; ++k, ++slot) {
      if (step < k || step - k >= depth) continue;
      const std::uint32_t d = step - k;
      const std::uint32_t tile = region.tile(d);
      if (progress != nullptr) {
        progress->publish(worker, slot);
        if (tile == region.begin && region.hasAbove) progress->waitFor(worker - 1, slot);
        if (tile + 1 == region.end && region.hasBelow) progress->waitFor(worker + 1, slot);
      }
      const float value = stage(k, tile);
      largest = largest > value ? largest : value;
    }
  }
  // Everything: a neighbour with a deeper region numbers its slots further than this one has any.
  if (progress != nullptr) progress->publish(worker, UINT32_MAX);
  return largest;
}

}  // namespace drape
