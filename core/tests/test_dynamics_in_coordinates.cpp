// The equations of motion in q on random members of every kind: M against
// the kinetic energy and against the virtual powers' inverse dynamics (two
// independent routes), h at rest against the gradient of the potential, and
// forward dynamics as the inverse of the inverse dynamics.
#include <cmath>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::at_rest;
using testing::evaluated;
using testing::kind_name;
using testing::kKinds;
using testing::Random;

TEST(MassMatrix, IsTheKineticEnergysQuadraticForm) {
  Random random(21);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      const Model model(random.member(kind));
      const testing::Motion motion = testing::random_motion(random, model);
      Data data = evaluated(model, motion, 0.0);
      mass_matrix(model, data);
      const MatX& M = data.mass_matrix;
      const double energy = kinetic_energy(model, data);  // from every body's velocities
      EXPECT_NEAR(0.5 * motion.qd0.dot(M * motion.qd0), energy, 1e-12 * (1.0 + energy)) << kind_name(kind);
      EXPECT_EQ((M - M.transpose()).norm(), 0.0);
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatX>(M).eigenvalues().minCoeff(), 0.0) << kind_name(kind);
    }
  }
}

TEST(MassMatrix, IsTheInverseDynamicsOfUnitAccelerationsAtRest) {
  // tau(q, 0, e_j) - tau(q, 0, 0) by the virtual powers' recursion (eq. 20-21).
  Random random(22);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const int k = model.coordinates();
    const VecX q = random.pose(model);
    Data data = evaluated(model, at_rest(q), 0.0);
    const VecX weight = data.generalized_force;
    mass_matrix(model, data);
    const MatX M = data.mass_matrix;
    for (int j = 0; j < k; ++j) {
      const Data unit = evaluated(model, {q, VecX::Zero(k), VecX::Unit(k, j)}, 0.0);
      EXPECT_NEAR((unit.generalized_force - weight - M.col(j)).norm(), 0.0, 1e-11 * (1.0 + M.norm()))
          << kind_name(kind) << " column " << j;
    }
  }
}

TEST(BiasForce, AtRestIsTheGradientOfThePotential) {
  Random random(23);
  constexpr double h = 1e-6;
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const int k = model.coordinates();
    const VecX q = random.pose(model);
    Data data(model);
    ASSERT_EQ(positions(model, data, q), Status::ok);
    ASSERT_EQ(velocities(model, data, VecX::Zero(k)), Status::ok);
    bias_force(model, data);
    const VecX bias = data.bias_force;
    for (int j = 0; j < k; ++j) {
      const VecX dq = h * VecX::Unit(k, j);
      const Data plus = evaluated(model, at_rest(q + dq), 0.0);
      const Data minus = evaluated(model, at_rest(q - dq), 0.0);
      const double gradient = (potential_energy(model, plus) - potential_energy(model, minus)) / (2 * h);
      EXPECT_NEAR(bias(j), gradient, 1e-6 * (1.0 + std::abs(gradient))) << kind_name(kind);
    }
  }
}

TEST(ForwardDynamics, InvertsTheInverseDynamics) {
  Random random(24);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 20; ++trial) {
      const Model model(random.member(kind));
      const testing::Motion motion = testing::random_motion(random, model);
      const Data inverse = evaluated(model, motion, 0.0);
      Data data(model);
      VecX qdd;
      ASSERT_EQ(forward_dynamics(model, data, motion.q0, motion.qd0, inverse.force, qdd), Status::ok);
      EXPECT_NEAR((qdd - motion.qdd0).norm(), 0.0, 1e-10 * (1.0 + motion.qdd0.norm())) << kind_name(kind);
    }
  }
}

TEST(ForwardDynamics, RefusesBadInputsAndSingularPoses) {
  const Model model;
  Data data(model);
  VecX qdd;
  const Vec3 q = model.home(), rest = Vec3::Zero();
  EXPECT_EQ(forward_dynamics(model, data, q, rest, Vec3(NAN, 0, 0), qdd), Status::non_finite_input);
  EXPECT_EQ(forward_dynamics(model, data, q, rest, VecX::Zero(2), qdd), Status::wrong_size);
  EXPECT_EQ(forward_dynamics(model, data, Vec3(0.0, 0.0, 0.0), rest, rest, qdd), Status::singular_hooke_joint);
  // Weightless and massless but for the platform: its six coordinates all move mass.
  Mechanism m = Random(25).member(testing::Kind::gough_stewart);
  for (auto& leg : m.legs) {
    for (AxialBodyParameters* body : {&leg.cylinder, &leg.piston}) *body = AxialBodyParameters();
  }
  const Model light(m);
  Data light_data(light);
  EXPECT_EQ(forward_dynamics(light, light_data, light.home(), VecX::Zero(6), VecX::Zero(6), qdd), Status::ok);
  m.platform.mass = 0.0;
  m.platform.inertia = Mat3::Zero();
  const Model massless(m);
  Data massless_data(massless);
  EXPECT_EQ(forward_dynamics(massless, massless_data, massless.home(), VecX::Zero(6), VecX::Zero(6), qdd),
            Status::singular_mass_matrix);
}

}  // namespace
}  // namespace paradyn
