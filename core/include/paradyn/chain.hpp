// A serial chain of bodies, each carried by one joint from the one before:
// the one recursion over bodies that serves every leg and the passive chain
// (eq. 11-13, 18, 21).
//
//   a leg:   its kind's three bodies, as its LegLayout (legs.hpp) says:
//            UPS cross (revolute about the Hooke joint's first axis u,
//            phi10), cylinder (about the cross's second axis, phi21),
//            piston (prismatic along the leg axis n, the stroke); PUS
//            slider (prismatic, the stroke), cross, rod;
//   passive chain: its k joints, the platform fixed to the last body; for
//            the paper's leg D: link 1 (prismatic along z0, lambda_D),
//            the Hooke cross (about x0, alpha1), the platform (about y, alpha2).
//
// Everything is in base axes. Body k's reference point is origin[k] (the
// paper's A_k, D_k); joint k's axis u_k is fixed in body k-1 and passes
// through origin[k] when revolute. The recursion is written once for a
// scalar S (Pinocchio's way): Chain<N> is the doubles' chain, the
// workspace's; the masses (ChainMasses) are the Model's doubles.
#pragma once

#include "paradyn/legs.hpp"

namespace paradyn {

template <typename S, int N>
struct ChainOf {
  static constexpr int kCapacity = N;
  using Scalar = S;
  using Vec3 = Vec3Of<S>;
  using Mat3 = Mat3Of<S>;
  using Values = Eigen::Matrix<S, N, 1>;

  // Set once per chain, from the Model's geometry: the joints, and the
  // joints that share their centre with the one before (a term of the
  // recursion that is an exact zero, left out).
  std::array<JointType, N> joint_type{};
  std::array<bool, N> at_previous_origin{};  // origin[k] is origin[k - 1], whatever the pose

  // Positions, set by positions(): the bodies' and their mass
  // distributions' (the masses are the Model's, ChainMasses).
  std::array<Vec3, N> axis;      // u_k
  std::array<Vec3, N> origin;    // A_k
  std::array<Vec3, N> com;       // centre of mass - A_k, in base axes
  std::array<Mat3, N> inertia;   // about the centre of mass, in base axes

  // Relative joint rates and accelerations: (omega10, omega21, v32) of the
  // paper for its active legs, (v10, omega21, omega32) for leg D.
  Values rate = Values::Zero();
  Values accel = Values::Zero();

  // Absolute motion of each body, set by chain_velocities / chain_accelerations.
  std::array<Vec3, N> omega;         // angular velocity
  std::array<Vec3, N> velocity;      // of A_k
  std::array<Vec3, N> epsilon;       // angular acceleration
  std::array<Vec3, N> acceleration;  // of A_k

  // Inertia-and-gravity wrench of bodies k.. about A_k (eq. 21) and its
  // projection on joint k, the joint's generalised inertia force.
  std::array<Vec3, N> force;
  std::array<Vec3, N> moment;
  Values generalized_force = Values::Zero();

  ChainOf() {
    for (int k = 0; k < N; ++k) {
      for (Vec3* v : {&axis[k], &origin[k], &com[k], &omega[k], &velocity[k], &epsilon[k], &acceleration[k],
                      &force[k], &moment[k]}) {
        v->setZero();
      }
      inertia[k].setZero();
    }
  }
};

template <int N>
using Chain = ChainOf<double, N>;
using LegChain = Chain<kLegBodies>;
using PassiveChain = Chain<kMaxCoordinates>;

// A chain's masses and which of its bodies' terms in the recursion are
// exact zeros, left out (the massless crosses, centres of mass on the
// joint): Model data, the same at every pose, read by the dynamics stages.
template <int N>
struct ChainMasses {
  std::array<double, N> mass{};              // m_k
  std::array<bool, N> rotational{};          // the inertia of body k is not zero
  std::array<bool, N> com_at_origin{};       // com[k] is zero, whatever the pose
  bool massive(int k) const { return mass[k] != 0.0; }
  bool massless(int k) const { return !massive(k) && !rotational[k]; }
};

using LegMasses = ChainMasses<kLegBodies>;
using PassiveChainMasses = ChainMasses<kMaxCoordinates>;

// Body k, a rigid body turned by `rotation` from its home axes: its centre
// of mass offset and its inertia in base axes, R r and R J R^T (an exact
// zero, not computed, for a body without inertia: `rotational` false).
template <typename S, int N>
void place_rigid_body(ChainOf<S, N>& c, int k, bool rotational, const Mat3Of<S>& rotation, const Vec3& com,
                      const Mat3& inertia) {
  c.com[k].noalias() = rotation * com.cast<S>();  // com itself for doubles
  if (rotational) {
    c.inertia[k].noalias() = rotation * inertia.cast<S>() * rotation.transpose();
  } else {
    c.inertia[k].setZero();
  }
}

// omega_k = omega_{k-1} + omega_{k,k-1} u_k                        eq. (11)-(12)
// v_k     = v_{k-1} + omega_{k-1} x r_{k,k-1} + v_{k,k-1} u_k        eq. (13)
// over the first `Bodies` bodies.
template <int Bodies, typename S, int N>
void chain_velocities(ChainOf<S, N>& c) {
  static_assert(Bodies <= N);
  using Vec = Vec3Of<S>;
  Vec omega = Vec::Zero();  // the base is at rest
  Vec velocity = Vec::Zero();
  Vec previous = c.origin[0];  // joint 1's centre is fixed in the base
  for (int k = 0; k < Bodies; ++k) {
    if (!c.at_previous_origin[k]) velocity += omega.cross(c.origin[k] - previous);
    if (c.joint_type[k] == JointType::revolute) {
      omega += c.rate(k) * c.axis[k];
    } else {
      velocity += c.rate(k) * c.axis[k];
    }
    c.omega[k] = omega;
    c.velocity[k] = velocity;
    previous = c.origin[k];
  }
}

// eps_k   = eps_{k-1} + eps_{k,k-1} u_k + omega_{k,k-1} omega_{k-1} x u_k
// gamma_k = gamma_{k-1} + (eps~ + omega~ omega~)_{k-1} r_{k,k-1}
//           + gamma_{k,k-1} u_k + 2 v_{k,k-1} omega_{k-1} x u_k        eq. (18)
// Needs chain_velocities first.
template <int Bodies, typename S, int N>
void chain_accelerations(ChainOf<S, N>& c) {
  using Vec = Vec3Of<S>;
  Vec omega = Vec::Zero();
  Vec epsilon = Vec::Zero();
  Vec acceleration = Vec::Zero();
  Vec previous = c.origin[0];
  for (int k = 0; k < Bodies; ++k) {
    const Vec& u = c.axis[k];
    if (!c.at_previous_origin[k]) {
      const Vec r = c.origin[k] - previous;
      acceleration += epsilon.cross(r) + omega.cross(omega.cross(r));
    }
    const bool revolute = c.joint_type[k] == JointType::revolute;
    if (k == 0) {  // on the base, at rest: omega x u = 0
      (revolute ? epsilon : acceleration) = c.accel(k) * u;
    } else if (revolute) {
      epsilon += c.accel(k) * u + c.rate(k) * omega.cross(u);
    } else {
      acceleration += c.accel(k) * u + 2.0 * c.rate(k) * omega.cross(u);
    }
    if (revolute) omega += c.rate(k) * u;
    c.omega[k] = omega;
    c.epsilon[k] = epsilon;
    c.acceleration[k] = acceleration;
    previous = c.origin[k];
  }
}

// Adds relative accelerations `accel` to the chain's, and their part of eq.
// (18), which is linear in them: the same recursion without the velocity
// products. After chain_accelerations at zero relative acceleration, this
// completes eq. (18) without a second full pass.
template <int Bodies, typename S, int N>
void chain_add_accelerations(ChainOf<S, N>& c, const typename ChainOf<S, N>::Values& accel) {
  using Vec = Vec3Of<S>;
  Vec epsilon = Vec::Zero();
  Vec acceleration = Vec::Zero();
  Vec previous = c.origin[0];
  for (int k = 0; k < Bodies; ++k) {
    if (!c.at_previous_origin[k]) acceleration += epsilon.cross(c.origin[k] - previous);
    (c.joint_type[k] == JointType::revolute ? epsilon : acceleration) += accel(k) * c.axis[k];
    c.epsilon[k] += epsilon;
    c.acceleration[k] += acceleration;
    previous = c.origin[k];
  }
  for (int k = 0; k < Bodies; ++k) c.accel(k) += accel(k);
}

// Velocity and acceleration of a point fixed in body k, at offset r from A_k.
// Inline: they run for every body and joint of every sample.
template <typename S, int N>
EIGEN_STRONG_INLINE Vec3Of<S> point_velocity(const ChainOf<S, N>& c, int body,
                                             const typename ChainOf<S, N>::Vec3& r) {
  return c.velocity[body] + c.omega[body].cross(r);
}
template <typename S, int N>
EIGEN_STRONG_INLINE Vec3Of<S> point_acceleration(const ChainOf<S, N>& c, int body,
                                                 const typename ChainOf<S, N>::Vec3& r) {
  const Vec3Of<S>& omega = c.omega[body];
  return c.acceleration[body] + c.epsilon[body].cross(r) + omega.cross(omega.cross(r));
}

// The velocity of a point fixed in body k, and the body's angular
// velocity, per rate of the first `Joints` joints: column j <= k is
// u_j x (point - A_j) and u_j for a revolute joint, u_j and 0 for a
// prismatic one (eq. 11-13 in matrix form).
template <int Joints, typename S, int N>
void body_jacobian(const ChainOf<S, N>& c, int k, const typename ChainOf<S, N>::Vec3& point,
                   Eigen::Matrix<S, 3, Joints>& linear, Eigen::Matrix<S, 3, Joints>& angular) {
  linear.setZero();
  angular.setZero();
  for (int j = 0; j <= k && j < Joints; ++j) {
    if (c.joint_type[j] == JointType::revolute) {
      angular.col(j) = c.axis[j];
      linear.col(j) = c.axis[j].cross(point - c.origin[j]);
    } else {
      linear.col(j) = c.axis[j];
    }
  }
}

// F_k0 = m_k (a_Ck - g),  M_k0 = J_k eps_k + omega_k x J_k omega_k + r_Ck x F_k0
// F_k  = F_k0 + F_{k+1},  M_k = M_k0 + M_{k+1} + r_{k+1,k} x F_{k+1}   eq. (21)
// then generalized_force_k = u_k . M_k (revolute) or u_k . F_k (prismatic).
// Needs chain_accelerations first.
template <int Bodies, typename S, int N>
void chain_wrenches(ChainOf<S, N>& c, const ChainMasses<N>& masses, const Vec3& gravity) {
  using Vec = Vec3Of<S>;
  const auto& g = gravity.cast<S>();  // gravity itself for doubles
  Vec force = Vec::Zero();
  Vec moment = Vec::Zero();
  for (int k = Bodies - 1; k >= 0; --k) {
    // Carry the outer bodies' wrench from A_{k+1} to A_k.
    if (k + 1 < Bodies && !c.at_previous_origin[k + 1]) moment += (c.origin[k + 1] - c.origin[k]).cross(force);
    const Vec& r = c.com[k];
    const Vec& omega = c.omega[k];
    const Mat3Of<S>& inertia = c.inertia[k];
    const bool offset = masses.massive(k) && !masses.com_at_origin[k];
    Vec body_force = Vec::Zero();
    if (masses.massive(k)) {
      body_force = masses.mass[k] * (point_acceleration(c, k, r) - g);
      force += body_force;
    }
    if (masses.rotational[k]) {
      Vec body_moment = inertia * c.epsilon[k] + omega.cross(inertia * omega);
      if (offset) body_moment += r.cross(body_force);
      moment += body_moment;
    } else if (offset) {
      moment += r.cross(body_force);
    }
    c.force[k] = force;
    c.moment[k] = moment;
    c.generalized_force(k) = c.axis[k].dot(c.joint_type[k] == JointType::revolute ? moment : force);
  }
}

}  // namespace paradyn
