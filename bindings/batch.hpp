// What every batch binding shares: the samples' array type, writing a vector
// into an output row, and splitting the samples over threads.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <new>
#include <sys/mman.h>
#include <cstring>
#include <thread>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "paradyn/types.hpp"

namespace paradyn::bindings {

namespace nb = nanobind;

// N samples of 3 values, C order: q, qd, qdd, strokes...
using Samples = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;

inline void put(double* out, const Vec3& v) { std::memcpy(out, v.data(), 3 * sizeof(double)); }

// An output array of `count` doubles, freed with std::free. A large one is
// aligned to 2 MiB and its whole 2 MiB pages are asked to be huge pages: a
// page fault per 2 MiB instead of per 4 kB takes 15-20 % off a batch of
// every output (docs/performance.md). A hint: without it, small pages.
inline double* output_buffer(size_t count) {
  constexpr size_t kHugePage = size_t{2} << 20;
  const size_t bytes = std::max<size_t>(count, 1) * sizeof(double);
  void* p = nullptr;
  if (bytes < 2 * kHugePage) {
    p = std::malloc(bytes);
  } else if (posix_memalign(&p, kHugePage, bytes) != 0) {
    p = nullptr;
  }
  if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  if (bytes >= 2 * kHugePage) madvise(p, bytes / kHugePage * kHugePage, MADV_HUGEPAGE);
#endif
  return static_cast<double*>(p);
}

// How many threads to split n samples over: `threads` (0: all cores), at
// most one per 256 samples, at least one.
inline unsigned thread_count(size_t n, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<size_t>(threads, std::max<size_t>(n / 256, 1)));
}

// Runs work(share, begin, end) over [0, n) in `shares` consecutive shares,
// one thread each, the calling thread taking the last, with the GIL released.
// Shares are in sample order, so share 0 holds the first samples.
template <typename Work>
void parallel_for(size_t n, unsigned shares, const Work& work) {
  nb::gil_scoped_release release;
  std::vector<std::thread> workers;
  for (unsigned w = 0; w + 1 < shares; ++w) workers.emplace_back(work, w, n * w / shares, n * (w + 1) / shares);
  work(shares - 1, n * (shares - 1) / shares, n);
  for (std::thread& worker : workers) worker.join();
}

}  // namespace paradyn::bindings
