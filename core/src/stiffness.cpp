#include "paradyn/stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "validation.hpp"

namespace paradyn {

void validate(const Hydraulics& hydraulics, int legs) {
  validation::require_positive("bulk_modulus", hydraulics.bulk_modulus);
  for (int i = 0; i < legs; ++i) {
    const Cylinder& c = hydraulics.cylinder[i];
    const std::string key = "cylinder[" + std::to_string(i) + "].";
    validation::require_positive(key + "area_cap", c.area_cap);
    validation::require_positive(key + "area_rod", c.area_rod);
    if (!(c.area_rod < c.area_cap)) validation::reject(key + "area_rod", "must be below area_cap", c.area_rod);
    validation::require_positive(key + "dead_volume_cap", c.dead_volume_cap);
    validation::require_positive(key + "dead_volume_rod", c.dead_volume_rod);
    validation::require_finite(key + "stroke_min", c.stroke_min);
    validation::require_finite(key + "stroke_max", c.stroke_max);
    if (!(c.stroke_min < c.stroke_max)) validation::reject(key + "stroke_max", "must be above stroke_min", c.stroke_max);
  }
}

double oil_column_stiffness(double bulk_modulus, const Cylinder& c, double stroke) {
  if (!(stroke >= c.stroke_min && stroke <= c.stroke_max)) return NAN;
  const double cap = c.dead_volume_cap + c.area_cap * (stroke - c.stroke_min);
  const double rod = c.dead_volume_rod + c.area_rod * (c.stroke_max - stroke);
  return bulk_modulus * (c.area_cap * c.area_cap / cap + c.area_rod * c.area_rod / rod);
}

Vibration::Vibration(const Model& model) {
  const int k = model.coordinates();
  leg_stiffness.setZero(k);
  stiffness.setZero(k, k);
  frequency.setZero(k);
  modes.setZero(k, k);
}

namespace {

constexpr double kTwoPi = 6.283185307179586;

// In the k x k matrices of at most kMaxCoordinates rows (no allocation):
// one instantiation of the eigensolver, not one per k, which would take
// most of the core's compile time for a step no loop is bound by.
Status solve(const Data& data, Vibration& vibration) {
  const MatX& J = data.jacobian;
  const MatX stiffness = J.transpose() * vibration.leg_stiffness.asDiagonal() * J;
  vibration.stiffness = 0.5 * (stiffness + stiffness.transpose());  // exactly symmetric
  const MatX& mass = data.mass_matrix;
  if (Eigen::LLT<MatX>(mass).info() != Eigen::Success) return Status::singular_mass_matrix;
  // K v = omega^2 M v; Eigen scales each v so that v^T M v = 1.
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatX> eigen(vibration.stiffness, mass);
  if (eigen.info() != Eigen::Success) return Status::non_finite_result;
  for (Eigen::Index j = 0; j < mass.rows(); ++j) {
    // K is positive semi-definite: a negative omega^2 is rounding, of a mode the legs do not hold.
    vibration.frequency(j) = std::sqrt(std::max(eigen.eigenvalues()(j), 0.0)) / kTwoPi;
  }
  vibration.modes = eigen.eigenvectors();
  if (!vibration.frequency.allFinite() || !vibration.modes.allFinite()) return Status::non_finite_result;
  return Status::ok;
}

}  // namespace

Status natural_frequencies(const Model& model, Data& data, const Hydraulics& hydraulics, Vibration& vibration) {
  const int k = model.coordinates();
  for (int i = 0; i < k; ++i) {
    vibration.leg_stiffness(i) = oil_column_stiffness(hydraulics.bulk_modulus, hydraulics.cylinder[i], data.stroke(i));
    if (std::isnan(vibration.leg_stiffness(i))) {
      data.failed_leg = i;
      return Status::outside_stroke;
    }
  }
  return solve(data, vibration);
}

}  // namespace paradyn
