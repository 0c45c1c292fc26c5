// positions() for a scalar S (data.hpp): the doubles' in positions.cpp.
// Internal to the core.
#pragma once

#include <cmath>
#include <limits>

#include "chain_pose.hpp"
#include "fast_atan2.hpp"
#include "legs/dispatch.hpp"
#include "paradyn/data.hpp"
#include "rotation.hpp"

namespace paradyn::stages {

// Below this, relative to the robot's size, a leg has no axis.
inline constexpr double kDegenerateLength = 1e-9;

// eq. (6)-(8) generalised: the passive chain's pose by the product of
// exponentials (chain_pose.hpp), and its bodies' mass distributions.
template <typename S, int K>
void place_chain(const Model& model, DataOf<S>& data, const Eigen::Matrix<S, K, 1>& q) {
  auto& c = data.chain;
  const auto at = [&](int j, const detail::ChainFrame<S>& frame, const Vec3Of<S>& axis, const Vec3Of<S>& origin) {
    c.axis[j] = axis;
    c.origin[j] = origin;
    data.chain_rotation[j] = frame.rotation;
    const Body& body = model.joint(j).body;
    place_rigid_body(c, j, model.chain_masses().rotational[j], frame.rotation, body.com, body.inertia);
  };
  const detail::ChainFrame<S> platform = detail::chain_pose<S, K>(model, q, at);
  data.platform_rotation = platform.rotation;
  data.platform_position = platform(model.platform_origin());
}

// eq. (9)-(10): leg i's loop closes on the platform's ball joint, which
// gives, by its kind, the leg's axis n and its stroke.
template <typename S>
Status close_leg_loop(const Model& model, DataOf<S>& data, int i) {
  const Leg& leg = model.leg(i);
  data.platform_arm[i].noalias() = data.platform_rotation * leg.platform;
  data.ball_joint[i] = data.platform_position + data.platform_arm[i];
  const double degenerate = kDegenerateLength * model.characteristic_length();
  return legs::visit(leg, [&](const auto& kind) {
    return legs::close_loop(kind, leg, degenerate, data.ball_joint[i], data.hooke_centre[i], data.leg_axis[i],
                            data.stroke(i), data.stroke_direction[i], data.carrier_rotation[i]);
  });
}

// The leg's axis n in the axes of the body carrying its Hooke joint's first
// axis (the base's but for a RUS crank), by components along the joint's
// axes at home, u, w0 and v = u x w0:
//   n = -cos psi u - sin psi sin phi10 w0 + sin psi cos phi10 v,
// psi = beta + phi21, on the branch sin psi > 0 that holds the home pose.
template <typename S>
struct HookeComponents {
  S u, w, v, sin_psi;
};

// Whether the leg's carrier turns with the stroke (a RUS crank) or is the base.
inline bool carrier_turns(const Leg& leg) {
  return legs::visit(leg, [](const auto& kind) { return legs::carrier_turns(kind); });
}

template <typename S>
HookeComponents<S> hooke_components(const Leg& leg, bool turns, const Mat3Of<S>& carrier, const Vec3Of<S>& axis) {
  using std::sqrt;
  const Vec3Of<S> n = turns ? Vec3Of<S>(carrier.transpose() * axis) : axis;
  HookeComponents<S> h{n.dot(leg.hooke_axis), n.dot(leg.hooke_second_axis), n.dot(leg.hooke_normal), S(0.0)};
  h.sin_psi = sqrt(h.w * h.w + h.v * h.v);  // |n| = 1: no overflow
  return h;
}

// The leg's bodies, from its axis n; the Hooke joint's components of n in
// hooke. The cross's second axis is turned out of the carrier's axes.
template <typename S>
Status place_leg(const Model& model, DataOf<S>& data, int i, HookeComponents<S>& hooke) {
  using Vec = Vec3Of<S>;
  const Leg& leg = model.leg(i);
  const Mat3Of<S>& carrier = data.carrier_rotation[i];
  const auto place_bodies = [&](const Vec& second) {
    legs::visit(leg, [&](const auto& kind) {
      legs::place_bodies(kind, leg, data.hooke_centre[i], data.ball_joint[i], data.leg_axis[i], second, carrier,
                         data.leg[i]);
    });
  };
  const bool turns = carrier_turns(leg);
  hooke = hooke_components(leg, turns, carrier, data.leg_axis[i]);
  data.hooke_sine(i) = hooke.sin_psi;
  if (!(hooke.sin_psi > 0.0)) {
    // The cross's second axis is undefined; the bodies' points and mass
    // properties, axisymmetric about n, are not.
    place_bodies(Vec::Constant(S(std::numeric_limits<double>::quiet_NaN())));
    return Status::singular_hooke_joint;
  }
  // cos phi10 = v / sin psi, sin phi10 = -w / sin psi: Rot(u, phi10) w0 = cos phi10 w0 + sin phi10 v.
  const S cos_phi10 = hooke.v / hooke.sin_psi, sin_phi10 = -hooke.w / hooke.sin_psi;
  const Vec second = cos_phi10 * leg.hooke_second_axis + sin_phi10 * leg.hooke_normal;
  place_bodies(turns ? Vec(carrier * second) : second);
  return Status::ok;
}

// The Hooke joint's angles: NaN where sin psi = 0 leaves them undefined.
template <typename S>
void hooke_angles(const Leg& leg, const HookeComponents<S>& hooke, S& phi10, S& phi21) {
  if (!(hooke.sin_psi > 0.0)) {
    phi10 = phi21 = S(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  phi10 = detail::fast_atan2(S(-hooke.w), hooke.v);
  phi21 = detail::fast_atan2(hooke.sin_psi, S(-hooke.u)) - leg.home_elevation;
}

// positions() at coordinates q, finite and of the model's size K.
template <typename S, int K>
Status positions(const Model& model, DataOf<S>& data, const Eigen::Matrix<S, K, 1>& q) {
  fixed<K, 1>(data.q) = q;
  place_chain<S, K>(model, data, q);
  // Each step for every leg before the next: the legs are independent, so
  // their square roots and divisions overlap. The first leg that fails, in
  // order, is reported. No step needs the arctangents (the Hooke angles, a
  // RUS crank's angle): a leg's are taken while the next leg is placed, so
  // that their long chains of products overlap its work, not wait on it.
  std::array<Status, K> status;
  std::array<HookeComponents<S>, K> hooke;
  const auto angles = [&](int i) {
    const Leg& leg = model.leg(i);
    if (status[i] != Status::ok && !is_singular(status[i])) return;  // the loop did not close
    hooke_angles(leg, hooke[i], data.phi10(i), data.phi21(i));
    legs::visit(leg, [&](const auto& kind) { legs::finish_stroke(kind, data.stroke_direction[i], data.stroke(i)); });
  };
  for (int i = 0; i < K; ++i) status[i] = close_leg_loop(model, data, i);
  for (int i = 0; i < K; ++i) {
    if (status[i] == Status::ok) status[i] = place_leg(model, data, i, hooke[i]);
    if (i > 0) angles(i - 1);
  }
  angles(K - 1);
  for (int i = 0; i < K; ++i) {
    if (status[i] != Status::ok) {
      data.failed_leg = i;
      if (is_singular(status[i])) {
        // The singularity measures: infinite for the leg, not computed for
        // the others and the Jacobian (velocities() would).
        data.leg_condition.setConstant(S(std::numeric_limits<double>::quiet_NaN()));
        data.leg_condition(i) = S(std::numeric_limits<double>::infinity());
        data.jacobian_condition = S(std::numeric_limits<double>::quiet_NaN());
      }
      return status[i];
    }
  }
  return Status::ok;
}

}  // namespace paradyn::stages
