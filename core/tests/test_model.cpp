#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "testing.hpp"

namespace paradyn {
namespace {

std::string rejection(const Parameters& p) {
  try {
    Model model(p);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(Model, PaperExampleDerivedGeometry) {
  const Model model;
  // Section 4: beta = 30 deg, l4 = 0.4330 m, l0 = 1.7321 m.
  EXPECT_NEAR(model.home_elevation(0), std::acos(-1.0) / 6.0, 1e-15);
  EXPECT_NEAR(model.platform_radius(), 0.75 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(model.base_radius(), 1.5 * std::cos(std::acos(-1.0) / 6.0) + 0.75 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(model.base_radius(), 1.7321, 5e-5);
  EXPECT_DOUBLE_EQ(model.cylinder().com, 0.6);
  EXPECT_DOUBLE_EQ(model.cylinder().inertia_transverse, 2.5 * 1.2 * 1.2 / 12.0);
  EXPECT_DOUBLE_EQ(model.piston().com, 0.625);
  EXPECT_DOUBLE_EQ(model.platform_inertia()(2, 2), 5.0 * 0.75 * 0.75 / 12.0);
  EXPECT_DOUBLE_EQ(model.platform_inertia()(0, 0), 5.0 * 0.75 * 0.75 / 24.0);
}

TEST(Model, DerivedDefaultsFollowTheGivenValues) {
  Parameters p;
  p.cylinder_length = 2.0;
  p.cylinder_mass = 3.0;
  p.platform_edge = 1.0;
  const Model model(p);
  EXPECT_DOUBLE_EQ(model.cylinder().com, 1.0);
  EXPECT_DOUBLE_EQ(model.cylinder().inertia_transverse, 1.0);
  EXPECT_NEAR(model.base_radius(), std::sqrt(1.5 * 1.5 - 0.75 * 0.75) + 1.0 / std::sqrt(3.0), 1e-15);
}

TEST(Model, RejectionsNameTheKey) {
  Parameters p;
  p.cylinder_mass = -1.0;
  EXPECT_EQ(rejection(p).rfind("cylinder.mass must be positive", 0), 0u) << rejection(p);

  p = Parameters();
  p.platform_edge = 0.0;
  EXPECT_EQ(rejection(p).rfind("geometry.platform_edge must be positive", 0), 0u);

  p = Parameters();
  p.piston_length = std::nan("");
  EXPECT_EQ(rejection(p).rfind("geometry.piston_length must be a finite number", 0), 0u);

  p = Parameters();
  p.gravity = INFINITY;
  EXPECT_EQ(rejection(p).rfind("gravity must be a finite number", 0), 0u);

  p = Parameters();
  p.piston_inertia_axial = -0.1;
  EXPECT_EQ(rejection(p).rfind("piston.inertia_axial must not be negative", 0), 0u);

  p = Parameters();
  Mat3 asymmetric = Mat3::Identity();
  asymmetric(0, 1) = 0.1;
  p.platform_inertia = asymmetric;
  EXPECT_EQ(rejection(p).rfind("platform.inertia must be symmetric", 0), 0u);

  p = Parameters();
  p.platform_inertia = Vec3(1.0, -1.0, 1.0).asDiagonal();
  EXPECT_EQ(rejection(p).rfind("platform.inertia must be positive definite", 0), 0u);

  p = Parameters();
  p.passive_link_length = 2.0;  // taller than the legs: no default base radius
  EXPECT_EQ(rejection(p).rfind("geometry.passive_link_length", 0), 0u);
  p.base_radius = 1.0;
  EXPECT_EQ(rejection(p), "");
}

}  // namespace
}  // namespace paradyn
