#include <cmath>


#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// |det J| / (product of its row norms) below this: the strokes no longer fix
// the platform's motion.
constexpr double kSingularJacobian = 1e-12;

}  // namespace

Status velocities(const Model& /*model*/, Data& data, const Vec3& qd) {
  data.failed_leg = -1;
  if (!qd.allFinite()) return Status::non_finite_input;
  data.qd = qd;

  // eq. (15): leg D's joint rates are the platform's rates.
  Chain& d = data.leg[kLegD];
  d.rate = qd;
  data.rate_map[kLegD].setIdentity();
  chain_velocities(d);

  // Each step for all three legs before the next, so that the legs'
  // independent divisions and products overlap.
  for (int i = 0; i < kActiveLegs; ++i) {
    // eq. (14): omega10 u1 x (A4 - A1) + omega21 u2 x (A4 - A1) + v32 n = v_A4.
    // Its determinant is |A4 - A1|^2 sin(psi), non-zero after positions().
    const Chain& c = data.leg[i];
    const Vec3 d14 = data.ball_joint[i] - c.origin[0];
    Mat3& leg_system = data.leg_system[i];
    leg_system << c.axis[0].cross(d14), c.axis[1].cross(d14), c.axis[2];
    data.leg_system_inverse[i] = leg_system.inverse();
  }
  for (int i = 0; i < kActiveLegs; ++i) {
    // Velocity of the ball joint per platform rate: v_A4 = P qd.
    const Vec3& r = data.platform_arm[i];
    Mat3 platform_point;
    platform_point << d.axis[0], d.axis[1].cross(r), d.axis[2].cross(r);
    data.rate_map[i] = data.leg_system_inverse[i] * platform_point;
    data.leg[i].rate = data.rate_map[i] * qd;
    data.jacobian.row(i) = data.rate_map[i].row(2);
    data.stroke_rate(i) = data.leg[i].rate(2);
  }
  for (int i = 0; i < kActiveLegs; ++i) chain_velocities(data.leg[i]);

  const double row_scale = data.jacobian.row(0).norm() * data.jacobian.row(1).norm() *
                           data.jacobian.row(2).norm();
  if (!(std::abs(data.jacobian.determinant()) > kSingularJacobian * row_scale)) {
    return Status::singular_jacobian;
  }
  return Status::ok;
}

}  // namespace paradyn
