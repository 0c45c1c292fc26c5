// Splitting samples over threads: the batches' one rule, for the C++ batch
// (batch.hpp) and every batch of the bindings.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <type_traits>
#include <vector>

namespace paradyn {

// How many threads to split n samples over: `threads` (0: all cores), at
// most one per 256 samples, at least one.
inline unsigned thread_count(std::size_t n, unsigned threads) {
  // Asked once: glibc reads the count from /sys on each call (microseconds).
  static const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (threads == 0) threads = cores;
  return static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(n / 256, 1)));
}

// Runs work(thread, begin, end) over [0, n) on `threads` threads, the
// calling thread one of them. One thread takes the whole range in one call.
// Several take chunks in sample order from a shared counter, so that a
// thread on a busier core takes fewer: each thread's chunks come in
// increasing order, and every chunk before a given one has been taken. A
// work that returns false (a failed sample) stops the handing out of
// further chunks.
template <typename Work>
void parallel_for(std::size_t n, unsigned threads, const Work& work) {
  if (threads <= 1) {
    work(0u, std::size_t{0}, n);
    return;
  }
  // A multiple of 8, so that the chunks keep the samples' packs (batch.cpp)
  // whatever the thread count.
  const std::size_t chunk = std::clamp<std::size_t>(n / (8 * threads), 256, 4096) / 8 * 8;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto run = [&](unsigned thread) {
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + chunk);
      if constexpr (std::is_void_v<decltype(work(thread, begin, end))>) {
        work(thread, begin, end);
      } else if (!work(thread, begin, end)) {
        stop.store(true, std::memory_order_relaxed);
      }
    }
  };
  std::vector<std::thread> workers;
  for (unsigned t = 1; t < threads; ++t) workers.emplace_back(run, t);
  run(0);
  for (std::thread& worker : workers) worker.join();
}

}  // namespace paradyn
