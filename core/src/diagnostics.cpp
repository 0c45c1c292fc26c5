#include "paradyn/diagnostics.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace paradyn {
namespace {

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double largest_eigenvalue(const Mat3& symmetric) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues()(2);
}

}  // namespace

void diagnostics(const Model& model, const Data& data, Diagnostics& out) {
  // sigma_max(J) / sigma_min(J) = sigma_max(J) sigma_max(J^-1): both largest
  // eigenvalues are accurate even when J is nearly singular.
  const Mat3& j = data.jacobian;
  const Mat3& j_inv = data.jacobian_inverse;
  out.jacobian_condition =
      std::sqrt(largest_eigenvalue(j.transpose() * j) * largest_eigenvalue(j_inv.transpose() * j_inv));
  const Vec3 normal = data.platform_rotation.col(2);
  for (int i = 0; i < kActiveLegs; ++i) {
    out.hooke_angle(i) = angle_between(data.leg_axis[i], model.home_axis(i));
    out.ball_angle(i) = angle_between(data.leg_axis[i], normal);
  }
  out.platform_tilt = angle_between(normal, Vec3::UnitZ());
}

}  // namespace paradyn
