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
                            data.stroke(i), data.carrier_rotation[i]);
  });
}

// The Hooke joint's angles and the leg's bodies, from its axis n. The
// angles are those in the axes of the body carrying the joint's first axis
// (the base's but for a RUS crank): n is taken into them, and the cross's
// and the leg's orientations and the cross's second axis out of them.
template <typename S>
Status place_leg(const Model& model, DataOf<S>& data, int i) {
  using std::sqrt;
  using Vec = Vec3Of<S>;
  using Mat = Mat3Of<S>;
  const Leg& leg = model.leg(i);
  const bool turns = legs::visit(leg, [](const auto& kind) { return legs::carrier_turns(kind); });
  const Mat& carrier = data.carrier_rotation[i];
  const Vec3& u = leg.hooke_axis;
  const Vec3& w0 = leg.hooke_second_axis;
  const Vec n = turns ? Vec(carrier.transpose() * data.leg_axis[i]) : data.leg_axis[i];
  const auto place_bodies = [&](const Vec& second) {
    legs::visit(leg, [&](const auto& kind) {
      legs::place_bodies(kind, leg, data.hooke_centre[i], data.ball_joint[i], data.leg_axis[i], second, carrier,
                         data.leg[i]);
    });
  };

  // n = -cos psi u - sin psi sin phi10 w0 + sin psi cos phi10 v in (u, w0, v),
  // psi = beta + phi21, on the branch sin psi > 0 that holds the home pose.
  const S n_u = n.dot(u);
  const S n_w = n.dot(w0);
  const S n_v = n.dot(leg.hooke_normal);
  const S sin_psi = sqrt(n_w * n_w + n_v * n_v);  // |n| = 1: no overflow
  data.hooke_sine(i) = sin_psi;
  if (!(sin_psi > 0.0)) {
    // The angles and the cross's second axis are undefined; the bodies'
    // points and mass properties, axisymmetric about n, are not.
    const S nan(std::numeric_limits<double>::quiet_NaN());
    data.phi10(i) = data.phi21(i) = nan;
    data.cross_rotation[i].setConstant(nan);
    data.leg_rotation[i].setConstant(nan);
    place_bodies(Vec::Constant(nan));
    return Status::singular_hooke_joint;
  }
  data.phi10(i) = detail::fast_atan2(S(-n_w), n_v);
  data.phi21(i) = detail::fast_atan2(sin_psi, S(-n_u)) - leg.home_elevation;

  // The rotations from the axis's components rather than from the angles:
  // cos phi10 = n_v / sin psi, sin phi10 = -n_w / sin psi; phi21 = psi - beta
  // with (cos psi, sin psi) = (-n_u, sin psi).
  const S cos_phi10 = n_v / sin_psi, sin_phi10 = -n_w / sin_psi;
  Mat& cross = data.cross_rotation[i];
  detail::rotation(u, cos_phi10, sin_phi10, cross);
  Mat phi21_rotation;
  detail::rotation(w0, S(sin_psi * leg.sin_beta - n_u * leg.cos_beta), S(sin_psi * leg.cos_beta + n_u * leg.sin_beta),
                   phi21_rotation);
  Vec second = cos_phi10 * w0 + sin_phi10 * leg.hooke_normal;  // Rot(u, phi10) w0; u x w0 = v
  if (turns) {
    cross = carrier * cross;
    second = carrier * second;
  }
  data.leg_rotation[i].noalias() = cross * phi21_rotation;
  place_bodies(second);
  return Status::ok;
}

// positions() at coordinates q, finite and of the model's size K.
template <typename S, int K>
Status positions(const Model& model, DataOf<S>& data, const Eigen::Matrix<S, K, 1>& q) {
  fixed<K, 1>(data.q) = q;
  place_chain<S, K>(model, data, q);
  // Each step for every leg before the next: the legs are independent, so
  // their square roots and divisions overlap. The first leg that fails, in
  // order, is reported.
  std::array<Status, K> status;
  for (int i = 0; i < K; ++i) status[i] = close_leg_loop(model, data, i);
  for (int i = 0; i < K; ++i) {
    if (status[i] == Status::ok) status[i] = place_leg(model, data, i);
  }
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
