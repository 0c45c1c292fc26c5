#include <cmath>

#include "fast_atan2.hpp"
#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// Below these, the leg axis (|A4 - A1| relative to l0) or the Hooke joint
// (sin psi) has no well-defined solution.
constexpr double kDegenerateLength = 1e-9;
constexpr double kSingularHooke = 1e-9;

// Rot(axis, angle) from the angle's cosine c and sine s (Rodrigues):
// c 1 + s [axis]x + (1 - c) axis axis^T, written in place.
void rotation(const Vec3& axis, double c, double s, Mat3& r) {
  const Vec3 sin_axis = s * axis;
  const Vec3 cos1_axis = (1.0 - c) * axis;
  r(0, 1) = cos1_axis(0) * axis(1) - sin_axis(2);
  r(1, 0) = cos1_axis(0) * axis(1) + sin_axis(2);
  r(0, 2) = cos1_axis(0) * axis(2) + sin_axis(1);
  r(2, 0) = cos1_axis(0) * axis(2) - sin_axis(1);
  r(1, 2) = cos1_axis(1) * axis(2) - sin_axis(0);
  r(2, 1) = cos1_axis(1) * axis(2) + sin_axis(0);
  r.diagonal() = cos1_axis.cwiseProduct(axis).array() + c;
}

// R = Rx(alpha1) Ry(alpha2), multiplied out.
void platform_rotation(double alpha1, double alpha2, Mat3& R) {
  const double c1 = std::cos(alpha1), s1 = std::sin(alpha1);
  const double c2 = std::cos(alpha2), s2 = std::sin(alpha2);
  R << c2, 0.0, s2,
       s1 * s2, c1, -s1 * c2,
       -c1 * s2, s1, c1 * c2;
}

// Axisymmetric body about axis n: I_t (1 - n n^T) + I_a n n^T, symmetric.
void axial_inertia(const AxialBody& body, const Vec3& n, Mat3& inertia) {
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      const double nn = n(a) * n(b);
      inertia(a, b) = inertia(b, a) = body.inertia_transverse * ((a == b ? 1.0 : 0.0) - nn) + body.inertia_axial * nn;
    }
  }
}

void place_leg_D(const Model& model, Data& data) {
  const Mat3& R = data.platform_rotation;
  const Vec3 G(0.0, 0.0, data.q(0));
  Chain& d = data.leg[kLegD];
  d.origin[0] = G - model.parameters().passive_link_length * Vec3::UnitZ();  // D1
  d.origin[1] = d.origin[2] = G;                                              // D2 = G
  d.axis[0] = Vec3::UnitZ();
  d.axis[1] = Vec3::UnitX();
  d.axis[2] = R.col(1);  // Rx(alpha1) y0
  d.mass = {model.passive_link_mass(), 0.0, model.platform_mass()};
  d.com[0].setZero();
  d.com[1].setZero();
  d.com[2] = R * model.platform_com();
  d.inertia[0].setZero();
  d.inertia[1].setZero();
  d.inertia[2].noalias() = R * model.platform_inertia() * R.transpose();
}

// eq. (9)-(10): the loop O A1 A2 A3 A4 of active leg i closes on the
// platform's ball joint, which gives the leg's axis n and its stroke.
Status close_leg_loop(const Model& model, Data& data, int i) {
  const Parameters& p = model.parameters();
  data.platform_arm[i] = data.platform_rotation * (model.platform_radius() * model.radial(i));
  data.ball_joint[i] = Vec3(0.0, 0.0, data.q(0)) + data.platform_arm[i];
  const Vec3 d = data.ball_joint[i] - model.base_joint(i);
  const double length = d.norm();
  if (!(length > kDegenerateLength * model.base_radius())) return Status::degenerate_leg;
  data.leg_axis[i] = d / length;
  data.stroke(i) = length - p.cylinder_offset - p.piston_length;  // lambda32
  return Status::ok;
}

// The Hooke joint's angles and the leg's bodies, from its axis n.
Status place_active_leg(const Model& model, Data& data, int i) {
  const Parameters& p = model.parameters();
  const Vec3& e = model.radial(i);
  const Vec3& t = model.tangential(i);
  const Vec3& A1 = model.base_joint(i);
  const Vec3& n = data.leg_axis[i];

  // n = (-cos psi, -sin psi sin phi10, sin psi cos phi10) in (e, t, z0),
  // psi = beta_i + phi21, on the branch sin psi > 0 that holds the home pose.
  const double n_e = n.dot(e);
  const double n_t = n.dot(t);
  const double sin_psi = std::sqrt(n_t * n_t + n(2) * n(2));  // |n| = 1: no overflow
  if (!(sin_psi > kSingularHooke)) return Status::singular_hooke_joint;
  const double phi10 = detail::fast_atan2(-n_t, n(2));
  const double phi21 = detail::fast_atan2(sin_psi, -n_e) - model.home_elevation(i);
  data.phi10(i) = phi10;
  data.phi21(i) = phi21;

  // The rotations from the axis's components rather than from the angles:
  // cos phi10 = n_z / sin psi, sin phi10 = -n_t / sin psi; phi21 = psi - beta_i
  // with (cos psi, sin psi) = (-n_e, sin psi) and the home axis
  // n0 = (-cos beta_i, 0, sin beta_i) in (e, t, z0).
  const double cos_phi10 = n(2) / sin_psi, sin_phi10 = -n_t / sin_psi;
  rotation(e, cos_phi10, sin_phi10, data.cross_rotation[i]);
  const double cos_beta = -model.home_axis(i).dot(e);
  const double sin_beta = model.home_axis(i)(2);
  Mat3 phi21_rotation;
  rotation(t, sin_psi * sin_beta - n_e * cos_beta, sin_psi * cos_beta + n_e * sin_beta, phi21_rotation);
  data.leg_rotation[i].noalias() = data.cross_rotation[i] * phi21_rotation;

  Chain& c = data.leg[i];
  c.origin[0] = c.origin[1] = A1;
  c.origin[2] = A1 + (p.cylinder_offset + data.stroke(i)) * n;  // A3
  c.axis[0] = e;
  c.axis[1] = cos_phi10 * t + sin_phi10 * Vec3::UnitZ();  // the cross's second axis Rot(e, phi10) t; e x t = z0
  c.axis[2] = n;
  c.mass = {0.0, model.cylinder().mass, model.piston().mass};
  c.com[0].setZero();
  c.com[1] = model.cylinder().com * n;
  c.com[2] = model.piston().com * n;
  c.inertia[0].setZero();
  axial_inertia(model.cylinder(), n, c.inertia[1]);
  axial_inertia(model.piston(), n, c.inertia[2]);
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
  platform_rotation(q(1), q(2), data.platform_rotation);
  place_leg_D(model, data);
  // Each step for all three legs before the next: the legs are independent,
  // so their square roots and divisions overlap. The first leg that fails,
  // in order, is reported.
  std::array<Status, kActiveLegs> status;
  for (int i = 0; i < kActiveLegs; ++i) status[i] = close_leg_loop(model, data, i);
  for (int i = 0; i < kActiveLegs; ++i) {
    if (status[i] == Status::ok) status[i] = place_active_leg(model, data, i);
  }
  for (int i = 0; i < kActiveLegs; ++i) {
    if (status[i] != Status::ok) {
      data.failed_leg = i;
      return status[i];
    }
  }
  return Status::ok;
}

}  // namespace paradyn
