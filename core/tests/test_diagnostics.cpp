#include <cmath>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Motion;
using testing::Random;
using testing::evaluated;

TEST(Diagnostics, HomePoseAnglesAndCondition) {
  const Model model;
  const Data data = evaluated(model, Motion{Vec3(model.home_height(), 0, 0), Vec3::Zero(), Vec3::Zero()}, 0.0);
  Diagnostics d;
  diagnostics(model, data, d);
  EXPECT_NEAR(d.hooke_angle.norm(), 0.0, 1e-15);
  EXPECT_NEAR(d.platform_tilt, 0.0, 0.0);
  // At home each leg is at beta = 30 deg above the horizontal: 60 deg from the normal.
  for (int i = 0; i < kActiveLegs; ++i) EXPECT_NEAR(d.ball_angle(i), std::acos(-1.0) / 3.0, 1e-14);
}

TEST(Diagnostics, ConditionNumberIsTheRatioOfSingularValues) {
  Random random(9);
  for (int trial = 0; trial < 100; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model);
    const Data data = evaluated(model, Motion{q, Vec3::Zero(), Vec3::Zero()}, 0.0);
    Diagnostics d;
    diagnostics(model, data, d);
    const Vec3 sigma = Eigen::JacobiSVD<Mat3>(data.jacobian).singularValues();
    EXPECT_NEAR(d.jacobian_condition, sigma(0) / sigma(2), 1e-12 * d.jacobian_condition);
    const Vec3 normal = data.platform_rotation.col(2);
    EXPECT_NEAR(std::cos(d.platform_tilt), normal(2), 1e-14);
    EXPECT_NEAR(std::cos(d.platform_tilt), std::cos(q(1)) * std::cos(q(2)), 1e-14);
  }
}

}  // namespace
}  // namespace paradyn
