// What every batch binding shares: the samples' array type, writing a vector
// into an output row, and splitting the samples over threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <type_traits>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "paradyn/types.hpp"

namespace paradyn::bindings {

namespace nb = nanobind;

// N samples of 3 values, C order: q, qd, qdd, strokes...
using Samples = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;

inline void put(double* out, const Vec3& v) { std::memcpy(out, v.data(), 3 * sizeof(double)); }

// How many threads to split n samples over: `threads` (0: all cores), at
// most one per 256 samples, at least one.
inline unsigned thread_count(size_t n, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<size_t>(threads, std::max<size_t>(n / 256, 1)));
}

// Runs work(thread, begin, end) over [0, n) on `threads` threads, the
// calling thread one of them, with the GIL released. One thread takes the
// whole range in one call. Several take chunks in sample order from a shared
// counter, so that a thread on a busier core takes fewer: each thread's
// chunks come in increasing order, and every chunk before a given one has
// been taken. A work that returns false (a failed sample) stops the handing
// out of further chunks.
template <typename Work>
void parallel_for(size_t n, unsigned threads, const Work& work) {
  nb::gil_scoped_release release;
  if (threads <= 1) {
    work(0u, size_t{0}, n);
    return;
  }
  const size_t chunk = std::clamp<size_t>(n / (8 * threads), 256, 4096);
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  const auto run = [&](unsigned thread) {
    while (!stop.load(std::memory_order_relaxed)) {
      const size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) return;
      const size_t end = std::min(n, begin + chunk);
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

}  // namespace paradyn::bindings
