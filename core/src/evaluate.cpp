#include "paradyn/algorithms.hpp"

#include "checked_input.hpp"

namespace paradyn {

Status evaluate(const Model& model, Data& data, VectorRef q, VectorRef qd, VectorRef qdd) {
  data.stage = Stage::none;
  Status status = positions(model, data, q);
  if (status == Status::ok || is_singular(status)) data.stage = Stage::positions;
  if (status != Status::ok) return status;
  status = velocities(model, data, qd);
  if (status != Status::ok && !is_singular(status)) return status;
  data.stage = Stage::velocities;
  const int failed_leg = data.failed_leg;
  const Status accelerated = accelerations(model, data, qdd);
  if (accelerated != Status::ok) return accelerated;
  data.stage = Stage::accelerations;
  inverse_dynamics(model, data);
  data.stage = Stage::dynamics;
  data.failed_leg = failed_leg;
  if (status == Status::ok && !detail::finite_results(data)) return Status::non_finite_result;
  return status;
}

}  // namespace paradyn
