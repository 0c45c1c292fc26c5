#include <Eigen/Cholesky>

#include "paradyn/algorithms.hpp"
#include "paradyn/dynamics.hpp"
#include "paradyn/friction.hpp"

namespace paradyn {

void bias_force(const Model& model, Data& data) {
  const VecX rest = VecX::Zero(model.coordinates());
  accelerations(model, data, rest);
  inverse_dynamics(model, data);
  data.bias_force = data.generalized_force;
}

double smoothed_friction(const Model& model, const Data& data, int i) {
  const FrictionParameters& friction = model.leg(i).friction;
  return has_friction(friction) ? smooth_friction_force(friction, data.stroke_rate(i)) : 0.0;
}

namespace {

template <int K>
Status solve(const Model& model, const Data& data, VectorRef force, VecX& qdd) {
  using VecK = Eigen::Matrix<double, K, 1>;
  const Eigen::LLT<Eigen::Matrix<double, K, K>> cholesky(fixed<K, K>(data.mass_matrix));
  if (cholesky.info() != Eigen::Success) return Status::singular_mass_matrix;
  // What reaches the bodies: the actuator forces less their friction, its
  // sign smoothed so that the motion stays continuous through rest.
  VecK driving = fixed<K, 1>(force);
  for (int i = 0; i < K; ++i) driving(i) -= smoothed_friction(model, data, i);  // x - 0 is x, bit for bit
  const VecK generalized = fixed<K, K>(data.jacobian).transpose() * driving - fixed<K, 1>(data.bias_force);
  const VecK result = cholesky.solve(generalized);
  if (!result.allFinite()) return Status::non_finite_result;
  qdd = result;
  return Status::ok;
}

}  // namespace

Status forward_dynamics(const Model& model, Data& data, VectorRef q, VectorRef qd, VectorRef force, VecX& qdd) {
  if (force.size() != model.legs()) return Status::wrong_size;
  if (!force.allFinite()) return Status::non_finite_input;
  Status status = positions(model, data, q);
  if (status == Status::ok) status = velocities(model, data, qd);
  if (status != Status::ok) return status;
  bias_force(model, data);
  mass_matrix(model, data);
  return with_coordinates(model.coordinates(),
                          [&](auto K) { return solve<decltype(K)::value>(model, data, force, qdd); });
}

}  // namespace paradyn
