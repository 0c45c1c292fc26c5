#include "paradyn/data.hpp"

namespace paradyn {

const char* describe(Status status) {
  switch (status) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "NaN or infinity in the platform motion";
    case Status::degenerate_leg: return "leg axis undefined (ball joint on the base joint)";
    case Status::singular_hooke_joint: return "Hooke joint singular (leg axis along its first axis)";
    case Status::singular_jacobian: return "Jacobian singular (strokes do not fix the platform)";
    case Status::non_finite_result: return "result not finite (inputs or parameters too large)";
    case Status::invalid_stroke: return "stroke NaN, infinite, or not longer than -(l3 + l5)";
    case Status::no_convergence: return "forward kinematics did not converge";
  }
  return "unknown status";
}

Data::Data(const Model& /*model*/) {
  constexpr auto R = JointType::revolute;
  constexpr auto P = JointType::prismatic;
  for (int i = 0; i < kActiveLegs; ++i) leg[i].joint_type = {R, R, P};  // cross, cylinder, piston
  leg[kLegD].joint_type = {P, R, R};                                     // link 1, cross, platform
  for (auto& chain : leg) {
    for (int k = 0; k < Chain::kBodies; ++k) {
      chain.axis[k].setZero();
      chain.origin[k].setZero();
      chain.mass[k] = 0.0;
      chain.com[k].setZero();
      chain.inertia[k].setZero();
      chain.omega[k].setZero();
      chain.velocity[k].setZero();
      chain.epsilon[k].setZero();
      chain.acceleration[k].setZero();
      chain.force[k].setZero();
      chain.moment[k].setZero();
    }
  }
  for (int i = 0; i < kActiveLegs; ++i) {
    platform_arm[i].setZero();
    ball_joint[i].setZero();
    leg_axis[i].setZero();
    cross_rotation[i].setIdentity();
    leg_rotation[i].setIdentity();
    leg_system[i].setZero();
    leg_system_inverse[i].setZero();
  }
  for (int c = 0; c < kLegs; ++c) {
    rate_map[c].setZero();
    virtual_rates[c].setZero();
  }
}

}  // namespace paradyn
