#include "velocities.hpp"

#include "checked_input.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {

Singularity singularity(const Model& model, const Data& data) { return stages::singularity(model, data); }

Status velocities(const Model& model, Data& data, VectorRef qd) {
  return detail::with_checked_input(model, data, qd, [&](const auto& x) { return stages::velocities(model, data, x); });
}

}  // namespace paradyn
