// What every batch binding shares: the samples' array type, writing a vector
// into an output row, and the core's split of the samples over threads with
// the GIL released.
#pragma once

#include <string>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include "paradyn/parallel.hpp"
#include "paradyn/types.hpp"

namespace paradyn::bindings {

namespace nb = nanobind;

// N samples of k values, C order: q, qd, qdd, strokes...
using Samples = nb::ndarray<const double, nb::ndim<2>, nb::c_contig, nb::device::cpu>;

// Sample s of `a` as a vector, without a copy.
inline Eigen::Map<const Eigen::VectorXd> row(const Samples& a, size_t s) {
  return Eigen::Map<const Eigen::VectorXd>(a.data() + a.shape(1) * s, static_cast<Eigen::Index>(a.shape(1)));
}

// Throws std::invalid_argument unless `a` has n samples (n = 0: any) of `width` values.
inline void require_samples(const char* name, const Samples& a, size_t width, size_t n = 0) {
  if (a.shape(1) != width || (n != 0 && a.shape(0) != n)) {
    throw std::invalid_argument(std::string(name) + ": expected shape (" + (n ? std::to_string(n) : "N") + ", " +
                                std::to_string(width) + "), got (" + std::to_string(a.shape(0)) + ", " +
                                std::to_string(a.shape(1)) + ")");
  }
}

// Writes the values of a vector or matrix (row by row) to out.
template <typename Matrix>
void put(double* out, const Matrix& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) *out++ = m(r, c);
}

using paradyn::thread_count;

// The core's parallel_for, with the GIL released.
template <typename Work>
void parallel_for(size_t n, unsigned threads, const Work& work) {
  nb::gil_scoped_release release;
  paradyn::parallel_for(n, threads, work);
}

}  // namespace paradyn::bindings
