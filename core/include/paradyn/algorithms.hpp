// The inverse model, stage by stage. Each stage reads what the stages before
// it wrote into Data and allocates nothing; evaluate() chains them.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// Inverse kinematics, eq. (6)-(10): lambda_D, and phi10, phi21, lambda of each
// active leg; every joint's position and every body's orientation.
Status positions(const Model& model, Data& data, const Vec3& q);

// Velocities, eq. (11)-(15): relative rates (omega10, omega21, v32) of each
// leg, absolute angular velocity of every body, velocity of every joint, and
// the 3x3 Jacobian from (ż, α̇1, α̇2) to the stroke rates. After positions().
Status velocities(const Model& model, Data& data, const Vec3& qd);

// Accelerations, eq. (17)-(18): (eps10, eps21, gamma32) of each leg and every
// body's angular and linear accelerations. After velocities().
Status accelerations(const Model& model, Data& data, const Vec3& qdd);

// Virtual velocities, eq. (16): every joint's rate for a unit rate of one
// actuator and none of the others. After velocities().
void virtual_velocities(const Model& model, Data& data);

// Inverse dynamics by virtual powers, eq. (19)-(21): the actuator forces and
// their powers p = f * stroke_rate. After accelerations() and virtual_velocities().
void inverse_dynamics(const Model& model, Data& data);

// The whole pipeline for one sample; stops at the first failing stage.
Status evaluate(const Model& model, Data& data, const Vec3& q, const Vec3& qd, const Vec3& qdd);

}  // namespace paradyn
