// Newton-Euler reactions on random members of every kind: the same actuator
// forces as the virtual powers (which never solve for a reaction), the whole
// robot's weight carried by the base, and a residual that sees a wrong
// reaction. The reactions themselves are checked against Pinocchio in
// tests/test_against_pinocchio.py.
#include <gtest/gtest.h>

#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::at_rest;
using testing::evaluated;
using testing::kind_name;
using testing::kKinds;
using testing::Random;

TEST(NewtonEuler, AgreesWithVirtualPowers) {
  Random random(8);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 40; ++trial) {
      const Model model(random.member(kind));
      const Data data = evaluated(model, testing::random_motion(random, model), 0.0);
      Reactions reactions;
      ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
      const double scale = data.force.cwiseAbs().maxCoeff();
      EXPECT_LT((reactions.actuator_force - data.force).cwiseAbs().maxCoeff(), 1e-10 * scale) << kind_name(kind);
      EXPECT_LT(newton_euler_residual(model, data, reactions), 1e-11 * scale) << kind_name(kind);
    }
  }
}

// Every mass of the member, from its parameters as given.
double total_mass(const Mechanism& m) {
  double mass = m.platform.mass;
  for (const auto& joint : m.chain) mass += joint.mass;
  for (const auto& leg : m.legs) {
    // Each kind sets its own bodies; the others' are zero.
    mass += leg.cylinder.mass + leg.piston.mass + leg.slider_mass + leg.rod.mass + (leg.crank ? leg.crank->mass : 0.0);
  }
  return mass;
}

TEST(NewtonEuler, AtRestTheBaseCarriesTheWeight) {
  Random random(9);
  for (const auto kind : kKinds) {
    const Mechanism mechanism = random.member(kind);
    const Model model(mechanism);
    const Data data = evaluated(model, at_rest(random.pose(model)), 0.0);
    Reactions reactions;
    ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
    Vec3 base = reactions.chain_joint_force[0];
    for (int i = 0; i < model.legs(); ++i) base += reactions.leg_joint_force[i][0];
    const double weight = total_mass(mechanism) * model.gravity();
    EXPECT_NEAR((base - weight * Vec3::UnitZ()).norm(), 0.0, 1e-12 * weight) << kind_name(kind);
  }
}

TEST(NewtonEuler, ResidualDetectsAWrongReaction) {
  const Model model;
  const Data data = evaluated(model, {Vec3(0.8, 0.1, 0.1), Vec3(0.1, 0.2, 0.3), Vec3(1, 1, 1)}, 0.0);
  Reactions reactions;
  ASSERT_EQ(newton_euler(model, data, reactions), Status::ok);
  reactions.leg_joint_force[1][1](0) += 1e-6;
  EXPECT_NEAR(newton_euler_residual(model, data, reactions), 1e-6, 1e-9);
}

TEST(NewtonEuler, RefusesASingularPose) {
  const Model model;
  Data data(model);
  const Status status = evaluate(model, data, testing::singular_pose(model), Vec3::Zero(), Vec3::Zero());
  ASSERT_EQ(status, Status::singular_jacobian);
  Reactions reactions;
  EXPECT_EQ(newton_euler(model, data, reactions), status);
}

}  // namespace
}  // namespace paradyn
