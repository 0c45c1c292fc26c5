// The search of assembly modes by many Newton starts: every solution it
// lists holds the legs at their strokes and is a distinct platform pose, the
// pose the strokes came from is among them, and for members with up to three
// coordinates it finds only modes of the proven list.
#include <cmath>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Kind;
using testing::kind_name;
using testing::Random;
using testing::strokes_at;

FoundModes search(const Model& model, const VecX& strokes, int starts = AssemblySearchOptions().starts) {
  Data data(model);
  FoundModes found;
  AssemblySearchOptions options;
  options.starts = starts;
  if (assembly_search(model, data, strokes, found, options) != Status::ok) throw std::runtime_error("search");
  return found;
}

// Each leg's length (UPS) or rod's reach from its slider's line (PUS) at q,
// from the ball joints alone: the legs' conditions, not the stroke function.
double leg_error(const Model& model, const VecX& q, const VecX& strokes) {
  Data data(model);
  if (positions(model, data, q) != Status::ok) throw std::runtime_error("pose");
  double worst = 0.0;
  for (int i = 0; i < model.legs(); ++i) {
    const Leg& leg = model.leg(i);
    const auto* ups = std::get_if<UpsLeg>(&leg.type);
    const auto* pus = std::get_if<PusLeg>(&leg.type);
    const Vec3 centre = ups ? leg.base : Vec3(leg.base + strokes(i) * pus->slider_axis);
    const double length = ups ? ups->closed_length + strokes(i) : pus->rod_length;
    worst = std::max(worst, std::abs((data.ball_joint[i] - centre).norm() - length));
  }
  return worst;
}

TEST(AssemblySearch, SixCoordinateMembersFindTheirPoseAndOnlySolutions) {
  Random random(40);
  for (const Kind kind : {Kind::gough_stewart, Kind::hexaglide}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Model model(random.member(kind));
      const VecX q = random.pose(model);
      const VecX strokes = strokes_at(model, q);
      const FoundModes found = search(model, strokes, 1000);
      EXPECT_FALSE(found.full);
      EXPECT_TRUE(found.box_proven);
      EXPECT_EQ(found.starts, 1000);
      ASSERT_GE(found.count, 1) << kind_name(kind);
      int hits = 0;
      bool original = false;
      for (int m = 0; m < found.count; ++m) {
        const AssemblyMode& mode = found.mode[m];
        EXPECT_FALSE(mode.certified);
        EXPECT_LE(mode.residual, 1e-13) << kind_name(kind);
        EXPECT_LE(leg_error(model, mode.q, strokes), 1e-10) << kind_name(kind);
        original = original || testing::pose_error(model, mode.q, q) <= 1e-9;
        hits += found.hits[m];
        // Distinct platform poses.
        Data a(model), b(model);
        positions(model, a, mode.q);
        for (int other = 0; other < m; ++other) {
          positions(model, b, found.mode[other].q);
          const double apart = (a.platform_position - b.platform_position).norm() / model.characteristic_length() +
                               (a.platform_rotation - b.platform_rotation).cwiseAbs().maxCoeff();
          EXPECT_GT(apart, kSamePose) << kind_name(kind);
        }
      }
      EXPECT_TRUE(original) << kind_name(kind) << ", trial " << trial;
      EXPECT_EQ(hits, found.converged);
    }
  }
}

TEST(AssemblySearch, FindsOnlyProvenModesOfThreeCoordinateMembers) {
  Random random(41);
  for (const Kind kind : {Kind::paper, Kind::tricept, Kind::pus3}) {
    const Model model(random.member(kind));
    const VecX strokes = strokes_at(model, random.pose(model));
    Data data(model);
    AssemblyModes proven;
    ASSERT_EQ(assembly_modes(model, data, strokes, proven), Status::ok);
    ASSERT_TRUE(proven.exhausted && proven.undecided == 0);
    const FoundModes found = search(model, strokes);
    for (int m = 0; m < found.count; ++m) {
      bool listed = false;
      for (int p = 0; p < proven.count; ++p) {
        listed = listed || testing::pose_error(model, found.mode[m].q, proven.mode[p].q) <= 1e-9;
      }
      EXPECT_TRUE(listed) << kind_name(kind) << ": (" << found.mode[m].q.transpose() << ")";
    }
    EXPECT_EQ(found.count, proven.count) << kind_name(kind);
  }
}

TEST(AssemblySearch, EulerAnglesOfOnePoseAreOneMode) {
  // (yaw + pi, pi - pitch, roll + pi) is the free platform's home pose again:
  // Newton reaches it, and the search lists the pose once, by the
  // coordinates nearer home.
  Random random(42);
  const Model model(random.member(Kind::gough_stewart));
  const VecX strokes = strokes_at(model, model.home());
  VecX twin = model.home();
  const double pi = std::acos(-1.0);
  twin.tail<3>() = Vec3(pi, pi, pi);
  Data data(model);
  ASSERT_TRUE(forward_kinematics(model, data, strokes, twin).converged);
  EXPECT_GT(testing::pose_error(model, data.q, model.home()), 1.0);
  EXPECT_LE((data.platform_position - model.platform_origin()).norm(), 1e-12);
  EXPECT_LE((data.platform_rotation - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  const FoundModes found = search(model, strokes, 1000);
  int at_home = 0;
  for (int m = 0; m < found.count; ++m) {
    positions(model, data, found.mode[m].q);
    if ((data.platform_position - model.platform_origin()).norm() <= 1e-9) {
      ++at_home;
      EXPECT_LE(testing::pose_error(model, found.mode[m].q, model.home()), 1e-9);
      EXPECT_GT(found.hits[m], 1);
    }
  }
  EXPECT_EQ(at_home, 1);
}

TEST(AssemblySearch, BadStrokes) {
  Random random(43);
  const Model model(random.member(Kind::gough_stewart));
  Data data(model);
  FoundModes found;
  EXPECT_EQ(assembly_search(model, data, VecX::Zero(3), found), Status::wrong_size);
  VecX strokes = VecX::Zero(6);
  strokes(2) = NAN;
  EXPECT_EQ(assembly_search(model, data, strokes, found), Status::invalid_stroke);
  strokes(2) = -std::get<UpsLeg>(model.leg(2).type).closed_length;
  EXPECT_EQ(assembly_search(model, data, strokes, found), Status::invalid_stroke);
}

}  // namespace
}  // namespace paradyn
