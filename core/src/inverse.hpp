// The inverse of a small fixed-size matrix for the per-sample path. Internal
// to the core.
#pragma once

#include <cmath>
#include <utility>

#include "paradyn/types.hpp"

namespace paradyn::detail {

// Up to 4 x 4, Eigen's cofactors; above, Gauss-Jordan elimination with
// partial pivoting, unrolled for K: Eigen's own LU takes its blocked path
// there, four times slower for 6 x 6. A singular matrix gives an inverse
// that is not finite.
template <int K, typename S>
Eigen::Matrix<S, K, K> inverse(const Eigen::Matrix<S, K, K>& a) {
  using std::abs;
  if constexpr (K <= 4) {
    return a.inverse();
  } else {
    // [m | inv] in row-major storage: the row operations run over contiguous memory.
    Eigen::Matrix<S, K, 2 * K, Eigen::RowMajor> augmented;
    augmented << a, Eigen::Matrix<S, K, K>::Identity();
    for (int c = 0; c < K; ++c) {
      int pivot = c;
      for (int r = c + 1; r < K; ++r) {
        if (abs(augmented(r, c)) > abs(augmented(pivot, c))) pivot = r;
      }
      if (pivot != c) augmented.row(c).swap(augmented.row(pivot));
      augmented.row(c) *= 1.0 / augmented(c, c);
      for (int r = 0; r < K; ++r) {
        if (r != c) augmented.row(r) -= augmented(r, c) * augmented.row(c);
      }
    }
    return augmented.template rightCols<K>();
  }
}

}  // namespace paradyn::detail
