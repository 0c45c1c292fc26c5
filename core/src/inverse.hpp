// The inverse and the determinant of a small fixed-size matrix for the
// per-sample path and for packs of samples (pack.hpp). Internal to the core.
#pragma once

#include <cmath>
#include <type_traits>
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
  // One sample's scalar compares to a bool; a pack of samples (pack.hpp)
  // lane by lane, and pivots each lane on its own rows.
  constexpr bool one_sample = std::is_same_v<decltype(std::declval<S>() > std::declval<S>()), bool>;
  if constexpr (K <= 4) {
    return a.inverse();
  } else {
    // [m | inv] in row-major storage: the row operations run over contiguous memory.
    Eigen::Matrix<S, K, 2 * K, Eigen::RowMajor> augmented;
    augmented << a, Eigen::Matrix<S, K, K>::Identity();
    for (int c = 0; c < K; ++c) {
      if constexpr (one_sample) {
        int pivot = c;
        for (int r = c + 1; r < K; ++r) {
          if (abs(augmented(r, c)) > abs(augmented(pivot, c))) pivot = r;
        }
        if (pivot != c) augmented.row(c).swap(augmented.row(pivot));
      } else {
        // Row c takes each larger row in turn: it ends the largest, the
        // first of equals, as above; the rows below it keep their values.
        for (int r = c + 1; r < K; ++r) {
          const auto larger = abs(augmented(r, c)) > abs(augmented(c, c));
          for (int j = c; j < 2 * K; ++j) {
            const S row_c = augmented(c, j);
            augmented(c, j) = select(larger, augmented(r, j), row_c);
            augmented(r, j) = select(larger, row_c, augmented(r, j));
          }
        }
      }
      augmented.row(c) *= 1.0 / augmented(c, c);
      for (int r = 0; r < K; ++r) {
        if (r != c) augmented.row(r) -= augmented(r, c) * augmented.row(c);
      }
    }
    return augmented.template rightCols<K>();
  }
}

// Up to 4 x 4, Eigen's cofactors; above, the product of the pivots of
// Gaussian elimination with partial pivoting, as inverse() pivots: Eigen's
// LU took 11 % of a pack of workspace poses (workspace.cpp). Zero when a
// pivot is.
template <int K, typename S>
S determinant(const Eigen::Matrix<S, K, K>& a) {
  using std::abs;
  constexpr bool one_sample = std::is_same_v<decltype(std::declval<S>() > std::declval<S>()), bool>;
  if constexpr (K <= 4) {
    return a.determinant();
  } else {
    Eigen::Matrix<S, K, K, Eigen::RowMajor> m = a;
    S det(1.0);
    auto zero_pivot = S(1.0) == S(0.0);  // in no lane
    for (int c = 0; c < K; ++c) {
      if constexpr (one_sample) {
        int pivot = c;
        for (int r = c + 1; r < K; ++r) {
          if (abs(m(r, c)) > abs(m(pivot, c))) pivot = r;
        }
        if (pivot != c) {
          m.row(c).swap(m.row(pivot));
          det = -det;
        }
      } else {  // as inverse(): each swap of a lane's rows changes its sign
        for (int r = c + 1; r < K; ++r) {
          const auto larger = abs(m(r, c)) > abs(m(c, c));
          for (int j = c; j < K; ++j) {
            const S row_c = m(c, j);
            m(c, j) = select(larger, m(r, j), row_c);
            m(r, j) = select(larger, row_c, m(r, j));
          }
          det = select(larger, S(-det), det);
        }
      }
      const S pivot = m(c, c);
      zero_pivot = zero_pivot || pivot == 0.0;
      det *= pivot;
      const S inverse_pivot = 1.0 / pivot;
      for (int r = c + 1; r < K; ++r) m.row(r) -= (m(r, c) * inverse_pivot) * m.row(c);
    }
    return select(zero_pivot, S(0.0), det);
  }
}

}  // namespace paradyn::detail
