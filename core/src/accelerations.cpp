#include "accelerations.hpp"

#include "checked_input.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {

Status accelerations(const Model& model, Data& data, VectorRef qdd) {
  return detail::with_checked_input(model, data, qdd, [&](const auto& x) { return stages::accelerations(model, data, x); });
}

}  // namespace paradyn
