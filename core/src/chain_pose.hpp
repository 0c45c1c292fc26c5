// The passive chain's joints as motions, and its pose by their product of
// exponentials (eq. 6-8 generalised), written once for a scalar: doubles
// for positions(), intervals for the assembly search's enclosures
// (leg_conditions.hpp). Internal to the core.
#pragma once

#include <cmath>

#include "paradyn/model.hpp"
#include "rotation.hpp"

namespace paradyn::detail {

// exp(S_j theta_j), theta_j = q_j - h_j: a turn about joint j's home axis
// a_j through its home point c_j, v -> c_j + Rot(a_j, theta_j)(v - c_j), or
// a slide along it, v -> v + a_j theta_j.
template <typename S>
struct JointMotion {
  const ChainJoint* joint = nullptr;
  S angle{};                                      // theta_j
  Mat3Of<S> rotation = Mat3Of<S>::Identity();     // Rot(a_j, theta_j); the identity for a slide

  JointMotion() = default;
  JointMotion(const ChainJoint& joint_, const S& q) : joint(&joint_), angle(q - S(joint_.home)) {
    using std::cos;
    using std::sin;
    if (revolute()) detail::rotation<S>(joint->axis, cos(angle), sin(angle), rotation);
  }
  bool revolute() const { return joint->type == JointType::revolute; }
  // The motion of a point v, and of a vector w (the turn alone).
  Vec3Of<S> operator()(const Vec3Of<S>& v) const {
    if (!revolute()) return v + joint->axis.template cast<S>() * angle;
    const Vec3Of<S> c = joint->point.template cast<S>();
    return c + rotation * (v - c);
  }
  Vec3Of<S> turn(const Vec3Of<S>& w) const { return revolute() ? Vec3Of<S>(rotation * w) : w; }
};

// The rigid motion x -> rotation x + translation of a chain body.
template <typename S>
struct ChainFrame {
  Mat3Of<S> rotation = Mat3Of<S>::Identity();
  Vec3Of<S> translation = Vec3Of<S>::Zero();
  bool turned = false;  // rotation is not the identity (skips products by it)

  Vec3Of<S> turn(const Vec3& w) const { return turned ? Vec3Of<S>(rotation * w.cast<S>()) : w.cast<S>(); }
  Vec3Of<S> operator()(const Vec3& x) const { return turn(x) + translation; }
};

// T_j = T_{j-1} exp(S_j theta_j) over the chain's K joints, outermost first:
// joint j's axis and point move with the bodies before it. Calls at(j, T_j,
// u_j, A_j) for each joint, with its axis and the reference point of the
// body it moves in base axes, and returns T_K, the platform's (fixed to the
// last body).
template <typename S, int K, typename Coordinates, typename At>
ChainFrame<S> chain_pose(const Model& model, const Coordinates& q, At&& at) {
  ChainFrame<S> frame;
  for (int j = 0; j < K; ++j) {
    const ChainJoint& joint = model.joint(j);
    const JointMotion<S> motion(joint, q[j]);
    const Vec3Of<S> axis = frame.turn(joint.axis);
    const Vec3Of<S> point = frame(joint.point);
    if (motion.revolute()) {
      frame.rotation = frame.turned ? Mat3Of<S>(frame.rotation * motion.rotation) : motion.rotation;
      frame.turned = true;
      frame.translation = point - frame.rotation * joint.point.cast<S>();  // the axis's points stay put
      at(j, frame, axis, point);
    } else {
      frame.translation += motion.angle * axis;
      at(j, frame, axis, Vec3Of<S>(point + motion.angle * axis));
    }
  }
  return frame;
}

}  // namespace paradyn::detail
