#include "paradyn/energy.hpp"

namespace paradyn {
namespace {

// The massless crosses: every term of theirs is an exact zero, left out.
bool massless(const Chain& c, int k) { return c.mass[k] == 0.0 && c.inertia[k].isZero(0.0); }

}  // namespace

double kinetic_energy(const Data& data) {
  double energy = 0.0;
  for (const Chain& c : data.leg) {
    for (int k = 0; k < Chain::kBodies; ++k) {
      if (massless(c, k)) continue;
      const Vec3 v = point_velocity(c, k, c.com[k]);
      energy += 0.5 * (c.mass[k] * v.squaredNorm() + c.omega[k].dot(c.inertia[k] * c.omega[k]));
    }
  }
  return energy;
}

double potential_energy(const Model& model, const Data& data) {
  double energy = 0.0;
  for (const Chain& c : data.leg) {
    for (int k = 0; k < Chain::kBodies; ++k) {
      if (massless(c, k)) continue;
      energy += c.mass[k] * model.gravity() * (c.origin[k] + c.com[k])(2);
    }
  }
  return energy;
}

double mechanical_power(const Model& model, const Data& data) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  double power = 0.0;
  for (const Chain& c : data.leg) {
    for (int k = 0; k < Chain::kBodies; ++k) {
      if (massless(c, k)) continue;
      const Vec3& omega = c.omega[k];
      const Vec3 v = point_velocity(c, k, c.com[k]);
      const Vec3 a = point_acceleration(c, k, c.com[k]);
      power += c.mass[k] * v.dot(a - gravity) +
               omega.dot(c.inertia[k] * c.epsilon[k] + omega.cross(c.inertia[k] * omega));
    }
  }
  return power;
}

}  // namespace paradyn
