#include <cmath>


#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// Below these, the leg axis (|A4 - A1| relative to l0) or the Hooke joint
// (sin psi) has no well-defined solution.
constexpr double kDegenerateLength = 1e-9;
constexpr double kSingularHooke = 1e-9;

Mat3 rotation(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// Axisymmetric body about axis n: I_t (1 - n n^T) + I_a n n^T.
Mat3 axial_inertia(const AxialBody& body, const Vec3& n) {
  const Mat3 nnT = n * n.transpose();
  return body.inertia_transverse * (Mat3::Identity() - nnT) + body.inertia_axial * nnT;
}

void place_leg_D(const Model& model, Data& data) {
  const Mat3& R = data.platform_rotation;
  const Vec3 G(0.0, 0.0, data.q(0));
  Chain& d = data.leg[kLegD];
  d.origin = {G - model.parameters().passive_link_length * Vec3::UnitZ(), G, G};  // D1, D2 = G, G
  d.axis = {Vec3::UnitZ(), Vec3::UnitX(), R.col(1)};  // R.col(1) = Rx(alpha1) y0
  d.mass = {model.passive_link_mass(), 0.0, model.platform_mass()};
  d.com = {Vec3::Zero(), Vec3::Zero(), R * model.platform_com()};
  d.inertia = {Mat3::Zero(), Mat3::Zero(), R * model.platform_inertia() * R.transpose()};
}

Status place_active_leg(const Model& model, Data& data, int i) {
  const Parameters& p = model.parameters();
  const Vec3& e = model.radial(i);
  const Vec3& t = model.tangential(i);
  const Vec3& A1 = model.base_joint(i);

  // eq. (9)-(10): the loop O A1 A2 A3 A4 closes on the platform's ball joint.
  data.platform_arm[i] = data.platform_rotation * (model.platform_radius() * e);
  data.ball_joint[i] = Vec3(0.0, 0.0, data.q(0)) + data.platform_arm[i];
  const Vec3 d = data.ball_joint[i] - A1;
  const double length = d.norm();
  if (!(length > kDegenerateLength * model.base_radius())) return Status::degenerate_leg;
  const Vec3 n = d / length;
  data.leg_axis[i] = n;

  // n = (-cos psi, -sin psi sin phi10, sin psi cos phi10) in (e, t, z0),
  // psi = beta_i + phi21, on the branch sin psi > 0 that holds the home pose.
  const double n_e = n.dot(e);
  const double n_t = n.dot(t);
  const double sin_psi = std::hypot(n_t, n(2));
  if (!(sin_psi > kSingularHooke)) return Status::singular_hooke_joint;
  const double phi10 = std::atan2(-n_t, n(2));
  const double phi21 = std::atan2(sin_psi, -n_e) - model.home_elevation(i);
  data.phi10(i) = phi10;
  data.phi21(i) = phi21;
  data.stroke(i) = length - p.cylinder_offset - p.piston_length;  // lambda32

  data.cross_rotation[i] = rotation(e, phi10);
  const Vec3 second_axis = data.cross_rotation[i] * t;
  data.leg_rotation[i] = data.cross_rotation[i] * rotation(t, phi21);

  Chain& c = data.leg[i];
  const Vec3 A3 = A1 + (p.cylinder_offset + data.stroke(i)) * n;
  c.origin = {A1, A1, A3};
  c.axis = {e, second_axis, n};
  c.mass = {0.0, model.cylinder().mass, model.piston().mass};
  c.com = {Vec3::Zero(), model.cylinder().com * n, model.piston().com * n};
  c.inertia = {Mat3::Zero(), axial_inertia(model.cylinder(), n), axial_inertia(model.piston(), n)};
  return Status::ok;
}

}  // namespace

Status positions(const Model& model, Data& data, const Vec3& q) {
  data.failed_leg = -1;
  if (!q.allFinite()) return Status::non_finite_input;
  data.q = q;
  // eq. (6)-(8): the passive leg fixes lambda_D = z - l1 - l6 and the
  // platform's orientation a^T = (theta2 theta1)^T = Rx(alpha1) Ry(alpha2).
  data.lambda_D = q(0) - model.home_height();
  data.platform_rotation = rotation(Vec3::UnitX(), q(1)) * rotation(Vec3::UnitY(), q(2));
  place_leg_D(model, data);
  for (int i = 0; i < kActiveLegs; ++i) {
    const Status status = place_active_leg(model, data, i);
    if (status != Status::ok) {
      data.failed_leg = i;
      return status;
    }
  }
  return Status::ok;
}

}  // namespace paradyn
