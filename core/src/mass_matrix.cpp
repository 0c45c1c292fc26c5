#include "paradyn/dynamics.hpp"

namespace paradyn {
namespace {

// Adds body k's share J_v^T m J_v + J_w^T I J_w of the mass matrix in the
// chain's own joint rates, for the first `Joints` joints, to `mass`.
template <int Joints, int N, typename Matrix>
void add_body(const Chain<N>& c, const ChainMasses<N>& masses, int k, Matrix& mass) {
  if (masses.massless(k)) return;
  Eigen::Matrix<double, 3, Joints> linear, angular;
  body_jacobian<Joints>(c, k, c.origin[k] + c.com[k], linear, angular);
  if (masses.massive(k)) mass.noalias() += masses.mass[k] * linear.transpose() * linear;
  if (masses.rotational[k]) mass.noalias() += angular.transpose() * c.inertia[k] * angular;
}

template <int K>
void mass_matrix_k(const Model& model, Data& data) {
  using MatK = Eigen::Matrix<double, K, K>;
  MatK mass = MatK::Zero();
  for (int k = 0; k < K; ++k) add_body<K>(data.chain, model.chain_masses(), k, mass);
  for (int i = 0; i < K; ++i) {
    // The leg's own mass matrix in its joint rates, carried to the
    // coordinates by its rate map L^-1 P (eq. 14).
    Mat3 leg = Mat3::Zero();
    for (int k = 0; k < kLegBodies; ++k) add_body<kLegBodies>(data.leg[i], model.leg(i).masses, k, leg);
    const Eigen::Matrix<double, 3, K> rates = data.leg_system_inverse[i] * fixed<3, K>(data.ball_velocity_map[i]);
    mass.noalias() += rates.transpose() * leg * rates;
  }
  fixed<K, K>(data.mass_matrix) = 0.5 * (mass + mass.transpose());  // exactly symmetric
}

}  // namespace

void mass_matrix(const Model& model, Data& data) {
  with_coordinates(model.coordinates(), [&](auto K) { mass_matrix_k<decltype(K)::value>(model, data); });
}

}  // namespace paradyn
