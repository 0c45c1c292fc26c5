// Inverse dynamics against identities: the power balance, statics by the
// principle of virtual work, and the virtual velocities' definition.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Motion;
using testing::Random;
using testing::evaluated;

TEST(InverseDynamics, ActuatorPowerIsTheRateOfMechanicalEnergy) {
  Random random(5);
  constexpr double h = 1e-5;
  for (int trial = 0; trial < 100; ++trial) {
    const Model model(random.parameters());
    const Motion motion{random.pose(model), random.rates(), random.rates()};
    const Data now = evaluated(model, motion, 0.0);
    const Data before = evaluated(model, motion, -h);
    const Data after = evaluated(model, motion, h);
    const auto energy = [&](const Data& d) { return kinetic_energy(d) + potential_energy(model, d); };
    const double rate = (energy(after) - energy(before)) / (2 * h);
    const double power = now.power.sum();
    const double scale = now.force.cwiseAbs().maxCoeff() * now.stroke_rate.cwiseAbs().maxCoeff() + 1.0;
    EXPECT_NEAR(power, mechanical_power(model, now), 1e-12 * scale);
    EXPECT_NEAR(power, rate, 1e-6 * scale);
  }
}

TEST(InverseDynamics, StaticsIsTheGradientOfThePotential) {
  // At rest, f . d(lambda) = dV for every displacement: J^T f = grad_q V.
  Random random(6);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Model model(random.parameters());
    const Vec3 q = random.pose(model);
    const Data rest = evaluated(model, Motion{q, Vec3::Zero(), Vec3::Zero()}, 0.0);
    Vec3 gradient;
    for (int j = 0; j < 3; ++j) {
      const Vec3 dq = h * Vec3::Unit(j);
      const Data plus = evaluated(model, Motion{q + dq, Vec3::Zero(), Vec3::Zero()}, 0.0);
      const Data minus = evaluated(model, Motion{q - dq, Vec3::Zero(), Vec3::Zero()}, 0.0);
      gradient(j) = (potential_energy(model, plus) - potential_energy(model, minus)) / (2 * h);
    }
    const Vec3 f = rest.jacobian.transpose().lu().solve(gradient);
    EXPECT_NEAR((rest.force - f).norm(), 0.0, 1e-6 * (1.0 + f.norm()));
  }
}

TEST(InverseDynamics, WeightlessRobotAtRestNeedsNoForce) {
  Parameters p;
  p.gravity = 0.0;
  const Model model(p);
  const Data data = evaluated(model, Motion{Vec3(0.8, 0.1, -0.2), Vec3::Zero(), Vec3::Zero()}, 0.0);
  EXPECT_LT(data.force.norm(), 1e-14);
}

TEST(VirtualVelocities, UnitRateOfOneActuatorOnly) {
  Random random(7);
  const Model model(random.parameters());
  const Data data = evaluated(model, Motion{random.pose(model), random.rates(), random.rates()}, 0.0);
  for (int j = 0; j < kActiveLegs; ++j) {
    for (int i = 0; i < kActiveLegs; ++i) {
      EXPECT_NEAR(data.virtual_rates[i](2, j), i == j ? 1.0 : 0.0, 1e-13);  // v32 of leg i
    }
  }
  EXPECT_NEAR((data.virtual_rates[kLegD] - data.jacobian_inverse).norm(), 0.0, 0.0);
}

}  // namespace
}  // namespace paradyn
