#include "paradyn/workspace.hpp"

#include <cmath>
#include <limits>

#include "paradyn/algorithms.hpp"

namespace paradyn {

JointLimits JointLimits::defaults(const Model& model) {
  const double pi = std::acos(-1.0);
  const double home_length = model.parameters().cylinder_offset + model.parameters().piston_length;
  JointLimits limits;
  limits.stroke_min = -0.5 * home_length;
  limits.stroke_max = 0.5 * home_length;
  limits.hooke_angle_max = pi / 4.0;
  limits.ball_angle_max = pi / 2.0;
  return limits;
}

bool within_limits(const JointLimits& limits, const Data& data, const Diagnostics& diagnostics) {
  return (data.stroke.array() >= limits.stroke_min).all() && (data.stroke.array() <= limits.stroke_max).all() &&
         (diagnostics.hooke_angle.array() <= limits.hooke_angle_max).all() &&
         (diagnostics.ball_angle.array() <= limits.ball_angle_max).all() &&
         diagnostics.platform_tilt <= limits.platform_tilt_max;
}

Status measure_pose(const Model& model, Data& data, const Vec3& q, const JointLimits& limits, bool statics,
                    double force_max, PoseMeasures& out) {
  Status status = statics ? evaluate(model, data, q, Vec3::Zero(), Vec3::Zero()) : positions(model, data, q);
  if (!statics && status == Status::ok) status = velocities(model, data, Vec3::Zero());
  if (status != Status::ok && status != Status::singular_jacobian) return status;
  // A singular Jacobian is a pose of the map too (on the singular locus):
  // measure it, with an infinite condition number.
  if (!statics || status == Status::singular_jacobian) virtual_velocities(model, data);
  diagnostics(model, data, out.diagnostics);
  for (int i = 0; i < kActiveLegs; ++i) {
    // det(eq. 14 matrix) = |d|^2 sin psi, and sin psi = |n x e_i| on the branch sin psi > 0.
    out.hooke_sine(i) = data.leg_axis[i].cross(model.radial(i)).norm();
  }
  out.jacobian_determinant = data.jacobian.determinant();
  out.within_limits = within_limits(limits, data, out.diagnostics);
  if (status == Status::singular_jacobian) out.diagnostics.jacobian_condition = std::numeric_limits<double>::infinity();
  if (statics && status == Status::ok) {
    static_payload(data, force_max, out);
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.static_force.setConstant(nan);
    out.payload_gain.setConstant(nan);
    out.payload = statics ? 0.0 : nan;  // a singular pose holds no payload
  }
  return Status::ok;
}

}  // namespace paradyn
