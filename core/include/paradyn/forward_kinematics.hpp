// Forward kinematics: from the actuator strokes to the coordinates q, and
// from the stroke rates and accelerations to q's. The inverse model
// (positions(), velocities(), accelerations()) does the geometry; these
// functions invert it.
#pragma once

#include <string>

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// The angle equal to `angle` modulo 2 pi in (-pi, pi]: the revolute
// coordinates' domain.
double wrap_angle(double angle);

// q with its revolute coordinates wrapped into (-pi, pi].
VecX wrap_coordinates(const Model& model, VectorRef q);

// Strokes the legs can take: one per leg, finite, and no UPS leg shortened
// to zero or less.
bool valid_strokes(const Model& model, VectorRef strokes);

// The first leg of `strokes` (one per leg) whose stroke it cannot take and
// why ("is not a finite number", "shortens the leg to -0.5 m, ..."); leg -1
// and "" when every one is valid.
struct StrokeProblem {
  int leg = -1;
  std::string what;
};
StrokeProblem stroke_problem(const Model& model, VectorRef strokes);

struct NewtonOptions {
  int max_iterations = 30;
  double tolerance = 1e-13;  // m: stop when max_i |stroke_i(q) - strokes_i| <= tolerance
};

// What Newton's method did. `status`: ok (converged at a regular pose),
// singular_jacobian, singular_hooke_joint or singular_slider (converged at a singular pose,
// or stopped at one before converging: see `converged`), no_convergence,
// invalid_stroke, or the failure of the start pose.
struct NewtonReport {
  Status status = Status::ok;
  bool converged = false;
  int iterations = 0;       // Newton steps taken
  int rejected_trials = 0;  // trial poses the legs could not take (each halved the step)
  double residual = 0.0;    // m, max_i |stroke_i(q) - strokes_i| at data.q
  double measure = 1.0;     // the singularity measure at data.q (the larger of J's and the legs')
};

// Newton's method on stroke(q) = strokes from q0, with the analytic Jacobian
// J of velocities() (eq. 14); a step that does not reduce |stroke(q) -
// strokes| is halved, up to 10 times. It converges to the assembly mode
// whose basin holds q0 (for a controller: the previous pose). On return
// data.q is the last iterate and Data holds positions() and velocities() at
// zero rate there. Allocation-free.
NewtonReport forward_kinematics(const Model& model, Data& data, VectorRef strokes, VectorRef q0,
                                const NewtonOptions& options = NewtonOptions());

// Forward velocity map: qd = J^-1 stroke_rate. After positions() at the pose
// (e.g. by forward_kinematics()); on return Data holds velocities() at qd.
Status forward_velocity(const Model& model, Data& data, VectorRef stroke_rate);

// Forward acceleration map: qdd = J^-1 (stroke_accel - b), where b, the
// velocity-product terms of eq. (17), is the stroke acceleration at qdd = 0.
// After forward_velocity() (or velocities()); on return Data holds
// accelerations() at qdd.
Status forward_acceleration(const Model& model, Data& data, VectorRef stroke_accel);

}  // namespace paradyn
