// Inverse kinematics against its definitions, and each stage against finite
// differences of the stage before it.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Motion;
using testing::Random;
using testing::evaluated;

constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;  // central differences: O(h^2) and O(eps / h)

Vec3 angular_velocity(const Mat3& before, const Mat3& after, const Mat3& now, double h) {
  const Mat3 skew = (after - before) / (2.0 * h) * now.transpose();
  return Vec3(skew(2, 1), skew(0, 2), skew(1, 0));
}

TEST(Positions, HomePose) {
  const Model model;
  Data data(model);
  ASSERT_EQ(positions(model, data, Vec3(model.home_height(), 0.0, 0.0)), Status::ok);
  EXPECT_NEAR(data.lambda_D, 0.0, 1e-15);
  for (int i = 0; i < kActiveLegs; ++i) {
    EXPECT_NEAR(data.stroke(i), 0.0, 1e-14) << kLegNames[i];
    EXPECT_NEAR(data.phi10(i), 0.0, 1e-14);
    EXPECT_NEAR(data.phi21(i), 0.0, 1e-14);
    EXPECT_NEAR((data.leg_axis[i] - model.home_axis(i)).norm(), 0.0, 1e-15);
  }
}

TEST(Positions, LoopsCloseAndHookeAnglesRebuildTheAxis) {
  Random random(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model(random.parameters());
    Data data(model);
    const Vec3 q = random.pose(model);
    ASSERT_EQ(positions(model, data, q), Status::ok);
    const Mat3& R = data.platform_rotation;
    EXPECT_NEAR((R - (Eigen::AngleAxisd(q(1), Vec3::UnitX()) * Eigen::AngleAxisd(q(2), Vec3::UnitY()))
                        .toRotationMatrix()).norm(), 0.0, 1e-15);
    for (int i = 0; i < kActiveLegs; ++i) {
      const Chain& c = data.leg[i];
      const Vec3 tip = c.origin[2] + model.parameters().piston_length * data.leg_axis[i];
      const Vec3 ball = Vec3(0, 0, q(0)) + R * (model.platform_radius() * model.radial(i));
      EXPECT_NEAR((tip - ball).norm(), 0.0, 1e-14);
      const Vec3 rebuilt = data.leg_rotation[i] * model.home_axis(i);
      EXPECT_NEAR((rebuilt - data.leg_axis[i]).norm(), 0.0, 1e-14);
      // The cross's second axis is perpendicular to e_i and to the leg axis.
      EXPECT_NEAR(c.axis[1].dot(model.radial(i)), 0.0, 1e-15);
      EXPECT_NEAR(c.axis[1].dot(data.leg_axis[i]), 0.0, 1e-15);
    }
  }
}

TEST(Positions, SingularAndDegeneratePosesAreReported) {
  const Model model;
  Data data(model);
  // z = 0, level: every leg lies along -e_i, on the Hooke joint's first axis.
  EXPECT_EQ(positions(model, data, Vec3(0.0, 0.0, 0.0)), Status::singular_hooke_joint);
  EXPECT_EQ(data.failed_leg, 0);
  EXPECT_EQ(positions(model, data, Vec3(NAN, 0.0, 0.0)), Status::non_finite_input);

  Parameters p;
  p.base_radius = p.platform_edge / std::sqrt(3.0);  // A1 right below A4
  const Model upright(p);
  EXPECT_EQ(positions(upright, data, Vec3(0.0, 0.0, 0.0)), Status::degenerate_leg);
  EXPECT_EQ(positions(upright, data, Vec3(upright.home_height(), 0.0, 0.0)), Status::ok);
}

TEST(Velocities, AgreeWithFiniteDifferencesOfPositions) {
  Random random(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Model model(random.parameters());
    const Motion motion{random.pose(model), random.rates(), random.rates()};
    const Data now = evaluated(model, motion, 0.0);
    const Data before = evaluated(model, motion, -kStep);
    const Data after = evaluated(model, motion, kStep);
    const auto rate = [&](double x_before, double x_after) { return (x_after - x_before) / (2 * kStep); };

    EXPECT_NEAR(now.leg[kLegD].velocity[0](2), rate(before.lambda_D, after.lambda_D), kFiniteDifferenceTolerance);
    EXPECT_NEAR((now.leg[kLegD].omega[2] - angular_velocity(before.platform_rotation, after.platform_rotation,
                                                          now.platform_rotation, kStep)).norm(),
                0.0, kFiniteDifferenceTolerance);
    for (int i = 0; i < kActiveLegs; ++i) {
      const Chain& c = now.leg[i];
      EXPECT_NEAR(c.rate(0), rate(before.phi10(i), after.phi10(i)), kFiniteDifferenceTolerance);
      EXPECT_NEAR(c.rate(1), rate(before.phi21(i), after.phi21(i)), kFiniteDifferenceTolerance);
      EXPECT_NEAR(now.stroke_rate(i), rate(before.stroke(i), after.stroke(i)), kFiniteDifferenceTolerance);
      EXPECT_NEAR((c.omega[0] - angular_velocity(before.cross_rotation[i], after.cross_rotation[i],
                                                 now.cross_rotation[i], kStep)).norm(),
                  0.0, kFiniteDifferenceTolerance);
      EXPECT_NEAR((c.omega[2] - angular_velocity(before.leg_rotation[i], after.leg_rotation[i],
                                                 now.leg_rotation[i], kStep)).norm(),
                  0.0, kFiniteDifferenceTolerance);
      // Velocity of the piston's joint A3 and of the ball joint A4.
      const Vec3 a3_rate = (after.leg[i].origin[2] - before.leg[i].origin[2]) / (2 * kStep);
      EXPECT_NEAR((c.velocity[2] - a3_rate).norm(), 0.0, kFiniteDifferenceTolerance);
      const Vec3 ball_rate = (after.ball_joint[i] - before.ball_joint[i]) / (2 * kStep);
      const Vec3 tip = model.parameters().piston_length * now.leg_axis[i];
      EXPECT_NEAR((point_velocity(c, 2, tip) - ball_rate).norm(), 0.0, kFiniteDifferenceTolerance);
      EXPECT_NEAR((point_velocity(now.leg[kLegD], 2, now.platform_arm[i]) - ball_rate).norm(), 0.0,
                  kFiniteDifferenceTolerance);
    }
    EXPECT_NEAR((now.stroke_rate - now.jacobian * motion.qd0).norm(), 0.0, 1e-13);
  }
}

TEST(Accelerations, AgreeWithFiniteDifferencesOfVelocities) {
  Random random(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Model model(random.parameters());
    const Motion motion{random.pose(model), random.rates(), random.rates()};
    const Data now = evaluated(model, motion, 0.0);
    const Data before = evaluated(model, motion, -kStep);
    const Data after = evaluated(model, motion, kStep);
    for (int c = 0; c < kLegs; ++c) {
      const Chain& chain = now.leg[c];
      const Vec3 accel = (after.leg[c].rate - before.leg[c].rate) / (2 * kStep);
      EXPECT_NEAR((chain.accel - accel).norm(), 0.0, kFiniteDifferenceTolerance) << kLegNames[c];
      for (int k = 0; k < Chain::kBodies; ++k) {
        const Vec3 epsilon = (after.leg[c].omega[k] - before.leg[c].omega[k]) / (2 * kStep);
        const Vec3 gamma = (after.leg[c].velocity[k] - before.leg[c].velocity[k]) / (2 * kStep);
        EXPECT_NEAR((chain.epsilon[k] - epsilon).norm(), 0.0, kFiniteDifferenceTolerance);
        EXPECT_NEAR((chain.acceleration[k] - gamma).norm(), 0.0, kFiniteDifferenceTolerance);
      }
    }
    for (int i = 0; i < kActiveLegs; ++i) {
      EXPECT_NEAR(now.stroke_accel(i), (after.stroke_rate(i) - before.stroke_rate(i)) / (2 * kStep),
                  kFiniteDifferenceTolerance);
    }
  }
}

TEST(Velocities, JacobianIsTheDerivativeOfTheStrokes) {
  Random random(4);
  const Model model(random.parameters());
  Data data(model);
  const Vec3 q = random.pose(model);
  ASSERT_EQ(positions(model, data, q), Status::ok);
  ASSERT_EQ(velocities(model, data, Vec3::Zero()), Status::ok);
  const Mat3 jacobian = data.jacobian;
  for (int j = 0; j < 3; ++j) {
    Data shifted(model);
    const Vec3 dq = kStep * Vec3::Unit(j);
    ASSERT_EQ(positions(model, shifted, q + dq), Status::ok);
    const Vec3 plus = shifted.stroke;
    ASSERT_EQ(positions(model, shifted, q - dq), Status::ok);
    EXPECT_NEAR((jacobian.col(j) - (plus - shifted.stroke) / (2 * kStep)).norm(), 0.0, kFiniteDifferenceTolerance);
  }
}

}  // namespace
}  // namespace paradyn
