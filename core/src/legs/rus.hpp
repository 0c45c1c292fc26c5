// The RUS leg's kernel for every stage: a motor turns a crank about a fixed
// axis, a Hooke joint at the crank's tip, a rod of constant length, a ball
// joint on the platform. Internal to the core; dispatch.hpp reaches it.
#pragma once

#include <cmath>
#include <string>

#include "../condition.hpp"
#include "../fast_atan2.hpp"
#include "../rotation.hpp"
#include "axial_body.hpp"
#include "paradyn/chain.hpp"
#include "paradyn/data.hpp"

namespace paradyn::legs {

// crank (about the motor axis through base), cross and rod (at the crank tip).
inline LegLayout layout(const RusLeg&) {
  return {"RUS",
          {{{"crank", JointType::revolute, "actuator"},
            {"cross", JointType::revolute, "hooke_first"},
            {"rod", JointType::revolute, "hooke_second"}}},
          1,
          0,
          {false, false, true}};
}

// The crank angle at which the rod of constant length from the crank tip
// C(lambda) = base + along a + cos(lambda) r + sin(lambda) a x r meets the
// ball joint, d = ball - base: |d - (C - base)|^2 = l^2 is
//   A cos(lambda) + B sin(lambda) = E,  A = d . r, B = d . (a x r),
//   E = (|d|^2 + |crank|^2 - l^2) / 2 - along (d . a),
// lambda = atan2(B, A) - branch acos(E / rho), rho^2 = A^2 + B^2: the root
// whose rod leans along the crank tip's path as at home, on (-pi, pi]. Its
// cosine and sine, formed directly, in c and s; false where no root is.
template <typename S>
bool crank_angle(const RusLeg& rus, const Vec3& base, const Vec3Of<S>& ball, S& c, S& s) {
  using std::sqrt;
  const Vec3Of<S> d = ball - base;
  const S A = d.dot(rus.crank_radial);
  const S B = d.dot(rus.crank_tangent);
  const double crank_squared = rus.crank_along * rus.crank_along + rus.crank_radius * rus.crank_radius;
  const S E =
      0.5 * (d.squaredNorm() + crank_squared - rus.rod_length * rus.rod_length) - rus.crank_along * d.dot(rus.motor_axis);
  const S rho_squared = A * A + B * B;
  const S discriminant = rho_squared - E * E;
  if (!(discriminant >= 0.0) || !(rho_squared > 0.0)) return false;
  const S root = rus.branch * sqrt(discriminant);
  c = (A * E + B * root) / rho_squared;
  s = (B * E - A * root) / rho_squared;
  return true;
}

// The kind's keys of LegParameters, defaults resolved and checked. The rod's
// length is by default the leg's at home, from crank_tip to the ball joint
// (zero stroke at home); a calibrated rod_length puts the home stroke where
// that length reaches, on the same branch.
inline RusLeg resolve(const RusLeg&, const LegParameters& p, const std::string& key, double, const Vec3&,
                      const Vec3& ball) {
  using validation::reject;
  if (!p.axis) reject(key + ".axis", "is required for a RUS leg (the motor axis)");
  if (!p.crank_tip) reject(key + ".crank_tip", "is required for a RUS leg (the Hooke centre at zero stroke)");
  if (p.closed_length) reject(key + ".closed_length", "is for UPS legs (a RUS leg's rod has a constant length)");
  RusLeg rus;
  rus.motor_axis = validation::unit_vector(key + ".axis", *p.axis);
  validation::require_finite(key + ".crank_tip", *p.crank_tip);
  rus.crank_tip = *p.crank_tip;
  const Vec3 crank = rus.crank_tip - p.base;
  rus.crank_along = crank.dot(rus.motor_axis);
  rus.crank_radial = crank - rus.crank_along * rus.motor_axis;
  rus.crank_radius = rus.crank_radial.norm();
  if (!(rus.crank_radius > 1e-9 * crank.norm())) {
    reject(key + ".crank_tip", "lies on the motor axis: the crank has no radius");
  }
  rus.crank_tangent = rus.motor_axis.cross(rus.crank_radial);
  const Vec3 rod = ball - rus.crank_tip;
  const double home_distance = rod.norm();
  if (!(home_distance > 0.0)) reject(key + ".platform", "puts the ball joint on the crank tip at home");
  const double along = rus.crank_tangent.dot(rod) / (rus.crank_radius * home_distance);
  if (!(std::abs(along) > 1e-9)) {
    reject(key, "has its rod perpendicular to its crank tip's path at home: the motor cannot move the platform there");
  }
  rus.branch = along > 0.0 ? 1.0 : -1.0;  // the root that is zero at home
  rus.rod_length = p.rod_length.value_or(home_distance);
  validation::require_positive(key + ".rod_length", rus.rod_length);
  // The crank's column over the crank's radius, the Hooke joint's over the rod's length.
  rus.condition_scale = Vec3(1.0 / rus.crank_radius, 1.0 / rus.rod_length, 1.0 / rus.rod_length);
  rus.condition_scale_inverse = rus.condition_scale.cwiseInverse();
  if (p.rod_length && !crank_angle<double>(rus, p.base, ball, rus.cos_home, rus.sin_home)) {
    reject(key + ".rod_length", "cannot reach the ball joint from the crank tip's circle at home", rus.rod_length);
  }
  rus.home_stroke = std::atan2(rus.sin_home, rus.cos_home);

  const std::string table = key + ".crank";
  const RigidBodyParameters crank_body = p.crank.value_or(RigidBodyParameters{});
  validation::require_non_negative(table + ".mass", crank_body.mass);
  const Vec3 com = crank_body.com.value_or(p.base);
  validation::require_finite(table + ".com", com);
  validation::require_inertia_tensor(table + ".inertia", crank_body.inertia, false);
  rus.crank_body = {crank_body.mass, com - p.base, crank_body.inertia};
  rus.rod = axial_body(key + ".rod", p.rod, rus.rod_length);
  return rus;
}

// The crank tip at the stroke whose angle has cosine c and sine s.
template <typename S>
Vec3Of<S> crank_tip_at(const RusLeg& rus, const Vec3& base, const S& c, const S& s) {
  return base + rus.crank_along * rus.motor_axis + c * rus.crank_radial + s * rus.crank_tangent;
}

// The rod's axis at home, from the crank tip at the home stroke to the ball joint.
inline Vec3 home_axis(const RusLeg& rus, const std::string&, const Leg& leg, const Vec3& ball, const Vec3&) {
  return (ball - crank_tip_at<double>(rus, leg.base, rus.cos_home, rus.sin_home)).normalized();
}

// Its bodies' masses, and which of their terms in the chain's recursion are
// exact zeros (chain.hpp).
inline LegMasses masses(const RusLeg& rus) {
  return {{rus.crank_body.mass, 0.0, rus.rod.mass},
          {!rus.crank_body.inertia.isZero(0.0), false, has_inertia(rus.rod)},
          {rus.crank_body.com.isZero(0.0), true, rus.rod.com == 0.0}};
}

// The crank carries the Hooke joint: its first axis turns with the stroke.
inline constexpr bool carrier_turns(const RusLeg&) { return true; }

// The crank angle, on (-pi, pi], from its cosine and sine.
template <typename S>
void finish_stroke(const RusLeg&, const Vec2Of<S>& direction, S& stroke) {
  stroke = detail::fast_atan2(direction(1), direction(0));
}

// eq. (9)-(10): the crank angle's cosine and sine (crank_angle) in
// direction, the crank tip there and the rod's axis; the crank's turn from
// home, Rot(a, lambda - lambda_home). The angle itself is finish_stroke()'s,
// which positions() takes for the legs it places; a degenerate rod's here.
template <typename S>
Status close_loop(const RusLeg& rus, const Leg& leg, double degenerate, const Vec3Of<S>& ball,
                  Vec3Of<S>& hooke_centre, Vec3Of<S>& axis, S& stroke, Vec2Of<S>& direction, Mat3Of<S>& carrier) {
  S c(1.0), s(0.0);
  if (!crank_angle(rus, leg.base, ball, c, s)) return Status::unreachable_crank;
  direction(0) = c;
  direction(1) = s;
  hooke_centre = crank_tip_at(rus, leg.base, c, s);
  // Rot(a, lambda - lambda_home)
  detail::rotation(rus.motor_axis, S(c * rus.cos_home + s * rus.sin_home), S(s * rus.cos_home - c * rus.sin_home),
                   carrier);
  const Vec3Of<S> rod = ball - hooke_centre;
  const S length = rod.norm();
  if (!(length > degenerate)) {
    finish_stroke(rus, direction, stroke);  // the crank's angle was found
    return Status::degenerate_leg;
  }
  axis = rod / length;
  return Status::ok;
}

// crank about the base point, turned with the motor; cross and rod at the tip.
template <typename S>
void place_bodies(const RusLeg& rus, const Leg& leg, const Vec3Of<S>& hooke_centre, const Vec3Of<S>&,
                  const Vec3Of<S>& n, const Vec3Of<S>& second, const Mat3Of<S>& carrier, ChainOf<S, kLegBodies>& c) {
  c.origin[0] = leg.base.cast<S>();
  c.origin[1] = c.origin[2] = hooke_centre;
  c.axis[0] = rus.motor_axis.cast<S>();
  c.axis[1].noalias() = carrier * leg.hooke_axis;
  c.axis[2] = second;
  place_rigid_body(c, 0, leg.masses.rotational[0], carrier, rus.crank_body.com, rus.crank_body.inertia);
  c.com[1].setZero();
  c.com[2] = rus.rod.com * n;
  c.inertia[1].setZero();
  axial_inertia(rus.rod, n, c.inertia[2]);
}

// The regressor's bodies: the crank, a rigid body about the motor axis's
// base point in its own axes, and the rod about the crank tip.
inline LegInertialBodies inertial_bodies(const RusLeg& rus) {
  LegInertialBodies bodies{{{{"crank", InertialKind::rigid, 0, ReferencePoint::origin, 1.0, {}, rus.crank_body},
                             {"rod", InertialKind::axial, 2, ReferencePoint::origin, 1.0, rus.rod, {}}}},
                           2};
  return bodies;
}

// The eq. (14) matrix with the crank's column over the crank's radius and
// the Hooke joint's over the rod's length: its part along n is then the
// cosine between the rod and the crank tip's path.
template <typename S>
S leg_condition(const RusLeg& rus, const DataOf<S>& data, int i) {
  return detail::scaled_condition(data.leg_system[i], data.leg_system_inverse[i], rus.condition_scale,
                                  rus.condition_scale_inverse);
}

// Singular with the rod along the Hooke joint's first axis (sin psi = 0) or
// perpendicular to the crank tip's path (crank and rod in one plane through
// the motor axis): the nearer of the two to zero.
template <typename S>
Status singular_status(const RusLeg& rus, const DataOf<S>& data, int i) {
  using std::abs;
  const Vec3Of<S> path = rus.motor_axis.cast<S>().cross(data.hooke_centre[i] - data.leg[i].origin[0]) / rus.crank_radius;
  return abs(path.dot(data.leg_axis[i])) < data.hooke_sine(i) ? Status::singular_crank
                                                              : Status::singular_hooke_joint;
}

inline bool valid_stroke(const RusLeg&, double) { return true; }

inline std::string stroke_problem(const RusLeg&, double) { return ""; }  // every angle is valid

// The crank tip at the stroke, in T from the model's doubles: base + along a
// + cos r + sin a x r, every product in T (intervals enclose it).
template <typename T, typename Lift>
StrokeSphere<T> stroke_sphere(const RusLeg& rus, const Leg& leg, double stroke, const Lift& lift) {
  using std::cos;
  using std::sin;
  std::array<T, 3> a, crank;
  for (int k = 0; k < 3; ++k) {
    a[k] = lift(rus.motor_axis(k));
    crank[k] = lift(rus.crank_tip(k)) - lift(leg.base(k));
  }
  const T along = a[0] * crank[0] + a[1] * crank[1] + a[2] * crank[2];
  std::array<T, 3> radial;
  for (int k = 0; k < 3; ++k) radial[k] = crank[k] - along * a[k];
  const std::array<T, 3> tangent = {a[1] * radial[2] - a[2] * radial[1], a[2] * radial[0] - a[0] * radial[2],
                                    a[0] * radial[1] - a[1] * radial[0]};
  const T angle = lift(stroke);
  const T c = cos(angle), s = sin(angle);
  std::array<T, 3> centre;
  for (int k = 0; k < 3; ++k) centre[k] = lift(leg.base(k)) + along * a[k] + c * radial[k] + s * tangent[k];
  return {centre, lift(rus.rod_length)};
}

}  // namespace paradyn::legs
