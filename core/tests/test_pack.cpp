// The stages compiled for a pack of samples (src/pack.hpp), on the presets'
// shapes and random members of every kind: each lane is its sample
// evaluated alone, to round-off, and a pack leaves a stage wherever one of
// its samples would.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../src/accelerations.hpp"
#include "../src/inverse_dynamics.hpp"
#include "../src/pack.hpp"
#include "../src/positions.hpp"
#include "../src/velocities.hpp"
#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::Random;

// The coordinate vectors of W samples as one of packs.
template <int K, int W>
Eigen::Matrix<Pack<W>, K, 1> packed(const std::array<VecX, W>& lanes) {
  Eigen::Matrix<Pack<W>, K, 1> out;
  for (int j = 0; j < K; ++j)
    for (int l = 0; l < W; ++l) out(j).set(l, lanes[l](j));
  return out;
}

// Lane l of a matrix of packs.
template <typename Matrix>
MatX lane(const Matrix& m, int l) {
  MatX out(m.rows(), m.cols());
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) out(r, c) = m(r, c)[l];
  return out;
}

void expect_near(const MatX& pack, const MatX& one, const std::string& what) {
  EXPECT_LE((pack - one).norm(), 1e-12 * (1.0 + one.cwiseAbs().maxCoeff())) << what;
}

// W samples of random motions as one pack, against each alone.
template <int K, int W>
void check(const Model& model, Random& random, const std::string& name) {
  using P = Pack<W>;
  std::array<testing::Motion, W> motions;
  std::array<VecX, W> q, qd, qdd;
  for (int l = 0; l < W; ++l) {
    motions[l] = testing::random_motion(random, model);
    q[l] = motions[l].q0;
    qd[l] = motions[l].qd0;
    qdd[l] = motions[l].qdd0;
  }
  DataOf<P> pack(model);
  ASSERT_EQ((stages::positions<P, K>(model, pack, packed<K, W>(q))), Status::ok) << name;
  ASSERT_EQ((stages::velocities<P, K>(model, pack, packed<K, W>(qd))), Status::ok) << name;
  ASSERT_EQ((stages::accelerations<P, K>(model, pack, packed<K, W>(qdd))), Status::ok) << name;
  stages::virtual_velocities(model, pack);
  stages::inverse_dynamics<P, K>(model, pack);
  for (int l = 0; l < W; ++l) {
    Data one = testing::evaluated(model, motions[l], 0.0);
    virtual_velocities(model, one);
    const std::string at = name + " W " + std::to_string(W) + " lane " + std::to_string(l);
    expect_near(lane(pack.stroke, l), one.stroke, at + " stroke");
    expect_near(lane(pack.phi10, l), one.phi10, at + " phi10");
    expect_near(lane(pack.phi21, l), one.phi21, at + " phi21");
    expect_near(lane(pack.stroke_rate, l), one.stroke_rate, at + " stroke_rate");
    expect_near(lane(pack.jacobian_inverse, l), one.jacobian_inverse, at + " jacobian_inverse");
    expect_near(lane(pack.leg_condition, l), one.leg_condition, at + " leg_condition");
    EXPECT_NEAR(pack.jacobian_condition[l], one.jacobian_condition, 1e-12 * one.jacobian_condition) << at;
    expect_near(lane(pack.stroke_accel, l), one.stroke_accel, at + " stroke_accel");
    for (int i = 0; i < model.legs(); ++i) expect_near(lane(pack.virtual_rates[i], l), one.virtual_rates[i], at);
    expect_near(lane(pack.force, l), one.force, at + " force");
    expect_near(lane(pack.power, l), one.power, at + " power");
  }
}

TEST(Pack, EachLaneIsItsSampleEvaluatedAlone) {
  Random random(71);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 4; ++trial) {
      Mechanism mechanism = random.member(kind);
      if (trial == 1) {  // with friction, whose sign is chosen lane by lane
        for (auto& leg : mechanism.legs) leg.friction = {random.uniform(0.0, 50.0), random.uniform(0.0, 20.0), 0.01};
      }
      const Model model(mechanism);
      const std::string name = kind_name(kind) + " #" + std::to_string(trial);
      // The builds' widths (2 and 4) and a wider one, whichever this build runs.
      testing::with_member_coordinates(model.coordinates(), [&](auto k) {
        constexpr int K = decltype(k)::value;
        check<K, 2>(model, random, name);
        check<K, 4>(model, random, name);
        check<K, 8>(model, random, name);
      });
    }
  }
}

template <int W>
void check_functions() {
  Random random(5);
  std::vector<double> x = {0.0, -0.0, 1e-300, -1e-300, 1e5, -1e5, INFINITY, -INFINITY, NAN, 1e6, 3e7};
  for (int m = -8; m <= 8; ++m) {  // about the multiples of pi/4, where the reduction changes quadrant
    for (const double d : {-1e-9, -1e-15, 0.0, 1e-15, 1e-9}) x.push_back(m * std::atan(1.0) + d);
  }
  for (int i = 0; i < 4000; ++i) x.push_back(random.uniform(-60.0, 60.0));
  for (int i = 0; i < 400; ++i) x.push_back(random.uniform(-1e5, 1e5));
  while (x.size() % W) x.push_back(0.5);
  for (std::size_t s = 0; s < x.size(); s += W) {
    Pack<W> a;
    for (int l = 0; l < W; ++l) a.set(l, x[s + l]);
    const Pack<W> c = cos(a), sine = sin(a);
    for (int l = 0; l < W; ++l) {
      const double v = x[s + l];
      EXPECT_LE(testing::ulps(c[l], std::cos(v)), 2) << "cos " << v << " W " << W;
      EXPECT_LE(testing::ulps(sine[l], std::sin(v)), 2) << "sin " << v << " W " << W;
    }
  }
  // atan2 is the doubles' polynomial lane by lane, signed zeros and axes included.
  std::vector<double> y = {0.0, -0.0, 0.0, -0.0, 1.0, -1.0, 1.0, -1.0, 0.0, 2.0, -3.0, 1e-300};
  std::vector<double> z = {0.0, 0.0, -0.0, -0.0, 0.0, -0.0, -1.0, -1.0, -2.0, 2.0, 3.0, -1e-300};
  for (int i = 0; i < 4000; ++i) {
    y.push_back(random.uniform(-2.0, 2.0));
    z.push_back(random.uniform(-2.0, 2.0));
  }
  for (std::size_t s = 0; s < y.size(); s += W) {
    Pack<W> py, px;
    for (int l = 0; l < W; ++l) py.set(l, y[s + l]), px.set(l, z[s + l]);
    const Pack<W> angle = atan2(py, px);
    for (int l = 0; l < W; ++l) {
      const double one = detail::fast_atan2(y[s + l], z[s + l]);
      EXPECT_LE(testing::ulps(angle[l], one), 1) << y[s + l] << ", " << z[s + l];
      EXPECT_EQ(std::signbit(angle[l]), std::signbit(one)) << y[s + l] << ", " << z[s + l];
    }
  }
}

TEST(Pack, FunctionsAreTheDoublesToRoundOff) {
  check_functions<2>();
  check_functions<4>();
  check_functions<8>();
}

TEST(Pack, LeavesAStageWhereOneOfItsSamplesWould) {
  constexpr int W = 4;
  using P = Pack<W>;
  const Model model;  // the paper's robot
  const VecX home = model.home();
  const std::array<VecX, W> rest = {VecX::Zero(3), VecX::Zero(3), VecX::Zero(3), VecX::Zero(3)};
  for (int l = 0; l < W; ++l) {
    // One lane singular: velocities() says so, as for that sample alone.
    std::array<VecX, W> q = {home, home, home, home};
    q[l] = testing::singular_pose(model);
    DataOf<P> pack(model);
    ASSERT_EQ((stages::positions<P, 3>(model, pack, packed<3, W>(q))), Status::ok);
    EXPECT_EQ((stages::velocities<P, 3>(model, pack, packed<3, W>(rest))), Status::singular_jacobian) << l;
    // One lane with a leg along its Hooke joint's first axis (x0): positions() stops.
    q = {home, home, home, home};
    Data one(model);
    q[l] = Vec3(0.0, 0.0, 0.0);
    const Status alone = positions(model, one, q[l]);
    EXPECT_NE(alone, Status::ok);
    EXPECT_EQ((stages::positions<P, 3>(model, pack, packed<3, W>(q))), alone) << l;
  }
}

}  // namespace
}  // namespace paradyn
