// accelerations() for a scalar S (data.hpp): the doubles' in
// accelerations.cpp. Internal to the core.
#pragma once

#include "paradyn/data.hpp"

namespace paradyn::stages {

// accelerations() at coordinate accelerations qdd, finite and of the model's size K.
template <typename S, int K>
Status accelerations(const Model& model, DataOf<S>& data, const Eigen::Matrix<S, K, 1>& accel) {
  fixed<K, 1>(data.qdd) = accel;

  auto& chain = data.chain;
  chain.accel.template head<K>() = accel;
  chain_accelerations<K>(chain);

  // eq. (17): the leg's relative accelerations make its tip follow the
  // platform's ball joint. The tip's acceleration is the eq. (14) matrix
  // times them plus the velocity-product terms, found at zero relative
  // acceleration; eq. (18) is then completed by its part linear in them.
  // Each step for every leg before the next, so that they overlap.
  for (int i = 0; i < K; ++i) {
    data.leg[i].accel.setZero();
    chain_accelerations<kLegBodies>(data.leg[i]);
  }
  for (int i = 0; i < K; ++i) {
    auto& c = data.leg[i];
    // The ball joint's offset from the leg's last body's reference point.
    const Vec3Of<S> tip = data.ball_joint[i] - c.origin[kLegBodies - 1];
    const Vec3Of<S> ball = point_acceleration(chain, K - 1, Vec3Of<S>(data.ball_joint[i] - chain.origin[K - 1]));
    const Vec3Of<S> missing = ball - point_acceleration(c, kLegBodies - 1, tip);
    chain_add_accelerations<kLegBodies>(c, data.leg_system_inverse[i] * missing);
    fixed<K, 1>(data.stroke_accel)(i) = c.accel(model.leg(i).layout.actuated);
  }
  return Status::ok;
}

}  // namespace paradyn::stages
