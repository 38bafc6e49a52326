#include "thread_pool.h"

#include <algorithm>

#include "denormals.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace drape {
namespace {

// About 50 to 100 microseconds of spinning before sleeping: longer than the gap between two batches
// of a large cloth, shorter than a frame of a renderer sharing the machine.
constexpr int kSpins = 4000;

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

ThreadPool::ThreadPool(int threads) { start(threads); }

ThreadPool::~ThreadPool() { stop(); }

void ThreadPool::resize(int threads) {
  if (threads == size_) return;
  stop();
  start(threads);
}

void ThreadPool::start(int threads) {
  size_ = std::max(1, threads);
  stopping_.store(false, std::memory_order_relaxed);
  workers_.reserve(static_cast<std::size_t>(size_ - 1));
  // Read before any worker starts: a worker that read it itself could miss a run begun meanwhile.
  const std::uint32_t generation = generation_.load(std::memory_order_relaxed);
  for (int worker = 1; worker < size_; ++worker)
    workers_.emplace_back(&ThreadPool::workerLoop, this, worker, generation);
}

void ThreadPool::stop() {
  if (workers_.empty()) return;
  stopping_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& worker : workers_) worker.join();
  workers_.clear();
  size_ = 1;
}

void ThreadPool::run(void (*task)(void*, int), void* context) {
  if (size_ == 1) {
    task(context, 0);
    return;
  }
  task_ = task;
  context_ = context;
  pending_.store(size_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes task_ and context_
  generation_.notify_all();
  task(context, 0);
  for (int spin = 0;; ++spin) {
    const int left = pending_.load(std::memory_order_acquire);
    if (left == 0) break;
    if (spin < kSpins)
      relax();
    else
      pending_.wait(left, std::memory_order_acquire);
  }
}

void ThreadPool::workerLoop(int worker, std::uint32_t seen) {
  const DenormalsAsZero denormalsAsZero;  // as the calling thread during a step: the same bytes
  for (;;) {
    for (int spin = 0; generation_.load(std::memory_order_acquire) == seen; ++spin) {
      if (spin < kSpins)
        relax();
      else
        generation_.wait(seen, std::memory_order_acquire);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stopping_.load(std::memory_order_relaxed)) return;
    task_(context_, worker);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

Share shareOf(std::uint32_t count, int worker, int workers, std::uint32_t align) {
  auto cut = [&](int w) -> std::uint32_t {
    if (w >= workers) return count;
    const std::uint64_t exact =
        std::uint64_t{count} * static_cast<std::uint64_t>(w) / static_cast<std::uint64_t>(workers);
    return std::min(count, static_cast<std::uint32_t>(exact / align * align));
  };
  return {cut(worker), cut(worker + 1)};
}

int hardwareThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

}  // namespace drape
