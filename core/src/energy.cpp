#include "paradyn/energy.hpp"

namespace paradyn {
namespace {

// f(chain, masses, body) summed over every body with mass: the passive
// chain's, then each leg's (the massless crosses' terms are exact zeros).
template <typename F>
double sum_over_bodies(const Model& model, const Data& data, F f) {
  double sum = 0.0;
  for (int k = 0; k < data.coordinates; ++k) {
    if (!model.chain_masses().massless(k)) sum += f(data.chain, model.chain_masses(), k);
  }
  for (int i = 0; i < data.coordinates; ++i) {
    const LegMasses& masses = model.leg(i).masses;
    for (int k = 0; k < kLegBodies; ++k) {
      if (!masses.massless(k)) sum += f(data.leg[i], masses, k);
    }
  }
  return sum;
}

}  // namespace

double kinetic_energy(const Model& model, const Data& data) {
  return sum_over_bodies(model, data, [](const auto& c, const auto& masses, int k) {
    const Vec3 v = point_velocity(c, k, c.com[k]);
    return 0.5 * (masses.mass[k] * v.squaredNorm() + c.omega[k].dot(c.inertia[k] * c.omega[k]));
  });
}

double potential_energy(const Model& model, const Data& data) {
  return sum_over_bodies(model, data, [&](const auto& c, const auto& masses, int k) {
    return masses.mass[k] * model.gravity() * (c.origin[k] + c.com[k])(2);
  });
}

double mechanical_power(const Model& model, const Data& data) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  return sum_over_bodies(model, data, [&](const auto& c, const auto& masses, int k) {
    const Vec3& omega = c.omega[k];
    const Vec3 v = point_velocity(c, k, c.com[k]);
    const Vec3 a = point_acceleration(c, k, c.com[k]);
    return masses.mass[k] * v.dot(a - gravity) +
           omega.dot(c.inertia[k] * c.epsilon[k] + omega.cross(c.inertia[k] * omega));
  });
}

}  // namespace paradyn
