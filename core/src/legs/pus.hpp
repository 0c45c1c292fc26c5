// The PUS leg's kernel for every stage: actuated slider on the base, Hooke
// joint on the slider, rod of constant length, ball joint on the platform.
// Internal to the core; dispatch.hpp reaches it.
#pragma once

#include <cmath>
#include <string>

#include "../condition.hpp"
#include "axial_body.hpp"
#include "paradyn/chain.hpp"
#include "paradyn/data.hpp"

namespace paradyn::legs {

// slider, cross, rod: all at the Hooke centre.
inline LegLayout layout(const PusLeg&) {
  return {"PUS",
          {{{"slider", JointType::prismatic, "actuator"},
            {"cross", JointType::revolute, "hooke_first"},
            {"rod", JointType::revolute, "hooke_second"}}},
          1,
          0,
          {false, true, true}};
}

// The kind's keys of LegParameters, defaults resolved and checked; the rod's
// length by default the leg's at home (the Hooke centre at `base` there).
inline PusLeg resolve(const PusLeg&, const LegParameters& p, const std::string& key, double home_length,
                      const Vec3& home_axis, const Vec3&) {
  using validation::reject;
  if (p.crank_tip || p.crank) reject(key + (p.crank_tip ? ".crank_tip" : ".crank"), "is for RUS legs");
  if (!p.axis) reject(key + ".axis", "is required for a PUS leg (the slider's direction)");
  if (p.closed_length) reject(key + ".closed_length", "is for UPS legs (a PUS leg's rod has a constant length)");
  PusLeg pus;
  pus.slider_axis = validation::unit_vector(key + ".axis", *p.axis);
  pus.rod_length = p.rod_length.value_or(home_length);
  validation::require_positive(key + ".rod_length", pus.rod_length);
  // Its revolute columns over the rod's length: the slider, the cross, the rod.
  pus.condition_scale = Vec3(1.0, 1.0 / pus.rod_length, 1.0 / pus.rod_length);
  pus.condition_scale_inverse = pus.condition_scale.cwiseInverse();
  const double along = pus.slider_axis.dot(home_axis);
  if (!(std::abs(along) > 1e-9)) {
    reject(key, "has its rod perpendicular to its slider at home: the slider cannot move the platform there");
  }
  pus.branch = along > 0.0 ? 1.0 : -1.0;  // the root nearer base at home
  validation::require_non_negative(key + ".slider.mass", p.slider_mass);
  pus.slider_mass = p.slider_mass;
  pus.rod = axial_body(key + ".rod", p.rod, pus.rod_length);
  return pus;
}

// The Hooke joint's first axis is fixed in the slider, which only translates.
inline constexpr bool carrier_turns(const PusLeg&) { return false; }

// The stroke is the slider's travel, which close_loop() sets.
template <typename S>
void finish_stroke(const PusLeg&, const Vec2Of<S>&, S&) {}

// Its bodies' masses, and which of their terms in the chain's recursion are
// exact zeros (chain.hpp).
inline LegMasses masses(const PusLeg& pus) {
  return {{pus.slider_mass, 0.0, pus.rod.mass}, {false, false, has_inertia(pus.rod)}, {true, true, pus.rod.com == 0.0}};
}

// eq. (9)-(10): where the rod of constant length l meets the slider's line,
// |d - lambda s| = l: lambda = s.d - branch sqrt((s.d)^2 - |d|^2 + l^2), the
// root that is zero at home.
template <typename S>
Status close_loop(const PusLeg& pus, const Leg& leg, double degenerate, const Vec3Of<S>& ball,
                  Vec3Of<S>& hooke_centre, Vec3Of<S>& axis, S& stroke, Vec2Of<S>&, Mat3Of<S>&) {
  using std::sqrt;
  const Vec3Of<S> d = ball - leg.base;
  const Vec3& s = pus.slider_axis;
  const S along = d.dot(s);
  const S discriminant = along * along - (d.squaredNorm() - pus.rod_length * pus.rod_length);
  if (!(discriminant >= 0.0)) return Status::unreachable_leg;
  stroke = along - pus.branch * sqrt(discriminant);
  hooke_centre = leg.base + stroke * s;
  const Vec3Of<S> rod = ball - hooke_centre;
  const S length = rod.norm();
  if (!(length > degenerate)) return Status::degenerate_leg;
  axis = rod / length;
  return Status::ok;
}

// The rod's axis at home, n0: `toward` (base to ball) when the rod is as long
// as that, else the loop's closure at home (where the rod's length puts the
// Hooke centre on the slider). `leg`: its base set.
inline Vec3 home_axis(const PusLeg& pus, const std::string& key, const Leg& leg, const Vec3& ball,
                      const Vec3& toward) {
  if (pus.rod_length == (ball - leg.base).norm()) return toward;
  Vec3 centre, axis;
  double stroke = 0.0;
  Vec2Of<double> direction;
  Mat3 carrier;
  if (close_loop<double>(pus, leg, 0.0, ball, centre, axis, stroke, direction, carrier) != Status::ok) {
    validation::reject(key + ".rod_length", "is too short to reach the ball joint from the slider at home", pus.rod_length);
  }
  return axis;
}

template <typename S>
void place_bodies(const PusLeg& pus, const Leg& leg, const Vec3Of<S>& hooke_centre, const Vec3Of<S>&,
                  const Vec3Of<S>& n, const Vec3Of<S>& second, const Mat3Of<S>&, ChainOf<S, kLegBodies>& c) {
  c.origin[0] = c.origin[1] = c.origin[2] = hooke_centre;
  c.axis[0] = pus.slider_axis.cast<S>();
  c.axis[1] = leg.hooke_axis.cast<S>();
  c.axis[2] = second;
  c.com[0].setZero();
  c.com[1].setZero();
  c.com[2] = pus.rod.com * n;
  c.inertia[0].setZero();
  c.inertia[1].setZero();
  axial_inertia(pus.rod, n, c.inertia[2]);
}

// The regressor's bodies: the slider, which only translates, and the rod
// about the Hooke centre.
inline LegInertialBodies inertial_bodies(const PusLeg& pus) {
  return {{{{"slider", InertialKind::point_mass, 0, ReferencePoint::origin, 1.0, {pus.slider_mass, 0.0, 0.0, 0.0}, {}},
            {"rod", InertialKind::axial, 2, ReferencePoint::origin, 1.0, pus.rod, {}}}},
          2};
}

// The eq. (14) matrix with its revolute columns over the rod's length.
template <typename S>
S leg_condition(const PusLeg& pus, const DataOf<S>& data, int i) {
  return detail::scaled_condition(data.leg_system[i], data.leg_system_inverse[i], pus.condition_scale,
                                  pus.condition_scale_inverse);
}

// Singular with the rod along the Hooke joint's first axis (sin psi = 0) or
// perpendicular to the slider (s . n = 0): the nearer of the two to zero.
template <typename S>
Status singular_status(const PusLeg& pus, const DataOf<S>& data, int i) {
  using std::abs;
  return abs(data.leg_axis[i].dot(pus.slider_axis)) < data.hooke_sine(i) ? Status::singular_slider
                                                                         : Status::singular_hooke_joint;
}

inline bool valid_stroke(const PusLeg&, double) { return true; }

inline std::string stroke_problem(const PusLeg&, double) { return ""; }  // every stroke is valid

template <typename T, typename Lift>
StrokeSphere<T> stroke_sphere(const PusLeg& pus, const Leg& leg, double stroke, const Lift& lift) {
  const T s = lift(stroke);
  const Vec3& a = pus.slider_axis;
  return {{lift(leg.base(0)) + lift(a(0)) * s, lift(leg.base(1)) + lift(a(1)) * s, lift(leg.base(2)) + lift(a(2)) * s},
          lift(pus.rod_length)};
}

}  // namespace paradyn::legs
