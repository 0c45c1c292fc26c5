// The checks of a user's parameters, each throwing std::invalid_argument
// with one line that names the config key: "cylinder.mass must be positive
// (got -1)". Internal to the core.
#pragma once

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "paradyn/mechanism.hpp"

namespace paradyn::validation {

// The shortest text that reads back to `value`.
inline std::string text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
}

[[noreturn]] inline void reject(const std::string& key, const std::string& what) {
  throw std::invalid_argument(key + " " + what);
}

[[noreturn]] inline void reject(const std::string& key, const std::string& what, double value) {
  reject(key, what + " (got " + text(value) + ")");
}

inline void require_finite(const std::string& key, double value) {
  if (!std::isfinite(value)) reject(key, "must be a finite number", value);
}

inline void require_finite(const std::string& key, const Vec3& v) {
  for (int i = 0; i < 3; ++i) require_finite(key + "[" + std::to_string(i) + "]", v(i));
}

inline void require_positive(const std::string& key, double value) {
  require_finite(key, value);
  if (!(value > 0.0)) reject(key, "must be positive", value);
}

inline void require_non_negative(const std::string& key, double value) {
  require_finite(key, value);
  if (value < 0.0) reject(key, "must not be negative", value);
}

// A direction: finite and not zero; returns it normalised.
inline Vec3 unit_vector(const std::string& key, const Vec3& v) {
  require_finite(key, v);
  const double norm = v.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) reject(key, "must be a non-zero vector");
  return v / norm;
}

// Transverse and axial moments of an axisymmetric body about its centre of
// mass: non-negative, and the triangle inequality I_a <= 2 I_t that every
// real mass distribution satisfies, to the round-off of a parallel-axis
// shift (an identified body may lie on the bound). `transverse_key` names
// inertia_transverse, or what its default came from.
inline void require_axial_inertia(const std::string& table, const std::string& transverse_key, double transverse,
                                  double axial) {
  require_non_negative(transverse_key, transverse);
  require_non_negative(table + ".inertia_axial", axial);
  if (axial > 2.0 * transverse + 1e-12 * axial) reject(table + ".inertia_axial", "must not exceed 2 * inertia_transverse", axial);
}

// A symmetric inertia tensor whose principal moments are non-negative and
// satisfy the triangle inequality (I1 <= I2 + I3...) of a real body;
// `positive`: none of them zero.
inline void require_inertia_tensor(const std::string& key, const Mat3& inertia, bool positive) {
  for (int i = 0; i < 9; ++i) require_finite(key, inertia(i));
  const double scale = inertia.cwiseAbs().maxCoeff();
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    reject(key, "must be symmetric (largest |I - I^T| entry " + text(asymmetry) + ")");
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(inertia, Eigen::EigenvaluesOnly);
  const Vec3 moments = solver.eigenvalues();  // ascending
  const double tolerance = 1e-12 * scale;
  if (positive ? !(moments(0) > tolerance) : moments(0) < -tolerance) {
    reject(key, std::string("must be positive ") + (positive ? "definite" : "semi-definite") +
                    " (smallest principal moment " + text(moments(0)) + ")");
  }
  if (moments(2) > moments(0) + moments(1) + tolerance) {
    reject(key, "must satisfy the triangle inequality of a real body (principal moments " + text(moments(0)) +
                    ", " + text(moments(1)) + ", " + text(moments(2)) + ")");
  }
}

// An actuator's friction, `table` its key ("leg.A.friction"): coefficients
// that take power (non-negative), a positive velocity scale.
inline void require_friction(const std::string& table, const FrictionParameters& friction) {
  require_non_negative(table + ".viscous", friction.viscous);
  require_non_negative(table + ".coulomb", friction.coulomb);
  require_positive(table + ".velocity_scale", friction.velocity_scale);
}

}  // namespace paradyn::validation
