// The paper's robot (Zhang & Staicu, docs/mechanism.md) in its own
// parameters, and as a member of the family: three UPS legs A, B, C and the
// passive P-U leg D, whose coordinates are q = (z, alpha1, alpha2).
#pragma once

#include <optional>

#include "paradyn/mechanism.hpp"

namespace paradyn {

// Dimensions and mass properties as a user gives them (SI units). An empty
// optional takes the default of docs/mechanism.md, derived from the other
// values. Field names follow the config file's dotted keys
// (geometry.platform_edge...).
struct Parameters {
  double gravity = 9.81;  // m/s^2, along -z

  double platform_edge = 0.75;        // l
  double passive_link_length = 0.65;  // l1 = D1 D2
  double cylinder_length = 1.2;       // l2
  double piston_length = 1.25;        // l3 = A3 A4
  double cylinder_offset = 0.25;      // l5 = A2 A3 at zero stroke
  double base_offset = 0.1;           // l6 = O D1 at zero lambda_D
  std::optional<double> base_radius;  // l0 = O A1

  double passive_link_mass = 1.0;  // m1

  double cylinder_mass = 2.5;                         // m2
  std::optional<double> cylinder_com;                 // c2, from A1 along the axis
  std::optional<double> cylinder_inertia_transverse;  // about the centre of mass
  double cylinder_inertia_axial = 0.0;

  double piston_mass = 1.5;                         // m3
  std::optional<double> piston_com;                 // c3, from A3 along the axis
  std::optional<double> piston_inertia_transverse;
  double piston_inertia_axial = 0.0;

  double platform_mass = 5.0;            // m4
  Vec3 platform_com = Vec3::Zero();      // c4 from G, platform axes
  std::optional<Mat3> platform_inertia;  // about the centre of mass, platform axes

  FrictionParameters friction;  // of each active leg's actuator: friction.viscous...

  double singularity_condition = kSingularityCondition;  // limits.singularity_condition
};

// The paper's parameters checked, every default resolved, with the constant
// geometry derived from them.
struct PaperRobot {
  Parameters parameters;  // every optional set
  double platform_radius;  // l4 = l / sqrt(3)
  double base_radius;      // l0
  double home_height;      // l1 + l6
};

// Throws std::invalid_argument naming the offending key, e.g.
// "cylinder.mass must be positive (got -1)".
PaperRobot paper_robot(const Parameters& parameters);

// The paper's robot as a member of the family: chain z (prismatic along z0,
// its body link 1 with its reference point D1), alpha1 (revolute about x0
// through G), alpha2 (revolute about the platform's y through G); legs A, B,
// C at the azimuths of eq. (1).
Mechanism paper_mechanism(const PaperRobot& robot);

}  // namespace paradyn
