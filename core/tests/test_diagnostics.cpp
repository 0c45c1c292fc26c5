// Diagnostics: the singularity measure against its definition by singular
// values, its invariance when every length of the robot is scaled, and the
// joint angles at home.
#include <cmath>

#include <Eigen/SVD>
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

TEST(Diagnostics, PaperHomePoseAngles) {
  const Model model;
  const Data data = evaluated(model, at_rest(model.home()), 0.0);
  Diagnostics d;
  diagnostics(model, data, d);
  EXPECT_NEAR(d.hooke_angle.norm(), 0.0, 1e-15);
  EXPECT_NEAR(d.platform_tilt, 0.0, 0.0);
  // At home each leg is at beta = 30 deg above the horizontal: 60 deg from the normal.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d.ball_angle(i), std::acos(-1.0) / 3.0, 1e-14);
}

TEST(Diagnostics, HookeAngleIsTheJointsOwnDeflection) {
  // The angle its two turns make between the leg axis and its home axis,
  // Rot(u, phi10) Rot(w0, phi21) n0 against n0: measured in the body that
  // carries the joint, whether the base, a slider or a RUS crank turning.
  Random random(12);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const Data data = evaluated(model, testing::random_motion(random, model), 0.0);
    Diagnostics d;
    diagnostics(model, data, d);
    for (int i = 0; i < model.legs(); ++i) {
      const Leg& leg = model.leg(i);
      const Vec3 turned = Eigen::AngleAxisd(data.phi10(i), leg.hooke_axis) *
                          (Eigen::AngleAxisd(data.phi21(i), leg.hooke_second_axis) * leg.home_axis);
      const double angle = std::atan2(turned.cross(leg.home_axis).norm(), turned.dot(leg.home_axis));
      EXPECT_NEAR(d.hooke_angle(i), angle, 1e-13) << kind_name(kind) << " leg " << leg.name;
    }
  }
}

// sqrt(sum sigma^2 * sum sigma^-2) / k of A D: the normalised Frobenius
// condition number from the singular values.
double from_singular_values(const MatX& a, const VecX& scale) {
  const VecX sigma = Eigen::JacobiSVD<MatX>(a * scale.asDiagonal()).singularValues();
  return std::sqrt(sigma.squaredNorm() * sigma.cwiseInverse().squaredNorm()) / a.rows();
}

TEST(Diagnostics, MeasureIsTheNormalisedFrobeniusConditionNumber) {
  Random random(9);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 20; ++trial) {
      const Model model(random.member(kind));
      const Data data = evaluated(model, at_rest(random.pose(model)), 0.0);
      EXPECT_NEAR(data.jacobian_condition, from_singular_values(data.jacobian, model.column_scale()),
                  1e-12 * data.jacobian_condition)
          << kind_name(kind);
      EXPECT_GE(data.jacobian_condition, 1.0);
      for (int i = 0; i < model.legs(); ++i) {
        const Leg& leg = model.leg(i);
        if (!std::holds_alternative<UpsLeg>(leg.type)) continue;
        // [u x n, w x n, n] has singular values (sin psi, 1, 1), sin psi = |n x u|.
        const double s = data.leg_axis[i].cross(leg.hooke_axis).norm();
        EXPECT_NEAR(data.leg_condition(i), std::sqrt((2.0 + s * s) * (2.0 + 1.0 / (s * s))) / 3.0, 1e-12);
      }
    }
  }
}

TEST(Diagnostics, SingularPoseHasAnInfiniteOrHugeMeasure) {
  const Model model;
  Data data(model);
  EXPECT_EQ(evaluate(model, data, testing::singular_pose(model), Vec3::Zero(), Vec3::Zero()),
            Status::singular_jacobian);
  EXPECT_GT(data.jacobian_condition, model.singularity_condition());
}

// The member with every length times s.
Mechanism scaled(Mechanism m, double s) {
  m.platform.origin *= s;
  m.platform.com *= s;
  if (m.platform.inertia) *m.platform.inertia *= s * s;
  for (auto& j : m.chain) {
    if (j.point) *j.point *= s;
    if (j.com) *j.com *= s;
    if (j.joint == JointType::prismatic) j.home *= s;
    j.inertia *= s * s;
  }
  for (auto& leg : m.legs) {
    leg.base *= s;
    leg.platform *= s;
    if (leg.closed_length) *leg.closed_length *= s;
    if (leg.rod_length) *leg.rod_length *= s;
    if (leg.crank_tip) *leg.crank_tip *= s;
    if (leg.crank) {
      if (leg.crank->com) *leg.crank->com *= s;
      leg.crank->inertia *= s * s;
    }
    for (AxialBodyParameters* b : {&leg.cylinder, &leg.piston, &leg.rod}) {
      if (b->com) *b->com *= s;
      if (b->length) *b->length *= s;
      if (b->inertia_transverse) *b->inertia_transverse *= s * s;
      b->inertia_axial *= s * s;
    }
  }
  return m;
}

TEST(Diagnostics, MeasureAndForcesDoNotDependOnTheUnitOfLength) {
  // Lengths times s and time times sqrt(s): every acceleration, hence every
  // force, is unchanged (a torque is times s), and so is the measure.
  Random random(10);
  const double s = 0.1, time = std::sqrt(s);
  for (const auto kind : kKinds) {
    const Mechanism mechanism = random.member(kind);
    const Model model(mechanism), small(scaled(mechanism, s));
    const testing::Motion motion = testing::random_motion(random, model);
    testing::Motion small_motion = motion;
    for (int j = 0; j < model.coordinates(); ++j) {
      const bool prismatic = model.joint(j).type == JointType::prismatic;
      const double length = prismatic ? s : 1.0;
      small_motion.q0(j) *= length;
      small_motion.qd0(j) *= length / time;
      small_motion.qdd0(j) *= length / (time * time);
    }
    const Data data = evaluated(model, motion, 0.0);
    const Data small_data = evaluated(small, small_motion, 0.0);
    EXPECT_NEAR(small_data.jacobian_condition, data.jacobian_condition, 1e-12 * data.jacobian_condition)
        << kind_name(kind);
    EXPECT_NEAR((small_data.leg_condition - data.leg_condition).cwiseAbs().maxCoeff(), 0.0, 1e-12);
    // A motor's torque is a force times a length.
    VecX force = data.force;
    for (int i = 0; i < model.legs(); ++i) {
      const LegLayout& layout = model.leg(i).layout;
      if (layout.bodies[layout.actuated].joint == JointType::revolute) force(i) *= s;
    }
    EXPECT_NEAR((small_data.force - force).cwiseAbs().maxCoeff(), 0.0, 1e-10 * data.force.cwiseAbs().maxCoeff());
  }
}

}  // namespace
}  // namespace paradyn
