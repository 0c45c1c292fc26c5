#include "paradyn/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "legs/dispatch.hpp"
#include "newton.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

double measure(const Data& data) { return std::max(data.jacobian_condition, data.leg_condition.maxCoeff()); }

}  // namespace

double wrap_angle(double angle) {
  const double pi = std::acos(-1.0);
  const double wrapped = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
  return wrapped == -pi ? pi : wrapped;
}

namespace {

// The first leg of `strokes` whose stroke it cannot take, or -1; no allocation
// (forward kinematics asks at every call).
int invalid_stroke_leg(const Model& model, VectorRef strokes) {
  for (int i = 0; i < std::min<int>(model.legs(), static_cast<int>(strokes.size())); ++i) {
    const bool valid = std::isfinite(strokes(i)) &&
                       legs::visit(model.leg(i), [&](const auto& kind) { return legs::valid_stroke(kind, strokes(i)); });
    if (!valid) return i;
  }
  return -1;
}

}  // namespace

StrokeProblem stroke_problem(const Model& model, VectorRef strokes) {
  const int i = invalid_stroke_leg(model, strokes);
  if (i < 0) return {};
  if (!std::isfinite(strokes(i))) return {i, "is not a finite number"};
  return {i, legs::visit(model.leg(i), [&](const auto& kind) { return legs::stroke_problem(kind, strokes(i)); })};
}

bool valid_strokes(const Model& model, VectorRef strokes) {
  return strokes.size() == model.legs() && invalid_stroke_leg(model, strokes) < 0;
}

VecX wrap_coordinates(const Model& model, VectorRef q) {
  VecX wrapped = q;
  for (int j = 0; j < model.coordinates(); ++j) {
    if (model.joint(j).type == JointType::revolute) wrapped(j) = wrap_angle(q(j));
  }
  return wrapped;
}

// In Data's dynamic sizes, not a compile-time K: a fixed-size product
// J^-1 error sums in another order, which changes the last bits where the
// compiler fuses multiplies and adds.
NewtonReport forward_kinematics(const Model& model, Data& data, VectorRef strokes, VectorRef q0,
                                const NewtonOptions& options) {
  NewtonReport report;
  if (!valid_strokes(model, strokes) || q0.size() != model.coordinates()) {
    report.status = Status::invalid_stroke;
    return report;
  }
  const VecX rest = VecX::Zero(model.coordinates());
  // The strokes' error at q, its angles wrapped; false where the legs cannot take q.
  const auto error_at = [&](VecX& q, VecX& error) {
    q = wrap_coordinates(model, q);
    report.status = positions(model, data, q);
    if (report.status != Status::ok) return false;
    error = data.stroke - strokes;
    return true;
  };
  // The step J^-1 error, J from velocities() (eq. 14), which leaves Data
  // with the velocities at every iterate; none where J is singular.
  const auto step = [&](const VecX&, const VecX& error, VecX& dq) {
    report.status = velocities(model, data, rest);
    if (report.status != Status::ok) return false;
    dq = data.jacobian_inverse * error;
    return true;
  };
  const auto converged = [&](const VecX& error) { return !(error.cwiseAbs().maxCoeff() > options.tolerance); };
  VecX q = q0, error;
  if (!error_at(q, error)) return report;
  const detail::NewtonOutcome outcome = detail::newton(error_at, step, converged, options.max_iterations, q, error);
  report.iterations = outcome.iterations;
  report.rejected_trials = outcome.rejected_trials;
  report.residual = error.cwiseAbs().maxCoeff();
  // Converged: ok, or converged at a singular pose; no step: J singular
  // before converging. The status is velocities()'.
  report.converged = outcome.end == detail::NewtonEnd::converged;
  if (outcome.end == detail::NewtonEnd::no_descent) {
    positions(model, data, q);  // leave Data at the best iterate
    velocities(model, data, rest);
  }
  if (outcome.end == detail::NewtonEnd::iteration_limit || outcome.end == detail::NewtonEnd::no_descent) {
    report.status = Status::no_convergence;
  }
  report.measure = measure(data);
  return report;
}

}  // namespace paradyn
