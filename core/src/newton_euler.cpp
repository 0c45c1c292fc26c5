#include "paradyn/newton_euler.hpp"

#include <algorithm>
#include <cmath>

namespace paradyn {
namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

// The inertia-and-weight wrench of body k of a chain: force m (a_C - g) and
// moment J eps + omega x J omega about the centre of mass C.
struct Wrench {
  Vec3 force;
  Vec3 moment;
};

Wrench effective_wrench(const Chain& c, int k, const Vec3& gravity) {
  const Vec3& omega = c.omega[k];
  return {c.mass[k] * (point_acceleration(c, k, c.com[k]) - gravity),
          c.inertia[k] * c.epsilon[k] + omega.cross(c.inertia[k] * omega)};
}

Vec3 centre_of_mass(const Chain& c, int k) { return c.origin[k] + c.com[k]; }

}  // namespace

Status newton_euler(const Model& model, Data& data, Reactions& out) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  const Chain& d = data.leg[kLegD];
  const Vec3& G = d.origin[2];

  // Unknowns: the ball-joint forces B_i on the platform (9). Every other
  // reaction follows from them body by body:
  //   piston:   P = B + W3,               N = M3 + (C3 - A3) x W3 + (A4 - A3) x B
  //   cylinder: H = P + W2,               K = M2 + (C2 - A1) x W2 + N + (A3 - A1) x P
  //   platform: Q = W4 - sum B,           T = M4 + (C4 - G) x W4 - sum r_i x B_i
  //   link 1:   E = Q + W1,               U = T + (G - D1) x Q   (C1 on the z axis)
  // with W, M each body's effective wrench. The joints close the system:
  //   K . e_i = K . u2_i = 0 (base Hooke joints), T . x0 = T . y4 = 0
  //   (platform Hooke joint), E . z0 = 0 (passive prismatic joint).
  Mat9 a = Mat9::Zero();
  Vec9 b = Vec9::Zero();
  std::array<Vec3, kActiveLegs> k0;  // K at B = 0
  for (int i = 0; i < kActiveLegs; ++i) {
    const Chain& c = data.leg[i];
    const Vec3& A1 = c.origin[0];
    const Vec3& A3 = c.origin[2];
    const Wrench w2 = effective_wrench(c, 1, gravity);
    const Wrench w3 = effective_wrench(c, 2, gravity);
    k0[i] = w2.moment + (centre_of_mass(c, 1) - A1).cross(w2.force) + w3.moment +
            (centre_of_mass(c, 2) - A3).cross(w3.force) + (A3 - A1).cross(w3.force);
    // K = K0 + (A4 - A1) x B, and u . (d x B) = (u x d) . B
    const Vec3 d14 = data.ball_joint[i] - A1;
    for (int j = 0; j < 2; ++j) {
      a.block<1, 3>(2 * i + j, 3 * i) = c.axis[j].cross(d14).transpose();
      b(2 * i + j) = -c.axis[j].dot(k0[i]);
    }
  }
  const Wrench w1 = effective_wrench(d, 0, gravity);
  const Wrench w4 = effective_wrench(d, 2, gravity);
  const Vec3 t0 = w4.moment + (centre_of_mass(d, 2) - G).cross(w4.force);
  for (int i = 0; i < kActiveLegs; ++i) {
    // T . u = t0 . u - sum (u x r_i) . B_i for u = x0, y4
    for (int j = 0; j < 2; ++j) {
      a.block<1, 3>(6 + j, 3 * i) = d.axis[1 + j].cross(data.platform_arm[i]).transpose();
    }
    a(8, 3 * i + 2) = 1.0;  // sum B_z = (W4 + W1)_z
  }
  b(6) = d.axis[1].dot(t0);
  b(7) = d.axis[2].dot(t0);
  b(8) = (w4.force + w1.force)(2);

  const Eigen::PartialPivLU<Mat9> lu(a);
  if (!(std::abs(lu.determinant()) > 0.0)) return Status::singular_jacobian;
  const Vec9 ball = lu.solve(b);

  Vec3 ball_sum = Vec3::Zero();
  Vec3 ball_moment = Vec3::Zero();
  for (int i = 0; i < kActiveLegs; ++i) {
    const Chain& c = data.leg[i];
    const Vec3& A1 = c.origin[0];
    const Vec3& A3 = c.origin[2];
    const Vec3 B = ball.segment<3>(3 * i);
    const Wrench w2 = effective_wrench(c, 1, gravity);
    const Wrench w3 = effective_wrench(c, 2, gravity);
    out.ball_force[i] = B;
    out.prismatic_force[i] = B + w3.force;
    out.prismatic_moment[i] =
        w3.moment + (centre_of_mass(c, 2) - A3).cross(w3.force) + (data.ball_joint[i] - A3).cross(B);
    out.hooke_force[i] = out.prismatic_force[i] + w2.force;
    out.hooke_moment[i] = k0[i] + (data.ball_joint[i] - A1).cross(B);
    out.actuator_force(i) = c.axis[2].dot(out.prismatic_force[i]);
    ball_sum += B;
    ball_moment += data.platform_arm[i].cross(B);
  }
  out.platform_hooke_force = w4.force - ball_sum;
  out.platform_hooke_moment = t0 - ball_moment;
  out.passive_prismatic_force = out.platform_hooke_force + w1.force;
  out.passive_prismatic_moment = out.platform_hooke_moment + (G - d.origin[0]).cross(out.platform_hooke_force);
  return Status::ok;
}

double newton_euler_residual(const Model& model, const Data& data, const Reactions& r) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  double worst = 0.0;
  // Sum of the external forces F_j at points p_j and moments on a body, less
  // its effective wrench (moments about the centre of mass).
  const auto check = [&](const Chain& c, int k, std::initializer_list<std::pair<Vec3, Vec3>> forces,
                         const Vec3& moments) {
    const Wrench w = effective_wrench(c, k, gravity);
    const Vec3 C = centre_of_mass(c, k);
    Vec3 force = -w.force;
    Vec3 moment = moments - w.moment;
    for (const auto& [f, at] : forces) {
      force += f;
      moment += (at - C).cross(f);
    }
    worst = std::max({worst, force.norm(), moment.norm()});
  };
  const Chain& d = data.leg[kLegD];
  const Vec3& D1 = d.origin[0];
  const Vec3& G = d.origin[2];
  for (int i = 0; i < kActiveLegs; ++i) {
    const Chain& c = data.leg[i];
    const Vec3& A1 = c.origin[0];
    const Vec3& A3 = c.origin[2];
    const Vec3& A4 = data.ball_joint[i];
    check(c, 2, {{r.prismatic_force[i], A3}, {-r.ball_force[i], A4}}, r.prismatic_moment[i]);
    check(c, 1, {{r.hooke_force[i], A1}, {-r.prismatic_force[i], A3}},
          r.hooke_moment[i] - r.prismatic_moment[i]);
  }
  check(d, 2,
        {{r.platform_hooke_force, G}, {r.ball_force[0], data.ball_joint[0]},
         {r.ball_force[1], data.ball_joint[1]}, {r.ball_force[2], data.ball_joint[2]}},
        r.platform_hooke_moment);
  check(d, 0, {{r.passive_prismatic_force, D1}, {-r.platform_hooke_force, G}},
        r.passive_prismatic_moment - r.platform_hooke_moment);
  return worst;
}

}  // namespace paradyn
