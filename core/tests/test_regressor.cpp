// The regressor against the inverse dynamics it must reproduce, on random
// members of every kind with friction: Y pi = f for the model's own pi, and
// for the pi of the same geometry with other mass properties, as many as
// there are parameters and more, so that every column of Y is checked.
#include <algorithm>
#include <cmath>
#include <utility>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::Random;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void add_friction(Random& random, Mechanism& m) {
  for (LegParameters& leg : m.legs) leg.friction = {random.uniform(0.0, 200.0), random.uniform(0.0, 50.0), 1e-3};
}

AxialBodyParameters random_axial(Random& random, double length) {
  const double transverse = random.uniform(0.01, 0.2);
  return {random.uniform(0.2, 4.0), random.uniform(-0.2, 1.0) * length, transverse,
          random.uniform(0.0, 2.0) * transverse, length};
}

// The same geometry with other mass properties and friction everywhere the
// mechanism has a body that pi holds: the platform, the chain's massive
// bodies, every leg's.
Mechanism other_masses(Random& random, Mechanism m) {
  m.platform.mass = random.uniform(1.0, 20.0);
  m.platform.com = random.vector(-0.2, 0.2);
  m.platform.inertia = random.inertia(0.5);
  for (ChainJointParameters& joint : m.chain) {
    if (joint.mass == 0.0 && joint.inertia.isZero(0.0)) continue;
    joint.mass = random.uniform(0.5, 5.0);
    joint.com = joint.point.value_or(Vec3::Zero()) + random.vector(-0.2, 0.2);
    joint.inertia = random.inertia(0.1);
  }
  for (LegParameters& leg : m.legs) {
    const double length = leg.cylinder.length.value_or(0.5);
    leg.cylinder = random_axial(random, length);
    leg.piston = random_axial(random, leg.piston.length.value_or(length));
    leg.rod = random_axial(random, 0.4);
    leg.rod.length.reset();
    leg.slider_mass = random.uniform(0.5, 5.0);
    if (leg.crank) {
      leg.crank->mass = random.uniform(0.2, 3.0);
      leg.crank->com = leg.base + random.vector(-0.2, 0.2);
      leg.crank->inertia = random.inertia(0.02);
    }
  }
  add_friction(random, m);
  return m;
}

RowMatrix regressor_at(const Model& model, const testing::Motion& motion) {
  Data data = testing::evaluated(model, motion, 0.0);
  virtual_velocities(model, data);
  RowMatrix y(model.legs(), model.parameter_count());
  regressor(model, data, y);
  return y;
}

// |Y pi - f| against the force scale: the largest term of Y pi or of f.
double relative_error(const RowMatrix& y, const Eigen::VectorXd& pi, const VecX& force) {
  const double terms = (y.cwiseAbs() * pi.cwiseAbs().asDiagonal()).maxCoeff();
  const double scale = std::max(terms, force.cwiseAbs().maxCoeff());
  return (y * pi - Eigen::VectorXd(force)).cwiseAbs().maxCoeff() / scale;
}

TEST(Regressor, TimesTheModelsParametersIsItsForce) {
  Random random(41);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      Mechanism m = random.member(kind);
      add_friction(random, m);
      const Model model(m);
      const testing::Motion motion = testing::random_motion(random, model);
      const RowMatrix y = regressor_at(model, motion);
      const Data data = testing::evaluated(model, motion, 0.0);
      EXPECT_LT(relative_error(y, model.inertial_parameters(), data.force), 1e-12) << kind_name(kind);
    }
  }
}

TEST(Regressor, EveryColumnByOtherMassProperties) {
  Random random(42);
  for (const auto kind : kKinds) {
    const Mechanism geometry = random.member(kind);
    const Model model(geometry);
    const testing::Motion motion = testing::random_motion(random, model);
    const RowMatrix y = regressor_at(model, motion);
    // As many other pi as parameters and a few more: spanning them, the
    // forces they give determine every column.
    Eigen::MatrixXd pis(model.parameter_count(), model.parameter_count() + 5);
    for (Eigen::Index s = 0; s < pis.cols(); ++s) {
      const Model other(other_masses(random, geometry));
      ASSERT_EQ(other.parameter_names(), model.parameter_names()) << kind_name(kind);
      pis.col(s) = other.inertial_parameters();
      const Data data = testing::evaluated(other, motion, 0.0);
      EXPECT_LT(relative_error(y, other.inertial_parameters(), data.force), 1e-12) << kind_name(kind) << " " << s;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(pis);
    lu.setThreshold(1e-9);
    EXPECT_EQ(lu.rank(), model.parameter_count()) << kind_name(kind);
  }
}

// The same geometry without any mass.
Mechanism massless(Mechanism m) {
  m.platform.mass = 0.0;
  m.platform.inertia = Mat3::Zero();
  for (ChainJointParameters& joint : m.chain) {
    joint.mass = 0.0;
    joint.inertia = Mat3::Zero();
  }
  for (LegParameters& leg : m.legs) {
    for (AxialBodyParameters* body : {&leg.cylinder, &leg.piston, &leg.rod}) {
      body->mass = 0.0;
      body->inertia_transverse = 0.0;
      body->inertia_axial = 0.0;
    }
    leg.slider_mass = 0.0;
    if (leg.crank) *leg.crank = RigidBodyParameters{};
  }
  return m;
}

// The mass properties are the Model's: a workspace made for one model of a
// geometry serves another of other masses, bodies with mass where it had
// none and none where it had some, as a workspace made for it would.
TEST(Regressor, MassPropertiesAreTheModelsNotTheWorkspaces) {
  Random random(46);
  for (const auto kind : kKinds) {
    const Mechanism geometry = random.member(kind);
    const Model none(massless(geometry));
    const Model some(other_masses(random, geometry));
    const testing::Motion motion = testing::random_motion(random, some);
    for (const auto& [made_for, used_for] : {std::pair{&none, &some}, std::pair{&some, &none}}) {
      Data shared(*made_for);
      ASSERT_EQ(evaluate(*made_for, shared, motion.q0, motion.qd0, motion.qdd0), Status::ok);
      ASSERT_EQ(evaluate(*used_for, shared, motion.q0, motion.qd0, motion.qdd0), Status::ok);
      const Data own = testing::evaluated(*used_for, motion, 0.0);
      EXPECT_EQ(shared.force, own.force) << kind_name(kind);
      EXPECT_EQ(kinetic_energy(*used_for, shared), kinetic_energy(*used_for, own)) << kind_name(kind);
      Data own_copy = own;
      mass_matrix(*used_for, shared);
      mass_matrix(*used_for, own_copy);
      EXPECT_EQ(shared.mass_matrix, own_copy.mass_matrix) << kind_name(kind);
      Reactions from_shared, from_own;
      ASSERT_EQ(newton_euler(*used_for, shared, from_shared), Status::ok);
      ASSERT_EQ(newton_euler(*used_for, own, from_own), Status::ok);
      for (int i = 0; i < used_for->legs(); ++i) EXPECT_EQ(from_shared.ball_force[i], from_own.ball_force[i]);
    }
    // And the masses matter: the two models' forces differ.
    EXPECT_GT((testing::evaluated(some, motion, 0.0).force - testing::evaluated(none, motion, 0.0).force)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-3)
        << kind_name(kind);
  }
}

TEST(Regressor, ParametersInTheConfigsTerms) {
  // A UPS piston's first moment is measured from its ball joint, as the
  // config's piston.com; its transverse inertia is about that point.
  Mechanism m = testing::one_leg_on_z(Vec3(0.3, 0.0, 0.0), Vec3(0.1, 0.0, 0.0), Vec3::UnitY());
  m.legs[0].piston = {2.0, 0.25, 0.1, 0.05, 0.6};
  m.legs[0].friction = {30.0, 5.0, 1e-3};
  const Model model(m);
  const auto value = [&](const std::string& name) {
    const auto& names = model.parameter_names();
    const auto at = std::find(names.begin(), names.end(), name);
    EXPECT_NE(at, names.end()) << name;
    return model.inertial_parameters()(at - names.begin());
  };
  EXPECT_DOUBLE_EQ(value("leg.A.piston.m"), 2.0);
  EXPECT_DOUBLE_EQ(value("leg.A.piston.mc"), 0.5);
  EXPECT_DOUBLE_EQ(value("leg.A.piston.I_transverse"), 0.1 + 2.0 * 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(value("leg.A.piston.I_axial"), 0.05);
  EXPECT_DOUBLE_EQ(value("leg.A.friction.viscous"), 30.0);
  EXPECT_DOUBLE_EQ(value("leg.A.friction.coulomb"), 5.0);
  EXPECT_DOUBLE_EQ(value("platform.m"), 0.0);
  // A massless chain body holds no parameter.
  EXPECT_EQ(model.parameter_count(), 10 + 2 * 4 + 2);
}

TEST(Friction, AddsToTheForceAndTakesPower) {
  Random random(43);
  for (const auto kind : kKinds) {
    Mechanism m = random.member(kind);
    const Model rigid(m);
    add_friction(random, m);
    const Model model(m);
    const testing::Motion motion = testing::random_motion(random, model);
    const Data without = testing::evaluated(rigid, motion, 0.0);
    const Data with = testing::evaluated(model, motion, 0.0);
    for (int i = 0; i < model.legs(); ++i) {
      const FrictionParameters& f = m.legs[i].friction;
      const double rate = with.stroke_rate(i);
      const double expected = f.viscous * rate + f.coulomb * (rate > 0 ? 1.0 : rate < 0 ? -1.0 : 0.0);
      EXPECT_NEAR(with.force(i) - without.force(i), expected, 1e-9 * (1.0 + std::abs(with.force(i))));
      EXPECT_EQ(with.friction(i), expected);
    }
    // The bodies' power is the actuators' less the friction's.
    const double friction_power = with.friction.dot(with.stroke_rate);
    const double scale = with.power.cwiseAbs().sum() + 1.0;
    EXPECT_NEAR(with.power.sum() - friction_power, mechanical_power(model, with), 1e-11 * scale) << kind_name(kind);
  }
}

TEST(Friction, ForwardDynamicsTakesItSmoothed) {
  Random random(44);
  for (const auto kind : kKinds) {
    Mechanism m = random.member(kind);
    add_friction(random, m);
    for (LegParameters& leg : m.legs) leg.friction.velocity_scale = 0.05;
    const Model model(m);
    const testing::Motion motion = testing::random_motion(random, model);
    Data data = testing::evaluated(model, motion, 0.0);
    // The inverse model's forces, their friction's sign replaced by tanh,
    // drive the motion it was given.
    VecX force = data.force;
    for (int i = 0; i < model.legs(); ++i) {
      const FrictionParameters& f = m.legs[i].friction;
      force(i) += f.coulomb * (std::tanh(data.stroke_rate(i) / f.velocity_scale) - friction_sign(data.stroke_rate(i)));
    }
    VecX qdd;
    ASSERT_EQ(forward_dynamics(model, data, motion.q0, motion.qd0, force, qdd), Status::ok);
    EXPECT_LT((qdd - motion.qdd0).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + motion.qdd0.cwiseAbs().maxCoeff()))
        << kind_name(kind);
  }
}

TEST(Friction, ZeroByDefaultLeavesEveryForceAsItWas) {
  Random random(45);
  Mechanism m = random.member(testing::Kind::gough_stewart);
  const Model model(m);
  EXPECT_FALSE(model.has_friction());
  for (LegParameters& leg : m.legs) leg.friction.velocity_scale = 0.5;  // no coefficient: still none
  EXPECT_FALSE(Model(m).has_friction());
  const testing::Motion motion = testing::random_motion(random, model);
  const Data data = testing::evaluated(model, motion, 0.0);
  EXPECT_EQ(data.friction.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Friction, NegativeCoefficientsAreRefusedByKey) {
  Mechanism m = testing::one_leg_on_z(Vec3(0.3, 0.0, 0.0), Vec3(0.1, 0.0, 0.0), Vec3::UnitY());
  m.legs[0].friction.coulomb = -1.0;
  try {
    const Model model(m);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("leg.A.friction.coulomb must not be negative", 0), 0u) << e.what();
  }
  Parameters p;
  p.friction.velocity_scale = 0.0;
  EXPECT_THROW(Model{p}, std::invalid_argument);
}

}  // namespace
}  // namespace paradyn
