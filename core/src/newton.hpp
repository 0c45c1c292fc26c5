// Newton's method with step halving, written once for the core's two
// solvers of k equations in k unknowns: forward kinematics (stroke(q) -
// strokes = 0, in Data's VecX) and the assembly search (the leg conditions
// f(q) = 0, in fixed-size vectors of K). Allocation-free for either: the
// loop's vectors are of the caller's type. Internal to the core.
#pragma once

#include "paradyn/types.hpp"

namespace paradyn::detail {

// A step is halved at most this many times.
inline constexpr int kNewtonHalvings = 10;

// How newton() ended.
enum class NewtonEnd {
  converged,        // the convergence test held at x
  no_step,          // no Newton step at x: its Jacobian is singular
  iteration_limit,  // max_iterations steps taken
  no_descent,       // no halving of the step reduced |r|: x is at a minimum of |r| (a root to rounding, or none)
};

struct NewtonOutcome {
  NewtonEnd end;
  int iterations = 0;       // steps taken
  int rejected_trials = 0;  // trial points outside the residual's domain (each halved the step)
};

// Newton's method on r(x) = 0 from x, whose residual r the caller has
// evaluated. At each iterate, the last one included: step(x, r, dx)
// linearizes there and puts the Newton step J(x)^-1 r in dx, or returns
// false when there is none; then converged(r) ends it, or the step is taken.
// The step is halved, up to kNewtonHalvings times, until the trial point
// x - fraction dx reduces |r|: far from a root the full step can overshoot
// into another root's basin. residual(trial, r_trial) puts r at the trial
// point in r_trial, or returns false where the trial is outside r's domain;
// it may change the trial to its domain's coordinates of the same point
// (angles wrapped). On return x is the last iterate and r its residual.
template <typename Vector, typename Residual, typename Step, typename Converged>
NewtonOutcome newton(Residual&& residual, Step&& step, Converged&& converged, int max_iterations, Vector& x,
                     Vector& r) {
  NewtonOutcome outcome;
  const auto end = [&outcome](NewtonEnd how) {
    outcome.end = how;
    return outcome;
  };
  while (true) {
    Vector dx;
    const bool stepped = step(x, r, dx);
    if (converged(r)) return end(NewtonEnd::converged);
    if (!stepped) return end(NewtonEnd::no_step);
    if (outcome.iterations == max_iterations) return end(NewtonEnd::iteration_limit);
    Vector trial, trial_r;
    bool reduced = false;
    double fraction = 1.0;
    for (int halving = 0; halving <= kNewtonHalvings && !reduced; ++halving, fraction *= 0.5) {
      trial = x - fraction * dx;
      if (!residual(trial, trial_r)) {
        ++outcome.rejected_trials;
        continue;
      }
      reduced = trial_r.squaredNorm() < r.squaredNorm();
    }
    ++outcome.iterations;
    if (!reduced) return end(NewtonEnd::no_descent);
    x = trial;
    r = trial_r;
  }
}

}  // namespace paradyn::detail
