#include "paradyn/data.hpp"

#include "legs/dispatch.hpp"

namespace paradyn {

const char* describe(Status status) {
  switch (status) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "NaN or infinity in the platform motion";
    case Status::degenerate_leg: return "leg axis undefined (ball joint on the Hooke joint's centre)";
    case Status::singular_hooke_joint: return "Hooke joint singular (leg axis along its first axis)";
    case Status::singular_jacobian: return "Jacobian singular (strokes do not fix the platform)";
    case Status::non_finite_result: return "result not finite (inputs or parameters too large)";
    case Status::invalid_stroke: return "stroke NaN, infinite, or shortening a leg to zero";
    case Status::no_convergence: return "forward kinematics did not converge";
    case Status::unreachable_leg: return "ball joint out of the rod's reach from the slider";
    case Status::wrong_size: return "input does not hold one value per coordinate";
    case Status::singular_mass_matrix: return "mass matrix not positive definite (a coordinate moves no mass)";
    case Status::outside_stroke: return "stroke outside its cylinder's travel";
    case Status::singular_slider: return "slider singular (rod perpendicular to its slider)";
    case Status::unreachable_crank: return "ball joint out of the rod's reach from the crank";
    case Status::singular_crank: return "crank singular (rod perpendicular to the crank tip's path)";
  }
  return "unknown status";
}

const char* status_name(Status status) {
  switch (status) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "non_finite_input";
    case Status::degenerate_leg: return "degenerate_leg";
    case Status::singular_hooke_joint: return "singular_hooke_joint";
    case Status::singular_jacobian: return "singular_jacobian";
    case Status::non_finite_result: return "non_finite_result";
    case Status::invalid_stroke: return "invalid_stroke";
    case Status::no_convergence: return "no_convergence";
    case Status::unreachable_leg: return "unreachable_leg";
    case Status::wrong_size: return "wrong_size";
    case Status::singular_mass_matrix: return "singular_mass_matrix";
    case Status::outside_stroke: return "outside_stroke";
    case Status::singular_slider: return "singular_slider";
    case Status::unreachable_crank: return "unreachable_crank";
    case Status::singular_crank: return "singular_crank";
  }
  return "unknown";
}

Data::Data(const Model& model) : coordinates(model.coordinates()) {
  const int k = coordinates;
  for (VecX* v : {&q, &qd, &qdd, &stroke, &phi10, &phi21, &hooke_sine, &stroke_rate, &leg_condition, &stroke_accel,
                  &generalized_force, &force, &friction, &power, &bias_force}) {
    v->setZero(k);
  }
  jacobian.setZero(k, k);
  jacobian_inverse.setZero(k, k);
  mass_matrix.setZero(k, k);
  leg_condition.setOnes(k);
  for (Mat3& r : chain_rotation) r.setIdentity();
  for (int j = 0; j < k; ++j) {
    const ChainJoint& joint = model.joint(j);
    chain.joint_type[j] = joint.type;
    // A revolute joint whose axis passes through the previous joint's point
    // keeps the moved body's reference point on it.
    chain.at_previous_origin[j] =
        j > 0 && joint.type == JointType::revolute && joint.point == model.joint(j - 1).point;
  }
  for (int i = 0; i < kMaxLegs; ++i) {
    if (i < k) {
      const Leg& l = model.leg(i);
      LegChain& c = leg[i];
      for (int m = 0; m < kLegBodies; ++m) c.joint_type[m] = l.layout.bodies[m].joint;
      c.at_previous_origin = l.layout.at_previous_origin;
    }
    for (Vec3* v : {&platform_arm[i], &ball_joint[i], &hooke_centre[i], &leg_axis[i]}) v->setZero();
    carrier_rotation[i].setIdentity();
    cross_rotation[i].setIdentity();
    leg_rotation[i].setIdentity();
    leg_system[i].setZero();
    leg_system_inverse[i].setZero();
    ball_velocity_map[i].setZero(3, k);
    virtual_rates[i].setZero(3, k);
  }
}

}  // namespace paradyn
