// Forward kinematics against the inverse model: IK then FK returns the pose,
// and the forward velocity and acceleration maps against finite differences
// of the FK solution along a motion of the strokes.
#include <cmath>

#include <gtest/gtest.h>

#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Random;
using testing::pose_error;
using testing::strokes_at;

constexpr double kPoseTolerance = 1e-12;
constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;

Vec3 home(const Model& model) { return Vec3(model.home_height(), 0.0, 0.0); }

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
  int worst_iterations = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Model model = trial == 0 ? Model() : Model(random.parameters());
    const Vec3 q = random.pose(model);
    Data data(model);
    const NewtonReport report = forward_kinematics(model, data, strokes_at(model, q), home(model));
    ASSERT_EQ(report.status, Status::ok) << describe(report.status);
    EXPECT_LE(report.residual, NewtonOptions().tolerance);
    EXPECT_LE(pose_error(data.q, q), kPoseTolerance) << "trial " << trial;
    worst_iterations = std::max(worst_iterations, report.iterations);
    // Data holds the solution's inverse model: its strokes and Jacobian.
    EXPECT_NEAR((data.stroke - strokes_at(model, q)).cwiseAbs().maxCoeff(), 0.0, 1e-13);
    EXPECT_NE(data.jacobian.determinant(), 0.0);
  }
  EXPECT_LE(worst_iterations, 8);
}

TEST(ForwardKinematics, FromThePreviousPoseOfAControllerTakesFewSteps) {
  Random random(12);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model);
    const Vec3 previous = q + random.vector(-0.01, 0.01);
    Data data(model);
    const NewtonReport report = forward_kinematics(model, data, strokes_at(model, q), previous);
    ASSERT_EQ(report.status, Status::ok);
    EXPECT_LE(report.iterations, 4);
    EXPECT_LE(pose_error(data.q, q), kPoseTolerance);
  }
}

TEST(ForwardKinematics, AnglesComeBackInTheirDomain) {
  const Model model;
  const double pi = std::acos(-1.0);
  const Vec3 q(0.8, 0.2, -0.1);
  Data data(model);
  const NewtonReport report = forward_kinematics(model, data, strokes_at(model, q), q + Vec3(0.0, 2.0 * pi, -4.0 * pi));
  ASSERT_EQ(report.status, Status::ok);
  EXPECT_LE(pose_error(data.q, q), kPoseTolerance);
  EXPECT_GT(data.q(1), -pi);
  EXPECT_LE(data.q(1), pi);
  EXPECT_NEAR(data.q(1), q(1), 1e-12);
}

TEST(ForwardKinematics, ReportsFailureClearly) {
  const Model model;
  Data data(model);
  const double l35 = model.parameters().piston_length + model.parameters().cylinder_offset;
  EXPECT_EQ(forward_kinematics(model, data, Vec3(NAN, 0.0, 0.0), home(model)).status, Status::invalid_stroke);
  EXPECT_EQ(forward_kinematics(model, data, Vec3(0.0, -l35, 0.0), home(model)).status, Status::invalid_stroke);
  EXPECT_EQ(forward_kinematics(model, data, Vec3(0.0, 0.0, 0.0), Vec3(INFINITY, 0, 0)).status,
            Status::non_finite_input);

  // Leg A 5 m longer than B and C: farther than the base and platform allow.
  const NewtonReport far = forward_kinematics(model, data, Vec3(5.0, 0.0, 0.0), home(model));
  EXPECT_EQ(far.status, Status::no_convergence);
  EXPECT_GT(far.residual, 0.1);
  EXPECT_EQ(positions(model, data, data.q), Status::ok);  // Data is left at a valid iterate

  NewtonOptions none;
  none.max_iterations = 0;
  const Vec3 q(0.8, 0.1, 0.1);
  const NewtonReport stopped = forward_kinematics(model, data, strokes_at(model, q), home(model), none);
  EXPECT_EQ(stopped.status, Status::no_convergence);
  EXPECT_EQ(stopped.iterations, 0);
  EXPECT_NEAR(stopped.residual, (strokes_at(model, q) - Vec3::Zero()).cwiseAbs().maxCoeff(), 1e-15);
}

// The strokes move as lambda(t) = lambda0 + rate0 t + accel0 t^2 / 2; the
// platform follows q(t) = FK(lambda(t)). The maps must give q's derivatives.
struct StrokeMotion {
  Vec3 lambda0, rate0, accel0;
  Vec3 lambda(double t) const { return lambda0 + rate0 * t + 0.5 * accel0 * t * t; }
  Vec3 rate(double t) const { return rate0 + accel0 * t; }
};

TEST(ForwardRates, AgreeWithFiniteDifferencesOfForwardKinematics) {
  Random random(13);
  for (int trial = 0; trial < 100; ++trial) {
    const Model model(random.parameters());
    const Vec3 q0 = random.pose(model);
    const StrokeMotion motion{strokes_at(model, q0), random.vector(-0.3, 0.3), random.vector(-1.0, 1.0)};
    const auto pose_at = [&](double t) {
      Data data(model);
      if (forward_kinematics(model, data, motion.lambda(t), q0).status != Status::ok) throw std::runtime_error("FK");
      return Vec3(data.q);
    };
    const auto rate_at = [&](double t) {
      Data data(model);
      positions(model, data, pose_at(t));
      if (forward_velocity(model, data, motion.rate(t)) != Status::ok) throw std::runtime_error("rates");
      return Vec3(data.qd);
    };
    Data data(model);
    ASSERT_EQ(positions(model, data, pose_at(0.0)), Status::ok);
    ASSERT_EQ(forward_velocity(model, data, motion.rate0), Status::ok);
    ASSERT_EQ(forward_acceleration(model, data, motion.accel0), Status::ok);
    const Vec3 fd_rate = (pose_at(kStep) - pose_at(-kStep)) / (2.0 * kStep);
    const Vec3 fd_accel = (rate_at(kStep) - rate_at(-kStep)) / (2.0 * kStep);
    // Relative to the rates' size: central differences err by O(h^2) times their derivatives.
    EXPECT_NEAR((data.qd - fd_rate).norm(), 0.0, kFiniteDifferenceTolerance * (1.0 + data.qd.norm())) << trial;
    EXPECT_NEAR((data.qdd - fd_accel).norm(), 0.0, 10 * kFiniteDifferenceTolerance * (1.0 + data.qdd.norm())) << trial;
    // Data holds the inverse model at the result: it reproduces the inputs.
    EXPECT_NEAR((data.stroke_rate - motion.rate0).norm(), 0.0, 1e-13);
    EXPECT_NEAR((data.stroke_accel - motion.accel0).norm(), 0.0, 1e-12);
  }
}

TEST(ForwardRates, InvertTheInverseModel) {
  Random random(14);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model), qd = random.rates(), qdd = random.rates();
    Data inverse(model);
    ASSERT_EQ(evaluate(model, inverse, q, qd, qdd), Status::ok);
    Data data(model);
    ASSERT_EQ(positions(model, data, q), Status::ok);
    ASSERT_EQ(forward_velocity(model, data, inverse.stroke_rate), Status::ok);
    ASSERT_EQ(forward_acceleration(model, data, inverse.stroke_accel), Status::ok);
    EXPECT_NEAR((data.qd - qd).norm(), 0.0, 1e-12 * (1.0 + qd.norm()));
    EXPECT_NEAR((data.qdd - qdd).norm(), 0.0, 1e-11 * (1.0 + qdd.norm()));
  }
}

TEST(ForwardRates, ReportSingularAndNonFiniteInputs) {
  const Model model;
  Data data(model);
  ASSERT_EQ(positions(model, data, home(model)), Status::ok);
  EXPECT_EQ(forward_velocity(model, data, Vec3(NAN, 0, 0)), Status::non_finite_input);
  ASSERT_EQ(forward_velocity(model, data, Vec3(0.1, 0, 0)), Status::ok);
  EXPECT_EQ(forward_acceleration(model, data, Vec3(0, INFINITY, 0)), Status::non_finite_input);
  ASSERT_EQ(positions(model, data, testing::singular_pose(model)), Status::ok);
  EXPECT_EQ(forward_velocity(model, data, Vec3(0.1, 0.1, 0.1)), Status::singular_jacobian);
}

}  // namespace
}  // namespace paradyn
