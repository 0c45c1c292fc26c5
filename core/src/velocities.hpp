// velocities() for a scalar S (data.hpp): the doubles' in velocities.cpp.
// Internal to the core.
#pragma once

#include "condition.hpp"
#include "inverse.hpp"
#include "legs/dispatch.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn::stages {

// A measure is never NaN once computed (an overflow is infinite): NaN is
// one that positions() did not get to.
template <typename S>
SingularityOf<S> singularity(const Model& model, const DataOf<S>& data) {
  const double limit = model.singularity_condition();
  for (int i = 0; i < model.legs(); ++i) {
    if (data.leg_condition(i) > limit) {
      // Which of the singular leg's joints is at fault, by its kind.
      const Status status =
          legs::visit(model.leg(i), [&](const auto& kind) { return legs::singular_status(kind, data, i); });
      return {status, i, data.leg_condition(i)};
    }
  }
  if (data.jacobian_condition > limit) return {Status::singular_jacobian, -1, data.jacobian_condition};
  return {Status::ok, -1, data.jacobian_condition};
}

// velocities() at coordinate rates qd, finite and of the model's size K.
template <typename S, int K>
Status velocities(const Model& model, DataOf<S>& data, const Eigen::Matrix<S, K, 1>& rates) {
  using Vec = Vec3Of<S>;
  using MatK = Eigen::Matrix<S, K, K>;
  using Mat3K = Eigen::Matrix<S, 3, K>;
  fixed<K, 1>(data.qd) = rates;

  // eq. (15): the passive chain's joint rates are the coordinates' rates.
  auto& chain = data.chain;
  chain.rate.template head<K>() = rates;
  chain_velocities<K>(chain);

  // Each step for every leg before the next, so that the legs' independent
  // divisions and products overlap.
  for (int i = 0; i < K; ++i) {
    // eq. (14): sum over the leg's joints of (joint rate) x (the ball's
    // velocity per unit rate: u_k x (A4 - A_k), or u_k when prismatic) = v_A4.
    const auto& c = data.leg[i];
    Mat3Of<S>& system = data.leg_system[i];
    for (int m = 0; m < kLegBodies; ++m) {
      system.col(m) = c.joint_type[m] == JointType::revolute ? Vec(c.axis[m].cross(data.ball_joint[i] - c.origin[m]))
                                                             : c.axis[m];
    }
    data.leg_system_inverse[i] = system.inverse();
  }
  MatK jacobian;
  for (int i = 0; i < K; ++i) {
    // The ball joint's velocity per coordinate rate, the same columns along
    // the passive chain: v_A4 = P qd.
    Mat3K ball_map;
    for (int j = 0; j < K; ++j) {
      ball_map.col(j) = chain.joint_type[j] == JointType::revolute
                            ? Vec(chain.axis[j].cross(data.ball_joint[i] - chain.origin[j]))
                            : chain.axis[j];
    }
    fixed<3, K>(data.ball_velocity_map[i]) = ball_map;
    // The leg's joint rates make its tip move with the ball joint; the
    // stroke rate's row of them is the leg's row of J.
    const Mat3Of<S>& system_inverse = data.leg_system_inverse[i];
    const int actuated = model.leg(i).layout.actuated;
    data.leg[i].rate = system_inverse * (ball_map * rates);
    jacobian.row(i) = system_inverse.row(actuated) * ball_map;
    fixed<K, 1>(data.stroke_rate)(i) = data.leg[i].rate(actuated);
  }
  for (int i = 0; i < K; ++i) chain_velocities<kLegBodies>(data.leg[i]);
  const MatK jacobian_inverse = detail::inverse<K>(jacobian);
  fixed<K, K>(data.jacobian) = jacobian;
  fixed<K, K>(data.jacobian_inverse) = jacobian_inverse;

  // The singularity measure: J with its revolute columns over L_c, and each
  // leg's eq. (14) matrix by its kind.
  const auto column_scale = fixed<K, 1>(model.column_scale());
  data.jacobian_condition =
      detail::scaled_condition(jacobian, jacobian_inverse, column_scale, column_scale.cwiseInverse());
  for (int i = 0; i < K; ++i) {
    data.leg_condition(i) =
        legs::visit(model.leg(i), [&](const auto& kind) { return legs::leg_condition(kind, data, i); });
  }
  const SingularityOf<S> verdict = singularity(model, data);
  data.failed_leg = verdict.leg;
  return verdict.status;
}

}  // namespace paradyn::stages
