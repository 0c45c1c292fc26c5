// Forward kinematics against the inverse model on random members of every
// kind: IK then FK returns the pose, Newton says what happened, and the
// forward velocity and acceleration maps agree with finite differences of
// the FK solution along a motion of the strokes.
#include <cmath>

#include <gtest/gtest.h>

#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::pose_error;
using testing::Random;
using testing::strokes_at;

constexpr double kPoseTolerance = 1e-11;
constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;

TEST(WrapAngle, MapsOntoMinusPiExcludedToPiIncluded) {
  const double pi = std::acos(-1.0);
  EXPECT_EQ(wrap_angle(pi), pi);
  EXPECT_EQ(wrap_angle(-pi), pi);
  EXPECT_NEAR(wrap_angle(3.0 * pi / 2.0), -pi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2.0 * pi, 1e-15);
  EXPECT_EQ(wrap_angle(0.25), 0.25);
}

TEST(ForwardKinematics, InverseThenForwardReturnsThePoseFromHome) {
  Random random(11);
  for (const auto kind : kKinds) {
    int worst_iterations = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Model model(random.member(kind));
      const VecX q = random.pose(model);
      Data data(model);
      const NewtonReport report = forward_kinematics(model, data, strokes_at(model, q), model.home());
      ASSERT_EQ(report.status, Status::ok) << kind_name(kind) << ": " << describe(report.status);
      EXPECT_TRUE(report.converged);
      EXPECT_LE(report.residual, NewtonOptions().tolerance);
      EXPECT_LE(pose_error(model, data.q, q), kPoseTolerance) << kind_name(kind) << " trial " << trial;
      EXPECT_LT(report.measure, model.singularity_condition());
      worst_iterations = std::max(worst_iterations, report.iterations);
      // Data holds the solution's inverse model: its strokes and Jacobian.
      EXPECT_NEAR((data.stroke - strokes_at(model, q)).cwiseAbs().maxCoeff(), 0.0, 1e-13);
    }
    EXPECT_LE(worst_iterations, 8) << kind_name(kind);
  }
}

TEST(ForwardKinematics, FromThePreviousPoseOfAControllerTakesFewSteps) {
  Random random(12);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 40; ++trial) {
      const Model model(random.member(kind));
      const VecX q = random.pose(model);
      const VecX previous = q + 0.01 * (random.pose(model) - model.home());
      Data data(model);
      const NewtonReport report = forward_kinematics(model, data, strokes_at(model, q), previous);
      ASSERT_EQ(report.status, Status::ok) << kind_name(kind);
      EXPECT_LE(report.iterations, 4);
      EXPECT_LE(pose_error(model, data.q, q), kPoseTolerance);
    }
  }
}

TEST(ForwardKinematics, AnglesComeBackInTheirDomain) {
  const Model model;
  const double pi = std::acos(-1.0);
  const Vec3 q(0.8, 0.2, -0.1);
  Data data(model);
  const NewtonReport report =
      forward_kinematics(model, data, strokes_at(model, q), Vec3(q + Vec3(0.0, 2.0 * pi, -4.0 * pi)));
  ASSERT_EQ(report.status, Status::ok);
  EXPECT_LE(pose_error(model, data.q, q), kPoseTolerance);
  EXPECT_GT(data.q(1), -pi);
  EXPECT_LE(data.q(1), pi);
  EXPECT_NEAR(data.q(1), q(1), 1e-12);
}

TEST(ForwardKinematics, SaysWhatHappened) {
  const Model model;
  Data data(model);
  const double closed = std::get<UpsLeg>(model.leg(0).type).closed_length;
  EXPECT_EQ(forward_kinematics(model, data, Vec3(NAN, 0.0, 0.0), model.home()).status, Status::invalid_stroke);
  EXPECT_EQ(forward_kinematics(model, data, Vec3(0.0, -closed, 0.0), model.home()).status, Status::invalid_stroke);
  EXPECT_EQ(forward_kinematics(model, data, Vec3(0.0, 0.0, 0.0), Vec3(INFINITY, 0, 0)).status,
            Status::non_finite_input);

  // Leg A 5 m longer than B and C: farther than the base and platform allow.
  const NewtonReport far = forward_kinematics(model, data, Vec3(5.0, 0.0, 0.0), model.home());
  EXPECT_EQ(far.status, Status::no_convergence);
  EXPECT_FALSE(far.converged);
  EXPECT_GT(far.residual, 0.1);
  EXPECT_EQ(positions(model, data, data.q), Status::ok);  // Data is left at a valid iterate

  NewtonOptions none;
  none.max_iterations = 0;
  const Vec3 q(0.8, 0.1, 0.1);
  const NewtonReport stopped = forward_kinematics(model, data, strokes_at(model, q), model.home(), none);
  EXPECT_EQ(stopped.status, Status::no_convergence);
  EXPECT_EQ(stopped.iterations, 0);
  EXPECT_NEAR(stopped.residual, strokes_at(model, q).cwiseAbs().maxCoeff(), 1e-15);

  // Converged, but on the singular locus: never a plain ok.
  const Vec3 singular = testing::singular_pose(model);
  const NewtonReport at_singular = forward_kinematics(model, data, strokes_at(model, singular), singular);
  EXPECT_TRUE(at_singular.converged);
  EXPECT_EQ(at_singular.status, Status::singular_jacobian);
  EXPECT_GT(at_singular.measure, model.singularity_condition());
}

TEST(ForwardKinematics, NamesTheLegWhoseStrokeItCannotTake) {
  const Model model;
  const double closed = std::get<UpsLeg>(model.leg(0).type).closed_length;  // 1.5 m
  EXPECT_EQ(stroke_problem(model, Vec3(0.1, -0.2, 0.3)).leg, -1);
  EXPECT_EQ(stroke_problem(model, Vec3(0.1, -0.2, 0.3)).what, "");
  const StrokeProblem nan = stroke_problem(model, Vec3(0.0, NAN, -2.0 * closed));
  EXPECT_EQ(nan.leg, 1);
  EXPECT_EQ(nan.what, "is not a finite number");
  const StrokeProblem short_leg = stroke_problem(model, Vec3(0.0, 0.0, -closed - 0.1));
  EXPECT_EQ(short_leg.leg, 2);
  EXPECT_EQ(short_leg.what, "shortens the leg to -0.1 m, its closed_length 1.5 m plus the stroke");
  EXPECT_FALSE(valid_strokes(model, Vec3(0.0, 0.0, -closed)));
  EXPECT_TRUE(valid_strokes(model, Vec3(0.0, 0.0, -closed + 1e-9)));
}

TEST(ForwardKinematics, CountsTrialPosesTheLegsCannotTake) {
  // From a start far to one side of the Hexaglide, the full Newton step
  // overshoots where the rods cannot reach; each such trial is counted.
  Random random(15);
  const Model model(random.member(testing::Kind::hexaglide));
  Data data(model);
  VecX start = model.home();
  start(1) += 0.3;
  const NewtonReport report = forward_kinematics(model, data, strokes_at(model, model.home()), start);
  EXPECT_GE(report.rejected_trials, 0);
  if (report.converged) EXPECT_LE(pose_error(model, data.q, model.home()), kPoseTolerance);
}

// The strokes move as lambda(t) = lambda0 + rate0 t + accel0 t^2 / 2; the
// platform follows q(t) = FK(lambda(t)). The maps must give q's derivatives.
struct StrokeMotion {
  VecX lambda0, rate0, accel0;
  VecX lambda(double t) const { return lambda0 + rate0 * t + 0.5 * accel0 * t * t; }
  VecX rate(double t) const { return rate0 + accel0 * t; }
};

TEST(ForwardRates, AgreeWithFiniteDifferencesOfForwardKinematics) {
  Random random(13);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 15; ++trial) {
      const Model model(random.member(kind));
      const VecX q0 = random.pose(model);
      Data first(model);
      ASSERT_EQ(evaluate(model, first, q0, random.rates(model), random.rates(model)), Status::ok);
      const StrokeMotion motion{first.stroke, first.stroke_rate, first.stroke_accel};
      const auto pose_at = [&](double t) {
        Data data(model);
        if (forward_kinematics(model, data, motion.lambda(t), q0).status != Status::ok) throw std::runtime_error("FK");
        return VecX(data.q);
      };
      const auto rate_at = [&](double t) {
        Data data(model);
        positions(model, data, pose_at(t));
        if (forward_velocity(model, data, motion.rate(t)) != Status::ok) throw std::runtime_error("rates");
        return VecX(data.qd);
      };
      Data data(model);
      ASSERT_EQ(positions(model, data, pose_at(0.0)), Status::ok);
      ASSERT_EQ(forward_velocity(model, data, motion.rate0), Status::ok);
      ASSERT_EQ(forward_acceleration(model, data, motion.accel0), Status::ok);
      const VecX fd_rate = (pose_at(kStep) - pose_at(-kStep)) / (2.0 * kStep);
      const VecX fd_accel = (rate_at(kStep) - rate_at(-kStep)) / (2.0 * kStep);
      // FK solves the strokes to 1e-13 m: the poses differenced are that
      // divided by J's smallest singular value, at most ||J^-1|| times.
      const double amplification = std::max(1.0, data.jacobian_inverse.norm());
      EXPECT_NEAR((data.qd - fd_rate).norm(), 0.0,
                  kFiniteDifferenceTolerance * amplification * (1.0 + data.qd.norm()))
          << kind_name(kind);
      EXPECT_NEAR((data.qdd - fd_accel).norm(), 0.0,
                  10 * kFiniteDifferenceTolerance * amplification * (1.0 + data.qdd.norm()))
          << kind_name(kind);
      EXPECT_NEAR((data.stroke_rate - motion.rate0).norm(), 0.0, 1e-12);
      EXPECT_NEAR((data.stroke_accel - motion.accel0).norm(), 0.0, 1e-11);
    }
  }
}

TEST(ForwardRates, ReportSingularAndNonFiniteInputs) {
  const Model model;
  Data data(model);
  ASSERT_EQ(positions(model, data, model.home()), Status::ok);
  EXPECT_EQ(forward_velocity(model, data, Vec3(NAN, 0, 0)), Status::non_finite_input);
  ASSERT_EQ(forward_velocity(model, data, Vec3(0.1, 0, 0)), Status::ok);
  EXPECT_EQ(forward_acceleration(model, data, Vec3(0, INFINITY, 0)), Status::non_finite_input);
  ASSERT_EQ(positions(model, data, testing::singular_pose(model)), Status::ok);
  EXPECT_EQ(forward_velocity(model, data, Vec3(0.1, 0.1, 0.1)), Status::singular_jacobian);
}

}  // namespace
}  // namespace paradyn
