// The singularity measure (docs/method.md): Angeles' normalised Frobenius
// condition number of a matrix whose columns are scaled to one unit.
// Internal to the core.
#pragma once

#include <cmath>
#include <limits>

#include "paradyn/types.hpp"

namespace paradyn::detail {

// ||A D||_F ||D^-1 A^-1||_F / K for A (K x K), its inverse, the column
// scales D and their inverses (a leg's, computed once with its model): 1 for
// an isotropic matrix, infinite for a singular one (and for an inverse that
// overflowed or is not finite).
template <typename Matrix, typename Inverse, typename Scale, typename ScaleInverse>
typename Matrix::Scalar scaled_condition(const Matrix& a, const Inverse& a_inverse, const Scale& scale,
                                         const ScaleInverse& scale_inverse) {
  using S = typename Matrix::Scalar;
  constexpr int K = Matrix::RowsAtCompileTime;
  const S norm = (a * scale.asDiagonal()).norm();
  const S inverse_norm = (scale_inverse.asDiagonal() * a_inverse).norm();
  const S kappa = norm * inverse_norm / K;
  return select(kappa <= std::numeric_limits<double>::max(), kappa, S(std::numeric_limits<double>::infinity()));
}

// The same number for a 3 x 3 matrix with the singular values (s, 1, 1):
// sqrt((2 + s^2) (2 + 1 / s^2)) / 3.
template <typename S>
S isotropic_but_one_condition(const S& s) {
  using std::sqrt;
  const S kappa = sqrt((2.0 + s * s) * (2.0 + 1.0 / (s * s))) / 3.0;
  return select(kappa <= std::numeric_limits<double>::max(), kappa, S(std::numeric_limits<double>::infinity()));
}

}  // namespace paradyn::detail
