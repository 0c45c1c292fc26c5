// The output arrays of the batches (inverse model, forward kinematics,
// workspace measures). The buffers of a dropped result are kept
// for the next batch that asks for the same size (a loop over equal chunks,
// repeated calls): reused memory costs no page faults, which otherwise take
// 10-30 % of a batch (docs/performance.md). At most kKeptBytes stay kept,
// the oldest freed first.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <new>
#include <sys/mman.h>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

namespace paradyn::bindings {

class OutputBuffers {
 public:
  static constexpr size_t kKeptBytes = size_t{256} << 20;

  // Room for `bytes` (at least one), 64-byte aligned; give it back with release().
  static void* acquire(size_t bytes) {
    bytes = std::max<size_t>(bytes, 1);
    if (void* kept = instance().take(bytes)) return kept;
    return allocate(bytes);
  }

  // For a capsule's destructor: keeps the buffer for reuse, or frees it.
  static void release(void* buffer) noexcept { instance().keep(buffer); }

 private:
  // Each buffer starts with a header that holds its size.
  static constexpr size_t kHeader = 64;
  static constexpr size_t kHugePage = size_t{2} << 20;

  static OutputBuffers& instance() {
    static OutputBuffers* buffers = new OutputBuffers;  // never destroyed: capsules may outlive statics
    return *buffers;
  }

  static size_t& size_of(void* buffer) { return *reinterpret_cast<size_t*>(static_cast<char*>(buffer) - kHeader); }

  // The allocation of a buffer of 2 MiB or more starts on a 2 MiB boundary
  // and its whole 2 MiB pages are hinted to be huge pages: a fault per 2 MiB,
  // not per 4 kB, the first time it is filled. A hint: without it, small pages.
  static void* allocate(size_t bytes) {
    const bool huge = bytes >= kHugePage;
    void* base = nullptr;
    if (posix_memalign(&base, huge ? kHugePage : kHeader, kHeader + bytes) != 0) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    if (huge) madvise(base, (kHeader + bytes) / kHugePage * kHugePage, MADV_HUGEPAGE);
#endif
    void* buffer = static_cast<char*>(base) + kHeader;
    size_of(buffer) = bytes;
    return buffer;
  }

  static void free_buffer(void* buffer) { std::free(static_cast<char*>(buffer) - kHeader); }

  void* take(size_t bytes) {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = kept_.begin(); it != kept_.end(); ++it) {
      if (size_of(*it) == bytes) {
        void* buffer = *it;
        kept_.erase(it);
        kept_bytes_ -= bytes;
        return buffer;
      }
    }
    return nullptr;
  }

  void keep(void* buffer) noexcept {
    const size_t bytes = size_of(buffer);
    if (bytes > kKeptBytes) return free_buffer(buffer);
    try {
      const std::lock_guard<std::mutex> lock(mutex_);
      while (kept_bytes_ + bytes > kKeptBytes) {
        kept_bytes_ -= size_of(kept_.front());
        free_buffer(kept_.front());
        kept_.pop_front();
      }
      kept_.push_back(buffer);
      kept_bytes_ += bytes;
    } catch (...) {  // no room to keep it: free it
      free_buffer(buffer);
    }
  }

  std::mutex mutex_;
  std::deque<void*> kept_;  // oldest first
  size_t kept_bytes_ = 0;
};

// A new numpy array of `shape`, C order, that owns a buffer of OutputBuffers.
template <typename T>
struct OutputArray {
  T* data;
  nanobind::ndarray<nanobind::numpy> array;

  explicit OutputArray(const std::vector<size_t>& shape) {
    size_t count = 1;
    for (size_t extent : shape) count *= extent;
    data = static_cast<T*>(OutputBuffers::acquire(count * sizeof(T)));
    nanobind::capsule owner(data, [](void* p) noexcept { OutputBuffers::release(p); });
    array = nanobind::ndarray<nanobind::numpy>(data, shape.size(), shape.data(), owner, nullptr,
                                               nanobind::dtype<T>());
  }
};

}  // namespace paradyn::bindings
