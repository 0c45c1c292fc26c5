// Pose measures of the workspace maps: limits, the singularity measure, and
// the static payload against the inverse dynamics with the payload's mass
// added.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::Random;

PoseMeasures measured(const Model& model, const VecX& q, const Limits& limits, bool statics = true) {
  Data data(model);
  PoseMeasures out;
  if (measure_pose(model, data, q, limits, statics, out) != Status::ok) throw std::runtime_error("pose");
  return out;
}

TEST(Limits, ValidationNamesTheKey) {
  const auto message = [](Limits limits) {
    try {
      validate(limits);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Limits limits;
  EXPECT_EQ(message(limits), "");
  limits.force_max = -1.0;
  EXPECT_EQ(message(limits), "limits.force_max must be positive (got -1)");
  limits = Limits();
  limits.stroke_min = 0.2;
  limits.stroke_max = 0.1;
  EXPECT_EQ(message(limits), "limits.stroke_min must be below limits.stroke_max (0.2 >= 0.1)");
}

TEST(Limits, EachLimitExcludesThePosesBeyondIt) {
  Random random(30);
  for (const auto kind : kKinds) {
    const Model model(random.member(kind));
    const VecX q = random.pose(model);
    const PoseMeasures free = measured(model, q, Limits());
    ASSERT_TRUE(free.within_limits) << kind_name(kind);
    Data data(model);
    ASSERT_EQ(evaluate(model, data, q, VecX::Zero(model.coordinates()), VecX::Zero(model.coordinates())), Status::ok);
    const auto check = [&](auto set, double at_limit) {
      Limits limits;
      set(limits, at_limit);
      EXPECT_TRUE(measured(model, q, limits).within_limits) << kind_name(kind);  // a bound is inclusive
      set(limits, at_limit * (1 - 1e-9) - 1e-12);
      EXPECT_FALSE(measured(model, q, limits).within_limits) << kind_name(kind);
    };
    check([](Limits& l, double v) { l.stroke_max = v; }, data.stroke.maxCoeff());
    check([](Limits& l, double v) { l.force_max = v; }, data.force.cwiseAbs().maxCoeff());
    check([](Limits& l, double v) { l.hooke_angle_max = v; }, free.diagnostics.hooke_angle.maxCoeff());
    check([](Limits& l, double v) { l.ball_angle_max = v; }, free.diagnostics.ball_angle.maxCoeff());
    check([](Limits& l, double v) { l.platform_tilt_max = v; }, free.diagnostics.platform_tilt);
    Limits low;
    low.stroke_min = data.stroke.minCoeff() + 1e-9;
    EXPECT_FALSE(measured(model, q, low).within_limits);
  }
}

TEST(Limits, ReportKeepsTheFirstAndWorstSampleAcrossMergedParts) {
  const Model model;
  Data data(model);
  Diagnostics diag;
  Limits limits;
  limits.stroke_max = 0.05;
  // Samples at rising then falling height: leg strokes rise past 0.05 and back.
  const std::vector<double> heights = {0.75, 0.8, 0.85, 0.9, 0.85, 0.8, 0.75};
  LimitReport whole, first_half, second_half;
  for (size_t s = 0; s < heights.size(); ++s) {
    ASSERT_EQ(evaluate(model, data, Vec3(heights[s], 0, 0), Vec3::Zero(), Vec3::Zero()), Status::ok);
    diagnostics(model, data, diag);
    LimitValues values;
    limit_values(model, limits, data, diag, true, values);
    whole.add(static_cast<long>(s), values);
    (s < 3 ? first_half : second_half).add(static_cast<long>(s), values);
  }
  LimitReport merged = second_half;  // merged out of order
  merged.merge(first_half);
  for (const LimitReport* report : {&whole, &merged}) {
    const LimitRecord& r = report->record[static_cast<int>(Limit::stroke_max)][1];
    EXPECT_EQ(r.count, 3);
    EXPECT_EQ(r.first, 2);
    EXPECT_EQ(r.worst, 3);
    EXPECT_GT(r.worst_value, r.first_value);
    EXPECT_EQ(report->record[static_cast<int>(Limit::stroke_min)][1].count, 0);
  }
}

TEST(Workspace, SingularPosesAreMeasuredAndOutside) {
  const Model model;
  const PoseMeasures out = measured(model, testing::singular_pose(model), Limits());
  EXPECT_TRUE(out.singular);
  EXPECT_FALSE(out.within_limits);
  EXPECT_GT(out.diagnostics.jacobian_condition, model.singularity_condition());
  EXPECT_NEAR(out.jacobian_determinant, 0.0, 1e-14);
  EXPECT_EQ(out.payload, 0.0);
}

// PoseBatch against measure_pose() pose by pose, on rows whose packs hold
// regular poses, a singular one (the paper's robot), one the legs cannot
// take and a NaN, and a count that leaves a tail: every status and measure
// alike, to round-off; det J as Eigen's LU gives it.
TEST(Workspace, PoseBatchMeasuresEachPoseAsMeasurePose) {
  Random random(37);
  const auto near = [](double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b || std::abs(a - b) <= 1e-10 * std::max(1.0, std::abs(b));
  };
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 3; ++trial) {
      const Model model(random.member(kind));
      const int k = model.coordinates();
      const int n = 39;
      std::vector<double> rows;
      for (int s = 0; s < n; ++s) {
        VecX q = random.pose(model);
        if (s == 9) q(0) += 100.0;  // out of the legs' reach
        if (s == 14) q(k - 1) = std::nan("");
        if (s == 21 && kind == testing::Kind::paper) q = testing::singular_pose(model);
        rows.insert(rows.end(), q.data(), q.data() + k);
      }
      Limits limits;
      limits.hooke_angle_max = random.uniform(0.05, 0.4);
      limits.force_max = random.uniform(10.0, 1e4);
      for (const bool statics : {false, true}) {
        PoseBatch poses(model, limits, statics);
        Data data(model);
        PoseMeasures expected;
        for (int s = 0; s < n; ++s) {
          const Status status = poses.measure(rows.data(), s, n);
          const std::string where = kind_name(kind) + " pose " + std::to_string(s);
          ASSERT_EQ(status, measure_pose(model, data, Eigen::Map<const Eigen::VectorXd>(&rows[s * k], k), limits,
                                         statics, expected))
              << where;
          if (status != Status::ok) continue;
          const double det = Eigen::MatrixXd(data.jacobian).determinant();  // Eigen's LU, not the core's
          EXPECT_NEAR(expected.jacobian_determinant, det, 1e-10 * std::max(1.0, std::abs(det))) << where;
          const PoseMeasures& got = poses.measures();
          EXPECT_EQ(got.singular, expected.singular) << where;
          EXPECT_EQ(got.within_limits, expected.within_limits) << where;
          const Diagnostics &a = got.diagnostics, &b = expected.diagnostics;
          std::vector<std::pair<double, double>> values = {{a.jacobian_condition, b.jacobian_condition},
                                                           {a.platform_tilt, b.platform_tilt},
                                                           {got.jacobian_determinant, expected.jacobian_determinant},
                                                           {got.payload, expected.payload}};
          for (int i = 0; i < k; ++i) {
            values.insert(values.end(), {{a.leg_condition(i), b.leg_condition(i)},
                                         {a.hooke_angle(i), b.hooke_angle(i)},
                                         {a.ball_angle(i), b.ball_angle(i)},
                                         {got.static_force(i), expected.static_force(i)},
                                         {got.payload_gain(i), expected.payload_gain(i)},
                                         {poses.data().stroke(i), data.stroke(i)}});
          }
          for (std::size_t v = 0; v < values.size(); ++v) {
            EXPECT_TRUE(near(values[v].first, values[v].second))
                << where << " value " << v << ": " << values[v].first << " vs " << values[v].second;
          }
        }
      }
    }
  }
}

// A point mass m at G is the platform with mass m4 + m and its centre of mass
// moved towards G: the inverse dynamics at rest with it must equal
// static_force + m g payload_gain.
TEST(Workspace, PayloadForcesAreExactlyLinearInTheLoad) {
  Random random(32);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 10; ++trial) {
      Mechanism m = random.member(kind);
      const Model model(m);
      const VecX q = random.pose(model);
      const PoseMeasures out = measured(model, q, Limits());
      const double load_mass = random.uniform(0.5, 20.0);
      PlatformParameters& p = m.platform;
      // The load at G: the platform's mass grows, its centre of mass moves
      // towards G, its inertia about the new centre by the parallel axes.
      const Vec3 com = p.com * p.mass / (p.mass + load_mass);
      const auto offset = [](const Vec3& d) { return Mat3(d.squaredNorm() * Mat3::Identity() - d * d.transpose()); };
      p.inertia = *p.inertia + p.mass * offset(p.com - com) + load_mass * offset(com);
      p.com = com;
      p.mass += load_mass;
      const Model loaded(m);
      Data data(loaded);
      ASSERT_EQ(evaluate(loaded, data, q, VecX::Zero(q.size()), VecX::Zero(q.size())), Status::ok);
      const VecX predicted = out.static_force + load_mass * m.gravity * out.payload_gain;
      EXPECT_NEAR((data.force - predicted).norm(), 0.0, 1e-10 * data.force.norm()) << kind_name(kind);
    }
  }
}

TEST(Workspace, PayloadCapacityPutsOneActuatorAtItsForceLimit) {
  Random random(33);
  for (int trial = 0; trial < 100; ++trial) {
    const Model model(random.parameters());
    const VecX q = random.pose(model);
    Limits limits;
    limits.force_max = random.uniform(200.0, 2000.0);
    const PoseMeasures out = measured(model, q, limits);
    if (out.static_force.cwiseAbs().maxCoeff() > limits.force_max) {
      EXPECT_EQ(out.payload, 0.0);
      continue;
    }
    ASSERT_GT(out.payload, 0.0);
    const VecX at_capacity = out.static_force + out.payload * out.payload_gain;
    EXPECT_NEAR(at_capacity.cwiseAbs().maxCoeff(), limits.force_max, 1e-9 * limits.force_max);
    // Every load up to the capacity is held.
    for (double fraction : {0.25, 0.5, 0.75}) {
      const VecX f = out.static_force + fraction * out.payload * out.payload_gain;
      EXPECT_LE(f.cwiseAbs().maxCoeff(), limits.force_max * (1 + 1e-12));
    }
  }
  // The paper's robot at home: three equal legs share the load.
  const Model model;
  Limits limits;
  limits.force_max = 1000.0;
  const PoseMeasures home = measured(model, model.home(), limits);
  EXPECT_NEAR(home.payload_gain(0), home.payload_gain(1), 1e-12);
  EXPECT_NEAR(home.payload, (1000.0 - home.static_force(0)) / home.payload_gain(0), 1e-9);
}

TEST(Workspace, RobotTooHeavyForItsActuatorsHoldsNothing) {
  const Model model;
  Limits limits;
  limits.force_max = 10.0;
  const PoseMeasures out = measured(model, model.home(), limits);
  EXPECT_GT(out.static_force.minCoeff(), 10.0);
  EXPECT_EQ(out.payload, 0.0);
  EXPECT_FALSE(out.within_limits);
}

}  // namespace
}  // namespace paradyn
