#include "paradyn/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "legs/dispatch.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

constexpr int kMaxHalvings = 10;

double measure(const Data& data) { return std::max(data.jacobian_condition, data.leg_condition.maxCoeff()); }

}  // namespace

double wrap_angle(double angle) {
  const double pi = std::acos(-1.0);
  const double wrapped = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
  return wrapped == -pi ? pi : wrapped;
}

bool valid_strokes(const Model& model, VectorRef strokes) {
  if (strokes.size() != model.legs() || !strokes.allFinite()) return false;
  for (int i = 0; i < model.legs(); ++i) {
    const bool valid = legs::visit(model.leg(i), [&](const auto& kind) { return legs::valid_stroke(kind, strokes(i)); });
    if (!valid) return false;
  }
  return true;
}

VecX wrap_coordinates(const Model& model, VectorRef q) {
  VecX wrapped = q;
  for (int j = 0; j < model.coordinates(); ++j) {
    if (model.joint(j).type == JointType::revolute) wrapped(j) = wrap_angle(q(j));
  }
  return wrapped;
}

NewtonReport forward_kinematics(const Model& model, Data& data, VectorRef strokes, VectorRef q0,
                                const NewtonOptions& options) {
  NewtonReport report;
  if (!valid_strokes(model, strokes) || q0.size() != model.coordinates()) {
    report.status = Status::invalid_stroke;
    return report;
  }
  report.status = positions(model, data, wrap_coordinates(model, q0));
  if (report.status != Status::ok) return report;
  const int k = model.coordinates();
  const VecX rest = VecX::Zero(k);
  VecX error = data.stroke - strokes;
  while (true) {
    report.residual = error.cwiseAbs().maxCoeff();
    const Status status = velocities(model, data, rest);
    report.measure = measure(data);
    if (!(report.residual > options.tolerance)) {
      report.converged = true;
      report.status = status;  // ok, or converged at a singular pose
      return report;
    }
    if (status != Status::ok) {  // J singular before converging: no step to take
      report.status = status;
      return report;
    }
    if (report.iterations == options.max_iterations) {
      report.status = Status::no_convergence;
      return report;
    }
    // Newton step J dq = -error, halved while it does not reduce |error|: far
    // from a solution the full step can overshoot into another basin.
    const VecX q = data.q;
    const VecX step = data.jacobian_inverse * error;
    double fraction = 1.0;
    bool reduced = false;
    for (int halving = 0; halving <= kMaxHalvings && !reduced; ++halving, fraction *= 0.5) {
      const VecX trial = q - fraction * step;  // a plain vector: an expression would be copied to the heap
      if (positions(model, data, wrap_coordinates(model, trial)) != Status::ok) {
        ++report.rejected_trials;
        continue;
      }
      const VecX trial_error = data.stroke - strokes;
      reduced = trial_error.squaredNorm() < error.squaredNorm();
      if (reduced) error = trial_error;
    }
    ++report.iterations;
    if (!reduced) {
      positions(model, data, q);  // leave Data at the best iterate
      velocities(model, data, rest);
      report.measure = measure(data);
      report.status = Status::no_convergence;
      return report;
    }
  }
}

}  // namespace paradyn
