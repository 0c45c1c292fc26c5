// The Newton loop that forward kinematics and the assembly search share,
// on residuals whose roots and steps are known in closed form: it converges
// quadratically, halves a step that does not reduce the residual, skips
// trials outside the domain, and says why it stopped.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "../src/newton.hpp"

namespace paradyn {
namespace {

using detail::newton;
using detail::NewtonEnd;
using detail::NewtonOutcome;
using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Matrix<double, 2, 1>;

const auto never = [](const auto&) { return false; };

// r(x) = x^2 - 2, root sqrt(2).
const auto square_minus_two = [](const Vec1& x, Vec1& r) {
  r(0) = x(0) * x(0) - 2.0;
  return true;
};
// The Newton step of r(x) = x^2 - c, none at x = 0.
const auto square_step = [](const Vec1& x, const Vec1& r, Vec1& dx) {
  dx(0) = r(0) / (2.0 * x(0));
  return x(0) != 0.0;
};

TEST(Newton, ConvergesQuadratically) {
  // r(x, y) = (x^2 + y^2 - 4, x - y), root (sqrt 2, sqrt 2): e_{n+1} ~ C e_n^2.
  const auto residual = [](const Vec2& x, Vec2& r) {
    r = Vec2(x.squaredNorm() - 4.0, x(0) - x(1));
    return true;
  };
  std::vector<Vec2> iterates;
  const auto step = [&](const Vec2& x, const Vec2& r, Vec2& dx) {
    iterates.push_back(x);
    Eigen::Matrix2d j;
    j << 2.0 * x(0), 2.0 * x(1), 1.0, -1.0;
    dx = j.inverse() * r;
    return true;
  };
  const auto converged = [](const Vec2& r) { return r.cwiseAbs().maxCoeff() <= 1e-15; };
  Vec2 x(3.0, 0.5), r;
  residual(x, r);
  const NewtonOutcome outcome = newton(residual, step, converged, 30, x, r);
  const Vec2 root = Vec2::Constant(std::sqrt(2.0));
  ASSERT_EQ(outcome.end, NewtonEnd::converged);
  EXPECT_EQ(outcome.rejected_trials, 0);
  EXPECT_LE((x - root).cwiseAbs().maxCoeff(), 4e-16);
  ASSERT_EQ(static_cast<int>(iterates.size()), outcome.iterations + 1);  // linearized at every iterate
  EXPECT_LE(outcome.iterations, 7);
  int quadratic_steps = 0;
  for (size_t n = 0; n + 1 < iterates.size(); ++n) {
    const double e = (iterates[n] - root).norm(), next = (iterates[n + 1] - root).norm();
    if (e > 1e-6 && e < 0.1) {
      EXPECT_LE(next, e * e) << "step " << n;
      ++quadratic_steps;
    }
  }
  EXPECT_GE(quadratic_steps, 2);
}

// The Newton step of r(x) = atan(x), dx = (1 + x^2) atan(x).
const auto atan_step = [](const Vec1& x, const Vec1& r, Vec1& dx) {
  dx(0) = (1.0 + x(0) * x(0)) * r(0);
  return true;
};

TEST(Newton, HalvesAStepThatDoesNotReduceTheResidual) {
  // r(x) = atan(x) from 2: the full step overshoots to -3.54, where |atan|
  // is larger; half of it lands at -0.77.
  std::vector<double> trials;
  const auto residual = [&](const Vec1& x, Vec1& r) {
    trials.push_back(x(0));
    r(0) = std::atan(x(0));
    return true;
  };
  Vec1 x(2.0), r(std::atan(2.0));
  const NewtonOutcome outcome = newton(residual, atan_step, never, 1, x, r);
  const double full = 5.0 * std::atan(2.0);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0], 2.0 - full);
  EXPECT_EQ(trials[1], 2.0 - 0.5 * full);
  EXPECT_EQ(x(0), 2.0 - 0.5 * full);  // the half step taken
  EXPECT_EQ(r(0), std::atan(x(0)));
  EXPECT_EQ(outcome.end, NewtonEnd::iteration_limit);
  EXPECT_EQ(outcome.iterations, 1);

  // Further on it converges to 0.
  const auto converged = [](const Vec1& r) { return std::abs(r(0)) <= 1e-15; };
  const NewtonOutcome on = newton(residual, atan_step, converged, 30, x, r);
  EXPECT_EQ(on.end, NewtonEnd::converged);
  EXPECT_LE(std::abs(x(0)), 1e-15);
}

TEST(Newton, TrialsOutsideTheDomainAreCountedAndHalved) {
  // atan again, defined here for x > -1 only: the full step's -3.54 is
  // rejected, not evaluated, and the half step taken.
  const auto residual = [](const Vec1& x, Vec1& r) {
    if (!(x(0) > -1.0)) return false;
    r(0) = std::atan(x(0));
    return true;
  };
  Vec1 x(2.0), r(std::atan(2.0));
  const NewtonOutcome outcome = newton(residual, atan_step, never, 1, x, r);
  EXPECT_EQ(outcome.rejected_trials, 1);
  EXPECT_EQ(x(0), 2.0 - 0.5 * 5.0 * std::atan(2.0));
}

TEST(Newton, StopsAtTheIterationLimit) {
  Vec1 x(1.0), r(-1.0);
  NewtonOutcome outcome = newton(square_minus_two, square_step, never, 2, x, r);
  EXPECT_EQ(outcome.end, NewtonEnd::iteration_limit);
  EXPECT_EQ(outcome.iterations, 2);
  const double second = 1.5 - 0.25 / 3.0;  // 1 -> 3/2 -> 17/12
  EXPECT_EQ(x(0), second);
  EXPECT_EQ(r(0), second * second - 2.0);

  outcome = newton(square_minus_two, square_step, never, 0, x, r);
  EXPECT_EQ(outcome.end, NewtonEnd::iteration_limit);
  EXPECT_EQ(outcome.iterations, 0);
  EXPECT_EQ(x(0), second);
}

TEST(Newton, StopsWhereNoHalvingReducesTheResidual) {
  // With no convergence test (the assembly search's use) it runs until the
  // root is reached to rounding: there every one of the 1 + kNewtonHalvings
  // trials fails to reduce |r|.
  int trials = 0;
  const auto residual = [&](const Vec1& x, Vec1& r) {
    ++trials;
    return square_minus_two(x, r);
  };
  int steps = 0;
  const auto step = [&](const Vec1& x, const Vec1& r, Vec1& dx) {
    ++steps;
    trials = 0;
    return square_step(x, r, dx);
  };
  Vec1 x(1.0), r(-1.0);
  const NewtonOutcome outcome = newton(residual, step, never, 60, x, r);
  EXPECT_EQ(outcome.end, NewtonEnd::no_descent);
  EXPECT_EQ(trials, 1 + detail::kNewtonHalvings);
  EXPECT_EQ(steps, outcome.iterations);
  EXPECT_LT(outcome.iterations, 10);
  EXPECT_LE(std::abs(x(0) - std::sqrt(2.0)), 2.3e-16);
  EXPECT_EQ(r(0), x(0) * x(0) - 2.0);  // the residual of the last iterate, not of a trial
}

TEST(Newton, TestsConvergenceBeforeItNeedsAStep) {
  // r(x) = x^2 - c at x = 0: J = 0, no step. Converged there for c = 0 (as
  // forward kinematics at a singular pose), stopped for c = 1.
  const auto converged = [](const Vec1& r) { return std::abs(r(0)) <= 1e-15; };
  const auto unused = [](const Vec1&, Vec1&) -> bool { throw std::logic_error("no trial without a step"); };
  Vec1 x(0.0), r(0.0);
  EXPECT_EQ(newton(unused, square_step, converged, 30, x, r).end, NewtonEnd::converged);
  r(0) = -1.0;
  const NewtonOutcome stopped = newton(unused, square_step, converged, 30, x, r);
  EXPECT_EQ(stopped.end, NewtonEnd::no_step);
  EXPECT_EQ(stopped.iterations, 0);
}

}  // namespace
}  // namespace paradyn
