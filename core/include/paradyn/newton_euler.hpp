// Inverse dynamics by Newton-Euler, body by body (section 4 and conclusion 2
// of the paper): every joint's reaction and the actuator forces, as a second
// method independent of the virtual powers of eq. (19)-(21).
//
// All vectors in base axes, SI units. Each reaction is the force (and moment)
// that the first-named body applies to the second, moments about the point
// named:
//   ball_force[i]          on the platform by piston i, at A4;
//   prismatic_force[i]     on piston i by cylinder i; its component along n is
//                          the actuator force f_i;
//   prismatic_moment[i]    on piston i by cylinder i, about A3;
//   hooke_force[i]         on cylinder i by the base (through the cross);
//   hooke_moment[i]        on cylinder i by the base, about A1; it has no
//                          component along e_i nor along the second axis;
//   passive_prismatic_*    on link 1 by the base; the force has no z component,
//                          the moment is about D1;
//   platform_hooke_*       on the platform by link 1; the moment, about G, has
//                          no component along x0 nor along the platform's y.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

struct Reactions {
  std::array<Vec3, kActiveLegs> ball_force;
  std::array<Vec3, kActiveLegs> prismatic_force;
  std::array<Vec3, kActiveLegs> prismatic_moment;
  std::array<Vec3, kActiveLegs> hooke_force;
  std::array<Vec3, kActiveLegs> hooke_moment;
  Vec3 passive_prismatic_force;
  Vec3 passive_prismatic_moment;
  Vec3 platform_hooke_force;
  Vec3 platform_hooke_moment;
  Vec3 actuator_force;  // f_A, f_B, f_C: n . prismatic_force
};

// Solves every body's Newton-Euler equations for the reactions. After
// accelerations(); returns singular_jacobian when the equations do not fix
// the ball-joint forces.
Status newton_euler(const Model& model, Data& data, Reactions& reactions);

// Largest residual, over the eight moving bodies, of the Newton-Euler
// equations with the given reactions: |sum of forces - m a_C| and
// |sum of moments about C - (J eps + omega x J omega)|. A self-check.
double newton_euler_residual(const Model& model, const Data& data, const Reactions& reactions);

}  // namespace paradyn
