// The kinds of actuated leg, each its own type: its resolved parameters
// here, its kernel for every stage in core/src/legs/<kind>.hpp. A Leg holds
// one of them in a std::variant, and every stage reaches a leg's kernel by
// std::visit (core/src/legs/dispatch.hpp), which fails to compile when a
// kind lacks one. docs/mechanisms.md says how to add a kind.
#pragma once

#include <array>
#include <variant>

#include "paradyn/inertial.hpp"
#include "paradyn/types.hpp"

namespace paradyn {

// Every kind's chain has three bodies (chain.hpp).
inline constexpr int kLegBodies = 3;

// Mass properties of a rigid body about its reference point, in base axes
// at the home pose.
struct Body {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();      // centre of mass - reference point
  Mat3 inertia = Mat3::Zero();  // about the centre of mass
};

// Mass properties of a body that is axisymmetric about its leg's axis.
struct AxialBody {
  double mass = 0.0;
  double com = 0.0;  // along the axis from the body's reference point
  double inertia_transverse = 0.0;
  double inertia_axial = 0.0;
};

// UPS: Hooke joint on the base, actuated prismatic joint along the leg, ball
// joint. stroke = |ball - base| - closed_length; A3 = ball - piston_length n.
struct UpsLeg {
  double closed_length = 0.0;
  double cylinder_length = 0.0;
  double piston_length = 0.0;
  AxialBody cylinder;  // com from the base
  AxialBody piston;    // com from A3
};

// PUS: actuated slider on the base, Hooke joint on the slider, rod of
// constant length, ball joint. The Hooke centre is base + stroke
// slider_axis; `branch` is +-1, the sign of the rod's component along the
// slider, the root of the loop closure that holds home.
struct PusLeg {
  Vec3 slider_axis = Vec3::UnitZ();
  double rod_length = 0.0;
  double branch = 1.0;
  // The eq. (14) matrix's column scales for its singularity measure, and their inverses.
  Vec3 condition_scale = Vec3::Ones(), condition_scale_inverse = Vec3::Ones();
  double slider_mass = 0.0;
  AxialBody rod;  // com from the Hooke centre
};

// RUS: a motor turns a crank about motor_axis through the leg's base; the
// Hooke joint at the crank's tip, C = base + Rot(motor_axis, stroke)
// (crank_tip - base); a rod of constant length to the ball joint. `branch`
// is +-1, the sign of the rod's component along the crank tip's path at home
// (the root of the loop closure that holds home), as PusLeg's. The home
// stroke is 0 unless a calibrated rod_length moves it.
struct RusLeg {
  Vec3 motor_axis = Vec3::UnitY();  // a, unit
  Vec3 crank_tip = Vec3::UnitX();   // the Hooke centre at zero stroke
  // crank_tip - base = crank_along a + crank_radial; crank_tangent = a x crank_radial.
  double crank_along = 0.0;
  Vec3 crank_radial = Vec3::UnitX();
  double crank_radius = 1.0;        // |crank_radial|
  Vec3 crank_tangent = Vec3::UnitZ();
  double rod_length = 0.0;
  double branch = 1.0;
  Vec3 condition_scale = Vec3::Ones(), condition_scale_inverse = Vec3::Ones();  // as PusLeg's
  double home_stroke = 0.0, cos_home = 1.0, sin_home = 0.0;
  Body crank_body;  // com from base, at home
  AxialBody rod;    // com from the Hooke centre
};

using LegType = std::variant<UpsLeg, PusLeg, RusLeg>;

// Where a leg's bodies sit in its chain (chain.hpp): body m is moved by
// joint m from body m - 1 (the base before body 0). The names are those of
// the outputs, the MJCF export and the drawing.
struct LegBody {
  const char* name = "";  // "cylinder", "slider", "rod"...
  JointType joint = JointType::revolute;  // the joint that moves it
  const char* joint_name = "";
};

struct LegLayout {
  const char* kind = "";  // "UPS", "PUS", "RUS": the config's leg.kind
  std::array<LegBody, kLegBodies> bodies{};
  int cross = 0;          // the Hooke joint's cross: its first joint (about u) moves it
  int actuated = 0;       // the actuated joint
  // Whether body m's reference point is body m - 1's whatever the pose
  // (chain.hpp skips the lever arm between them).
  std::array<bool, kLegBodies> at_previous_origin{};
};

// A leg's body in the regressor's parameters (inertial.hpp), as its kind
// declares it: axisymmetric about the leg's axis or a point mass, with its
// properties about its reference point, com measured along direction * n.
struct LegInertialBody {
  const char* name = "";
  InertialKind kind = InertialKind::axial;
  int body = 0;  // in the leg's chain
  ReferencePoint reference = ReferencePoint::origin;
  double direction = 1.0;
  AxialBody properties;  // com from the reference point (axial, point_mass)
  Body rigid;            // about the reference point (rigid: a body carrying its Hooke joint)
};

struct LegInertialBodies {
  std::array<LegInertialBody, kLegBodies> body{};
  int count = 0;
};

}  // namespace paradyn
