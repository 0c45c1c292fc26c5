#include "paradyn/paper.hpp"

#include <cmath>

#include "validation.hpp"

namespace paradyn {
namespace {

using validation::reject;
using validation::require_finite;
using validation::require_positive;
using validation::text;

// A rod's com and transverse inertia, its defaults (com = length / 2, slender
// rod) resolved; a derived default names the keys it comes from.
void resolve_rod(const std::string& table, double mass, double length, std::optional<double>& com,
                 std::optional<double>& transverse, double axial) {
  require_positive(table + ".mass", mass);
  const std::string length_key = "geometry." + table + "_length";
  const std::string com_key = table + ".com" + (com ? "" : " (default: " + length_key + " / 2)");
  const std::string transverse_key =
      table + ".inertia_transverse" +
      (transverse ? "" : " (default slender rod from " + table + ".mass and " + length_key + ")");
  com = com.value_or(length / 2.0);
  transverse = transverse.value_or(mass * length * length / 12.0);
  require_finite(com_key, *com);
  require_positive(transverse_key, *transverse);
  validation::require_axial_inertia(table, transverse_key, *transverse, axial);
}

}  // namespace

PaperRobot paper_robot(const Parameters& given) {
  PaperRobot robot{given, 0.0, 0.0, 0.0};
  Parameters& p = robot.parameters;
  require_finite("gravity", p.gravity);
  require_positive("geometry.platform_edge", p.platform_edge);
  require_positive("geometry.passive_link_length", p.passive_link_length);
  require_positive("geometry.cylinder_length", p.cylinder_length);
  require_positive("geometry.piston_length", p.piston_length);
  require_positive("geometry.cylinder_offset", p.cylinder_offset);
  require_positive("geometry.base_offset", p.base_offset);
  require_positive("passive_link.mass", p.passive_link_mass);
  require_positive("platform.mass", p.platform_mass);
  require_finite("platform.com", p.platform_com);

  robot.platform_radius = p.platform_edge / std::sqrt(3.0);  // l4
  robot.home_height = p.passive_link_length + p.base_offset;
  const double home_leg_length = p.piston_length + p.cylinder_offset;
  if (p.base_radius) {
    require_positive("geometry.base_radius", *p.base_radius);
  } else {
    // sin(beta) = (l1 + l6) / (l3 + l5), l0 = (l3 + l5) cos(beta) + l4 (section 4)
    if (!(robot.home_height < home_leg_length)) {
      reject("geometry.passive_link_length",
             "+ geometry.base_offset (" + text(robot.home_height) +
                 ") must be less than geometry.piston_length + geometry.cylinder_offset (" +
                 text(home_leg_length) + ") to derive the default geometry.base_radius");
    }
    const double reach = std::sqrt(home_leg_length * home_leg_length - robot.home_height * robot.home_height);
    p.base_radius = reach + robot.platform_radius;
    require_finite("geometry.base_radius (default (l3 + l5) cos(beta) + l4)", *p.base_radius);
    // A platform so much larger than its legs that l0 - l4 rounds off their reach.
    if (!(std::abs((*p.base_radius - robot.platform_radius) - reach) <= 1e-9 * reach)) {
      reject("geometry.platform_edge", "is too large beside the legs: the default geometry.base_radius " +
                                           text(*p.base_radius) + " loses their reach " + text(reach) +
                                           " to round-off");
    }
  }
  robot.base_radius = *p.base_radius;
  // At home each leg rises at beta from the base to the platform; lying
  // flat, it would lie along its Hooke joint's first axis e_i.
  const double reach = robot.base_radius - robot.platform_radius;
  const double sin_beta = robot.home_height / std::hypot(reach, robot.home_height);
  if (!(sin_beta > 1e-9) || !std::isfinite(reach)) {
    reject("geometry.base_radius", "leaves the legs flat at home, along their Hooke joints' first axes (sin beta " +
                                       text(sin_beta) + ")");
  }

  validation::require_friction("friction", p.friction);
  resolve_rod("cylinder", p.cylinder_mass, p.cylinder_length, p.cylinder_com, p.cylinder_inertia_transverse,
              p.cylinder_inertia_axial);
  resolve_rod("piston", p.piston_mass, p.piston_length, p.piston_com, p.piston_inertia_transverse,
              p.piston_inertia_axial);

  // Thin triangular plate about its centroid, platform axes.
  const double plate = p.platform_mass * p.platform_edge * p.platform_edge;
  const bool default_inertia = !p.platform_inertia;
  p.platform_inertia = p.platform_inertia.value_or(Vec3(plate / 24.0, plate / 24.0, plate / 12.0).asDiagonal());
  validation::require_inertia_tensor(
      default_inertia ? "platform.inertia (default thin plate from platform.mass and geometry.platform_edge)"
                      : "platform.inertia",
      *p.platform_inertia, true);
  return robot;
}

Mechanism paper_mechanism(const PaperRobot& robot) {
  const Parameters& p = robot.parameters;
  const double l4 = robot.platform_radius;
  const Vec3 G(0.0, 0.0, robot.home_height);

  Mechanism m;
  m.gravity = p.gravity;
  m.singularity_condition = p.singularity_condition;
  m.platform.origin = G;
  m.platform.mass = p.platform_mass;
  m.platform.com = p.platform_com;
  m.platform.inertia = p.platform_inertia;

  // Leg D, eq. (6)-(8): link 1 slides along z0 (its lower end D1 is its
  // reference point, l1 below G); the Hooke joint at G turns about x0 by
  // alpha1, then about the platform's y by alpha2: R = Rx(alpha1) Ry(alpha2).
  ChainJointParameters z;
  z.name = "z";
  z.joint = JointType::prismatic;
  z.axis = Vec3::UnitZ();
  z.point = G - p.passive_link_length * Vec3::UnitZ();
  z.home = robot.home_height;
  z.mass = p.passive_link_mass;
  z.com = z.point;  // it only translates: where along it changes only V, by a constant
  ChainJointParameters alpha1;
  alpha1.name = "alpha1";
  alpha1.axis = Vec3::UnitX();
  alpha1.point = G;
  ChainJointParameters alpha2 = alpha1;
  alpha2.name = "alpha2";
  alpha2.axis = Vec3::UnitY();
  m.chain = {z, alpha1, alpha2};

  // Legs A, B, C at the azimuths of eq. (1): A1 = l0 e_i, A4 = G + R l4 e_i,
  // the Hooke joint's first axis e_i; length l5 + l3 at zero stroke.
  const double pi = std::acos(-1.0);
  const std::array<double, 3> azimuth = {0.0, 2.0 * pi / 3.0, -2.0 * pi / 3.0};
  const std::array<const char*, 3> names = {"A", "B", "C"};
  for (int i = 0; i < 3; ++i) {
    const Vec3 e(std::cos(azimuth[i]), std::sin(azimuth[i]), 0.0);
    LegParameters leg;
    leg.name = names[i];
    leg.kind = LegKind::ups;
    leg.base = robot.base_radius * e;
    leg.platform = l4 * e;
    leg.hooke_axis = e;
    leg.closed_length = p.cylinder_offset + p.piston_length;
    leg.cylinder = {p.cylinder_mass, p.cylinder_com, p.cylinder_inertia_transverse, p.cylinder_inertia_axial,
                    p.cylinder_length};
    // c3 is measured from A3, the family's piston com from A4: l3 - c3.
    leg.piston = {p.piston_mass, p.piston_length - *p.piston_com, p.piston_inertia_transverse,
                  p.piston_inertia_axial, p.piston_length};
    leg.friction = p.friction;
    m.legs.push_back(leg);
  }
  return m;
}

}  // namespace paradyn
