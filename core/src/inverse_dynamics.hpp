// inverse_dynamics() and virtual_velocities() for a scalar S (data.hpp): the
// doubles' in inverse_dynamics.cpp. Internal to the core.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/friction.hpp"

namespace paradyn::stages {

template <typename S, int K>
void inverse_dynamics(const Model& model, DataOf<S>& data) {
  using VecK = Eigen::Matrix<S, K, 1>;
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  // eq. (21): every body's inertia-and-weight wrench, carried down each
  // chain and projected on its joints (the legs first: they overlap).
  for (int i = 0; i < K; ++i) chain_wrenches<kLegBodies>(data.leg[i], model.leg(i).masses, gravity);
  chain_wrenches<K>(data.chain, model.chain_masses(), gravity);
  // eq. (20): in the virtual motion of a unit rate of actuator j alone the
  // coordinates move at column j of J^-1 and each leg's joints at its rate
  // map L^-1 P times that (eq. 16); the actuators' virtual power, f_j,
  // equals the bodies'. Over every j at once: with tau the bodies'
  // generalised forces in the coordinates, tau = Q_chain + sum over legs of
  // P^T L^-T Q_leg, and f = J^-T tau.
  VecK tau = data.chain.generalized_force.template head<K>();
  for (int i = 0; i < K; ++i) {
    const Vec3Of<S> at_ball = data.leg_system_inverse[i].transpose() * data.leg[i].generalized_force;
    tau.noalias() += fixed<3, K>(data.ball_velocity_map[i]).transpose() * at_ball;
  }
  fixed<K, 1>(data.generalized_force) = tau;
  VecK force = fixed<K, K>(data.jacobian_inverse).transpose() * tau;
  // The actuators' friction, on top of the bodies' forces; an exact zero
  // without it, whatever the rate.
  for (int i = 0; i < K; ++i) {
    const FrictionParameters& friction = model.leg(i).friction;
    const bool with = has_friction(friction);
    data.friction(i) = with ? friction_force(friction, data.stroke_rate(i)) : S(0.0);
    if (with) force(i) += data.friction(i);
  }
  fixed<K, 1>(data.force) = force;
  fixed<K, 1>(data.power) = force.cwiseProduct(fixed<K, 1>(data.stroke_rate));  // p32 = v32 f32
}

// eq. (16): a unit rate of actuator j and none of the others moves the
// coordinates at column j of J^-1, and every leg's joints at its rate map
// times that, through the same velocity relations as the real motion.
template <typename S>
void virtual_velocities(const Model& model, DataOf<S>& data) {
  for (int i = 0; i < model.legs(); ++i) {
    data.virtual_rates[i] = data.leg_system_inverse[i] * (data.ball_velocity_map[i] * data.jacobian_inverse);
  }
}

}  // namespace paradyn::stages
