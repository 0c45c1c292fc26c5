#include <Eigen/LU>

#include "paradyn/algorithms.hpp"
#include "paradyn/forward_kinematics.hpp"

namespace paradyn {

Status forward_velocity(const Model& model, Data& data, const Vec3& stroke_rate) {
  if (!stroke_rate.allFinite()) return Status::non_finite_input;
  // J does not depend on the rates: get it at rest, then evaluate at qd = J^-1 stroke_rate.
  Status status = velocities(model, data, Vec3::Zero());
  if (status != Status::ok) return status;
  status = velocities(model, data, data.jacobian.partialPivLu().solve(stroke_rate));
  if (status == Status::ok && !data.qd.allFinite()) status = Status::non_finite_result;
  return status;
}

Status forward_acceleration(const Model& model, Data& data, const Vec3& stroke_accel) {
  if (!stroke_accel.allFinite()) return Status::non_finite_input;
  // Differentiating stroke_rate = J qd: stroke_accel = J qdd + b(q, qd), eq. (17);
  // b is the stroke acceleration at qdd = 0.
  Status status = accelerations(model, data, Vec3::Zero());
  if (status != Status::ok) return status;
  const Vec3 velocity_products = data.stroke_accel;
  status = accelerations(model, data, data.jacobian.partialPivLu().solve(stroke_accel - velocity_products));
  if (status == Status::ok && !(data.qdd.allFinite() && data.stroke_accel.allFinite())) {
    status = Status::non_finite_result;
  }
  return status;
}

}  // namespace paradyn
