// The batch's policy: what a sample's outputs are for each status.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "paradyn/paradyn.hpp"
#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

// One coordinate z (prismatic along z0) and one UPS leg whose Hooke joint's
// first axis u = x0: at z = 0 the leg lies along -u, exactly on the Hooke
// joint's singularity, where positions() cannot finish the leg.
Model one_leg_robot() {
  Mechanism m = testing::one_leg_on_z(Vec3(1.0, 0.0, 0.0), Vec3(0.5, 0.0, 0.0), Vec3::UnitX());
  m.platform.mass = 10.0;
  m.platform.inertia = Mat3::Identity();
  m.legs[0].cylinder.mass = 2.0;
  m.legs[0].piston.mass = 1.0;
  return Model(m);
}

struct Columns {
  std::vector<std::vector<double>> values;
  std::vector<BatchColumn> columns;
  // Every output of Newton-Euler, or those named.
  Columns(const Model& model, size_t samples, const std::vector<std::string>* names = nullptr) {
    const std::vector<const Output*> every = select_outputs(model, Method::newton_euler, names);
    values.resize(every.size());
    for (size_t c = 0; c < every.size(); ++c) {
      values[c].assign(samples * every[c]->size(model), -7.0);  // never a value of theirs
      columns.push_back({every[c], values[c].data(), every[c]->size(model)});
    }
  }
  const std::vector<double>& of(const std::string& name) const {
    for (size_t c = 0; c < columns.size(); ++c) {
      if (name == columns[c].output->name) return values[c];
    }
    throw std::out_of_range(name);
  }
};

TEST(Batch, SampleOnAHookeSingularityGetsNaNForWhatWasNotComputed) {
  const Model model = one_leg_robot();
  const std::vector<double> q{1.0, 0.5, 0.0}, qd{0.1, 0.2, 0.3}, qdd{0.0, 1.0, 2.0};
  Columns out(model, 3);
  Batch batch(model, out.columns, BatchOptions{false, nullptr});
  ASSERT_TRUE(batch.run(q.data(), qd.data(), qdd.data(), 0, 3));
  // Computed: the stroke, |A4 - A1| - closed length (1.118... at home).
  const double closed = std::hypot(0.5, 1.0);
  EXPECT_NEAR(out.of("stroke")[2], 0.5 - closed, 1e-15);
  EXPECT_TRUE(std::isinf(out.of("leg_cond")[2]));
  // The bodies' points: the piston's end A3 = A4 - piston length n, the
  // piston as long as the leg at home, n = -x0.
  EXPECT_NEAR(out.of("piston_joint")[2 * 3], 0.5 + closed, 1e-15);
  EXPECT_EQ(out.of("piston_joint")[2 * 3 + 1], 0.0);
  EXPECT_TRUE(std::isfinite(out.of("potential_energy")[2]));
  // Not computed, whatever the sample before had: NaN.
  for (const char* name : {"phi10", "phi21", "stroke_rate", "stroke_accel", "force", "power", "jacobian",
                           "jacobian_cond", "virtual_rates", "kinetic_energy", "ball_force",
                           "newton_euler_force", "cross_rotation"}) {
    const std::vector<double>& v = out.of(name);
    const size_t size = v.size() / 3;
    for (size_t j = 0; j < size; ++j) EXPECT_TRUE(std::isnan(v[2 * size + j])) << name << "[" << j << "]";
    EXPECT_TRUE(std::isfinite(v[size])) << name << " of the regular sample before";
  }
}

TEST(Batch, CheckedSingularSampleFailsWithItsLegAndMeasure) {
  const Model model = one_leg_robot();
  const std::vector<double> q{1.0, 0.5, 0.0}, zero{0.0, 0.0, 0.0};
  Columns out(model, 3);
  Batch batch(model, out.columns, BatchOptions{true, nullptr});
  EXPECT_FALSE(batch.run(q.data(), zero.data(), zero.data(), 0, 3));
  EXPECT_EQ(batch.failure().index, 2u);
  EXPECT_EQ(batch.failure().leg, 0);
  EXPECT_EQ(batch.failure().status, Status::singular_hooke_joint);
  EXPECT_TRUE(std::isinf(batch.failure().measure));
}

// A Batch reused sample by sample (Robot.evaluate_one): after clear_failure()
// the failure is the next sample's, not the first one's.
TEST(Batch, ClearedFailureIsTheNextSamples) {
  const Model model = one_leg_robot();  // one coordinate, z
  Columns out(model, 1);
  Batch batch(model, out.columns, BatchOptions{true, nullptr});
  const auto z = [](double value) { return Eigen::VectorXd::Constant(1, value); };
  EXPECT_EQ(batch.evaluate(z(std::nan("")), z(0.0), z(0.0)), Status::non_finite_input);
  EXPECT_EQ(batch.failure().status, Status::non_finite_input);
  batch.clear_failure();
  EXPECT_EQ(batch.evaluate(z(0.0), z(0.0), z(0.0)), Status::singular_hooke_joint);
  EXPECT_EQ(batch.failure().status, Status::singular_hooke_joint);
  EXPECT_EQ(batch.failure().leg, 0);
  batch.clear_failure();
  EXPECT_EQ(batch.evaluate(z(0.5), z(0.0), z(0.0)), Status::ok);
  EXPECT_EQ(batch.failure().status, Status::ok);
}

// Near a singular Jacobian every stage runs: a kept sample has every output,
// and its measure says how singular it is.
TEST(Batch, SampleNearASingularJacobianKeepsEveryOutput) {
  const Model model;
  const Vec3 pose = testing::singular_pose(model);
  const std::vector<double> q{pose(0), pose(1), pose(2)}, qd{0.0, 0.01, 0.0}, qdd{0.0, 0.0, 0.0};
  Columns out(model, 1);
  Batch batch(model, out.columns, BatchOptions{false, nullptr});
  ASSERT_TRUE(batch.run(q.data(), qd.data(), qdd.data(), 0, 1));
  EXPECT_GT(out.of("jacobian_cond")[0], model.singularity_condition());
  for (const char* name : {"stroke_rate", "stroke_accel", "force", "power"}) {
    for (double v : out.of(name)) EXPECT_FALSE(std::isnan(v)) << name;
  }
}

TEST(Batch, UnknownOutputAndMethodAreNamed) {
  const Model model;
  const std::vector<std::string> names{"stroke", "nonsense"};
  EXPECT_THROW(select_outputs(model, Method::virtual_powers, &names), std::invalid_argument);
  const std::vector<std::string> reaction{"ball_force"};
  EXPECT_THROW(select_outputs(model, Method::virtual_powers, &reaction), std::invalid_argument);
  EXPECT_EQ(select_outputs(model, Method::newton_euler, &reaction).size(), 1u);
  EXPECT_THROW(method_named("lagrange"), std::invalid_argument);
}

}  // namespace
}  // namespace paradyn

namespace paradyn {
namespace {

// Over threads, the same values as one thread, and the earliest failure.
TEST(Batch, ThreadsGiveTheOneThreadResultsAndTheEarliestFailure) {
  const Model model;
  const size_t n = 3000;
  std::vector<double> q, qd, qdd;
  for (size_t s = 0; s < n; ++s) {
    const Vec3 pose = model.home() + Vec3(0.05 * std::sin(0.01 * s), 0.1 * std::cos(0.02 * s), 0.0);
    for (int j = 0; j < 3; ++j) {
      q.push_back(pose(j));
      qd.push_back(0.1 * j);
      qdd.push_back(0.2 * j);
    }
  }
  Columns one(model, n), two(model, n);
  const BatchResult serial = run_batch(model, one.columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 1);
  const BatchResult threaded = run_batch(model, two.columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 2);
  EXPECT_EQ(serial.failure.status, Status::ok);
  EXPECT_EQ(threaded.failure.status, Status::ok);
  EXPECT_EQ(one.values, two.values);
  for (size_t bad : {2900u, 700u}) q[3 * bad] = std::nan("");  // two failing samples: the earlier one is reported
  const BatchResult failed = run_batch(model, two.columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 2);
  EXPECT_EQ(failed.failure.index, 700u);
  EXPECT_EQ(failed.failure.status, Status::non_finite_input);
}

// The outputs a batch computes over packs of samples: the copies of a field of Data.
std::vector<std::string> pack_outputs(const Model& model) {
  std::vector<std::string> names;
  for (const Output& o : outputs()) {
    if (o.write.field && o.available(model)) names.push_back(o.name);
  }
  return names;
}

TEST(Batch, PacksOfSamplesGiveEachSampleItsOwnValuesAndStatus) {
  testing::Random random(81);
  for (const auto kind : testing::kKinds) {
    const Model model(random.member(kind));
    const int k = model.coordinates();
    const size_t n = 23;  // five packs and a tail of three
    const auto [q, qd, qdd] = testing::random_motion_rows(random, model, n);
    for (bool with_pinned_output : {false, true}) {
      // With an output that packs do not give, every sample goes alone.
      std::vector<std::string> names = pack_outputs(model);
      if (with_pinned_output) names.push_back("ball_joint");
      Columns batch(model, n, &names);
      const BatchResult result =
          run_batch(model, batch.columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 1);
      ASSERT_EQ(result.failure.status, Status::ok) << testing::kind_name(kind);
      for (size_t s = 0; s < n; ++s) {
        const Eigen::Map<const VecX> qs(q.data() + s * k, k), qds(qd.data() + s * k, k), qdds(qdd.data() + s * k, k);
        Batch alone(model, batch.columns, BatchOptions{});
        ASSERT_EQ(alone.evaluate(qs, qds, qdds), Status::ok);
        for (const BatchColumn& c : batch.columns) {
          std::vector<double> expected(c.size);
          alone.write(*c.output, expected.data());
          const std::vector<double>& values = batch.of(c.output->name);
          for (size_t v = 0; v < c.size; ++v) {
            EXPECT_NEAR(values[s * c.size + v], expected[v], 1e-12 * (1.0 + std::abs(expected[v])))
                << testing::kind_name(kind) << " sample " << s << " " << c.output->name;
          }
        }
      }
    }
  }
}

// Between the middle two of a measure's values over the samples: about
// half of them beyond it, none within round-off of it.
double between_the_middle_two(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return 0.5 * (values[values.size() / 2 - 1] + values[values.size() / 2]);
}

// Limits that about half the samples exceed, each limit: the packs' report
// and flags are those of the samples one by one (an output that packs do
// not give sends every sample alone).
TEST(Batch, PacksCheckEachSamplesLimitsAsItAlone) {
  testing::Random random(83);
  for (const auto kind : testing::kKinds) {
    const Model model(random.member(kind));
    const int k = model.coordinates();
    const size_t n = 23;
    const auto [q, qd, qdd] = testing::random_motion_rows(random, model, n);
    std::vector<double> strokes, forces, hooke, ball, tilt;
    Data data(model);
    Diagnostics diagnosed;
    for (size_t s = 0; s < n; ++s) {
      const Eigen::Map<const VecX> qs(&q[s * k], k), qds(&qd[s * k], k), qdds(&qdd[s * k], k);
      ASSERT_EQ(evaluate(model, data, qs, qds, qdds), Status::ok);
      diagnostics(model, data, diagnosed);
      strokes.push_back(data.stroke.maxCoeff());
      forces.push_back(data.force.cwiseAbs().maxCoeff());
      hooke.push_back(diagnosed.hooke_angle.maxCoeff());
      ball.push_back(diagnosed.ball_angle.maxCoeff());
      tilt.push_back(diagnosed.platform_tilt);
    }
    Limits limits;
    limits.stroke_max = between_the_middle_two(strokes);
    limits.force_max = between_the_middle_two(forces);
    limits.hooke_angle_max = between_the_middle_two(hooke);
    limits.ball_angle_max = between_the_middle_two(ball);
    limits.platform_tilt_max = between_the_middle_two(tilt);
    std::vector<LimitReport> reports;
    std::vector<std::vector<char>> flags;
    for (bool with_pinned_output : {false, true}) {
      std::vector<std::string> names = pack_outputs(model);
      if (with_pinned_output) names.push_back("ball_joint");
      Columns batch(model, n, &names);
      bool violated[n] = {};
      const BatchResult result = run_batch(model, batch.columns, BatchOptions{true, &limits}, q.data(), qd.data(),
                                           qdd.data(), n, 1, violated);
      ASSERT_EQ(result.failure.status, Status::ok) << testing::kind_name(kind);
      reports.push_back(result.limits);
      flags.emplace_back(violated, violated + n);
    }
    EXPECT_EQ(flags[0], flags[1]) << testing::kind_name(kind);
    EXPECT_GT(std::count(flags[1].begin(), flags[1].end(), 1), 0) << testing::kind_name(kind);
    for (int l = 0; l < kLimitCount; ++l) {
      for (int i = 0; i < kMaxLegs; ++i) {
        const LimitRecord &packed = reports[0].record[l][i], &alone = reports[1].record[l][i];
        const std::string where =
            testing::kind_name(kind) + " limit " + std::to_string(l) + " leg " + std::to_string(i);
        EXPECT_EQ(packed.count, alone.count) << where;
        EXPECT_EQ(packed.first, alone.first) << where;
        EXPECT_EQ(packed.worst, alone.worst) << where;
        EXPECT_NEAR(packed.first_value, alone.first_value, 1e-12 * (1.0 + std::abs(alone.first_value))) << where;
        EXPECT_NEAR(packed.worst_value, alone.worst_value, 1e-12 * (1.0 + std::abs(alone.worst_value))) << where;
      }
    }
  }
}

TEST(Batch, PackWithASingularOrFailingSampleGoesOneByOne) {
  const Model model;
  const size_t n = 12;
  std::vector<double> q, qd(3 * n, 0.1), qdd(3 * n, 0.2);
  for (size_t s = 0; s < n; ++s)
    for (int j = 0; j < 3; ++j) q.push_back(model.home()(j) + 0.01 * static_cast<double>(s) * (j == 1));
  const Vec3 singular = testing::singular_pose(model);
  for (int j = 0; j < 3; ++j) q[3 * 6 + j] = singular(j);
  // Kept without check: the singular sample's outputs are its own, the others' too.
  const std::vector<std::string> names = pack_outputs(model);
  Columns kept(model, n, &names), alone_values(model, 1, &names);
  ASSERT_EQ(run_batch(model, kept.columns, BatchOptions{false, nullptr}, q.data(), qd.data(), qdd.data(), n, 1)
                .failure.status,
            Status::ok);
  Batch alone(model, alone_values.columns, BatchOptions{false, nullptr});
  EXPECT_EQ(alone.evaluate(singular, Vec3::Constant(0.1), Vec3::Constant(0.2)), Status::singular_jacobian);
  for (const BatchColumn& c : kept.columns) {
    std::vector<double> expected(c.size);
    alone.write(*c.output, expected.data());
    for (size_t v = 0; v < c.size; ++v) {
      const double value = kept.of(c.output->name)[6 * c.size + v];
      EXPECT_TRUE(value == expected[v] || (std::isnan(value) && std::isnan(expected[v]))) << c.output->name;
    }
  }
  // Checked: the batch fails at that sample, with its status and leg.
  Columns checked(model, n, &names);
  const BatchResult result =
      run_batch(model, checked.columns, BatchOptions{}, q.data(), qd.data(), qdd.data(), n, 1);
  EXPECT_EQ(result.failure.index, 6u);
  EXPECT_EQ(result.failure.status, Status::singular_jacobian);
  EXPECT_EQ(result.failure.leg, -1);
}

}  // namespace
}  // namespace paradyn
