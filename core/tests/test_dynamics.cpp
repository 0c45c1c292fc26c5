// Inverse dynamics against identities on random members of every kind: the
// power balance, statics by the principle of virtual work, and the virtual
// velocities' definition.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::at_rest;
using testing::evaluated;
using testing::kind_name;
using testing::kKinds;
using testing::Random;

TEST(InverseDynamics, ActuatorPowerIsTheRateOfMechanicalEnergy) {
  Random random(5);
  constexpr double h = 1e-5;
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 20; ++trial) {
      const Model model(random.member(kind));
      const testing::Motion motion = testing::random_motion(random, model);
      const Data now = evaluated(model, motion, 0.0);
      const Data before = evaluated(model, motion, -h);
      const Data after = evaluated(model, motion, h);
      const auto energy = [&](const Data& d) { return kinetic_energy(model, d) + potential_energy(model, d); };
      // d/dt (T + V) from the energies alone, against the actuators' power.
      const double rate = (energy(after) - energy(before)) / (2 * h);
      const double power = now.power.sum();
      const double scale = now.force.cwiseAbs().maxCoeff() * now.stroke_rate.cwiseAbs().maxCoeff() + 1.0;
      EXPECT_NEAR(power, mechanical_power(model, now), 1e-12 * scale) << kind_name(kind);
      EXPECT_NEAR(power, rate, 1e-6 * scale) << kind_name(kind);
    }
  }
}

TEST(InverseDynamics, StaticsIsTheGradientOfThePotential) {
  // At rest, f . d(lambda) = dV for every displacement: J^T f = grad_q V.
  Random random(6);
  constexpr double h = 1e-6;
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      const Model model(random.member(kind));
      const int k = model.coordinates();
      const VecX q = random.pose(model);
      const Data rest = evaluated(model, at_rest(q), 0.0);
      VecX gradient(k);
      for (int j = 0; j < k; ++j) {
        const VecX dq = h * VecX::Unit(k, j);
        const Data plus = evaluated(model, at_rest(q + dq), 0.0);
        const Data minus = evaluated(model, at_rest(q - dq), 0.0);
        gradient(j) = (potential_energy(model, plus) - potential_energy(model, minus)) / (2 * h);
      }
      const VecX f = rest.jacobian.transpose().lu().solve(gradient);
      EXPECT_NEAR((rest.force - f).norm(), 0.0, 1e-6 * (1.0 + f.norm())) << kind_name(kind);
    }
  }
}

TEST(InverseDynamics, WeightlessRobotAtRestNeedsNoForce) {
  Random random(8);
  for (const auto kind : kKinds) {
    Mechanism m = random.member(kind);
    m.gravity = 0.0;
    const Model model(m);
    const Data data = evaluated(model, at_rest(random.pose(model)), 0.0);
    EXPECT_LT(data.force.norm(), 1e-13) << kind_name(kind);
  }
}

TEST(VirtualVelocities, UnitRateOfOneActuatorOnly) {
  Random random(7);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    Data data = evaluated(model, testing::random_motion(random, model), 0.0);
    virtual_velocities(model, data);
    for (int j = 0; j < model.legs(); ++j) {
      for (int i = 0; i < model.legs(); ++i) {
        const int actuated = model.leg(i).layout.actuated;
        EXPECT_NEAR(data.virtual_rates[i](actuated, j), i == j ? 1.0 : 0.0, 1e-12) << kind_name(kind);
      }
    }
  }
}

}  // namespace
}  // namespace paradyn
