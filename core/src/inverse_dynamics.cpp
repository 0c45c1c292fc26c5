#include "inverse_dynamics.hpp"

#include "paradyn/algorithms.hpp"

namespace paradyn {

void inverse_dynamics(const Model& model, Data& data) {
  with_coordinates(model.coordinates(),
                   [&](auto k) { stages::inverse_dynamics<double, decltype(k)::value>(model, data); });
}

void virtual_velocities(const Model& model, Data& data) { stages::virtual_velocities(model, data); }

}  // namespace paradyn
