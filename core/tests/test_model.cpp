// The Model: the paper's derived geometry, and one line naming the key for
// every bad parameter of the paper's robot and of a member of the family.
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

using testing::Kind;
using testing::Random;

template <typename Description>
std::string rejection(const Description& d) {
  try {
    Model model(d);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(Model, PaperExampleDerivedGeometry) {
  const Model model;
  const PaperRobot& paper = *model.paper();
  // Section 4: beta = 30 deg, l4 = 0.4330 m, l0 = 1.7321 m.
  EXPECT_NEAR(model.leg(0).home_elevation, std::acos(-1.0) / 6.0, 1e-15);
  EXPECT_NEAR(paper.platform_radius, 0.75 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(paper.base_radius, 1.5 * std::cos(std::acos(-1.0) / 6.0) + 0.75 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(paper.base_radius, 1.7321, 5e-5);
  EXPECT_DOUBLE_EQ(*paper.parameters.cylinder_com, 0.6);
  EXPECT_DOUBLE_EQ(std::get<UpsLeg>(model.leg(0).type).cylinder.inertia_transverse, 2.5 * 1.2 * 1.2 / 12.0);
  EXPECT_DOUBLE_EQ(std::get<UpsLeg>(model.leg(0).type).piston.com, 0.625);  // from A3
  EXPECT_DOUBLE_EQ((*paper.parameters.platform_inertia)(2, 2), 5.0 * 0.75 * 0.75 / 12.0);
  EXPECT_DOUBLE_EQ((*paper.parameters.platform_inertia)(0, 0), 5.0 * 0.75 * 0.75 / 24.0);
  EXPECT_DOUBLE_EQ(model.characteristic_length(), paper.platform_radius);
  EXPECT_EQ(model.coordinates(), 3);
  EXPECT_EQ(model.joint(0).name, "z");
  EXPECT_EQ(model.leg(2).name, "C");
}

TEST(Model, DerivedDefaultsFollowTheGivenValues) {
  Parameters p;
  p.cylinder_length = 2.0;
  p.cylinder_mass = 3.0;
  p.platform_edge = 1.0;
  const Model model(p);
  EXPECT_DOUBLE_EQ(std::get<UpsLeg>(model.leg(0).type).cylinder.com, 1.0);
  EXPECT_DOUBLE_EQ(std::get<UpsLeg>(model.leg(0).type).cylinder.inertia_transverse, 1.0);
  EXPECT_NEAR(model.paper()->base_radius, std::sqrt(1.5 * 1.5 - 0.75 * 0.75) + 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(Model, TheChainsLastBodyCarriesThePlatform) {
  // The last body = its link and the platform as one rigid body: the same
  // mass, first moment and second moment about the base origin.
  Random random(17);
  for (const Kind kind : {Kind::paper, Kind::gough_stewart, Kind::tricept}) {
    const Model model(random.member(kind));
    const ChainJoint& last = model.joint(model.coordinates() - 1);
    const Body& platform = model.platform();
    const Vec3 link_com = last.point + last.link.com, platform_com = model.platform_origin() + platform.com;
    const Vec3 body_com = last.point + last.body.com;
    EXPECT_NEAR(last.body.mass, last.link.mass + platform.mass, 1e-12);
    EXPECT_LT((last.body.mass * body_com - last.link.mass * link_com - platform.mass * platform_com).norm(), 1e-12);
    const auto about_origin = [](const Mat3& inertia, double mass, const Vec3& c) {
      return Mat3(inertia + mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose()));
    };
    const Mat3 sum = about_origin(last.link.inertia, last.link.mass, link_com) +
                     about_origin(platform.inertia, platform.mass, platform_com);
    EXPECT_LT((about_origin(last.body.inertia, last.body.mass, body_com) - sum).norm(), 1e-10 * (1.0 + sum.norm()));
  }
}

TEST(Model, PaperRejectionsNameTheKey) {
  const auto expect = [](const std::function<void(Parameters&)>& set, const std::string& start) {
    Parameters p;
    set(p);
    EXPECT_EQ(rejection(p).rfind(start, 0), 0u) << rejection(p);
  };
  expect([](Parameters& p) { p.cylinder_mass = -1.0; }, "cylinder.mass must be positive");
  expect([](Parameters& p) { p.platform_edge = 0.0; }, "geometry.platform_edge must be positive");
  expect([](Parameters& p) { p.piston_length = std::nan(""); }, "geometry.piston_length must be a finite number");
  expect([](Parameters& p) { p.gravity = INFINITY; }, "gravity must be a finite number");
  expect([](Parameters& p) { p.piston_inertia_axial = -0.1; }, "piston.inertia_axial must not be negative");
  expect([](Parameters& p) {
    Mat3 asymmetric = Mat3::Identity();
    asymmetric(0, 1) = 0.1;
    p.platform_inertia = asymmetric;
  }, "platform.inertia must be symmetric");
  expect([](Parameters& p) { p.platform_inertia = Vec3(1.0, -1.0, 1.0).asDiagonal(); },
         "platform.inertia must be positive definite");
  expect([](Parameters& p) { p.platform_inertia = Vec3(1.0, 1.0, 3.0).asDiagonal(); },
         "platform.inertia must satisfy the triangle inequality");
  expect([](Parameters& p) { p.singularity_condition = 0.5; }, "limits.singularity_condition must exceed 1");
  Parameters p;
  p.passive_link_length = 2.0;  // taller than the legs: no default base radius
  EXPECT_EQ(rejection(p).rfind("geometry.passive_link_length", 0), 0u);
  p.base_radius = 1.0;
  EXPECT_EQ(rejection(p), "");
}

TEST(Model, FamilyRejectionsNameTheKey) {
  Random random(1);
  const Mechanism stewart = random.member(Kind::gough_stewart);
  const Mechanism hexaglide = random.member(Kind::hexaglide);
  const auto expect = [](Mechanism m, const std::function<void(Mechanism&)>& set, const std::string& start) {
    set(m);
    EXPECT_EQ(rejection(m).rfind(start, 0), 0u) << rejection(m);
  };
  EXPECT_EQ(rejection(stewart), "");
  expect(hexaglide, [](Mechanism& m) { m.legs[2].axis = Vec3::Zero(); }, "leg.C.axis must be a non-zero vector");
  expect(stewart, [](Mechanism& m) { m.legs.pop_back(); },
         "6 chain joints but 5 legs: the actuator forces need as many legs as coordinates");
  expect(stewart, [](Mechanism& m) { m.chain.clear(); m.legs.clear(); }, "chain must have 1 to 6 joints (got 0)");
  expect(stewart, [](Mechanism& m) { m.legs[1].name = "A"; }, "leg.A is named twice");
  expect(stewart, [](Mechanism& m) { m.chain[3].name = "2nd"; }, "chain.2nd.name must be a name of letters");
  expect(stewart, [](Mechanism& m) { m.chain[3].point.reset(); }, "chain.yaw.point is required for a revolute joint");
  expect(stewart, [](Mechanism& m) { m.chain[0].axis(1) = NAN; }, "chain.x.axis[1] must be a finite number");
  expect(stewart, [&](Mechanism& m) {
    m.legs[0].hooke_axis = m.platform.origin + m.legs[0].platform - m.legs[0].base;
  }, "leg.A.hooke_axis lies along the leg at home");
  expect(stewart, [](Mechanism& m) { m.legs[0].cylinder.mass = -2.0; }, "leg.A.cylinder.mass must not be negative");
  expect(stewart, [](Mechanism& m) { m.legs[0].closed_length = 0.0; }, "leg.A.closed_length must be positive");
  expect(stewart, [](Mechanism& m) { m.legs[0].axis = Vec3::UnitZ(); }, "leg.A.axis is for PUS and RUS legs");
  expect(stewart, [](Mechanism& m) { m.platform.inertia.reset(); }, "platform.inertia is required");
  expect(stewart, [](Mechanism& m) { m.chain[4].inertia = Vec3(1.0, 1.0, 3.0).asDiagonal(); },
         "chain.pitch.inertia must satisfy the triangle inequality");
  expect(hexaglide, [](Mechanism& m) {
    const Vec3 n0 = m.platform.origin + m.legs[4].platform - m.legs[4].base;
    m.legs[4].axis = n0.cross(m.legs[4].hooke_axis);  // perpendicular to the rod
  }, "leg.E has its rod perpendicular to its slider at home");
  expect(hexaglide, [](Mechanism& m) { m.legs[0].axis.reset(); }, "leg.A.axis is required for a PUS leg");
  // Every leg on one point of the platform: the legs cannot fix its turning.
  expect(stewart, [](Mechanism& m) {
    for (auto& leg : m.legs) leg.platform = Vec3(0.1, 0.0, 0.0);
  }, "the home pose: Jacobian singular");
}

}  // namespace
}  // namespace paradyn
