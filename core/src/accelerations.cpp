#include "paradyn/algorithms.hpp"

namespace paradyn {

Status accelerations(const Model& model, Data& data, const Vec3& qdd) {
  data.failed_leg = -1;
  if (!qdd.allFinite()) return Status::non_finite_input;
  data.qdd = qdd;

  Chain& d = data.leg[kLegD];
  d.accel = qdd;
  chain_accelerations(d);

  // eq. (17): the leg's relative accelerations make the piston's tip follow
  // the platform's ball joint. The tip's acceleration is the eq. (14) matrix
  // times them plus the velocity-product terms, found at zero relative
  // acceleration; eq. (18) is then completed by its part linear in them.
  // Each step for all three legs before the next, so that they overlap.
  for (int i = 0; i < kActiveLegs; ++i) {
    data.leg[i].accel.setZero();
    chain_accelerations(data.leg[i]);
  }
  const double l3 = model.parameters().piston_length;
  for (int i = 0; i < kActiveLegs; ++i) {
    Chain& c = data.leg[i];
    const Vec3 ball = point_acceleration(d, 2, data.platform_arm[i]);
    const Vec3 tip = l3 * c.axis[2];
    chain_add_accelerations(c, data.leg_system_inverse[i] * (ball - point_acceleration(c, 2, tip)));
    data.stroke_accel(i) = c.accel(2);
  }
  return Status::ok;
}

}  // namespace paradyn
