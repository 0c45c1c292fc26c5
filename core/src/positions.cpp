#include "positions.hpp"

#include "checked_input.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {

Status positions(const Model& model, Data& data, VectorRef q) {
  return detail::with_checked_input(model, data, q, [&](const auto& x) { return stages::positions(model, data, x); });
}

}  // namespace paradyn
