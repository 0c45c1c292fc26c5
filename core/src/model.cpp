#include "paradyn/model.hpp"

#include <cmath>
#include <charconv>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace paradyn {
namespace {

// The shortest text that reads back to `value`.
std::string text(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
}

[[noreturn]] void reject(const std::string& key, const std::string& what) {
  throw std::invalid_argument(key + " " + what);
}

[[noreturn]] void reject(const std::string& key, const std::string& what, double value) {
  reject(key, what + " (got " + text(value) + ")");
}

void require_finite(const std::string& key, double value) {
  if (!std::isfinite(value)) reject(key, "must be a finite number", value);
}

void require_positive(const std::string& key, double value) {
  require_finite(key, value);
  if (!(value > 0.0)) reject(key, "must be positive", value);
}

// Transverse and axial moments of an axisymmetric body about its centre of
// mass: positive transverse, non-negative axial, and the triangle inequality
// I_a <= 2 I_t that every real mass distribution satisfies.
// `transverse_key` names inertia_transverse, or what its default came from.
void require_axial_inertia(const std::string& table, const std::string& transverse_key, double transverse,
                           double axial) {
  require_positive(transverse_key, transverse);
  require_finite(table + ".inertia_axial", axial);
  if (axial < 0.0) reject(table + ".inertia_axial", "must not be negative", axial);
  if (axial > 2.0 * transverse) {
    reject(table + ".inertia_axial", "must not exceed 2 * inertia_transverse", axial);
  }
}

void require_inertia_tensor(const std::string& key, const Mat3& inertia) {
  for (int i = 0; i < 9; ++i) require_finite(key, inertia(i));
  const double scale = inertia.cwiseAbs().maxCoeff();
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    reject(key, "must be symmetric (largest |I - I^T| entry " + text(asymmetry) + ")");
  }
  const Eigen::LLT<Mat3> cholesky(inertia);
  if (scale == 0.0 || cholesky.info() != Eigen::Success) {
    reject(key, "must be positive definite (determinant " + text(inertia.determinant()) + ")");
  }
}

AxialBody axial_body(const std::string& table, double mass, double length,
                     const std::optional<double>& com, const std::optional<double>& transverse,
                     double axial) {
  require_positive(table + ".mass", mass);
  AxialBody body{mass, com.value_or(length / 2.0),
                 transverse.value_or(mass * length * length / 12.0),  // slender rod
                 axial};
  // A derived default names the keys it comes from.
  const std::string length_key = "geometry." + table + "_length";
  require_finite(table + ".com" + (com ? "" : " (default: " + length_key + " / 2)"), body.com);
  const std::string transverse_key =
      table + ".inertia_transverse" +
      (transverse ? "" : " (default slender rod from " + table + ".mass and " + length_key + ")");
  require_axial_inertia(table, transverse_key, body.inertia_transverse, body.inertia_axial);
  return body;
}

}  // namespace

Model::Model(const Parameters& p) : parameters_(p) {
  require_finite("gravity", p.gravity);
  require_positive("geometry.platform_edge", p.platform_edge);
  require_positive("geometry.passive_link_length", p.passive_link_length);
  require_positive("geometry.cylinder_length", p.cylinder_length);
  require_positive("geometry.piston_length", p.piston_length);
  require_positive("geometry.cylinder_offset", p.cylinder_offset);
  require_positive("geometry.base_offset", p.base_offset);
  require_positive("passive_link.mass", p.passive_link_mass);
  require_positive("platform.mass", p.platform_mass);
  for (int i = 0; i < 3; ++i) require_finite("platform.com", p.platform_com(i));

  l4_ = p.platform_edge / std::sqrt(3.0);
  const double home_height = p.passive_link_length + p.base_offset;
  const double home_leg_length = p.piston_length + p.cylinder_offset;
  if (p.base_radius) {
    require_positive("geometry.base_radius", *p.base_radius);
    l0_ = *p.base_radius;
  } else {
    // sin(beta) = (l1 + l6) / (l3 + l5), l0 = (l3 + l5) cos(beta) + l4 (section 4)
    if (!(home_height < home_leg_length)) {
      reject("geometry.passive_link_length",
             "+ geometry.base_offset (" + text(home_height) +
             ") must be less than geometry.piston_length + geometry.cylinder_offset (" +
             text(home_leg_length) + ") to derive the default geometry.base_radius");
    }
    l0_ = std::sqrt(home_leg_length * home_leg_length - home_height * home_height) + l4_;
  }

  cylinder_ = axial_body("cylinder", p.cylinder_mass, p.cylinder_length, p.cylinder_com,
                         p.cylinder_inertia_transverse, p.cylinder_inertia_axial);
  piston_ = axial_body("piston", p.piston_mass, p.piston_length, p.piston_com,
                       p.piston_inertia_transverse, p.piston_inertia_axial);

  // Thin triangular plate about its centroid, platform axes.
  const double plate = p.platform_mass * p.platform_edge * p.platform_edge;
  platform_inertia_ = p.platform_inertia.value_or(Vec3(plate / 24.0, plate / 24.0, plate / 12.0).asDiagonal());
  require_inertia_tensor(p.platform_inertia ? "platform.inertia"
                                            : "platform.inertia (default thin plate from platform.mass and "
                                              "geometry.platform_edge)",
                         platform_inertia_);

  const double pi = std::acos(-1.0);
  azimuth_ = {0.0, 2.0 * pi / 3.0, -2.0 * pi / 3.0};  // eq. (1)
  for (int i = 0; i < kActiveLegs; ++i) {
    const double c = std::cos(azimuth_[i]);
    const double s = std::sin(azimuth_[i]);
    radial_[i] = Vec3(c, s, 0.0);
    tangential_[i] = Vec3(-s, c, 0.0);
    base_joint_[i] = l0_ * radial_[i];
    // At home the ball joint is at (l4 e_i, l1 + l6): the leg lies in the
    // vertical plane through e_i, pointing inwards and up.
    home_elevation_[i] = std::atan2(home_height, l0_ - l4_);
    home_axis_[i] = Vec3(l4_ * c, l4_ * s, home_height) - base_joint_[i];
    home_axis_[i].normalize();
  }
}

}  // namespace paradyn
