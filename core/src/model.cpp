#include "paradyn/model.hpp"

#include <algorithm>
#include <cmath>

#include "paradyn/algorithms.hpp"
#include "paradyn/friction.hpp"
#include "legs/dispatch.hpp"
#include "validation.hpp"

namespace paradyn {
namespace {

using validation::reject;
using validation::require_finite;
using validation::require_non_negative;
using validation::require_positive;
using validation::text;
using validation::unit_vector;

void require_identifier(const std::string& key, const std::string& name) {
  if (!is_identifier(name)) reject(key, "must be a name of letters, digits and underscores, not starting with a digit (got '" + name + "')");
}

// "chain.alpha1" or "chain[2]": how errors name an entry.
std::string entry_key(const char* table, const std::string& name, size_t index) {
  return name.empty() ? std::string(table) + "[" + std::to_string(index) + "]" : std::string(table) + "." + name;
}

template <typename Entries>
void require_unique_names(const char* table, const Entries& entries) {
  for (size_t i = 0; i < entries.size(); ++i) {
    const std::string key = entry_key(table, entries[i].name, i);
    require_identifier(key + ".name", entries[i].name);
    for (size_t j = 0; j < i; ++j) {
      if (entries[j].name == entries[i].name) reject(key, "is named twice: names must be unique");
    }
  }
}

ChainJoint chain_joint(const ChainJointParameters& p, const std::string& key, const Vec3& previous_point) {
  ChainJoint j;
  j.name = p.name;
  j.type = p.joint;
  j.axis = unit_vector(key + ".axis", p.axis);
  if (!p.point && p.joint == JointType::revolute) reject(key + ".point", "is required for a revolute joint");
  j.point = p.point.value_or(previous_point);
  require_finite(key + ".point", j.point);
  require_finite(key + ".home", p.home);
  j.home = p.home;
  require_non_negative(key + ".mass", p.mass);
  const Vec3 com = p.com.value_or(j.point);
  require_finite(key + ".com", com);
  validation::require_inertia_tensor(key + ".inertia", p.inertia, false);
  j.link = {p.mass, com - j.point, p.inertia};
  j.body = j.link;
  return j;
}

// Combines the platform (about G, platform axes = base axes at home) with
// the chain's last body (about its reference point o): one rigid body.
Body with_platform(const Body& last, const Vec3& reference, const PlatformParameters& platform) {
  const double mass = last.mass + platform.mass;
  if (mass == 0.0) return {0.0, last.com, Mat3(last.inertia + *platform.inertia)};
  const Vec3 c_last = reference + last.com;
  const Vec3 c_platform = platform.origin + platform.com;
  const Vec3 c = (last.mass * c_last + platform.mass * c_platform) / mass;
  // Parallel axes: I_C + m (|d|^2 1 - d d^T) for each part's offset d from c.
  const auto shifted = [&](const Mat3& inertia, double m, const Vec3& at) {
    const Vec3 d = at - c;
    return Mat3(inertia + m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  return {mass, c - reference,
          shifted(last.inertia, last.mass, c_last) + shifted(*platform.inertia, platform.mass, c_platform)};
}

Leg leg_model(const LegParameters& p, const std::string& key, const Vec3& platform_origin) {
  Leg leg;
  leg.name = p.name;
  require_finite(key + ".base", p.base);
  require_finite(key + ".platform", p.platform);
  leg.base = p.base;
  leg.platform = p.platform;
  leg.hooke_axis = unit_vector(key + ".hooke_axis", p.hooke_axis);
  leg.ball_axis = unit_vector(key + ".ball_axis", p.ball_axis.value_or(Vec3::UnitZ()));
  const Vec3 ball = platform_origin + p.platform;  // at home
  const double home_length = (ball - p.base).norm();
  if (!(home_length > 0.0)) reject(key + ".platform", "puts the ball joint on the leg's base point at home");
  const Vec3 toward = (ball - p.base) / home_length;
  std::visit(
      [&](const auto& kind) {
        const auto resolved = legs::resolve(kind, p, key, home_length, toward, ball);
        leg.home_axis = legs::home_axis(resolved, key, leg, ball, toward);
        leg.type = resolved;
        leg.layout = legs::layout(kind);
        leg.masses = legs::masses(resolved);
      },
      legs::type_of(p.kind));

  // The Hooke joint's frame (u, w0, v) and the home axis's elevation beta in it.
  const Vec3& u = leg.hooke_axis;
  const Vec3 second = leg.home_axis.cross(u);
  if (!(second.norm() > 1e-9)) reject(key + ".hooke_axis", "lies along the leg at home: the Hooke joint is singular");
  leg.hooke_second_axis = second.normalized();
  leg.hooke_normal = u.cross(leg.hooke_second_axis);
  const double beta = std::atan2(leg.home_axis.dot(leg.hooke_normal), -leg.home_axis.dot(u));
  leg.home_elevation = beta;
  leg.cos_beta = std::cos(beta);
  leg.sin_beta = std::sin(beta);

  validation::require_friction(key + ".friction", p.friction);
  leg.friction = p.friction;
  return leg;
}

// A rigid body's parameters about its reference point, in its own axes: m,
// m c, and the inertia I_C + m (|c|^2 1 - c c^T) (parallel axes).
std::vector<double> rigid_parameters(const Body& body) {
  const double m = body.mass;
  const Vec3& c = body.com;
  const Mat3 about = body.inertia + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  return {m, m * c(0), m * c(1), m * c(2), about(0, 0), about(0, 1), about(0, 2), about(1, 1), about(1, 2), about(2, 2)};
}

// An axisymmetric body's: m, m c, I_t + m c^2 (parallel axes), I_a.
std::vector<double> axial_parameters(const AxialBody& body) {
  const double m = body.mass, c = body.com;
  return {m, m * c, body.inertia_transverse + m * c * c, body.inertia_axial};
}

}  // namespace

const char* parameter_name(InertialKind kind, int index) {
  static const char* const rigid[] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
  static const char* const axial[] = {"m", "mc", "I_transverse", "I_axial"};
  static const char* const friction[] = {"viscous", "coulomb"};
  switch (kind) {
    case InertialKind::rigid: return rigid[index];
    case InertialKind::axial: return axial[index];
    case InertialKind::point_mass: return "m";
    case InertialKind::friction: return friction[index];
  }
  return "";
}

bool is_identifier(const std::string& name) {
  const auto ascii = [](char c, bool digit) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || (digit && c >= '0' && c <= '9');
  };
  return !name.empty() && ascii(name[0], false) &&
         std::all_of(name.begin(), name.end(), [&](char c) { return ascii(c, true); });
}

void validate_singularity_condition(double value) {
  require_finite("limits.singularity_condition", value);
  if (!(value > 1.0)) reject("limits.singularity_condition", "must exceed 1", value);
}

const char* kind_name(LegKind kind) {
  return std::visit([](const auto& type) { return legs::layout(type).kind; }, legs::type_of(kind));
}

std::optional<LegKind> kind_named(const std::string& name) {
  for (LegKind kind : kLegKinds) {
    if (name == kind_name(kind)) return kind;
  }
  return std::nullopt;
}

Model::Model(const Parameters& parameters) : Model(paper_robot(parameters)) {}

Model::Model(const PaperRobot& paper) : Model(paper_mechanism(paper), paper) {}

Model::Model(const Mechanism& mechanism) : Model(mechanism, std::nullopt) {}

Model::Model(const Mechanism& m, std::optional<PaperRobot> paper) : mechanism_(m), paper_(std::move(paper)) {
  require_finite("gravity", m.gravity);
  gravity_ = m.gravity;
  validate_singularity_condition(m.singularity_condition);
  singularity_condition_ = m.singularity_condition;

  const size_t k = m.chain.size();
  if (k < 1 || k > static_cast<size_t>(kMaxCoordinates)) {
    reject("chain", "must have 1 to " + std::to_string(kMaxCoordinates) + " joints (got " + std::to_string(k) + ")");
  }
  if (m.legs.size() != k) {
    reject(std::to_string(k) + " chain joints but " + std::to_string(m.legs.size()) + " legs:",
           "the actuator forces need as many legs as coordinates");
  }
  require_unique_names("chain", m.chain);
  require_unique_names("leg", m.legs);
  coordinates_ = static_cast<int>(k);

  const PlatformParameters& platform = m.platform;
  require_finite("platform.origin", platform.origin);
  require_non_negative("platform.mass", platform.mass);
  require_finite("platform.com", platform.com);
  if (platform.mass > 0.0 && !platform.inertia) {
    reject("platform.inertia", "is required when platform.mass is not zero (3x3 about the centre of mass)");
  }
  if (platform.inertia) validation::require_inertia_tensor("platform.inertia", *platform.inertia, false);
  PlatformParameters resolved_platform = platform;
  resolved_platform.inertia = platform.inertia.value_or(Mat3::Zero());
  platform_origin_ = platform.origin;
  platform_ = {platform.mass, platform.com, *resolved_platform.inertia};

  home_.setZero(coordinates_);
  column_scale_.setOnes(coordinates_);
  Vec3 previous_point = Vec3::Zero();
  for (int j = 0; j < coordinates_; ++j) {
    chain_[j] = chain_joint(m.chain[j], entry_key("chain", m.chain[j].name, j), previous_point);
    previous_point = chain_[j].point;
    home_(j) = chain_[j].home;
  }
  ChainJoint& last = chain_[coordinates_ - 1];
  last.body = with_platform(last.body, last.point, resolved_platform);
  for (int j = 0; j < coordinates_; ++j) {
    const Body& body = chain_[j].body;
    chain_masses_.mass[j] = body.mass;
    chain_masses_.rotational[j] = !body.inertia.isZero(0.0);
    chain_masses_.com_at_origin[j] = body.com.isZero(0.0);
  }

  double squared = 0.0;
  for (int i = 0; i < coordinates_; ++i) {
    legs_[i] = leg_model(m.legs[i], entry_key("leg", m.legs[i].name, i), platform_origin_);
    squared += legs_[i].platform.squaredNorm();
  }
  characteristic_length_ = std::sqrt(squared / coordinates_);
  if (!(characteristic_length_ > 0.0)) reject("leg.platform", "puts every ball joint at G: the platform has no size");
  for (int j = 0; j < coordinates_; ++j) {
    if (chain_[j].type == JointType::revolute) column_scale_(j) = 1.0 / characteristic_length_;
  }

  // pi: the platform about G, each chain body with mass about its joint's
  // point, then leg by leg its bodies and its actuator's friction.
  add_group({InertialKind::rigid, "platform", 0, -1, coordinates_ - 1, ReferencePoint::platform},
            rigid_parameters(platform_));
  for (int j = 0; j < coordinates_; ++j) {
    const Body& link = chain_[j].link;
    if (link.mass == 0.0 && link.inertia.isZero(0.0)) continue;
    add_group({InertialKind::rigid, "chain." + chain_[j].name, 0, -1, j}, rigid_parameters(link));
  }
  for (int i = 0; i < coordinates_; ++i) {
    const Leg& leg = legs_[i];
    const LegInertialBodies bodies = legs::visit(leg, [](const auto& kind) { return legs::inertial_bodies(kind); });
    for (int b = 0; b < bodies.count; ++b) {
      const LegInertialBody& body = bodies.body[b];
      std::vector<double> values =
          body.kind == InertialKind::rigid ? rigid_parameters(body.rigid) : axial_parameters(body.properties);
      values.resize(static_cast<size_t>(paradyn::parameter_count(body.kind)));
      add_group({body.kind, "leg." + leg.name + "." + body.name, 0, i, body.body, body.reference, body.direction},
                values);
    }
    add_group({InertialKind::friction, "leg." + leg.name + ".friction", 0, i},
              {leg.friction.viscous, leg.friction.coulomb});
    has_friction_ |= paradyn::has_friction(leg.friction);
  }

  // The home pose must be one the legs hold and fix.
  Data data(*this);
  Status status = positions(*this, data, home_);
  if (status == Status::ok) status = velocities(*this, data, VecX::Zero(coordinates_));
  if (status != Status::ok) {
    const std::string where = data.failed_leg >= 0 ? ", leg " + legs_[data.failed_leg].name : "";
    const double measure = data.failed_leg >= 0 ? data.leg_condition(data.failed_leg) : data.jacobian_condition;
    reject("the home pose" + where + ":", std::string(describe(status)) +
                                               (is_singular(status) ? " (singularity measure " + text(measure) + ")" : ""));
  }
}

void Model::add_group(InertialGroup group, const std::vector<double>& values) {
  group.first = parameter_count();
  const Eigen::Index size = inertial_parameters_.size();
  inertial_parameters_.conservativeResize(size + static_cast<Eigen::Index>(values.size()));
  for (size_t v = 0; v < values.size(); ++v) {
    inertial_parameters_(size + static_cast<Eigen::Index>(v)) = values[v];
    parameter_names_.push_back(group.name + "." + parameter_name(group.kind, static_cast<int>(v)));
  }
  inertial_groups_.push_back(std::move(group));
}

}  // namespace paradyn
