// Inverse kinematics against its definitions, and each stage against finite
// differences of the stage before it, on random members of every kind.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::evaluated;
using testing::kind_name;
using testing::kKinds;
using testing::Motion;
using testing::Random;

constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;  // central differences: O(h^2) and O(eps / h)

Vec3 angular_velocity(const Mat3& before, const Mat3& after, const Mat3& now, double h) {
  const Mat3 skew = (after - before) / (2.0 * h) * now.transpose();
  return Vec3(skew(2, 1), skew(0, 2), skew(1, 0));
}

TEST(Positions, PaperHomePose) {
  const Model model;
  Data data(model);
  ASSERT_EQ(positions(model, data, Vec3(0.75, 0.0, 0.0)), Status::ok);
  // Section 4: beta = 30 deg, l4 = 0.4330 m, l0 = 1.7321 m.
  EXPECT_NEAR(model.leg(0).home_elevation, std::acos(-1.0) / 6.0, 1e-15);
  EXPECT_NEAR(model.paper()->base_radius, 1.7321, 5e-5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(data.stroke(i), 0.0, 1e-14);
    EXPECT_NEAR(data.phi10(i), 0.0, 1e-14);
    EXPECT_NEAR(data.phi21(i), 0.0, 1e-14);
  }
}

TEST(Positions, EveryKindAtHome) {
  Random random(11);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    Data data(model);
    ASSERT_EQ(positions(model, data, model.home()), Status::ok) << kind_name(kind);
    EXPECT_NEAR((data.platform_rotation - Mat3::Identity()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((data.platform_position - model.platform_origin()).norm(), 0.0, 1e-15);
    for (int i = 0; i < model.legs(); ++i) {
      const Leg& leg = model.leg(i);
      const auto* ups = std::get_if<UpsLeg>(&leg.type);
      const auto* rus = std::get_if<RusLeg>(&leg.type);  // its crank turned at home by a rod of its own length
      const double stroke = ups ? (data.ball_joint[i] - leg.base).norm() - ups->closed_length
                            : rus ? rus->home_stroke
                                  : 0.0;
      EXPECT_NEAR(data.stroke(i), stroke, 1e-14) << kind_name(kind) << " leg " << leg.name;
      EXPECT_NEAR(data.phi10(i), 0.0, 1e-14);
      EXPECT_NEAR(data.phi21(i), 0.0, 1e-14);
      EXPECT_NEAR((data.leg_axis[i] - leg.home_axis).norm(), 0.0, 1e-15);
    }
  }
}

// The chain's pose by its definition: the product of exponentials, each
// factor by Eigen's own rotations.
Eigen::Isometry3d product_of_exponentials(const Model& model, const VecX& q) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int j = 0; j < model.coordinates(); ++j) {
    const ChainJoint& joint = model.joint(j);
    const double angle = q(j) - joint.home;
    Eigen::Isometry3d factor = Eigen::Isometry3d::Identity();
    if (joint.type == JointType::revolute) {
      factor.rotate(Eigen::AngleAxisd(angle, joint.axis));
      factor.pretranslate(joint.point - factor.linear() * joint.point);
    } else {
      factor.translate(angle * joint.axis);
    }
    pose = pose * factor;
  }
  return pose;
}

TEST(Positions, LoopsCloseAndHookeAnglesRebuildTheAxis) {
  Random random(1);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 20; ++trial) {
      const Model model(random.member(kind));
      Data data(model);
      const VecX q = random.pose(model);
      ASSERT_EQ(positions(model, data, q), Status::ok) << kind_name(kind);
      const Eigen::Isometry3d pose = product_of_exponentials(model, q);
      EXPECT_NEAR((data.platform_rotation - pose.linear()).norm(), 0.0, 1e-14);
      EXPECT_NEAR((data.platform_position - pose * model.platform_origin()).norm(), 0.0, 1e-14);
      for (int i = 0; i < model.legs(); ++i) {
        const Leg& leg = model.leg(i);
        const LegChain& c = data.leg[i];
        const Vec3 ball = pose * (model.platform_origin() + leg.platform);
        EXPECT_NEAR((data.ball_joint[i] - ball).norm(), 0.0, 1e-14);
        if (const auto* ups = std::get_if<UpsLeg>(&leg.type)) {
          // The piston's tip is the ball joint; the stroke, the length less the closed length.
          EXPECT_NEAR((c.origin[2] + ups->piston_length * data.leg_axis[i] - ball).norm(), 0.0, 1e-14);
          EXPECT_NEAR(data.stroke(i), (ball - leg.base).norm() - ups->closed_length, 1e-14);
        } else if (const auto* pus = std::get_if<PusLeg>(&leg.type)) {
          // The rod, of constant length, from the slider's Hooke centre to the ball joint.
          const Vec3 hooke = leg.base + data.stroke(i) * pus->slider_axis;
          EXPECT_NEAR((ball - hooke).norm(), pus->rod_length, 1e-14);
          EXPECT_GT(pus->branch * (ball - hooke).dot(pus->slider_axis), 0.0);  // the home branch
        }
        // The body carrying the Hooke joint: a RUS crank, turned from home by
        // the stroke less the home stroke about the motor axis.
        Mat3 carrier = Mat3::Identity();
        if (const auto* rus = std::get_if<RusLeg>(&leg.type)) {
          carrier = Eigen::AngleAxisd(data.stroke(i) - rus->home_stroke, rus->motor_axis).toRotationMatrix();
          const Vec3 tip = leg.base + Eigen::AngleAxisd(data.stroke(i), rus->motor_axis) * (rus->crank_tip - leg.base);
          EXPECT_NEAR((data.hooke_centre[i] - tip).norm(), 0.0, 1e-14);
          EXPECT_NEAR((ball - tip).norm(), rus->rod_length, 1e-14);
          EXPECT_GT(rus->branch * (ball - tip).dot(rus->motor_axis.cross(tip - leg.base)), 0.0);  // the home branch
        }
        // n = C Rot(u, phi10) Rot(w0, phi21) n0 (C the carrier), and the
        // cross's second axis is perpendicular to the first and to the leg.
        const Mat3 rebuilt = carrier * (Eigen::AngleAxisd(data.phi10(i), leg.hooke_axis) *
                                        Eigen::AngleAxisd(data.phi21(i), leg.hooke_second_axis)).toRotationMatrix();
        EXPECT_NEAR((rebuilt * leg.home_axis - data.leg_axis[i]).norm(), 0.0, 1e-14);
        EXPECT_NEAR((leg_orientations(model, data, i).leg - rebuilt).norm(), 0.0, 1e-14);
        const Vec3& second = c.axis[leg.layout.cross + 1];
        EXPECT_NEAR(second.dot(carrier * leg.hooke_axis), 0.0, 1e-15);
        EXPECT_NEAR(second.dot(data.leg_axis[i]), 0.0, 1e-15);
      }
    }
  }
}

TEST(Positions, SingularAndDegeneratePosesAreReported) {
  const Model model;
  Data data(model);
  // z = 0, level: every leg lies along -e_i, on the Hooke joint's first axis.
  EXPECT_EQ(positions(model, data, Vec3(0.0, 0.0, 0.0)), Status::singular_hooke_joint);
  EXPECT_EQ(data.failed_leg, 0);
  EXPECT_EQ(positions(model, data, Vec3(NAN, 0.0, 0.0)), Status::non_finite_input);
  EXPECT_EQ(positions(model, data, VecX::Zero(2)), Status::wrong_size);

  Parameters p;
  p.base_radius = p.platform_edge / std::sqrt(3.0);  // A1 right below A4
  const Model upright(p);
  EXPECT_EQ(positions(upright, data, Vec3(0.0, 0.0, 0.0)), Status::degenerate_leg);

  Random random(2);
  const Model pus(random.member(testing::Kind::hexaglide));
  Data pus_data(pus);
  VecX far = pus.home();
  far(1) += 10.0;  // y, across the rails: beyond the rods' reach
  EXPECT_EQ(positions(pus, pus_data, far), Status::unreachable_leg);

  const Model rus(random.member(testing::Kind::rus_stewart));
  Data rus_data(rus);
  far = rus.home();
  far(2) += 1.0;  // z: beyond the cranks' and rods' reach
  EXPECT_EQ(positions(rus, rus_data, far), Status::unreachable_crank);
  EXPECT_EQ(rus_data.failed_leg, 0);
}

TEST(Velocities, AgreeWithFiniteDifferencesOfPositions) {
  Random random(2);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      const Model model(random.member(kind));
      const Motion motion = testing::random_motion(random, model);
      const Data now = evaluated(model, motion, 0.0);
      const Data before = evaluated(model, motion, -kStep);
      const Data after = evaluated(model, motion, kStep);
      const auto rate = [&](double x_before, double x_after) { return (x_after - x_before) / (2 * kStep); };
      const int last = model.coordinates() - 1;
      EXPECT_NEAR((now.chain.omega[last] - angular_velocity(before.platform_rotation, after.platform_rotation,
                                                            now.platform_rotation, kStep)).norm(),
                  0.0, kFiniteDifferenceTolerance)
          << kind_name(kind);
      for (int j = 0; j <= last; ++j) {
        const Vec3 origin_rate = (after.chain.origin[j] - before.chain.origin[j]) / (2 * kStep);
        EXPECT_NEAR((now.chain.velocity[j] - origin_rate).norm(), 0.0, kFiniteDifferenceTolerance);
      }
      for (int i = 0; i < model.legs(); ++i) {
        const LegChain& c = now.leg[i];
        const Leg& leg = model.leg(i);
        const int hooke = leg.layout.cross;  // the first Hooke joint in the leg's chain
        EXPECT_NEAR(c.rate(hooke), rate(before.phi10(i), after.phi10(i)), kFiniteDifferenceTolerance);
        EXPECT_NEAR(c.rate(hooke + 1), rate(before.phi21(i), after.phi21(i)), kFiniteDifferenceTolerance);
        EXPECT_NEAR(now.stroke_rate(i), rate(before.stroke(i), after.stroke(i)), kFiniteDifferenceTolerance);
        const LegOrientations b = leg_orientations(model, before, i), a = leg_orientations(model, after, i),
                              n = leg_orientations(model, now, i);
        EXPECT_NEAR((c.omega[hooke] - angular_velocity(b.cross, a.cross, n.cross, kStep)).norm(), 0.0,
                    kFiniteDifferenceTolerance);
        EXPECT_NEAR((c.omega[2] - angular_velocity(b.leg, a.leg, n.leg, kStep)).norm(), 0.0,
                    kFiniteDifferenceTolerance);
        for (int m = 0; m < kLegBodies; ++m) {
          const Vec3 origin_rate = (after.leg[i].origin[m] - before.leg[i].origin[m]) / (2 * kStep);
          EXPECT_NEAR((c.velocity[m] - origin_rate).norm(), 0.0, kFiniteDifferenceTolerance);
        }
        const Vec3 ball_rate = (after.ball_joint[i] - before.ball_joint[i]) / (2 * kStep);
        EXPECT_NEAR((point_velocity(c, 2, now.ball_joint[i] - c.origin[2]) - ball_rate).norm(), 0.0,
                    kFiniteDifferenceTolerance);
        EXPECT_NEAR((now.ball_velocity_map[i] * motion.qd0 - ball_rate).norm(), 0.0, kFiniteDifferenceTolerance);
      }
      EXPECT_NEAR((now.stroke_rate - now.jacobian * motion.qd0).norm(), 0.0, 1e-13);
    }
  }
}

TEST(Accelerations, AgreeWithFiniteDifferencesOfVelocities) {
  Random random(3);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      const Model model(random.member(kind));
      const Motion motion = testing::random_motion(random, model);
      const Data now = evaluated(model, motion, 0.0);
      const Data before = evaluated(model, motion, -kStep);
      const Data after = evaluated(model, motion, kStep);
      // The differences' error is relative: a RUS crank's short radius makes
      // its accelerations tens of rad/s^2.
      const auto tolerance = [](double magnitude) { return kFiniteDifferenceTolerance * (1.0 + magnitude); };
      const auto check = [&](const auto& chain, const auto& chain_before, const auto& chain_after, int bodies) {
        for (int k = 0; k < bodies; ++k) {
          const Vec3 epsilon = (chain_after.omega[k] - chain_before.omega[k]) / (2 * kStep);
          const Vec3 gamma = (chain_after.velocity[k] - chain_before.velocity[k]) / (2 * kStep);
          EXPECT_NEAR((chain.epsilon[k] - epsilon).norm(), 0.0, tolerance(epsilon.norm())) << kind_name(kind);
          EXPECT_NEAR((chain.acceleration[k] - gamma).norm(), 0.0, tolerance(gamma.norm())) << kind_name(kind);
          const double accel = (chain_after.rate(k) - chain_before.rate(k)) / (2 * kStep);
          EXPECT_NEAR(chain.accel(k), accel, tolerance(std::abs(accel)));
        }
      };
      check(now.chain, before.chain, after.chain, model.coordinates());
      for (int i = 0; i < model.legs(); ++i) {
        check(now.leg[i], before.leg[i], after.leg[i], kLegBodies);
        const double stroke_accel = (after.stroke_rate(i) - before.stroke_rate(i)) / (2 * kStep);
        EXPECT_NEAR(now.stroke_accel(i), stroke_accel, tolerance(std::abs(stroke_accel)));
      }
    }
  }
}

TEST(Velocities, JacobianIsTheDerivativeOfTheStrokes) {
  Random random(4);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    Data data(model);
    const VecX q = random.pose(model);
    ASSERT_EQ(positions(model, data, q), Status::ok);
    ASSERT_EQ(velocities(model, data, VecX::Zero(model.coordinates())), Status::ok);
    const MatX jacobian = data.jacobian;
    for (int j = 0; j < model.coordinates(); ++j) {
      Data shifted(model);
      const VecX dq = kStep * VecX::Unit(model.coordinates(), j);
      ASSERT_EQ(positions(model, shifted, q + dq), Status::ok);
      const VecX plus = shifted.stroke;
      ASSERT_EQ(positions(model, shifted, q - dq), Status::ok);
      EXPECT_NEAR((jacobian.col(j) - (plus - shifted.stroke) / (2 * kStep)).norm(), 0.0, kFiniteDifferenceTolerance)
          << kind_name(kind);
    }
  }
}

}  // namespace
}  // namespace paradyn
