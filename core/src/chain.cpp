#include "paradyn/chain.hpp"

namespace paradyn {

namespace {

// Terms with an exactly zero factor (coincident joint centres, the massless
// crosses) are skipped: adding them would add exact zeros.
bool is_zero(const Vec3& v) { return v.isZero(0.0); }

}  // namespace

void chain_velocities(Chain& c) {
  Vec3 omega = Vec3::Zero();     // the base is at rest
  Vec3 velocity = Vec3::Zero();
  Vec3 previous = c.origin[0];   // joint 1's centre is fixed in the base
  for (int k = 0; k < Chain::kBodies; ++k) {
    const Vec3 r = c.origin[k] - previous;
    if (!is_zero(r)) velocity += omega.cross(r);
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

void chain_accelerations(Chain& c) {
  Vec3 omega = Vec3::Zero();
  Vec3 epsilon = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 previous = c.origin[0];
  for (int k = 0; k < Chain::kBodies; ++k) {
    const Vec3 r = c.origin[k] - previous;
    const Vec3& u = c.axis[k];
    if (!is_zero(r)) acceleration += epsilon.cross(r) + omega.cross(omega.cross(r));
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

void chain_add_accelerations(Chain& c, const Vec3& accel) {
  Vec3 epsilon = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 previous = c.origin[0];
  for (int k = 0; k < Chain::kBodies; ++k) {
    const Vec3 r = c.origin[k] - previous;
    if (!is_zero(r)) acceleration += epsilon.cross(r);
    (c.joint_type[k] == JointType::revolute ? epsilon : acceleration) += accel(k) * c.axis[k];
    c.epsilon[k] += epsilon;
    c.acceleration[k] += acceleration;
    previous = c.origin[k];
  }
  c.accel += accel;
}

void chain_wrenches(Chain& c, const Vec3& gravity) {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  for (int k = Chain::kBodies - 1; k >= 0; --k) {
    if (k + 1 < Chain::kBodies) {
      // Carry the outer bodies' wrench from A_{k+1} to A_k.
      const Vec3 r = c.origin[k + 1] - c.origin[k];
      if (!is_zero(r)) moment += r.cross(force);
    }
    const Vec3& r = c.com[k];
    const Vec3& omega = c.omega[k];
    const Mat3& inertia = c.inertia[k];
    const bool massive = c.mass[k] != 0.0;
    const bool offset = massive && !is_zero(r);
    Vec3 body_force = Vec3::Zero();
    if (massive) {
      body_force = c.mass[k] * (point_acceleration(c, k, r) - gravity);
      force += body_force;
    }
    if (!inertia.isZero(0.0)) {
      Vec3 body_moment = inertia * c.epsilon[k] + omega.cross(inertia * omega);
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
