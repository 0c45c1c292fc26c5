// Newton-Euler reactions: the same actuator forces as the virtual powers, every
// body in equilibrium, and no reaction moment along a free joint axis.
#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Motion;
using testing::Random;
using testing::evaluated;

TEST(NewtonEuler, AgreesWithVirtualPowersAndBalancesEveryBody) {
  Random random(8);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model(random.parameters());
    Data data = evaluated(model, Motion{random.pose(model), random.rates(), random.rates()}, 0.0);
    Reactions reactions;
    ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
    const double scale = data.force.cwiseAbs().maxCoeff();
    EXPECT_LT((reactions.actuator_force - data.force).cwiseAbs().maxCoeff(), 1e-10 * scale);
    EXPECT_LT(newton_euler_residual(model, data, reactions), 1e-12 * scale);

    const Chain& d = data.leg[kLegD];
    EXPECT_NEAR(reactions.passive_prismatic_force(2), 0.0, 1e-12 * scale);
    EXPECT_NEAR(reactions.platform_hooke_moment.dot(d.axis[1]), 0.0, 1e-12 * scale);
    EXPECT_NEAR(reactions.platform_hooke_moment.dot(d.axis[2]), 0.0, 1e-12 * scale);
    for (int i = 0; i < kActiveLegs; ++i) {
      EXPECT_NEAR(reactions.hooke_moment[i].dot(data.leg[i].axis[0]), 0.0, 1e-12 * scale);
      EXPECT_NEAR(reactions.hooke_moment[i].dot(data.leg[i].axis[1]), 0.0, 1e-12 * scale);
    }
  }
}

TEST(NewtonEuler, ResidualDetectsAWrongReaction) {
  const Model model;
  Data data = evaluated(model, Motion{Vec3(0.8, 0.1, 0.1), Vec3(0.1, 0.2, 0.3), Vec3(1, 1, 1)}, 0.0);
  Reactions reactions;
  ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
  reactions.hooke_force[1](0) += 1e-6;
  EXPECT_NEAR(newton_euler_residual(model, data, reactions), 1e-6, 1e-9);
}

TEST(NewtonEuler, StaticBallForcesCarryThePlatform) {
  // At rest the pistons and link 1 hold the platform's weight: the vertical
  // ball forces and the Hooke joint's vertical force sum to m4 g.
  const Model model;
  Data data = evaluated(model, Motion{Vec3(0.8, 0.2, -0.1), Vec3::Zero(), Vec3::Zero()}, 0.0);
  Reactions reactions;
  ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
  double vertical = reactions.platform_hooke_force(2);
  for (const Vec3& b : reactions.ball_force) vertical += b(2);
  EXPECT_NEAR(vertical, model.platform_mass() * model.gravity(), 1e-12);
}

}  // namespace
}  // namespace paradyn
