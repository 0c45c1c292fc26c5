// The assembly-mode search: it finds the pose the strokes came from, every
// mode it lists is a solution, the mirror of a solution in the base plane is
// one too, and a dense scan of Newton starts over the whole domain finds no
// solution it missed; for the paper's robot and for every member with up to
// three coordinates.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "../src/chain_pose.hpp"
#include "../src/interval.hpp"
#include "singular_pose.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Kind;
using testing::kind_name;
using testing::Random;
using testing::strokes_at;

// Largest difference of two of the paper's poses, angles modulo 2 pi.
double pose_error(const Vec3& a, const Vec3& b) { return testing::pose_error(Model(), a, b); }

// Index of the listed mode within `tolerance` of q, or -1.
int find(const AssemblyModes& modes, const Vec3& q, double tolerance) {
  for (int m = 0; m < modes.count; ++m) {
    if (pose_error(modes.mode[m].q, q) <= tolerance) return m;
  }
  return -1;
}

AssemblyModes solve(const Model& model, const VecX& strokes) {
  Data data(model);
  AssemblyModes modes;
  if (assembly_modes(model, data, strokes, modes) != Status::ok) throw std::runtime_error("assembly_modes");
  return modes;
}

// The search's proofs rest on these enclosures: every value of the operation
// over the operands' points lies in the result.
TEST(Interval, EnclosuresHoldEverySampledValue) {
  using interval::Interval;
  Random random(20);
  const auto inside = [](double x, Interval r) { return r.lo <= x && x <= r.hi; };
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = trial % 3 == 0 ? 1e-3 : (trial % 3 == 1 ? 1.0 : 10.0);
    const double a0 = random.uniform(-2, 2) * scale, b0 = random.uniform(-2, 2) * scale;
    const Interval a{a0, a0 + random.uniform(0, 1) * scale}, b{b0, b0 + random.uniform(0, 1) * scale};
    for (int k = 0; k <= 20; ++k) {
      // Points of the operands (rounding must not take them outside).
      const double x = std::clamp(a.lo + (a.hi - a.lo) * k / 20.0, a.lo, a.hi);
      const double y = std::clamp(b.hi - (b.hi - b.lo) * k / 20.0, b.lo, b.hi);
      EXPECT_TRUE(inside(x + y, a + b));
      EXPECT_TRUE(inside(x - y, a - b));
      EXPECT_TRUE(inside(x * y, a * b));
      EXPECT_TRUE(inside(x * y, Interval(x) * b));  // a point factor
      EXPECT_TRUE(inside(x * y, a * Interval(y)));
      EXPECT_TRUE(inside(y, Interval(1.0) * b));
      EXPECT_TRUE(inside(x + y, Interval(x) + b));
      EXPECT_TRUE(inside(x - y, a - Interval(y)));
      EXPECT_TRUE(inside(-1.5 * x, -1.5 * a));
      EXPECT_TRUE(inside(x * x, interval::sqr(a)));
      EXPECT_TRUE(inside(std::sin(x), interval::sin(a)));
      EXPECT_TRUE(inside(std::cos(x), interval::cos(a)));
    }
  }
  const double pi = std::acos(-1.0);
  // Extrema inside the interval, not at its ends.
  EXPECT_EQ(interval::cos(Interval{-0.1, 0.2}).hi, 1.0);
  EXPECT_EQ(interval::cos(Interval{3.0, 3.3}).lo, -1.0);
  EXPECT_EQ(interval::sin(Interval{1.5, 1.7}).hi, 1.0);
  EXPECT_EQ(interval::sin(Interval{-pi / 2 - 0.1, -1.5}).lo, -1.0);
  EXPECT_LT(interval::sin(Interval{0.1, 0.2}).hi, 0.2);
  // Exact zeros stay exact: a base axis's zero components add nothing.
  EXPECT_EQ((Interval(0.0) * Interval{1.0, 2.0}).hi, 0.0);
  EXPECT_EQ((Interval{1.0, 2.0} + Interval(0.0)).hi, 2.0);
  // Rounding is outward, and never into subnormal numbers.
  EXPECT_LT(interval::down(1.0), 1.0);
  EXPECT_GT(interval::up(-1.0), -1.0);
  EXPECT_EQ(interval::up(0.0), interval::kTiny);
  EXPECT_EQ(interval::down(0.0), -interval::kTiny);
}

// The chain's pose and its recursion (eq. 11-13, 18, 21) are one template
// for every scalar: compiled for intervals over a box of coordinates, rates
// and accelerations, they enclose the workspace's doubles (positions(),
// velocities(), accelerations(), inverse_dynamics()) at every point of the
// box, for every kind of member. Wide boxes try the interval operations
// over ranges; narrow ones (`width` 1e-9) make the enclosures tight enough
// that any difference between the stages and the template shows.
template <int K>
void expect_chain_enclosed(const Model& model, Random& random, double width) {
  using interval::Interval;
  const auto box_around = [&](double centre, double width) {
    const double c = centre + random.uniform(-1, 1) * width;
    return Interval{c - width, c + width};
  };
  const VecX home = model.home();
  std::array<Interval, K> box;
  ChainOf<Interval, kMaxCoordinates> chain;
  const PassiveChain& layout = Data(model).chain;
  for (int j = 0; j < K; ++j) {
    const bool revolute = model.joint(j).type == JointType::revolute;
    box[j] = box_around(home(j) + random.uniform(-0.05, 0.05),
                        revolute ? width : width * model.characteristic_length());
    chain.rate(j) = box_around(random.uniform(-0.5, 0.5), width);
    chain.accel(j) = box_around(random.uniform(-0.5, 0.5), width);
    chain.joint_type[j] = layout.joint_type[j];
    chain.at_previous_origin[j] = layout.at_previous_origin[j];
  }
  std::array<Mat3Of<Interval>, K> rotation;
  const auto at = [&](int j, const detail::ChainFrame<Interval>& frame, const Vec3Of<Interval>& u,
                      const Vec3Of<Interval>& a) {
    chain.axis[j] = u;
    chain.origin[j] = a;
    rotation[j] = frame.rotation;
    const Body& body = model.joint(j).body;
    place_rigid_body(chain, j, model.chain_masses().rotational[j], frame.rotation, body.com, body.inertia);
  };
  const detail::ChainFrame<Interval> platform = detail::chain_pose<Interval, K>(model, box, at);
  const Vec3Of<Interval> platform_position = platform(model.platform_origin());
  chain_velocities<K>(chain);
  chain_accelerations<K>(chain);
  chain_wrenches<K>(chain, model.chain_masses(), Vec3(0.0, 0.0, -model.gravity()));

  const auto inside = [](const auto& value, const auto& enclosure) {
    for (int k = 0; k < value.size(); ++k) {
      if (!enclosure(k).contains(value(k))) return false;
    }
    return true;
  };
  const auto point_in = [&](const auto& intervals) {
    VecX x(K);
    for (int j = 0; j < K; ++j) {
      x(j) = std::clamp(random.uniform(intervals(j).lo, intervals(j).hi), intervals(j).lo, intervals(j).hi);
    }
    return x;
  };
  Data data(model);
  for (int sample = 0; sample < 20; ++sample) {
    VecX q(K);
    for (int j = 0; j < K; ++j) q(j) = std::clamp(random.uniform(box[j].lo, box[j].hi), box[j].lo, box[j].hi);
    // The stages stop at a leg's singularity or limit; the chain is placed
    // and moved before any leg's status.
    positions(model, data, q);
    velocities(model, data, point_in(chain.rate));
    accelerations(model, data, point_in(chain.accel));
    inverse_dynamics(model, data);
    for (int j = 0; j < K; ++j) {
      SCOPED_TRACE("joint " + std::to_string(j));
      EXPECT_TRUE(inside(data.chain.axis[j], chain.axis[j]));
      EXPECT_TRUE(inside(data.chain.origin[j], chain.origin[j]));
      EXPECT_TRUE(inside(data.chain_rotation[j].reshaped(), rotation[j].reshaped()));
      EXPECT_TRUE(inside(data.chain.omega[j], chain.omega[j]));
      EXPECT_TRUE(inside(data.chain.velocity[j], chain.velocity[j]));
      EXPECT_TRUE(inside(data.chain.epsilon[j], chain.epsilon[j]));
      EXPECT_TRUE(inside(data.chain.acceleration[j], chain.acceleration[j]));
      EXPECT_TRUE(chain.generalized_force(j).contains(data.chain.generalized_force(j)));
    }
    EXPECT_TRUE(inside(data.platform_rotation.reshaped(), platform.rotation.reshaped()));
    EXPECT_TRUE(inside(data.platform_position, platform_position));
  }
  // Not vacuously: the enclosures are bounded (by a little more than the
  // spread of the box, which outermost-first products overestimate).
  for (int k = 0; k < 3; ++k) EXPECT_LT(platform_position(k).width(), 2.0 * model.characteristic_length());
}

TEST(Interval, ChainOverABoxEnclosesEveryMotionInIt) {
  Random random(23);
  for (const Kind kind : testing::kKinds) {
    SCOPED_TRACE(kind_name(kind));
    for (int trial = 0; trial < 6; ++trial) {
      const Model model(random.member(kind));
      const double width = trial % 2 == 0 ? 0.05 : 1e-9;
      testing::with_member_coordinates(
          model.coordinates(), [&](auto k) { expect_chain_enclosed<decltype(k)::value>(model, random, width); });
    }
  }
}

TEST(AssemblyModes, FindTheOriginalPoseAndOnlySolutions) {
  Random random(21);
  const double pi = std::acos(-1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Model model = trial == 0 ? Model() : Model(random.parameters());
    // Half near home, half anywhere in the domain (up to 2 m above or below the base).
    const Vec3 q = trial % 2 ? Vec3(random.pose(model))
                             : Vec3(random.uniform(-2.0, 2.0), random.uniform(-pi, pi), random.uniform(-pi, pi));
    const Vec3 strokes = strokes_at(model, q);
    const AssemblyModes modes = solve(model, strokes);
    EXPECT_TRUE(modes.exhausted);
    EXPECT_EQ(modes.undecided, 0);
    EXPECT_GE(find(modes, q, 1e-12), 0) << "trial " << trial;
    for (int m = 0; m < modes.count; ++m) {
      const AssemblyMode& mode = modes.mode[m];
      EXPECT_TRUE(mode.certified);
      EXPECT_LE(mode.residual, 1e-13);
      EXPECT_NEAR((strokes_at(model, mode.q) - strokes).cwiseAbs().maxCoeff(), mode.residual, 1e-16);
      EXPECT_GT(mode.q(1), -pi);
      EXPECT_LE(mode.q(1), pi);
      EXPECT_GT(mode.q(2), -pi);
      EXPECT_LE(mode.q(2), pi);
      // Reflecting the pose in the base plane, (z, a1, a2) -> (-z, -a1, -a2),
      // keeps every leg's length: the mirror is listed too.
      EXPECT_GE(find(modes, -mode.q, 1e-11), 0) << "mirror of mode " << m << ", trial " << trial;
      for (int other = 0; other < m; ++other) EXPECT_GT(pose_error(modes.mode[other].q, mode.q), 1e-6);
    }
  }
}

// Newton from a grid of starts covering the search domain, z in
// [-(l4 + L_min), l4 + L_min] and both angles over the whole circle: every
// solution it converges to must be listed. This is the independent check that
// the interval search is complete.
TEST(AssemblyModes, DenseScanOfNewtonStartsFindsNothingMissed) {
  Random random(22);
  constexpr int kZ = 12, kAngles = 24;
  for (int trial = 0; trial < 8; ++trial) {
    const Model model = trial == 0 ? Model() : Model(random.parameters());
    const Vec3 strokes = strokes_at(model, Vec3(random.pose(model)));
    const AssemblyModes modes = solve(model, strokes);
    ASSERT_TRUE(modes.exhausted);
    const double home_length = std::get<UpsLeg>(model.leg(0).type).closed_length;
    const double z_range = model.paper()->platform_radius + home_length + strokes.minCoeff();
    const double pi = std::acos(-1.0);
    NewtonOptions options;
    options.max_iterations = 60;
    Data data(model);
    int converged = 0;
    std::array<int, AssemblyModes::kCapacity> hits{};
    for (int a = 0; a < kZ; ++a)
      for (int b = 0; b < kAngles; ++b)
        for (int c = 0; c < kAngles; ++c) {
          const Vec3 start(-z_range + 2.0 * z_range * (a + 0.5) / kZ, -pi + 2.0 * pi * (b + 0.5) / kAngles,
                           -pi + 2.0 * pi * (c + 0.5) / kAngles);
          if (forward_kinematics(model, data, strokes, start, options).status != Status::ok) continue;
          ++converged;
          const int m = find(modes, data.q, 1e-9);
          EXPECT_GE(m, 0) << "missed (" << data.q.transpose() << "), trial " << trial;
          if (m >= 0) ++hits[m];
        }
    EXPECT_GT(converged, kZ * kAngles * kAngles / 4);
    // Every listed mode has a basin the scan falls into.
    for (int m = 0; m < modes.count; ++m) EXPECT_GT(hits[m], 0) << "mode " << m << ", trial " << trial;
  }
}

TEST(AssemblyModes, SymmetricStrokesHaveSolutionsOnTheSymmetryPlanes) {
  // Equal strokes: the level platform at home is a solution at alpha = 0
  // exactly, which an exact mid-point cut would straddle.
  const Model model;
  const AssemblyModes modes = solve(model, Vec3::Zero());
  EXPECT_TRUE(modes.exhausted);
  EXPECT_EQ(modes.undecided, 0);
  EXPECT_EQ(modes.count, 8);
  const int home = find(modes, Vec3(model.home()), 1e-14);
  ASSERT_GE(home, 0);
  EXPECT_TRUE(modes.mode[home].certified);
}

TEST(AssemblyModes, UnreachableAndInvalidStrokes) {
  const Model model;
  Data data(model);
  AssemblyModes modes;
  // Leg A 5 m longer than B and C: the platform cannot span the difference.
  ASSERT_EQ(assembly_modes(model, data, Vec3(5.0, 0.0, 0.0), modes), Status::ok);
  EXPECT_EQ(modes.count, 0);
  EXPECT_TRUE(modes.exhausted);
  // Legs too short to reach the platform from the base joints at all.
  const double l35 = std::get<UpsLeg>(model.leg(0).type).closed_length;
  ASSERT_EQ(assembly_modes(model, data, Vec3::Constant(0.1 - l35), modes), Status::ok);
  EXPECT_EQ(modes.count, 0);
  EXPECT_TRUE(modes.exhausted);
  EXPECT_EQ(assembly_modes(model, data, Vec3(NAN, 0.0, 0.0), modes), Status::invalid_stroke);
  EXPECT_EQ(assembly_modes(model, data, Vec3(0.0, -l35, 0.0), modes), Status::invalid_stroke);
}

TEST(AssemblyModes, SingularStrokesListTheSingularPoseUncertified) {
  // On the singular locus two modes meet: no box around the double solution
  // can be certified, and the search says so.
  const Model model;
  const Vec3 q = testing::singular_pose(model);
  const AssemblyModes modes = solve(model, strokes_at(model, q));
  EXPECT_TRUE(modes.exhausted);
  EXPECT_GT(modes.undecided, 0);
  const int m = find(modes, q, 1e-5);
  ASSERT_GE(m, 0);
  EXPECT_FALSE(modes.mode[m].certified);
  EXPECT_LE(modes.mode[m].residual, 1e-12);
}

// A member with one coordinate: z along z0, one UPS leg from (0.7, 0, 0) to
// the ball joint (0.2, 0, z): the leg's length L gives z = +-sqrt(L^2 - 0.5^2).
Mechanism slider_on_one_leg() { return testing::one_leg_on_z(Vec3(0.7, 0.0, 0.0), Vec3(0.2, 0.0, 0.0), Vec3::UnitY()); }

// Two coordinates, z along z0 then alpha about x through G, and two UPS legs
// in the y-z plane.
Mechanism planar_pair() {
  Mechanism m;
  const Vec3 G(0.0, 0.0, 1.0);
  m.platform.origin = G;
  ChainJointParameters z, alpha;
  z.name = "z";
  z.joint = JointType::prismatic;
  z.axis = Vec3::UnitZ();
  z.home = 1.0;
  alpha.name = "alpha";
  alpha.joint = JointType::revolute;
  alpha.axis = Vec3::UnitX();
  alpha.point = G;
  m.chain = {z, alpha};
  for (const double side : {-1.0, 1.0}) {
    LegParameters leg;
    leg.name = side < 0 ? "A" : "B";
    leg.base = Vec3(0.0, 0.8 * side, 0.0);
    leg.platform = Vec3(0.0, 0.3 * side, 0.0);
    leg.hooke_axis = Vec3::UnitX();
    m.legs.push_back(leg);
  }
  return m;
}

VecX single(double x) { return VecX::Constant(1, x); }

// A pose anywhere in the search domain: prismatic coordinates within one
// characteristic length of home, revolute ones anywhere; one the legs can take.
VecX anywhere(Random& random, const Model& model) {
  const double pi = std::acos(-1.0);
  Data data(model);
  while (true) {
    VecX q = model.home();
    for (int j = 0; j < model.coordinates(); ++j) {
      q(j) = model.joint(j).type == JointType::revolute ? random.uniform(-pi, pi)
                                                         : q(j) + random.uniform(-1.0, 1.0) * model.characteristic_length();
    }
    if (positions(model, data, q) == Status::ok) return q;
  }
}

// Index of the listed mode within `tolerance` of q, or -1 (any member).
int find_in(const Model& model, const AssemblyModes& modes, const VecX& q, double tolerance) {
  for (int m = 0; m < modes.count; ++m) {
    if (testing::pose_error(model, modes.mode[m].q, q) <= tolerance) return m;
  }
  return -1;
}

TEST(AssemblyModes, OneCoordinateHasBothClosedFormSolutions) {
  const Model model(slider_on_one_leg());
  const double length = std::hypot(0.5, 1.0) + 0.2;
  const AssemblyModes modes = solve(model, single(0.2));
  EXPECT_TRUE(modes.exhausted);
  EXPECT_EQ(modes.undecided, 0);
  ASSERT_EQ(modes.count, 2);
  const double z = std::sqrt(length * length - 0.25);
  EXPECT_GE(find_in(model, modes, single(z), 1e-13), 0);
  EXPECT_GE(find_in(model, modes, single(-z), 1e-13), 0);
  // Too short to reach the slider's line: none.
  const AssemblyModes none = solve(model, single(0.4 - std::hypot(0.5, 1.0)));
  EXPECT_TRUE(none.exhausted);
  EXPECT_EQ(none.count, 0);
}

// Every member with up to three coordinates: the original pose is listed,
// every mode is a solution on the legs' branches (a PUS slider's other root
// is not a mode), certified, and Newton from a grid of starts over the
// search domain finds no mode the search missed.
TEST(AssemblyModes, EveryMemberUpToThreeCoordinates) {
  Random random(23);
  std::vector<std::pair<std::string, Model>> members = {{"one coordinate", Model(slider_on_one_leg())},
                                                        {"planar pair", Model(planar_pair())}};
  for (const Kind kind : {Kind::paper, Kind::tricept, Kind::pus3}) {
    for (int r = 0; r < 3; ++r) members.emplace_back(kind_name(kind), Model(random.member(kind)));
  }
  const double pi = std::acos(-1.0);
  for (const auto& [name, model] : members) {
    const int k = model.coordinates();
    for (int trial = 0; trial < 4; ++trial) {
      const VecX q = trial % 2 ? random.pose(model) : anywhere(random, model);
      const VecX strokes = strokes_at(model, q);
      const AssemblyModes modes = solve(model, strokes);
      ASSERT_TRUE(modes.exhausted) << name;
      EXPECT_EQ(modes.undecided, 0) << name;
      EXPECT_GE(find_in(model, modes, q, 1e-11), 0) << name << ", trial " << trial;
      for (int m = 0; m < modes.count; ++m) {
        EXPECT_TRUE(modes.mode[m].certified) << name;
        EXPECT_LE(modes.mode[m].residual, 1e-13) << name;
        EXPECT_LE((strokes_at(model, modes.mode[m].q) - strokes).cwiseAbs().maxCoeff(), 1e-13) << name;
      }
      if (trial > 1) continue;
      // The dense scan: 32 values along twice each prismatic coordinate's
      // range (the search's own, which the scan must not trust), 24 along
      // each revolute one's circle; every solution lies within the range.
      bool proven = false;
      const double reach = assembly_reach(model, strokes, proven);
      ASSERT_TRUE(proven) << name;
      std::array<int, 3> counts{};
      int total = 1;
      for (int j = 0; j < k; ++j) total *= counts[j] = model.joint(j).type == JointType::revolute ? 24 : 32;
      NewtonOptions options;
      options.max_iterations = 60;
      Data data(model);
      int converged = 0;
      std::array<int, AssemblyModes::kCapacity> hits{};
      for (int index = 0; index < total; ++index) {
        VecX start(k);
        for (int j = 0, rest = index; j < k; rest /= counts[j], ++j) {
          const double u = (rest % counts[j] + 0.5) / counts[j];
          start(j) = model.joint(j).type == JointType::revolute ? -pi + 2.0 * pi * u
                                                                 : model.joint(j).home + 2.0 * reach * (2.0 * u - 1.0);
        }
        if (forward_kinematics(model, data, strokes, start, options).status != Status::ok) continue;
        ++converged;
        for (int j = 0; j < k; ++j) {
          if (model.joint(j).type == JointType::prismatic) {
            EXPECT_LE(std::abs(data.q(j) - model.joint(j).home), reach) << name << ": beyond assembly_reach()";
          }
        }
        const int m = find_in(model, modes, data.q, 1e-9);
        EXPECT_GE(m, 0) << name << ": missed (" << data.q.transpose() << ")";
        if (m >= 0) ++hits[m];
      }
      EXPECT_GT(converged, total / 20) << name;
      for (int m = 0; m < modes.count; ++m) EXPECT_GT(hits[m], 0) << name << ": mode " << m;
    }
  }
}

TEST(AssemblyModes, WrongSizesAndMoreThanThreeCoordinates) {
  Random random(24);
  const Model stewart(random.member(Kind::gough_stewart));
  Data data(stewart);
  AssemblyModes modes;
  EXPECT_EQ(assembly_modes(stewart, data, VecX::Zero(6), modes), Status::wrong_size);
  const Model paper;
  Data paper_data(paper);
  EXPECT_EQ(assembly_modes(paper, paper_data, VecX::Zero(2), modes), Status::wrong_size);
}

TEST(AssemblyModes, BudgetStopsTheSearchVisibly) {
  const Model model;
  Data data(model);
  AssemblyModes modes;
  AssemblyModeOptions options;
  options.max_boxes = 10;
  ASSERT_EQ(assembly_modes(model, data, Vec3::Zero(), modes, options), Status::ok);
  EXPECT_FALSE(modes.exhausted);
  EXPECT_EQ(modes.boxes, 11);
}

}  // namespace
}  // namespace paradyn
