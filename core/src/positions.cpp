#include <cmath>
#include <limits>

#include "chain_pose.hpp"
#include "fast_atan2.hpp"
#include "rotation.hpp"
#include "legs/dispatch.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// Below this, relative to the robot's size, a leg has no axis.
constexpr double kDegenerateLength = 1e-9;

using detail::rotation;

// eq. (6)-(8) generalised: the passive chain's pose by the product of
// exponentials (chain_pose.hpp), and its bodies' mass distributions.
template <int K>
void place_chain(const Model& model, Data& data, const Eigen::Matrix<double, K, 1>& q) {
  PassiveChain& c = data.chain;
  const auto at = [&](int j, const detail::ChainFrame<double>& frame, const Vec3& axis, const Vec3& origin) {
    c.axis[j] = axis;
    c.origin[j] = origin;
    data.chain_rotation[j] = frame.rotation;
    const Body& body = model.joint(j).body;
    place_rigid_body(c, j, model.chain_masses().rotational[j], frame.rotation, body.com, body.inertia);
  };
  const detail::ChainFrame<double> platform = detail::chain_pose<double, K>(model, q, at);
  data.platform_rotation = platform.rotation;
  data.platform_position = platform(model.platform_origin());
}

// eq. (9)-(10): leg i's loop closes on the platform's ball joint, which
// gives, by its kind, the leg's axis n and its stroke.
Status close_leg_loop(const Model& model, Data& data, int i) {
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
Status place_leg(const Model& model, Data& data, int i) {
  const Leg& leg = model.leg(i);
  const bool turns = legs::visit(leg, [](const auto& kind) { return legs::carrier_turns(kind); });
  const Mat3& carrier = data.carrier_rotation[i];
  const Vec3& u = leg.hooke_axis;
  const Vec3& w0 = leg.hooke_second_axis;
  const Vec3 n = turns ? Vec3(carrier.transpose() * data.leg_axis[i]) : data.leg_axis[i];
  const auto place_bodies = [&](const Vec3& second) {
    legs::visit(leg, [&](const auto& kind) {
      legs::place_bodies(kind, leg, data.hooke_centre[i], data.ball_joint[i], data.leg_axis[i], second, carrier,
                         data.leg[i]);
    });
  };

  // n = -cos psi u - sin psi sin phi10 w0 + sin psi cos phi10 v in (u, w0, v),
  // psi = beta + phi21, on the branch sin psi > 0 that holds the home pose.
  const double n_u = n.dot(u);
  const double n_w = n.dot(w0);
  const double n_v = n.dot(leg.hooke_normal);
  const double sin_psi = std::sqrt(n_w * n_w + n_v * n_v);  // |n| = 1: no overflow
  data.hooke_sine(i) = sin_psi;
  if (!(sin_psi > 0.0)) {
    // The angles and the cross's second axis are undefined; the bodies'
    // points and mass properties, axisymmetric about n, are not.
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    data.phi10(i) = data.phi21(i) = nan;
    data.cross_rotation[i].setConstant(nan);
    data.leg_rotation[i].setConstant(nan);
    place_bodies(Vec3::Constant(nan));
    return Status::singular_hooke_joint;
  }
  data.phi10(i) = detail::fast_atan2(-n_w, n_v);
  data.phi21(i) = detail::fast_atan2(sin_psi, -n_u) - leg.home_elevation;

  // The rotations from the axis's components rather than from the angles:
  // cos phi10 = n_v / sin psi, sin phi10 = -n_w / sin psi; phi21 = psi - beta
  // with (cos psi, sin psi) = (-n_u, sin psi).
  const double cos_phi10 = n_v / sin_psi, sin_phi10 = -n_w / sin_psi;
  Mat3& cross = data.cross_rotation[i];
  rotation(u, cos_phi10, sin_phi10, cross);
  Mat3 phi21_rotation;
  rotation(w0, sin_psi * leg.sin_beta - n_u * leg.cos_beta, sin_psi * leg.cos_beta + n_u * leg.sin_beta,
           phi21_rotation);
  Vec3 second = cos_phi10 * w0 + sin_phi10 * leg.hooke_normal;  // Rot(u, phi10) w0; u x w0 = v
  if (turns) {
    cross = carrier * cross;
    second = carrier * second;
  }
  data.leg_rotation[i].noalias() = cross * phi21_rotation;
  place_bodies(second);
  return Status::ok;
}

template <int K>
Status positions_k(const Model& model, Data& data, VectorRef q) {
  data.failed_leg = -1;
  if (q.size() != K) return Status::wrong_size;
  const Eigen::Matrix<double, K, 1> coordinates = fixed<K, 1>(q);
  if (!coordinates.allFinite()) return Status::non_finite_input;
  fixed<K, 1>(data.q) = coordinates;
  place_chain<K>(model, data, coordinates);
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
        data.leg_condition.setConstant(std::numeric_limits<double>::quiet_NaN());
        data.leg_condition(i) = std::numeric_limits<double>::infinity();
        data.jacobian_condition = std::numeric_limits<double>::quiet_NaN();
      }
      return status[i];
    }
  }
  return Status::ok;
}

}  // namespace

Status positions(const Model& model, Data& data, VectorRef q) {
  return with_coordinates(model.coordinates(), [&](auto K) { return positions_k<decltype(K)::value>(model, data, q); });
}

}  // namespace paradyn
