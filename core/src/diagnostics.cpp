#include "paradyn/diagnostics.hpp"

#include "joint_angles.hpp"

namespace paradyn {

void diagnostics(const Model& model, const Data& data, Diagnostics& out) {
  out.jacobian_condition = data.jacobian_condition;
  out.leg_condition = data.leg_condition;
  detail::joint_angles(model, data, out.hooke_angle, out.ball_angle, out.platform_tilt);
}

}  // namespace paradyn
