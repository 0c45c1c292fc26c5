#include "paradyn/control.hpp"

#include <cmath>

#include "paradyn/algorithms.hpp"
#include "paradyn/dynamics.hpp"
#include "paradyn/friction.hpp"
#include "validation.hpp"

namespace paradyn {

void validate(const ControlGains& gains) {
  validation::require_positive("bandwidth", gains.bandwidth);
  validation::require_positive("damping", gains.damping);
}

ComputedTorque::ComputedTorque(const Model& model, const ControlGains& gains) : model_(model) {
  validate(gains);
  kp_ = gains.bandwidth * gains.bandwidth;
  kd_ = 2.0 * gains.damping * gains.bandwidth;
}

Status ComputedTorque::force(Data& data, VectorRef q, VectorRef qd, VectorRef q_ref, VectorRef qd_ref,
                             VectorRef qdd_ref, VecX& f) const {
  Status status = positions(model_, data, q);
  if (status == Status::ok) status = velocities(model_, data, qd);
  if (status != Status::ok) return status;
  bias_force(model_, data);
  mass_matrix(model_, data);
  const VecX command = qdd_ref + kd_ * (qd_ref - qd) + kp_ * (q_ref - q);
  const VecX tau = data.mass_matrix * command + data.bias_force;
  f.noalias() = data.jacobian_inverse.transpose() * tau;  // J^T f = tau
  // The actuators' friction as forward dynamics has it: cancelled exactly
  // (nothing added without it, where -0.0 + 0.0 would change a force's sign bit).
  for (int i = 0; i < model_.legs(); ++i) {
    if (has_friction(model_.leg(i).friction)) f(i) += smoothed_friction(model_, data, i);
  }
  return f.allFinite() ? Status::ok : Status::non_finite_result;
}

StrokePD::StrokePD(const Model& model, const ControlGains& gains) : model_(model) {
  validate(gains);
  const int k = model.coordinates();
  Data data(model);
  positions(model, data, model.home());
  velocities(model, data, VecX::Zero(k));  // the home pose is regular: the Model checked it
  mass_matrix(model, data);
  const MatX effective = data.jacobian_inverse.transpose() * data.mass_matrix * data.jacobian_inverse;
  const VecX mass = effective.diagonal();
  stiffness_ = gains.bandwidth * gains.bandwidth * mass;
  damping_ = 2.0 * gains.damping * gains.bandwidth * mass;
}

Status StrokePD::force(Data& data, VectorRef q, VectorRef qd, VectorRef stroke_ref, VectorRef rate_ref,
                       VecX& f) const {
  Status status = positions(model_, data, q);
  if (status == Status::ok) status = velocities(model_, data, qd);
  if (status != Status::ok && !is_singular(status)) return status;  // strokes are measured at a singular pose too
  f = stiffness_.cwiseProduct(stroke_ref - data.stroke) + damping_.cwiseProduct(rate_ref - data.stroke_rate);
  return f.allFinite() ? Status::ok : Status::non_finite_result;
}

Status rk4_step(const Model& model, Data& data, VecX& q, VecX& qd, VectorRef start, VectorRef middle,
                VectorRef end, double dt) {
  // x' = (qd, qdd(t, q, qd)): four slopes, each a forward dynamics.
  VecX a1, a2, a3, a4;
  Status status = forward_dynamics(model, data, q, qd, start, a1);
  if (status != Status::ok) return status;
  const VecX v1 = qd;
  VecX q2 = q + 0.5 * dt * v1, v2 = qd + 0.5 * dt * a1;
  status = forward_dynamics(model, data, q2, v2, middle, a2);
  if (status != Status::ok) return status;
  VecX q3 = q + 0.5 * dt * v2, v3 = qd + 0.5 * dt * a2;
  status = forward_dynamics(model, data, q3, v3, middle, a3);
  if (status != Status::ok) return status;
  VecX q4 = q + dt * v3, v4 = qd + dt * a3;
  status = forward_dynamics(model, data, q4, v4, end, a4);
  if (status != Status::ok) return status;
  q += dt / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
  qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  return Status::ok;
}

}  // namespace paradyn
