// The rule every stage's input obeys, once: the member's k values, all
// finite; and the rule of a regular pose's results. Internal to the core.
#pragma once

#include <cmath>

#include "paradyn/data.hpp"

namespace paradyn::detail {

// Every value finite: of a pack of samples (pack.hpp), in every lane.
template <typename Vector>
bool all_finite(const Vector& values) {
  using std::isfinite;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!isfinite(values(i))) return false;
  }
  return true;
}

// Finite inputs can still overflow (a huge rate squared): a regular pose's
// results are finite, or the sample is non_finite_result.
template <typename S>
bool finite_results(const DataOf<S>& data) {
  return all_finite(data.power) && all_finite(data.stroke_accel);
}

// stage(x), x the input as a fixed-size vector of K = k doubles, once it
// holds k finite values; wrong_size or non_finite_input otherwise.
template <typename Stage>
Status with_checked_input(const Model& model, Data& data, VectorRef input, Stage&& stage) {
  data.failed_leg = -1;
  return with_coordinates(model.coordinates(), [&](auto k) {
    constexpr int K = decltype(k)::value;
    if (input.size() != K) return Status::wrong_size;
    const Eigen::Matrix<double, K, 1> x = fixed<K, 1>(input);
    if (!all_finite(x)) return Status::non_finite_input;
    return stage(x);
  });
}

}  // namespace paradyn::detail
