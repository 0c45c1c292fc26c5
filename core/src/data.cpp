#include "paradyn/data.hpp"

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

template struct DataOf<double>;

}  // namespace paradyn
