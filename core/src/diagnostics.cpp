#include "paradyn/diagnostics.hpp"

#include "fast_atan2.hpp"

namespace paradyn {
namespace {

double angle_between(const Vec3& a, const Vec3& b) { return detail::fast_atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

void diagnostics(const Model& model, const Data& data, Diagnostics& out) {
  const int n = model.legs();
  out.jacobian_condition = data.jacobian_condition;
  out.leg_condition = data.leg_condition;
  out.hooke_angle.resize(n);
  out.ball_angle.resize(n);
  for (int i = 0; i < n; ++i) {
    // From the home axis as the body carrying the Hooke joint holds it now.
    out.hooke_angle(i) = angle_between(data.leg_axis[i], data.carrier_rotation[i] * model.leg(i).home_axis);
    out.ball_angle(i) = angle_between(data.leg_axis[i], data.platform_rotation * model.leg(i).ball_axis);
  }
  out.platform_tilt = angle_between(data.platform_rotation.col(2), Vec3::UnitZ());
}

}  // namespace paradyn
