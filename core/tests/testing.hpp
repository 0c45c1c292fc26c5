// Shared helpers of the C++ tests: random robots and motions, seeded.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "paradyn/paradyn.hpp"

namespace paradyn::testing {

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  Vec3 vector(double lo, double hi) { return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }

  // The paper's robot with every dimension and mass scaled by up to +-20 %,
  // and the optional mass properties set: axial inertias, a platform centre
  // of mass offset, a full platform inertia tensor, a user-set base radius.
  Parameters parameters() {
    Parameters p;
    const auto scale = [this](double x) { return x * uniform(0.8, 1.2); };
    p.gravity = scale(p.gravity);
    p.platform_edge = scale(p.platform_edge);
    p.passive_link_length = scale(p.passive_link_length);
    p.cylinder_length = scale(p.cylinder_length);
    p.piston_length = scale(p.piston_length);
    p.cylinder_offset = scale(p.cylinder_offset);
    p.base_offset = scale(p.base_offset);
    p.base_radius = scale(Model(p).base_radius());
    p.passive_link_mass = scale(p.passive_link_mass);
    p.cylinder_mass = scale(p.cylinder_mass);
    p.cylinder_com = uniform(0.2, 0.8) * p.cylinder_length;
    p.cylinder_inertia_transverse = uniform(0.05, 0.5);
    p.cylinder_inertia_axial = uniform(0.0, 2.0) * *p.cylinder_inertia_transverse;
    p.piston_mass = scale(p.piston_mass);
    p.piston_com = uniform(0.2, 0.8) * p.piston_length;
    p.piston_inertia_transverse = uniform(0.05, 0.5);
    p.piston_inertia_axial = uniform(0.0, 2.0) * *p.piston_inertia_transverse;
    p.platform_mass = scale(p.platform_mass);
    p.platform_com = vector(-0.1, 0.1);
    const Mat3 a = Mat3::Identity() + 0.3 * Mat3::Random();
    p.platform_inertia = 0.2 * a * a.transpose();
    return p;
  }

  // A pose inside the workspace, and arbitrary rates and accelerations.
  Vec3 pose(const Model& model) {
    return Vec3(model.home_height() + uniform(-0.1, 0.2), uniform(-0.3, 0.3), uniform(-0.3, 0.3));
  }
  Vec3 rates() { return Vec3(uniform(-0.5, 0.5), uniform(-1.0, 1.0), uniform(-1.0, 1.0)); }

 private:
  std::mt19937 engine_;
};

// The platform's motion q(t) = q0 + qd0 t + qdd0 t^2 / 2, evaluated at t.
struct Motion {
  Vec3 q0, qd0, qdd0;
  Vec3 q(double t) const { return q0 + qd0 * t + 0.5 * qdd0 * t * t; }
  Vec3 qd(double t) const { return qd0 + qdd0 * t; }
};

// Largest difference of two poses, angles compared modulo 2 pi.
inline double pose_error(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a(0) - b(0)), std::abs(wrap_angle(a(1) - b(1))), std::abs(wrap_angle(a(2) - b(2)))});
}

// The strokes of pose q.
inline Vec3 strokes_at(const Model& model, const Vec3& q) {
  Data data(model);
  if (positions(model, data, q) != Status::ok) throw std::runtime_error("pose out of reach");
  return data.stroke;
}

inline Data evaluated(const Model& model, const Motion& m, double t) {
  Data data(model);
  const Status status = evaluate(model, data, m.q(t), m.qd(t), m.qdd0);
  if (status != Status::ok) throw std::runtime_error(describe(status));
  return data;
}

}  // namespace paradyn::testing
