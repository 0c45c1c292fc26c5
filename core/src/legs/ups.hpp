// The UPS leg's kernel for every stage: Hooke joint on the base, actuated
// prismatic joint along the leg, ball joint on the platform. Internal to
// the core; dispatch.hpp reaches it.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

#include "../condition.hpp"
#include "axial_body.hpp"
#include "paradyn/chain.hpp"
#include "paradyn/data.hpp"

namespace paradyn::legs {

// cross, cylinder (both at the Hooke centre), piston (from A3).
inline LegLayout layout(const UpsLeg&) {
  return {"UPS",
          {{{"cross", JointType::revolute, "hooke_first"},
            {"cylinder", JointType::revolute, "hooke_second"},
            {"piston", JointType::prismatic, "actuator"}}},
          0,
          2,
          {false, true, false}};
}

// The kind's keys of LegParameters, defaults resolved and checked.
inline UpsLeg resolve(const UpsLeg&, const LegParameters& p, const std::string& key, double home_length, const Vec3&,
                      const Vec3&) {
  using validation::reject;
  if (p.axis) reject(key + ".axis", "is for PUS and RUS legs (a UPS leg's actuator lies along the leg)");
  if (p.rod_length) reject(key + ".rod_length", "is for PUS and RUS legs (a UPS leg's length is its stroke's)");
  if (p.crank_tip || p.crank) reject(key + (p.crank_tip ? ".crank_tip" : ".crank"), "is for RUS legs");
  UpsLeg ups;
  ups.closed_length = p.closed_length.value_or(home_length);
  validation::require_positive(key + ".closed_length", ups.closed_length);
  ups.cylinder_length = p.cylinder.length.value_or(ups.closed_length);
  ups.piston_length = p.piston.length.value_or(ups.closed_length);
  validation::require_positive(key + ".cylinder.length", ups.cylinder_length);
  validation::require_positive(key + ".piston.length", ups.piston_length);
  ups.cylinder = axial_body(key + ".cylinder", p.cylinder, ups.cylinder_length);
  // Given from the ball joint; the chain measures it from A3.
  ups.piston = axial_body(key + ".piston", p.piston, ups.piston_length);
  ups.piston.com = ups.piston_length - ups.piston.com;
  return ups;
}

// The leg's axis at home, n0: along `toward`, the unit vector from base to the ball.
inline Vec3 home_axis(const UpsLeg&, const std::string&, const Leg&, const Vec3&, const Vec3& toward) {
  return toward;
}

// Its bodies' masses, and which of their terms in the chain's recursion are
// exact zeros (chain.hpp).
inline LegMasses masses(const UpsLeg& ups) {
  return {{0.0, ups.cylinder.mass, ups.piston.mass},
          {false, has_inertia(ups.cylinder), has_inertia(ups.piston)},
          {true, ups.cylinder.com == 0.0, ups.piston.com == 0.0}};
}

// The Hooke joint's first axis is fixed in the base.
inline constexpr bool carrier_turns(const UpsLeg&) { return false; }

// The stroke is its length, which close_loop() sets.
template <typename S>
void finish_stroke(const UpsLeg&, const Vec2Of<S>&, S&) {}

// eq. (9)-(10): the leg's axis n and stroke lambda32 = |A4 - A1| - closed
// length, from the ball joint A4. `degenerate`: the length below which the
// leg has no axis.
template <typename S>
Status close_loop(const UpsLeg& ups, const Leg& leg, double degenerate, const Vec3Of<S>& ball,
                  Vec3Of<S>& hooke_centre, Vec3Of<S>& axis, S& stroke, Vec2Of<S>&, Mat3Of<S>&) {
  const Vec3Of<S> d = ball - leg.base;
  const S length = d.norm();
  if (!(length > degenerate)) return Status::degenerate_leg;
  hooke_centre = leg.base.cast<S>();
  axis = d / length;
  stroke = length - ups.closed_length;
  return Status::ok;
}

// The bodies at the pose: `second` is the cross's second axis Rot(u, phi10) w0.
template <typename S>
void place_bodies(const UpsLeg& ups, const Leg& leg, const Vec3Of<S>& hooke_centre, const Vec3Of<S>& ball,
                  const Vec3Of<S>& n, const Vec3Of<S>& second, const Mat3Of<S>&, ChainOf<S, kLegBodies>& c) {
  c.origin[0] = c.origin[1] = hooke_centre;
  c.origin[2] = ball - ups.piston_length * n;  // A3
  c.axis[0] = leg.hooke_axis.cast<S>();
  c.axis[1] = second;
  c.axis[2] = n;
  c.com[0].setZero();
  c.com[1] = ups.cylinder.com * n;
  c.com[2] = ups.piston.com * n;
  c.inertia[0].setZero();
  axial_inertia(ups.cylinder, n, c.inertia[1]);
  axial_inertia(ups.piston, n, c.inertia[2]);
}

// The regressor's bodies: the cylinder about the base, the piston about the
// ball joint (its com measured back along the leg, as the config does).
inline LegInertialBodies inertial_bodies(const UpsLeg& ups) {
  AxialBody piston = ups.piston;
  piston.com = ups.piston_length - ups.piston.com;
  return {{{{"cylinder", InertialKind::axial, 1, ReferencePoint::origin, 1.0, ups.cylinder, {}},
            {"piston", InertialKind::axial, 2, ReferencePoint::ball_joint, -1.0, piston, {}}}},
          2};
}

// The singularity measure of the leg's eq. (14) matrix [u x n, w x n, n],
// whose singular values are (sin psi, 1, 1).
template <typename S>
S leg_condition(const UpsLeg&, const DataOf<S>& data, int i) {
  return detail::isotropic_but_one_condition(data.hooke_sine(i));
}

// Singular only with its axis along the Hooke joint's first axis.
template <typename S>
Status singular_status(const UpsLeg&, const DataOf<S>&, int) { return Status::singular_hooke_joint; }

// A stroke the leg can take: one that leaves it a length.
inline bool valid_stroke(const UpsLeg& ups, double stroke) { return stroke + ups.closed_length > 0.0; }

// Why the leg cannot take a stroke (valid_stroke false), for messages.
inline std::string stroke_problem(const UpsLeg& ups, double stroke) {
  std::ostringstream out;
  out << std::setprecision(6) << "shortens the leg to " << ups.closed_length + stroke << " m, its closed_length "
      << ups.closed_length << " m plus the stroke";
  return out.str();
}

template <typename T, typename Lift>
StrokeSphere<T> stroke_sphere(const UpsLeg& ups, const Leg& leg, double stroke, const Lift& lift) {
  return {{lift(leg.base(0)), lift(leg.base(1)), lift(leg.base(2))}, lift(ups.closed_length) + lift(stroke)};
}

}  // namespace paradyn::legs
