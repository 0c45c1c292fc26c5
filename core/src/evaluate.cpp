#include "paradyn/algorithms.hpp"

namespace paradyn {

Status evaluate(const Model& model, Data& data, const Vec3& q, const Vec3& qd, const Vec3& qdd) {
  Status status = positions(model, data, q);
  if (status == Status::ok) status = velocities(model, data, qd);
  if (status != Status::ok) return status;
  status = accelerations(model, data, qdd);
  if (status != Status::ok) return status;
  virtual_velocities(model, data);
  inverse_dynamics(model, data);
  // Finite inputs can still overflow (a huge rate squared): never pass an
  // infinity or a NaN on as a result.
  if (!data.power.allFinite() || !data.stroke_accel.allFinite()) return Status::non_finite_result;
  return Status::ok;
}

}  // namespace paradyn
