// A leg as a serial chain of three bodies, each carried by one joint: the one
// recursion over a leg's bodies that serves all four legs (eq. 11-13, 18, 21).
//
//   active leg A, B, C: 1 Hooke cross (revolute about e_i, phi10),
//                       2 cylinder    (revolute about the cross's second axis, phi21),
//                       3 piston      (prismatic along the leg axis n, lambda);
//   passive leg D:      1 link 1      (prismatic along z0, lambda_D),
//                       2 Hooke cross (revolute about x0, alpha1),
//                       3 platform    (revolute about the platform's y, alpha2).
//
// Everything is in base axes. Body k's reference point is its joint centre
// A_k (the paper's A_k, D_k); joint k's axis u_k is fixed in body k-1.
#pragma once

#include "paradyn/types.hpp"

namespace paradyn {

enum class JointType { revolute, prismatic };

struct Chain {
  static constexpr int kBodies = 3;

  // Set once per leg kind.
  std::array<JointType, kBodies> joint_type;

  // Positions, set by positions().
  std::array<Vec3, kBodies> axis;      // u_k
  std::array<Vec3, kBodies> origin;    // A_k
  std::array<double, kBodies> mass;    // m_k
  std::array<Vec3, kBodies> com;       // centre of mass - A_k
  std::array<Mat3, kBodies> inertia;   // about the centre of mass

  // Relative joint rates and accelerations: (omega10, omega21, v32) of the
  // paper for an active leg, (v10, omega21, omega32) for leg D.
  Vec3 rate = Vec3::Zero();
  Vec3 accel = Vec3::Zero();

  // Absolute motion of each body, set by chain_velocities / chain_accelerations.
  std::array<Vec3, kBodies> omega;         // angular velocity
  std::array<Vec3, kBodies> velocity;      // of A_k
  std::array<Vec3, kBodies> epsilon;       // angular acceleration
  std::array<Vec3, kBodies> acceleration;  // of A_k

  // Inertia-and-gravity wrench of bodies k..3 about A_k (eq. 21) and its
  // projection on joint k, the joint's generalised inertia force.
  std::array<Vec3, kBodies> force;
  std::array<Vec3, kBodies> moment;
  Vec3 generalized_force = Vec3::Zero();
};

// omega_k = omega_{k-1} + omega_{k,k-1} u_k                        eq. (11)-(12)
// v_k     = v_{k-1} + omega_{k-1} x r_{k,k-1} + v_{k,k-1} u_k        eq. (13)
void chain_velocities(Chain& chain);

// eps_k   = eps_{k-1} + eps_{k,k-1} u_k + omega_{k,k-1} omega_{k-1} x u_k
// gamma_k = gamma_{k-1} + (eps~ + omega~ omega~)_{k-1} r_{k,k-1}
//           + gamma_{k,k-1} u_k + 2 v_{k,k-1} omega_{k-1} x u_k        eq. (18)
// Needs chain_velocities first.
void chain_accelerations(Chain& chain);

// Adds relative accelerations `accel` to the chain's, and their part of eq.
// (18), which is linear in them: the same recursion without the velocity
// products. After chain_accelerations at zero relative acceleration, this
// completes eq. (18) without a second full pass.
void chain_add_accelerations(Chain& chain, const Vec3& accel);

// Velocity and acceleration of a point fixed in body k, at offset r from A_k
// (inline: they run for every body and joint of every sample).
inline Vec3 point_velocity(const Chain& c, int body, const Vec3& r) {
  return c.velocity[body] + c.omega[body].cross(r);
}
inline Vec3 point_acceleration(const Chain& c, int body, const Vec3& r) {
  const Vec3& omega = c.omega[body];
  return c.acceleration[body] + c.epsilon[body].cross(r) + omega.cross(omega.cross(r));
}

// F_k0 = m_k (a_Ck - g),  M_k0 = J_k eps_k + omega_k x J_k omega_k + r_Ck x F_k0
// F_k  = F_k0 + F_{k+1},  M_k = M_k0 + M_{k+1} + r_{k+1,k} x F_{k+1}   eq. (21)
// then generalized_force_k = u_k . M_k (revolute) or u_k . F_k (prismatic).
// Needs chain_accelerations first.
void chain_wrenches(Chain& chain, const Vec3& gravity);

}  // namespace paradyn
