// engine/src/stages/parallel.h — fork/join helpers for preprocessing (private).
//
// Results never depend on the number of threads: work is split only where
// every index is computed independently (each writes its own slots), and
// what is combined across threads is combined in a fixed order or is an
// integer sum.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace morph::detail {

/// The number of threads to use: `requested`, or one per core when 0.
inline unsigned threadCount(unsigned requested) {
  if (requested) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

/// Workers for `items` independent items handed out in chunks of `chunk`:
/// `threads` (see threadCount), but no more than there are chunks, and at
/// least `least` when threads allows (a stage with that many chains).
inline unsigned workersFor(unsigned threads, size_t items, size_t chunk, unsigned least) {
  const size_t chunks = (items + chunk - 1) / std::max<size_t>(chunk, 1);
  const size_t cap = std::max<size_t>(chunks, least);
  return unsigned(std::min<size_t>(threadCount(threads), std::max<size_t>(cap, 1)));
}

/// Calls work(w) for w = 0 … workers−1, w = 0 on the calling thread, the
/// others each on a thread of its own, and returns when all have returned.
template <typename Work>
void runWorkers(unsigned workers, Work work) {
  std::vector<std::thread> pool;
  pool.reserve(workers > 0 ? workers - 1 : 0);
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back([&work, w] { work(w); });
  work(0u);
  for (std::thread& t : pool) t.join();
}

/// Hands out [0, n) in consecutive chunks to whichever thread asks next, so
/// threads that start late or run slowly take fewer.
class ChunkQueue {
 public:
  ChunkQueue(size_t n, size_t chunk) : n_(n), chunk_(std::max<size_t>(chunk, 1)) {}
  /// The next chunk [*begin, *end), or false when none is left.
  bool take(size_t* begin, size_t* end) {
    const size_t b = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (b >= n_) return false;
    *begin = b;
    *end = std::min(n_, b + chunk_);
    return true;
  }

 private:
  std::atomic<size_t> next_{0};
  size_t n_, chunk_;
};

/// Counts down from `count`; wait() returns once every party has arrived.
/// Waiting yields the core: it is for short waits between fork and join.
class Countdown {
 public:
  explicit Countdown(int count) : left_(count) {}
  void arrive() { left_.fetch_sub(1, std::memory_order_acq_rel); }
  void wait() const {
    while (left_.load(std::memory_order_acquire) > 0) std::this_thread::yield();
  }

 private:
  std::atomic<int> left_;
};

}  // namespace morph::detail
