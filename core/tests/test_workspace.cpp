// Pose measures of the workspace maps: limits, singularity measures, and the
// static payload against the inverse dynamics with the payload's mass added.
#include <cmath>

#include <gtest/gtest.h>

#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Random;

PoseMeasures measured(const Model& model, const Vec3& q, const JointLimits& limits, bool statics = true,
                      double force_max = kDefaultForceMax) {
  Data data(model);
  PoseMeasures out;
  if (measure_pose(model, data, q, limits, statics, force_max, out) != Status::ok) throw std::runtime_error("pose");
  return out;
}

TEST(Workspace, DefaultLimits) {
  const Model model;
  const JointLimits limits = JointLimits::defaults(model);
  const double pi = std::acos(-1.0);
  EXPECT_DOUBLE_EQ(limits.stroke_min, -0.75);  // half of l3 + l5 = 1.5 m
  EXPECT_DOUBLE_EQ(limits.stroke_max, 0.75);
  EXPECT_DOUBLE_EQ(limits.hooke_angle_max, pi / 4.0);
  EXPECT_DOUBLE_EQ(limits.ball_angle_max, pi / 2.0);
  EXPECT_EQ(limits.platform_tilt_max, INFINITY);
  EXPECT_TRUE(measured(model, Vec3(model.home_height(), 0, 0), limits).within_limits);
}

TEST(Workspace, EachLimitExcludesThePosesBeyondIt) {
  const Model model;
  const Vec3 q(0.9, 0.2, -0.1);
  const PoseMeasures free = measured(model, q, JointLimits());
  ASSERT_TRUE(free.within_limits);
  Data data(model);
  ASSERT_EQ(positions(model, data, q), Status::ok);
  const auto check = [&](auto set, double at_limit) {
    JointLimits limits;
    set(limits, at_limit);
    EXPECT_TRUE(measured(model, q, limits).within_limits);  // a bound is inclusive
    set(limits, at_limit * (1 - 1e-9) - 1e-12);
    EXPECT_FALSE(measured(model, q, limits).within_limits);
  };
  check([](JointLimits& l, double v) { l.stroke_max = v; }, data.stroke.maxCoeff());
  check([](JointLimits& l, double v) { l.hooke_angle_max = v; }, free.diagnostics.hooke_angle.maxCoeff());
  check([](JointLimits& l, double v) { l.ball_angle_max = v; }, free.diagnostics.ball_angle.maxCoeff());
  check([](JointLimits& l, double v) { l.platform_tilt_max = v; }, free.diagnostics.platform_tilt);
  JointLimits low;
  low.stroke_min = data.stroke.minCoeff() + 1e-9;
  EXPECT_FALSE(measured(model, q, low).within_limits);
}

TEST(Workspace, HookeSineIsTheNormalisedDeterminantOfTheLegSystem) {
  Random random(31);
  for (int trial = 0; trial < 50; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model);
    Data data(model);
    PoseMeasures out;
    ASSERT_EQ(measure_pose(model, data, q, JointLimits(), false, kDefaultForceMax, out), Status::ok);
    for (int i = 0; i < kActiveLegs; ++i) {
      const Chain& c = data.leg[i];
      const Vec3 d = data.ball_joint[i] - c.origin[0];
      Mat3 system;  // eq. (14)
      system << c.axis[0].cross(d), c.axis[1].cross(d), c.axis[2];
      EXPECT_NEAR(out.hooke_sine(i), system.determinant() / d.squaredNorm(), 1e-13);
    }
    EXPECT_NEAR(out.jacobian_determinant, data.jacobian.determinant(), 1e-15);
    EXPECT_TRUE(std::isnan(out.payload));  // no statics asked for
  }
}

TEST(Workspace, SingularPosesAreMeasuredNotRejected) {
  const Model model;
  const PoseMeasures out = measured(model, testing::singular_pose(model), JointLimits::defaults(model));
  EXPECT_EQ(out.diagnostics.jacobian_condition, INFINITY);
  EXPECT_NEAR(out.jacobian_determinant, 0.0, 1e-14);
  EXPECT_EQ(out.payload, 0.0);
}

// A point mass m at G is the platform with mass m4 + m and its centre of mass
// moved towards G: the inverse dynamics at rest with it must equal
// static_force + m g payload_gain.
TEST(Workspace, PayloadForcesAreExactlyLinearInTheLoad) {
  Random random(32);
  for (int trial = 0; trial < 100; ++trial) {
    Parameters p = random.parameters();
    const Model model(p);
    const Vec3 q = random.pose(model);
    const PoseMeasures out = measured(model, q, JointLimits());
    const double load_mass = random.uniform(0.5, 20.0);
    p.platform_com = p.platform_com * p.platform_mass / (p.platform_mass + load_mass);
    p.platform_mass += load_mass;
    const Model loaded(p);
    Data data(loaded);
    ASSERT_EQ(evaluate(loaded, data, q, Vec3::Zero(), Vec3::Zero()), Status::ok);
    const Vec3 predicted = out.static_force + load_mass * p.gravity * out.payload_gain;
    EXPECT_NEAR((data.force - predicted).norm(), 0.0, 1e-10 * data.force.norm()) << "trial " << trial;
  }
}

TEST(Workspace, PayloadCapacityPutsOneActuatorAtItsForceLimit) {
  Random random(33);
  for (int trial = 0; trial < 100; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model);
    const double force_max = random.uniform(200.0, 2000.0);
    const PoseMeasures out = measured(model, q, JointLimits(), true, force_max);
    if (out.static_force.cwiseAbs().maxCoeff() > force_max) {
      EXPECT_EQ(out.payload, 0.0);
      continue;
    }
    ASSERT_GT(out.payload, 0.0);
    const Vec3 at_capacity = out.static_force + out.payload * out.payload_gain;
    EXPECT_NEAR(at_capacity.cwiseAbs().maxCoeff(), force_max, 1e-9 * force_max);
    // Every load up to the capacity is held.
    for (double fraction : {0.25, 0.5, 0.75}) {
      const Vec3 f = out.static_force + fraction * out.payload * out.payload_gain;
      EXPECT_LE(f.cwiseAbs().maxCoeff(), force_max * (1 + 1e-12));
    }
  }
  // The paper's robot at home: three equal legs share the load.
  const Model model;
  const PoseMeasures home = measured(model, Vec3(model.home_height(), 0, 0), JointLimits());
  EXPECT_NEAR(home.payload_gain(0), home.payload_gain(1), 1e-12);
  EXPECT_NEAR(home.payload, (kDefaultForceMax - home.static_force(0)) / home.payload_gain(0), 1e-9);
}

TEST(Workspace, RobotTooHeavyForItsActuatorsHoldsNothing) {
  const Model model;
  const PoseMeasures out = measured(model, Vec3(model.home_height(), 0, 0), JointLimits(), true, 10.0);
  EXPECT_GT(out.static_force.minCoeff(), 10.0);
  EXPECT_EQ(out.payload, 0.0);
}

}  // namespace
}  // namespace paradyn
