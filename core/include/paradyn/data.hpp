// Data: the preallocated workspace that every algorithm writes into. Fields
// are grouped by the stage that computes them; make one Data per thread.
#pragma once

#include <cstdint>

#include "paradyn/chain.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// Why a stage could not finish; Data::failed_leg names the leg when relevant.
enum class Status : std::uint8_t {
  ok,
  non_finite_input,      // q, qd or qdd holds a NaN or an infinity
  degenerate_leg,        // ball joint on the base joint: the leg axis is undefined
  singular_hooke_joint,  // leg axis along the Hooke joint's first axis e_i
  singular_jacobian,     // the strokes do not determine the platform's motion
  non_finite_result,     // finite inputs overflowed to a NaN or an infinity
  invalid_stroke,        // a stroke is NaN, infinite, or makes a leg no longer than zero
  no_convergence,        // forward kinematics: Newton did not reach its tolerance
};

// One line of English for a Status, e.g. "Hooke joint singular".
const char* describe(Status status);

struct Data {
  explicit Data(const Model& model);

  // Inputs of the last evaluation: q = (z, alpha1, alpha2) and its derivatives.
  Vec3 q = Vec3::Zero();
  Vec3 qd = Vec3::Zero();
  Vec3 qdd = Vec3::Zero();

  // positions() -- eq. (6)-(10)
  double lambda_D = 0.0;                           // passive stroke, eq. (8)
  Mat3 platform_rotation = Mat3::Identity();       // R = Rx(alpha1) Ry(alpha2) = a^T
  std::array<Chain, kLegs> leg;                    // A, B, C, D
  std::array<Vec3, kActiveLegs> platform_arm;      // G -> A4 = R l4 e_i
  std::array<Vec3, kActiveLegs> ball_joint;        // A4
  std::array<Vec3, kActiveLegs> leg_axis;          // n = (A4 - A1) / |A4 - A1|
  std::array<Mat3, kActiveLegs> cross_rotation;    // Rot(e_i, phi10)
  std::array<Mat3, kActiveLegs> leg_rotation;      // cylinder and piston: Rot(e_i, phi10) Rot(t_i, phi21)
  Vec3 stroke = Vec3::Zero();                      // lambda = |A4 - A1| - l5 - l3
  Vec3 phi10 = Vec3::Zero();
  Vec3 phi21 = Vec3::Zero();

  // velocities() -- eq. (11)-(15)
  std::array<Mat3, kActiveLegs> leg_system;          // a leg's eq. (14) matrix: its tip's velocity per joint rate
  std::array<Mat3, kActiveLegs> leg_system_inverse;
  std::array<Mat3, kLegs> rate_map;   // a leg's joint rates per platform rate (ż, α̇1, α̇2)
  Mat3 jacobian = Mat3::Zero();       // stroke rates = jacobian * qd
  Vec3 stroke_rate = Vec3::Zero();

  // accelerations() -- eq. (17)-(18)
  Vec3 stroke_accel = Vec3::Zero();

  // virtual_velocities() -- eq. (16)
  Mat3 jacobian_inverse = Mat3::Zero();     // column j: platform rates for a unit rate of actuator j
  std::array<Mat3, kLegs> virtual_rates;    // column j: a leg's joint rates for a unit rate of actuator j

  // inverse_dynamics() -- eq. (19)-(21)
  Vec3 force = Vec3::Zero();   // f_A, f_B, f_C along +n on the piston
  Vec3 power = Vec3::Zero();   // p = f * stroke_rate

  int failed_leg = -1;  // 0..3 for A..D when a stage returned a leg's failure, else -1
};

}  // namespace paradyn
