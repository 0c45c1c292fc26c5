#include "paradyn/diagnostics.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "fast_atan2.hpp"

namespace paradyn {
namespace {

double angle_between(const Vec3& a, const Vec3& b) { return detail::fast_atan2(a.cross(b).norm(), a.dot(b)); }

double largest_eigenvalue(const Mat3& symmetric) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues()(2);
}

// sigma_max(A) / sigma_min(A) = sigma_max(A) sigma_max(A^-1): both largest
// eigenvalues are accurate even when A is nearly singular.
// Scaled by the largest entry first, so that squaring cannot overflow.
double condition_number(const Mat3& a, const Mat3& a_inverse) {
  const double scale = a.cwiseAbs().maxCoeff();
  const Mat3 unit = a / scale;
  const Mat3 unit_inverse = a_inverse * scale;
  return std::sqrt(largest_eigenvalue(unit.transpose() * unit) *
                   largest_eigenvalue(unit_inverse.transpose() * unit_inverse));
}

}  // namespace

void diagnostics(const Model& model, const Data& data, Diagnostics& out) {
  out.jacobian_condition = condition_number(data.jacobian, data.jacobian_inverse);
  const Vec3 normal = data.platform_rotation.col(2);
  for (int i = 0; i < kActiveLegs; ++i) {
    out.leg_condition(i) = condition_number(data.leg_system[i], data.leg_system_inverse[i]);
    out.hooke_angle(i) = angle_between(data.leg_axis[i], model.home_axis(i));
    out.ball_angle(i) = angle_between(data.leg_axis[i], normal);
  }
  out.platform_tilt = angle_between(normal, Vec3::UnitZ());
}

}  // namespace paradyn
