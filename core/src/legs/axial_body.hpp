// What the kinds share about their axisymmetric bodies (a cylinder, a
// piston, a rod): their resolved properties and their inertia in base axes.
// Internal to the core.
#pragma once

#include <string>

#include "../validation.hpp"
#include "paradyn/legs.hpp"
#include "paradyn/mechanism.hpp"

namespace paradyn::legs {

// A body's properties, defaults resolved: com at half its length, the
// transverse inertia of a slender rod.
inline AxialBody axial_body(const std::string& key, const AxialBodyParameters& p, double length) {
  validation::require_non_negative(key + ".mass", p.mass);
  AxialBody body{p.mass, p.com.value_or(length / 2.0), p.inertia_transverse.value_or(p.mass * length * length / 12.0),
                 p.inertia_axial};
  validation::require_finite(key + ".com" + (p.com ? "" : " (default: length / 2)"), body.com);
  validation::require_axial_inertia(
      key, key + ".inertia_transverse" + (p.inertia_transverse ? "" : " (default slender rod from mass and length)"),
      body.inertia_transverse, body.inertia_axial);
  return body;
}

// About the centre of mass, for the axis n: I_t 1 + (I_a - I_t) n n^T, symmetric.
template <typename S>
void axial_inertia(const AxialBody& body, const Vec3Of<S>& n, Mat3Of<S>& inertia) {
  const double t = body.inertia_transverse;
  const Vec3Of<S> dn = (body.inertia_axial - t) * n;
  inertia(0, 0) = dn(0) * n(0) + t;
  inertia(1, 1) = dn(1) * n(1) + t;
  inertia(2, 2) = dn(2) * n(2) + t;
  inertia(0, 1) = inertia(1, 0) = dn(0) * n(1);
  inertia(0, 2) = inertia(2, 0) = dn(0) * n(2);
  inertia(1, 2) = inertia(2, 1) = dn(1) * n(2);
}

inline bool has_inertia(const AxialBody& b) { return b.inertia_transverse != 0.0 || b.inertia_axial != 0.0; }

// The sphere a leg's ball joint lies on at a given stroke, in a scalar T
// (double, or the assembly search's intervals): stroke_sphere<T>(kind, leg,
// stroke, lift) of each kind, `lift` making a T of a model's double.
template <typename T>
struct StrokeSphere {
  std::array<T, 3> centre;
  T radius;
};

}  // namespace paradyn::legs
