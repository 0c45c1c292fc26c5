// Control and integration: RK4's order, the energy of an unforced run, the
// computed-torque law's exact error dynamics, the stroke PD's gains.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::Random;

double energy(const Model& model, const VecX& q, const VecX& qd) {
  Data data(model);
  positions(model, data, q);
  velocities(model, data, qd);
  return kinetic_energy(model, data) + potential_energy(model, data);
}

// The state after `time` of a free, frictionless run with steps of dt.
std::pair<VecX, VecX> free_run(const Model& model, const VecX& q0, const VecX& qd0, double time, double dt) {
  Data data(model);
  VecX q = q0, qd = qd0;
  const VecX none = VecX::Zero(model.legs());
  for (int s = 0; s < std::lround(time / dt); ++s) {
    if (rk4_step(model, data, q, qd, none, dt) != Status::ok) throw std::runtime_error("rk4");
  }
  return {q, qd};
}

TEST(Rk4, IsFourthOrderAndConservesEnergy) {
  // Unforced, the robot moves under gravity alone. Halving the step divides
  // the error 16-fold (against a run with steps 8 times finer), and T + V
  // stays constant.
  Random random(31);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const VecX q0 = random.pose(model);
    const VecX qd0 = random.rates(model);
    const double time = 0.2;
    const auto exact = free_run(model, q0, qd0, time, 1.25e-3);
    const auto coarse = free_run(model, q0, qd0, time, 1e-2);
    const auto fine = free_run(model, q0, qd0, time, 5e-3);
    const double coarse_error = (coarse.first - exact.first).norm();
    const double fine_error = (fine.first - exact.first).norm();
    EXPECT_NEAR(std::log2(coarse_error / fine_error), 4.0, 0.5) << kind_name(kind);
    const double scale = 1.0 + std::abs(energy(model, q0, qd0));
    EXPECT_LT(std::abs(energy(model, fine.first, fine.second) - energy(model, q0, qd0)), 1e-6 * scale);
  }
}

TEST(ComputedTorque, GivesTheErrorDynamicsOfItsGains) {
  // With the plant's model the closed loop is e'' + 2 w e' + w^2 e = 0
  // (zeta = 1): from e(0) = e0, e'(0) = 0, e(t) = e0 (1 + w t) exp(-w t).
  Random random(32);
  const ControlGains gains{15.0, 1.0};
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const int k = model.coordinates();
    const ComputedTorque controller(model, gains);
    const VecX reference = random.pose(model);
    const VecX e0 = 0.1 * (random.pose(model) - model.home());
    VecX q = reference - e0, qd = VecX::Zero(k), f(k);
    Data plant(model), scratch(model);
    const double dt = 1e-4, time = 0.2;
    const VecX rest = VecX::Zero(k);
    for (int s = 0; s < std::lround(time / dt); ++s) {
      // The law holds f over each step: the continuous error dynamics up to O(dt).
      ASSERT_EQ(controller.force(scratch, q, qd, reference, rest, rest, f), Status::ok);
      ASSERT_EQ(rk4_step(model, plant, q, qd, f, dt), Status::ok);
    }
    const double w = gains.bandwidth;
    const VecX expected = e0 * (1.0 + w * time) * std::exp(-w * time);
    EXPECT_NEAR(((reference - q) - expected).norm(), 0.0, 2e-3 * e0.norm()) << kind_name(kind);
  }
}

TEST(StrokePD, GainsAreTheEffectiveMassesTimesTheBandwidth) {
  Random random(33);
  const ControlGains gains{10.0, 0.7};
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const StrokePD pd(model, gains);
    // The effective mass of leg i: moved alone at a unit stroke acceleration
    // (the others held), the force it needs, less the weight's, from the
    // inverse dynamics at rest.
    const int k = model.coordinates();
    Data data(model);
    positions(model, data, model.home());
    velocities(model, data, VecX::Zero(k));
    const MatX inverse = data.jacobian_inverse;
    for (int i = 0; i < k; ++i) {
      const VecX unit = inverse.col(i);  // qdd of a unit stroke acceleration of leg i alone
      const Data moved = testing::evaluated(model, {model.home(), VecX::Zero(k), unit}, 0.0);
      const Data still = testing::evaluated(model, testing::at_rest(model.home()), 0.0);
      const double mass = moved.force(i) - still.force(i);
      EXPECT_NEAR(pd.stiffness()(i), 100.0 * mass, 1e-9 * std::abs(100.0 * mass)) << kind_name(kind);
      EXPECT_NEAR(pd.damping()(i), 2.0 * 0.7 * 10.0 * mass, 1e-9 * std::abs(14.0 * mass));
      EXPECT_GT(mass, 0.0);
    }
  }
}

TEST(Control, BadGainsNameTheGain) {
  const Model model;
  try {
    ComputedTorque(model, ControlGains{-1.0, 1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bandwidth must be positive (got -1)");
  }
}

}  // namespace
}  // namespace paradyn
