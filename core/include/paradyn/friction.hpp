// An actuator's friction force (FrictionParameters, mechanism.hpp): what its
// seals and guides take of the force, against the stroke rate.
#pragma once

#include <cmath>

#include "paradyn/mechanism.hpp"

namespace paradyn {

inline bool has_friction(const FrictionParameters& f) { return f.viscous != 0.0 || f.coulomb != 0.0; }

// sign(rate), 0 at rest.
template <typename S>
double friction_sign(const S& rate) {
  return static_cast<double>((rate > 0.0) - (rate < 0.0));
}

// Fv rate + Fc sign(rate): the share of the actuator force in the inverse
// model, in the rate's scalar.
template <typename S>
S friction_force(const FrictionParameters& f, const S& rate) {
  return f.viscous * rate + f.coulomb * friction_sign(rate);
}

// Fv rate + Fc tanh(rate / v_s): the same, smooth, for forward dynamics,
// whose integrators need a force continuous in the state.
inline double smooth_friction_force(const FrictionParameters& f, double rate) {
  return f.viscous * rate + f.coulomb * std::tanh(rate / f.velocity_scale);
}

}  // namespace paradyn
