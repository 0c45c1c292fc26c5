// The rule every stage's input obeys, once: the member's k values, all
// finite. Internal to the core.
#pragma once

#include "paradyn/data.hpp"

namespace paradyn::detail {

// stage(x), x the input as a fixed-size vector of K = k doubles, once it
// holds k finite values; wrong_size or non_finite_input otherwise.
template <typename Stage>
Status with_checked_input(const Model& model, Data& data, VectorRef input, Stage&& stage) {
  data.failed_leg = -1;
  return with_coordinates(model.coordinates(), [&](auto k) {
    constexpr int K = decltype(k)::value;
    if (input.size() != K) return Status::wrong_size;
    const Eigen::Matrix<double, K, 1> x = fixed<K, 1>(input);
    if (!x.allFinite()) return Status::non_finite_input;
    return stage(x);
  });
}

}  // namespace paradyn::detail
