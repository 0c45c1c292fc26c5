// The leg conditions of a member at given strokes, f_i(q) = |b_i(q) - c_i|^2
// - r_i^2 (assembly_modes.hpp), written once for a scalar: intervals, for
// the proven search's enclosures, or doubles, for Newton's method on them
// (the proven search's preconditioner, the search of assembly_search.hpp).
// Internal to the core.
#pragma once

#include <array>
#include <type_traits>

#include "interval.hpp"
#include "legs/dispatch.hpp"
#include "paradyn/model.hpp"

namespace paradyn::legs {

using interval::Interval;

// --- vectors and matrices of intervals or doubles ---------------------------

template <typename T>
using V3 = std::array<T, 3>;
template <typename T>
using M3 = std::array<V3<T>, 3>;  // [row][column]
using IVec3 = V3<Interval>;
using IMat3 = M3<Interval>;

using interval::sqr;
inline double sqr(double x) { return x * x; }
inline Interval cosine(const Interval& x) { return interval::cos(x); }
inline Interval sine(const Interval& x) { return interval::sin(x); }
inline double cosine(double x) { return std::cos(x); }
inline double sine(double x) { return std::sin(x); }

inline Interval point(double x) { return Interval::point(x); }
inline IVec3 point(const Vec3& v) { return {point(v(0)), point(v(1)), point(v(2))}; }
// An enclosed constant as a T: itself, or its midpoint.
template <typename T>
T value(const Interval& x) {
  if constexpr (std::is_same_v<T, Interval>) {
    return x;
  } else {
    return x.mid();
  }
}
template <typename T>
V3<T> value(const IVec3& v) {
  return {value<T>(v[0]), value<T>(v[1]), value<T>(v[2])};
}

template <typename T>
V3<T> add(const V3<T>& a, const V3<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <typename T>
V3<T> subtract(const V3<T>& a, const V3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <typename T>
V3<T> scale(const V3<T>& v, const T& s) {
  return {v[0] * s, v[1] * s, v[2] * s};
}
template <typename T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// a x w and a t for a constant a: products by a's doubles, which are exact.
template <typename T>
V3<T> cross(const Vec3& a, const V3<T>& w) {
  return {a(1) * w[2] - a(2) * w[1], a(2) * w[0] - a(0) * w[2], a(0) * w[1] - a(1) * w[0]};
}
template <typename T>
V3<T> scale(const Vec3& a, const T& t) {
  return {a(0) * t, a(1) * t, a(2) * t};
}

// --- the leg conditions ---------------------------------------------------

// One chain joint's constants, enclosed (the model's doubles are the exact
// data of the problem; products of them are rounded outwards).
struct Joint {
  bool revolute = false;
  Interval home;
  Vec3 axis;     // a, at home
  IVec3 point;   // c0 (revolute), on the axis at home
  IMat3 axial;   // a a^T
  // Entries of Rot(a, theta) that are 0 or 1 whatever theta (most, for a
  // joint about a base axis).
  std::array<std::array<bool, 3>, 3> zero{}, one{};
};

struct LegCondition {
  IVec3 ball_home;   // b0 = origin + platform: the ball joint at home
  IVec3 centre;      // c_i: the Hooke centre at the given stroke
  Interval radius_squared;  // r_i^2
};

// Rot(a, theta) from cos and sin (Rodrigues), each entry with either only
// once: a_k^2 + (1 - a_k^2) cos on the diagonal, a_k a_l (1 - cos) -+ a_m sin
// off it.
template <typename T>
M3<T> rotation(const Joint& j, const T& c, const T& s) {
  const T one = value<T>(point(1.0));
  const T one_minus_c = one - c;
  M3<T> r;
  for (int k = 0; k < 3; ++k) r[k][k] = value<T>(j.axial[k][k]) + (one - value<T>(j.axial[k][k])) * c;
  const auto off = [&](int k, int l, int m, double sign) {
    r[k][l] = value<T>(j.axial[k][l]) * one_minus_c + (sign * j.axis(m)) * s;
  };
  off(0, 1, 2, -1.0);
  off(1, 0, 2, 1.0);
  off(0, 2, 1, 1.0);
  off(2, 0, 1, -1.0);
  off(1, 2, 0, -1.0);
  off(2, 1, 0, 1.0);
  return r;
}

// Rot v, without products by the entries that are exactly 0 or 1.
template <typename T>
V3<T> turned(const Joint& j, const M3<T>& rot, const V3<T>& v) {
  V3<T> out;
  for (int r = 0; r < 3; ++r) {
    bool first = true;
    for (int c = 0; c < 3; ++c) {
      if (j.zero[r][c]) continue;
      const T term = j.one[r][c] ? v[c] : rot[r][c] * v[c];
      out[r] = first ? term : out[r] + term;
      first = false;
    }
    if (first) out[r] = value<T>(point(0.0));
  }
  return out;
}

template <int K>
struct Problem {
  using Box = std::array<Interval, K>;
  using Jacobian = std::array<Box, K>;  // [leg][coordinate]
  std::array<Joint, K> joint;
  std::array<LegCondition, K> leg;
  std::array<double, K> scale;  // 1 / L_c for a prismatic coordinate, 1 for a revolute one
};
// K is deduced from the Problem alone (std::array's size is not an int).
template <int K>
using Box = typename Problem<K>::Box;
template <int K>
using IJacobian = typename Problem<K>::Jacobian;

// The leg conditions f at x (T = Interval: enclosures over the box x) and,
// with `jacobian`, df/dq. The ball joint is the product of exponentials
// applied to its home position, innermost factor first,
// b_i = E_1(E_2(... E_k(b0_i))), each E_j a turn about joint j's home axis
// (a_j through c_j: v -> c_j + Rot(a_j, theta_j)(v - c_j)) or a slide
// (v -> v + a_j theta_j), theta_j = q_j - h_j. So every intermediate point is
// the home geometry turned and moved, with no large terms that would have to
// cancel (which intervals cannot do). Its derivatives: with v_j = E_j(...
// E_k(b0_i)) and R_<j the turns of the joints before j,
//   df_i/dq_j = 2 (b_i - c_i) . R_<j (a_j x (v_j - c_j))   (revolute)
//             = 2 (b_i - c_i) . R_<j a_j                    (prismatic).
template <int K, typename T>
void leg_conditions(const Problem<K>& p, const std::array<T, K>& x, std::array<T, K>& f,
                    std::array<std::array<T, K>, K>* jacobian) {
  std::array<T, K> theta;
  std::array<M3<T>, K> turn;  // Rot(a_j, theta_j) of the revolute joints
  for (int j = 0; j < K; ++j) {
    const Joint& joint = p.joint[j];
    theta[j] = x[j] - value<T>(joint.home);
    if (joint.revolute) turn[j] = rotation(joint, cosine(theta[j]), sine(theta[j]));
  }
  for (int i = 0; i < K; ++i) {
    const LegCondition& leg = p.leg[i];
    V3<T> v = value<T>(leg.ball_home);
    std::array<V3<T>, K> local;  // the ball's velocity per unit rate of joint j, before R_<j
    for (int j = K - 1; j >= 0; --j) {
      const Joint& joint = p.joint[j];
      if (joint.revolute) {
        const V3<T> c = value<T>(joint.point);
        v = add(c, turned(joint, turn[j], subtract(v, c)));
        local[j] = cross(joint.axis, subtract(v, c));
      } else {
        v = add(v, scale(joint.axis, theta[j]));
        local[j] = {value<T>(point(joint.axis(0))), value<T>(point(joint.axis(1))), value<T>(point(joint.axis(2)))};
      }
    }
    const V3<T> d = subtract(v, value<T>(leg.centre));
    f[i] = sqr(d[0]) + sqr(d[1]) + sqr(d[2]) - value<T>(leg.radius_squared);
    if (!jacobian) continue;
    for (int j = 0; j < K; ++j) {
      V3<T> velocity = local[j];
      for (int m = j - 1; m >= 0; --m) {
        if (p.joint[m].revolute) velocity = turned(p.joint[m], turn[m], velocity);
      }
      (*jacobian)[i][j] = 2.0 * dot(d, velocity);
    }
  }
}

// The constants of the leg conditions at `strokes`.
template <int K>
Problem<K> problem(const Model& model, const VecX& strokes) {
  Problem<K> p;
  const Vec3& origin = model.platform_origin();
  for (int j = 0; j < K; ++j) {
    const ChainJoint& joint = model.joint(j);
    Joint& out = p.joint[j];
    out.revolute = joint.type == JointType::revolute;
    out.home = point(joint.home);
    out.axis = joint.axis;
    out.point = point(joint.point);
    const Vec3& a = joint.axis;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        out.axial[r][c] = point(a(r)) * point(a(c));
        // Off the diagonal a_r a_c (1 - cos) -+ a_m sin, m the third index;
        // on it a_r^2 + (1 - a_r^2) cos.
        out.zero[r][c] = r != c && (a(r) == 0.0 || a(c) == 0.0) && a(3 - r - c) == 0.0;
        out.one[r][c] = r == c && a(r) * a(r) == 1.0;
      }
    p.scale[j] = out.revolute ? 1.0 : 1.0 / model.characteristic_length();
  }
  for (int i = 0; i < K; ++i) {
    const Leg& leg = model.leg(i);
    LegCondition& out = p.leg[i];
    out.ball_home = add(point(origin), point(leg.platform));
    const auto sphere = visit(leg, [&](const auto& kind) {
      return stroke_sphere<Interval>(kind, leg, strokes(i), [](double x) { return point(x); });
    });
    out.centre = sphere.centre;
    out.radius_squared = interval::sqr(sphere.radius);
  }
  return p;
}

}  // namespace paradyn::legs
