// Shared helpers of the C++ tests: random members of the family and their
// motions, seeded.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "paradyn/paradyn.hpp"

namespace paradyn::testing {

// The members the tests draw from: the paper's robot, and one of each shape
// of docs/mechanisms.md's presets.
enum class Kind { paper, gough_stewart, tricept, hexaglide, pus3, rus_stewart, delta };
inline const std::vector<Kind> kKinds = {Kind::paper, Kind::gough_stewart, Kind::tricept, Kind::hexaglide,
                                         Kind::pus3,  Kind::rus_stewart,   Kind::delta};
// f(std::integral_constant<int, K>) for a random member's k: 3 or 6, the
// only counts of kKinds' shapes, so that a test templated on K compiles
// only those two. Any other k is a failure of the test, not a skip.
template <typename F>
void with_member_coordinates(int k, F&& f) {
  if (k == 3) {
    f(std::integral_constant<int, 3>{});
  } else if (k == 6) {
    f(std::integral_constant<int, 6>{});
  } else {
    throw std::logic_error("a random member has " + std::to_string(k) + " coordinates, not 3 or 6");
  }
}

inline std::string kind_name(Kind kind) {
  switch (kind) {
    case Kind::paper: return "paper";
    case Kind::gough_stewart: return "gough_stewart";
    case Kind::tricept: return "tricept";
    case Kind::hexaglide: return "hexaglide";
    case Kind::pus3: return "pus3";
    case Kind::rus_stewart: return "rus_stewart";
    case Kind::delta: return "delta";
  }
  return "";
}

// A member with one coordinate, z along z0 (1 at home, G = (0, 0, z)), and
// one massless UPS leg from `base` to its ball joint `platform` from G.
inline Mechanism one_leg_on_z(const Vec3& base, const Vec3& platform, const Vec3& hooke_axis) {
  Mechanism m;
  m.platform.origin = Vec3(0.0, 0.0, 1.0);
  ChainJointParameters z;
  z.name = "z";
  z.joint = JointType::prismatic;
  z.axis = Vec3::UnitZ();
  z.home = 1.0;
  m.chain = {z};
  LegParameters leg;
  leg.name = "A";
  leg.base = base;
  leg.platform = platform;
  leg.hooke_axis = hooke_axis;
  m.legs = {leg};
  return m;
}

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  Vec3 vector(double lo, double hi) { return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); }
  Mat3 rotation() {
    const Eigen::Quaterniond q(Eigen::Vector4d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
    return q.normalized().toRotationMatrix();
  }
  // A real body's inertia tensor: principal moments that satisfy the
  // triangle inequality, in random axes.
  Mat3 inertia(double scale) {
    Vec3 moments;
    do {
      moments = scale * vector(0.2, 1.0);
    } while (moments.maxCoeff() > moments.sum() - moments.maxCoeff());
    const Mat3 r = rotation();
    return r * moments.asDiagonal() * r.transpose();
  }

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
    p.base_radius = scale(Model(p).paper()->base_radius);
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
    p.platform_inertia = inertia(0.2);
    return p;
  }

  // A random member of the kind, with masses everywhere (off-centre coms,
  // full inertia tensors) and a home pose well away from singularities.
  Mechanism member(Kind kind) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      Mechanism m = draw(kind);
      try {
        const Model model(m);
        Data data(model);
        positions(model, data, model.home());
        velocities(model, data, VecX::Zero(model.coordinates()));
        if (data.jacobian_condition < 30.0 && data.leg_condition.maxCoeff() < 30.0) return m;
      } catch (const std::invalid_argument&) {
      }
    }
    throw std::runtime_error("no well-conditioned " + kind_name(kind));
  }

  // A pose near home (about 5 % of the robot's size, 0.15 rad), and rates.
  VecX pose(const Model& model) {
    VecX q = model.home();
    for (int j = 0; j < model.coordinates(); ++j) {
      q(j) += model.joint(j).type == JointType::revolute ? uniform(-0.15, 0.15)
                                                         : uniform(-0.05, 0.05) * size_of(model);
    }
    return q;
  }
  VecX rates(const Model& model) {
    VecX qd(model.coordinates());
    for (int j = 0; j < model.coordinates(); ++j) {
      qd(j) = model.joint(j).type == JointType::revolute ? uniform(-1.0, 1.0) : uniform(-0.5, 0.5) * size_of(model);
    }
    return qd;
  }

 private:
  static double size_of(const Model& model) { return model.characteristic_length(); }

  AxialBodyParameters rod(double length, bool axial) {
    AxialBodyParameters b;
    b.mass = uniform(0.5, 3.0);
    b.com = uniform(0.2, 0.8) * length;
    b.inertia_transverse = b.mass * length * length * uniform(0.03, 0.12);
    b.inertia_axial = axial ? uniform(0.0, 0.2) * *b.inertia_transverse : 0.0;
    b.length = length * uniform(0.5, 1.0);
    return b;
  }

  void platform(Mechanism& m, const Vec3& origin, double radius) {
    m.gravity = uniform(5.0, 12.0);
    m.platform.origin = origin;
    m.platform.mass = uniform(2.0, 20.0);
    m.platform.com = radius * vector(-0.2, 0.2);
    m.platform.inertia = inertia(m.platform.mass * radius * radius * 0.3);
  }

  ChainJointParameters joint(const char* name, JointType type, const Vec3& axis, const Vec3& point, double home = 0.0) {
    ChainJointParameters j;
    j.name = name;
    j.joint = type;
    j.axis = axis;
    j.point = point;
    j.home = home;
    return j;
  }

  // x, y, z along the base axes, then yaw, pitch, roll about z, y, x through G.
  void free_platform(Mechanism& m, const Vec3& G) {
    const auto P = JointType::prismatic, R = JointType::revolute;
    m.chain = {joint("x", P, Vec3::UnitX(), Vec3::Zero(), G(0)), joint("y", P, Vec3::UnitY(), Vec3::Zero(), G(1)),
               joint("z", P, Vec3::UnitZ(), Vec3::Zero(), G(2)), joint("yaw", R, Vec3::UnitZ(), G),
               joint("pitch", R, Vec3::UnitY(), G), joint("roll", R, Vec3::UnitX(), G)};
  }

  LegParameters ups(const std::string& name, const Vec3& base, const Vec3& platform, const Vec3& G) {
    LegParameters leg;
    leg.name = name;
    leg.kind = LegKind::ups;
    leg.base = base;
    leg.platform = platform;
    const Vec3 n0 = (G + platform - base).normalized();
    // A Hooke axis across the leg, tilted at random about it.
    const Vec3 across = Vec3::UnitZ().cross(n0).normalized();
    leg.hooke_axis = (across + uniform(-0.3, 0.3) * n0.cross(across)).normalized();
    const double length = (G + platform - base).norm();
    leg.closed_length = length * uniform(0.9, 1.05);
    leg.cylinder = rod(length * 0.6, true);
    leg.piston = rod(length * 0.6, true);
    return leg;
  }

  LegParameters pus(const std::string& name, const Vec3& base, const Vec3& axis, const Vec3& platform,
                    const Vec3& hooke_axis) {
    LegParameters leg;
    leg.name = name;
    leg.kind = LegKind::pus;
    leg.base = base;
    leg.axis = axis;
    leg.platform = platform;
    leg.hooke_axis = hooke_axis;
    leg.slider_mass = uniform(0.5, 3.0);
    leg.rod = rod(0.7, true);
    leg.rod.length.reset();
    return leg;
  }

  // A motor about `axis` through `base`, its crank to `tip`, a rod to the
  // ball joint (`platform` from G); the Hooke joint's first axis near the
  // motor's. Half the rods are of their own length, not the home distance:
  // the crank is then turned at home.
  LegParameters rus(const std::string& name, const Vec3& base, const Vec3& axis, const Vec3& tip, const Vec3& platform,
                    const Vec3& G) {
    LegParameters leg;
    leg.name = name;
    leg.kind = LegKind::rus;
    leg.base = base;
    leg.axis = axis;
    leg.crank_tip = tip;
    leg.platform = platform;
    leg.hooke_axis = (axis + vector(-0.2, 0.2)).normalized();
    RigidBodyParameters crank;
    crank.mass = uniform(0.3, 1.5);
    crank.com = base + uniform(0.2, 0.7) * (tip - base) + vector(-0.02, 0.02);
    crank.inertia = inertia(crank.mass * (tip - base).squaredNorm() * 0.1);
    leg.crank = crank;
    leg.rod = rod(0.6, true);
    leg.rod.length.reset();
    if (uniform(0.0, 1.0) < 0.5) leg.rod_length = (G + platform - tip).norm() * uniform(0.98, 1.02);
    return leg;
  }

  Mechanism draw(Kind kind) {
    const double pi = std::acos(-1.0);
    const auto planar = [](double radius, double angle, double z) {
      return Vec3(radius * std::cos(angle), radius * std::sin(angle), z);
    };
    const char* names[] = {"A", "B", "C", "D", "E", "F"};
    Mechanism m;
    switch (kind) {
      case Kind::paper: return paper_mechanism(paper_robot(parameters()));
      case Kind::gough_stewart: {
        const double rb = uniform(0.8, 1.2), rp = uniform(0.4, 0.6), h = uniform(0.8, 1.2);
        const double db = uniform(0.15, 0.3), dp = uniform(0.15, 0.3);
        const Vec3 G(uniform(-0.05, 0.05), uniform(-0.05, 0.05), h);
        platform(m, G, rp);
        free_platform(m, G);
        for (int i = 0; i < 6; ++i) {
          const double side = i % 2 == 0 ? -1.0 : 1.0;
          const double base_angle = 2.0 * pi / 3.0 * (i / 2) + side * db;
          const double platform_angle = 2.0 * pi / 3.0 * (i / 2) + side * (pi / 3.0 - dp);
          m.legs.push_back(ups(names[i], planar(rb, base_angle, 0.0), planar(rp, platform_angle, 0.0), G));
        }
        return m;
      }
      case Kind::tricept: {
        const double rb = uniform(0.7, 1.0), rp = uniform(0.25, 0.4), h = uniform(0.8, 1.2);
        const Vec3 G(0.0, 0.0, h);
        platform(m, G, rp);
        const auto P = JointType::prismatic, R = JointType::revolute;
        m.chain = {joint("theta_x", R, Vec3::UnitX(), Vec3::Zero()), joint("theta_y", R, Vec3::UnitY(), Vec3::Zero()),
                   joint("d", P, Vec3::UnitZ(), Vec3::Zero(), h)};
        m.chain[2].mass = uniform(2.0, 6.0);  // the tube
        m.chain[2].com = Vec3(0.0, 0.0, uniform(0.3, 0.6) * h);
        m.chain[2].inertia = inertia(0.05);
        m.chain[1].mass = uniform(0.2, 1.0);  // the Hooke cross of the passive leg
        m.chain[1].inertia = inertia(0.002);
        for (int i = 0; i < 3; ++i) {
          const double angle = 2.0 * pi / 3.0 * i + uniform(-0.1, 0.1);
          m.legs.push_back(ups(names[i], planar(rb, angle, 0.0), planar(rp, angle, uniform(-0.05, 0.05)), G));
        }
        return m;
      }
      case Kind::hexaglide: {
        // Three parallel horizontal rails along x, two sliders on each; the
        // rods rise to a hexagon of ball joints.
        const double w = uniform(0.5, 0.7), rp = uniform(0.25, 0.35), h = uniform(0.4, 0.6);
        const Vec3 G(0.0, 0.0, h);
        platform(m, G, rp);
        free_platform(m, G);
        const double rails[] = {-w, 0.0, w};
        for (int i = 0; i < 6; ++i) {
          const double y = rails[i / 2];
          const double side = i % 2 == 0 ? -1.0 : 1.0;
          const double angle = (y < 0 ? -pi / 2 : y > 0 ? pi / 2 : (side < 0 ? pi : 0.0)) + side * uniform(0.4, 0.6);
          const Vec3 ball = planar(rp, angle, 0.0);
          const Vec3 base(ball(0) + side * uniform(0.55, 0.75), y, 0.0);
          m.legs.push_back(pus(names[i], base, Vec3::UnitX(), ball, Vec3::UnitY()));
        }
        return m;
      }
      case Kind::pus3: {
        // Vertical sliders around the paper's passive P-U leg.
        const double rb = uniform(0.6, 0.9), rp = uniform(0.25, 0.4), h = uniform(0.8, 1.1), l1 = uniform(0.4, 0.6);
        const Vec3 G(0.0, 0.0, h);
        platform(m, G, rp);
        const auto P = JointType::prismatic, R = JointType::revolute;
        m.chain = {joint("z", P, Vec3::UnitZ(), G - l1 * Vec3::UnitZ(), h), joint("alpha1", R, Vec3::UnitX(), G),
                   joint("alpha2", R, Vec3::UnitY(), G)};
        m.chain[0].mass = uniform(0.5, 2.0);
        for (int i = 0; i < 3; ++i) {
          const double angle = 2.0 * pi / 3.0 * i;
          const Vec3 tangent(-std::sin(angle), std::cos(angle), 0.0);
          m.legs.push_back(pus(names[i], planar(rb, angle, uniform(0.2, 0.4)), Vec3::UnitZ(),
                               planar(rp, angle + uniform(-0.1, 0.1), 0.0), tangent));
        }
        return m;
      }
      case Kind::rus_stewart: {
        // Gough-Stewart's pairs of base points, each a motor about the base
        // circle's tangent turning a horizontal crank inwards.
        const double rb = uniform(0.5, 0.7), rp = uniform(0.2, 0.3), h = uniform(0.5, 0.7), rc = uniform(0.25, 0.35);
        const double db = uniform(0.15, 0.3), dp = uniform(0.15, 0.3);
        const Vec3 G(uniform(-0.03, 0.03), uniform(-0.03, 0.03), h);
        platform(m, G, rp);
        free_platform(m, G);
        for (int i = 0; i < 6; ++i) {
          const double side = i % 2 == 0 ? -1.0 : 1.0;
          const double base_angle = 2.0 * pi / 3.0 * (i / 2) + side * db;
          const double platform_angle = 2.0 * pi / 3.0 * (i / 2) + side * (pi / 3.0 - dp);
          const Vec3 base = planar(rb, base_angle, 0.0);
          const Vec3 axis(-std::sin(base_angle), std::cos(base_angle), uniform(-0.1, 0.1));
          const Vec3 tip = base - rc * planar(1.0, base_angle + uniform(-0.2, 0.2), uniform(-0.2, 0.2));
          m.legs.push_back(rus(names[i], base, axis, tip, planar(rp, platform_angle, 0.0), G));
        }
        return m;
      }
      case Kind::delta: {
        // Three motors about the base circle's tangents, cranks outwards
        // and down; the platform below, kept level by an x, y, z chain.
        const double rb = uniform(0.15, 0.25), rp = uniform(0.04, 0.08), h = uniform(0.5, 0.7), rc = uniform(0.2, 0.3);
        const Vec3 G(uniform(-0.03, 0.03), uniform(-0.03, 0.03), -h);
        platform(m, G, rp);
        const auto P = JointType::prismatic;
        m.chain = {joint("x", P, Vec3::UnitX(), Vec3::Zero(), G(0)), joint("y", P, Vec3::UnitY(), Vec3::Zero(), G(1)),
                   joint("z", P, Vec3::UnitZ(), Vec3::Zero(), G(2))};
        for (int i = 0; i < 3; ++i) {
          const double angle = 2.0 * pi / 3.0 * i + uniform(-0.05, 0.05);
          const Vec3 base = planar(rb, angle, 0.0);
          const Vec3 axis(-std::sin(angle), std::cos(angle), 0.0);
          const double down = uniform(0.3, 0.6);
          const Vec3 tip = base + rc * planar(std::cos(down), angle, -std::sin(down));
          m.legs.push_back(rus(names[i], base, axis, tip, planar(rp, angle, 0.0), G));
        }
        return m;
      }
    }
    return m;
  }

  std::mt19937 engine_;
};

// The coordinates' motion q(t) = q0 + qd0 t + qdd0 t^2 / 2, evaluated at t.
struct Motion {
  VecX q0, qd0, qdd0;
  VecX q(double t) const { return q0 + qd0 * t + 0.5 * qdd0 * t * t; }
  VecX qd(double t) const { return qd0 + qdd0 * t; }
};

inline Motion random_motion(Random& random, const Model& model) {
  return {random.pose(model), random.rates(model), random.rates(model)};
}

// The q0, qd0, qdd0 of n random motions as rows of k values each: a
// batch's inputs.
struct MotionRows {
  std::vector<double> q, qd, qdd;
};

inline MotionRows random_motion_rows(Random& random, const Model& model, size_t n) {
  MotionRows rows;
  for (size_t s = 0; s < n; ++s) {
    const Motion m = random_motion(random, model);
    rows.q.insert(rows.q.end(), m.q0.data(), m.q0.data() + m.q0.size());
    rows.qd.insert(rows.qd.end(), m.qd0.data(), m.qd0.data() + m.qd0.size());
    rows.qdd.insert(rows.qdd.end(), m.qdd0.data(), m.qdd0.data() + m.qdd0.size());
  }
  return rows;
}

inline Motion at_rest(const VecX& q) { return {q, VecX::Zero(q.size()), VecX::Zero(q.size())}; }

// Largest difference of two poses, revolute coordinates compared modulo 2 pi.
inline double pose_error(const Model& model, const VecX& a, const VecX& b) {
  double worst = 0.0;
  for (int j = 0; j < model.coordinates(); ++j) {
    const double d = a(j) - b(j);
    worst = std::max(worst, std::abs(model.joint(j).type == JointType::revolute ? wrap_angle(d) : d));
  }
  return worst;
}

// The strokes of pose q.
inline VecX strokes_at(const Model& model, const VecX& q) {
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

// Distance in units in the last place; a sign mismatch counts as far apart
// unless both are zeros.
inline std::int64_t ulps(double a, double b) {
  if (a == b) return 0;
  if (std::signbit(a) != std::signbit(b)) return std::numeric_limits<std::int64_t>::max();
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

}  // namespace paradyn::testing
