// The joint angles that joint limits bound, written once for one sample's
// doubles and for a pack of samples (pack.hpp): diagnostics() and the
// workspace's packs of poses. Internal to the core.
#pragma once

#include "fast_atan2.hpp"
#include "paradyn/data.hpp"

namespace paradyn::detail {

template <typename S>
S angle_between(const Vec3Of<S>& a, const Vec3Of<S>& b) {
  return fast_atan2(S(a.cross(b).norm()), S(a.dot(b)));
}

// After positions(): each leg axis's angle from its home axis as the body
// carrying the Hooke joint holds it now, from the ball joint's axis on the
// platform, and the platform's tilt, R z0 from z0.
template <typename S>
void joint_angles(const Model& model, const DataOf<S>& data, VecXOf<S>& hooke, VecXOf<S>& ball, S& tilt) {
  const int n = model.legs();
  hooke.resize(n);
  ball.resize(n);
  for (int i = 0; i < n; ++i) {
    const Leg& leg = model.leg(i);
    hooke(i) = angle_between<S>(data.leg_axis[i], data.carrier_rotation[i] * leg.home_axis);
    ball(i) = angle_between<S>(data.leg_axis[i], data.platform_rotation * leg.ball_axis);
  }
  tilt = angle_between<S>(data.platform_rotation.col(2), Vec3Of<S>::UnitZ());
}

}  // namespace paradyn::detail
