// Forward kinematics: from the actuator strokes (lambda_A, lambda_B, lambda_C)
// to the platform's pose q = (z, alpha1, alpha2), and from the stroke rates
// and accelerations to the platform's. The inverse model (positions(),
// velocities(), accelerations()) does the geometry; these functions invert it.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// The angle equal to `angle` modulo 2 pi in (-pi, pi]: the platform angles'
// domain.
double wrap_angle(double angle);

struct NewtonOptions {
  int max_iterations = 30;
  double tolerance = 1e-13;  // m: stop when max_i |stroke_i(q) - strokes_i| <= tolerance
};

struct NewtonReport {
  Status status = Status::ok;  // ok, invalid_stroke, no_convergence, singular_jacobian, or a positions() failure
  int iterations = 0;          // Newton steps taken
  double residual = 0.0;       // m, max_i |stroke_i(q) - strokes_i| at data.q
};

// Newton's method on stroke(q) = strokes from q0, with the analytic Jacobian
// J = d stroke / dq of velocities() (eq. 14); a step that does not reduce
// |stroke(q) - strokes| is halved, up to 10 times. It converges to the
// assembly mode whose basin holds q0 (for a controller: the previous pose).
// Angles are kept in (-pi, pi]. On return data.q is the last iterate and Data
// holds positions() and velocities() at zero rate there: data.jacobian is J at
// the solution. Allocation-free.
NewtonReport forward_kinematics(const Model& model, Data& data, const Vec3& strokes, const Vec3& q0,
                                const NewtonOptions& options = NewtonOptions());

// Forward velocity map: qd = J^-1 stroke_rate. After positions() at the pose
// (e.g. by forward_kinematics()); on return Data holds velocities() at qd, and
// data.qd is qd.
Status forward_velocity(const Model& model, Data& data, const Vec3& stroke_rate);

// Forward acceleration map: qdd = J^-1 (stroke_accel - b), where b, the
// velocity-product terms of eq. (17), is the stroke acceleration at qdd = 0.
// After forward_velocity() (or velocities()); on return Data holds
// accelerations() at qdd, and data.qdd is qdd.
Status forward_acceleration(const Model& model, Data& data, const Vec3& stroke_accel);

}  // namespace paradyn
