#include "paradyn/forward_kinematics.hpp"

#include <cmath>

#include <Eigen/LU>

#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

constexpr int kMaxHalvings = 10;

Vec3 wrapped(const Vec3& q) { return Vec3(q(0), wrap_angle(q(1)), wrap_angle(q(2))); }

}  // namespace

double wrap_angle(double angle) {
  const double pi = std::acos(-1.0);
  const double wrapped = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
  return wrapped == -pi ? pi : wrapped;
}

NewtonReport forward_kinematics(const Model& model, Data& data, const Vec3& strokes, const Vec3& q0,
                                const NewtonOptions& options) {
  NewtonReport report;
  const double home_length = model.parameters().cylinder_offset + model.parameters().piston_length;
  // A leg's length |A4 - A1| = l5 + l3 + lambda cannot be zero or negative.
  if (!strokes.allFinite() || !((strokes.array() + home_length > 0.0).all())) {
    report.status = Status::invalid_stroke;
    return report;
  }
  report.status = positions(model, data, wrapped(q0));
  if (report.status != Status::ok) return report;
  Vec3 error = data.stroke - strokes;
  while (true) {
    report.residual = error.cwiseAbs().maxCoeff();
    const Status status = velocities(model, data, Vec3::Zero());
    if (!(report.residual > options.tolerance)) {
      report.status = Status::ok;  // converged; J at the solution is in Data, singular or not
      return report;
    }
    if (status != Status::ok) {
      report.status = status;
      return report;
    }
    if (report.iterations == options.max_iterations) {
      report.status = Status::no_convergence;
      return report;
    }
    // Newton step J dq = -error, halved while it does not reduce |error|: far
    // from a solution the full step can overshoot into another basin.
    const Vec3 q = data.q;
    const Vec3 step = data.jacobian.partialPivLu().solve(error);
    double fraction = 1.0;
    bool reduced = false;
    for (int halving = 0; halving <= kMaxHalvings && !reduced; ++halving, fraction *= 0.5) {
      if (positions(model, data, wrapped(q - fraction * step)) != Status::ok) continue;
      const Vec3 trial_error = data.stroke - strokes;
      reduced = trial_error.squaredNorm() < error.squaredNorm();
      if (reduced) error = trial_error;
    }
    ++report.iterations;
    if (!reduced) {
      positions(model, data, q);  // leave Data at the best iterate
      velocities(model, data, Vec3::Zero());
      report.status = Status::no_convergence;
      return report;
    }
  }
}

}  // namespace paradyn
