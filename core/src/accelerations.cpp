#include "paradyn/algorithms.hpp"

namespace paradyn {

Status accelerations(const Model& model, Data& data, const Vec3& qdd) {
  data.failed_leg = -1;
  if (!qdd.allFinite()) return Status::non_finite_input;
  data.qdd = qdd;

  Chain& d = data.leg[kLegD];
  d.accel = qdd;
  chain_accelerations(d);

  const double l3 = model.parameters().piston_length;
  for (int i = 0; i < kActiveLegs; ++i) {
    Chain& c = data.leg[i];
    // eq. (17): the leg's relative accelerations make the piston's tip follow
    // the platform's ball joint. The tip's acceleration is the eq. (14) matrix
    // times them plus the velocity-product terms, found at zero relative
    // acceleration.
    const Vec3 ball = point_acceleration(d, 2, data.platform_arm[i]);
    const Vec3 tip = l3 * c.axis[2];
    c.accel.setZero();
    chain_accelerations(c);
    c.accel = data.leg_system_inverse[i] * (ball - point_acceleration(c, 2, tip));
    chain_accelerations(c);  // eq. (18) with the actual relative accelerations
    data.stroke_accel(i) = c.accel(2);
  }
  return Status::ok;
}

}  // namespace paradyn
