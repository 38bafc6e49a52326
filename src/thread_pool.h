#pragma once
// A small pool of worker threads for the data-parallel stages of a step (cloth integration, patch
// bounds, a cloth's relaxation sweep). The calling thread is worker 0 and takes its share too, so a
// pool of one thread has no workers and runs everything inline. Work is split by index into fixed
// shares whose results do not depend on the split (per particle, per patch, or the wavefront sweep
// of wavefront.h, which keeps the literal order of every pair of projections that share a
// particle), so the step gives the same bytes for every thread count.
//
// Waiting workers spin briefly (the next stage is often microseconds away) and then sleep on the atomic,
// so an idle world costs no CPU (the demo's renderer needs the other core).

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "drape/world_def.h"

namespace drape {

class ThreadPool {
 public:
  // threads >= 1: the caller plus threads - 1 workers.
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return size_; }
  // Stops the workers and starts threads - 1 new ones.
  void resize(int threads);

  // Calls task(context, worker) once for every worker in [0, size()), at the same time; returns when
  // all have returned.
  void run(void (*task)(void* context, int worker), void* context);

  // Calls body(worker) for every worker, as run().
  template <class Body>
  void forEachWorker(Body& body) {
    run([](void* context, int worker) { (*static_cast<Body*>(context))(worker); }, &body);
  }

 private:
  void start(int threads);
  void stop();
  void workerLoop(int worker, std::uint32_t generation);

  int size_ = 1;
  std::vector<std::thread> workers_;
  void (*task_)(void*, int) = nullptr;
  void* context_ = nullptr;
  std::atomic<std::uint32_t> generation_{0};  // bumped once per run (and once to stop)
  std::atomic<int> pending_{0};               // workers still inside the current task
  std::atomic<bool> stopping_{false};
};

// The share [begin, end) of count items that worker `worker` of `workers` takes: contiguous, in
// order, cut at multiples of align (so vector kernels see aligned chunks), the last share taking the
// rest.
struct Share {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};
Share shareOf(std::uint32_t count, int worker, int workers, std::uint32_t align);

// Calls body(worker, workers) for every worker of the pool at once when split is true and the pool
// has several threads, otherwise body(0, 1) on the calling thread. Returns the largest value a body
// returned (bodies return a float maximum, such as the largest violation they met).
template <class Body>
float parallelMax(ThreadPool& pool, bool split, Body&& body) {
  const int workers = split ? pool.size() : 1;
  if (workers == 1) return body(0, 1);
  struct alignas(64) Slot {  // one cache line each: no false sharing between workers
    float value = 0.0f;
  };
  Slot slots[kMaxThreads];
  auto share = [&](int worker) { slots[worker].value = body(worker, workers); };
  pool.forEachWorker(share);
  float largest = 0.0f;
  for (int w = 0; w < workers; ++w) largest = largest > slots[w].value ? largest : slots[w].value;
  return largest;
}

// Particles per thread below which a cloth is stepped on one thread. Every stage of a cloth is split
// or none is: a stage on one thread after a split one moves the other core's half of the cloth back
// through the caches. Measured: a 128 x 128 curtain (16k particles) was 30 % slower on two threads,
// 192 x 192 (37k) 1.4 times faster.
inline constexpr std::uint32_t kMinParticlesPerThread = 12288;

// Whether a cloth of that many particles is large enough to split between the pool's threads (a
// cloth's stages ask splitsNow in cloth.h, which also asks the cloth's SplitGovernor).
inline bool worthSplitting(std::size_t particles, const ThreadPool& pool) {
  return pool.size() > 1 && particles >= std::size_t{kMinParticlesPerThread} * static_cast<std::size_t>(pool.size());
}

// Shares of particles (and of per-particle arrays) start at multiples of 16: whole cache lines,
// aligned vectors.
inline constexpr std::uint32_t kParticleAlign = 16;

// Calls body(begin, end) on the workers' shares of [0, count) (shareOf) when split is true, otherwise
// body(0, count) on the calling thread; returns the largest value body returned.
template <class Body>
float parallelMaxOverRange(ThreadPool& pool, bool split, std::uint32_t count, Body&& body) {
  return parallelMax(pool, split, [&](int worker, int workers) {
    const Share s = shareOf(count, worker, workers, kParticleAlign);
    return s.end > s.begin ? body(s.begin, s.end) : 0.0f;
  });
}

// Threads of the machine (at least 1).
int hardwareThreads();

}  // namespace drape
