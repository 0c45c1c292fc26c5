// The equations of motion in the coordinates q: J^T f = M(q) qdd + h(q, qd),
// J the n x k stroke-rate Jacobian, f the actuator forces, M the mass
// matrix, h the Coriolis, centrifugal and gravity terms (docs/control.md).
// No loop can drift in q: the legs follow from the coordinates exactly.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// M(q) into data.mass_matrix (k x k, symmetric positive definite when every
// coordinate moves some mass): sum over the bodies of J_v^T m J_v +
// J_w^T I J_w, each leg's in its joint rates L^-1 P (eq. 14, 16) — the
// kinetic energy qd^T M qd / 2 of the virtual-power recursion. After
// velocities().
void mass_matrix(const Model& model, Data& data);

// h(q, qd) into data.bias_force: the generalised inertia and weight forces
// of the virtual powers (eq. 20-21) at qdd = 0. After velocities() at qd;
// runs accelerations() at qdd = 0 and inverse_dynamics().
void bias_force(const Model& model, Data& data);

// Leg i's actuator friction as forward dynamics takes it, at data's stroke
// rate: its sign smoothed (friction.hpp); exactly 0 without friction.
double smoothed_friction(const Model& model, const Data& data, int i);

// qdd = M^-1 (J^T (f - f_friction) - h) at (q, qd) under the actuator forces
// f (one per leg), f_friction each actuator's smoothed_friction. Returns positions()'s or velocities()'s failure (a singular pose
// stops it: the forces no longer determine the motion near it),
// singular_mass_matrix when M is not positive definite, or
// non_finite_result. Data then holds positions, velocities, M and h.
Status forward_dynamics(const Model& model, Data& data, VectorRef q, VectorRef qd, VectorRef force, VecX& qdd);

}  // namespace paradyn
