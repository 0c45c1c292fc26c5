// The leg conditions of a member at given strokes, f_i(q) = |b_i(q) - c_i|^2
// - r_i^2 (assembly_modes.hpp), for a scalar: intervals, for the proven
// search's enclosures, or doubles, for Newton's method on them (the proven
// search's preconditioner, the search of assembly_search.hpp). The chain's
// pose is positions()'s, compiled for the scalar. Internal to the core.
#pragma once

#include <array>
#include <type_traits>

#include "chain_pose.hpp"
#include "interval.hpp"
#include "legs/dispatch.hpp"
#include "paradyn/model.hpp"

namespace paradyn::legs {

using interval::Interval;

using interval::sqr;
inline double sqr(double x) { return x * x; }

// An enclosed constant as a T: itself, or its midpoint.
template <typename T>
T value(const Interval& x) {
  if constexpr (std::is_same_v<T, Interval>) {
    return x;
  } else {
    return x.mid();
  }
}

template <int K>
struct Problem {
  using Box = std::array<Interval, K>;
  using Jacobian = std::array<Box, K>;  // [leg][coordinate]
  const Model* model = nullptr;
  std::array<bool, K> revolute{};
  std::array<Vec3Of<Interval>, K> centre;    // c_i: the Hooke centre at the given stroke
  std::array<Interval, K> radius_squared;   // r_i^2
  std::array<double, K> scale{};  // 1 / L_c for a prismatic coordinate, 1 for a revolute one
};
// K is deduced from the Problem alone (std::array's size is not an int).
template <int K>
using Box = typename Problem<K>::Box;
template <int K>
using IJacobian = typename Problem<K>::Jacobian;

// The leg conditions f at x (T = Interval: enclosures over the box x) and,
// with `jacobian`, df/dq. The ball joint is the chain's product of
// exponentials (chain_pose.hpp) applied to its home position, innermost
// factor first, b_i = E_1(E_2(... E_k(b0_i))): every intermediate point is
// the home geometry turned and moved, with no large terms that would have to
// cancel (which intervals cannot do), and no products of enclosed rotations.
// Its derivatives: with v_j = E_j(... E_k(b0_i)) and R_<j the turns of the
// joints before j,
//   df_i/dq_j = 2 (b_i - c_i) . R_<j (a_j x (v_j - c_j))   (revolute)
//             = 2 (b_i - c_i) . R_<j a_j                    (prismatic).
template <int K, typename T>
void leg_conditions(const Problem<K>& p, const std::array<T, K>& x, std::array<T, K>& f,
                    std::array<std::array<T, K>, K>* jacobian) {
  const Model& model = *p.model;
  std::array<detail::JointMotion<T>, K> motion;
  for (int j = 0; j < K; ++j) motion[j] = detail::JointMotion<T>(model.joint(j), x[j]);
  const Vec3Of<T> origin = model.platform_origin().template cast<T>();
  for (int i = 0; i < K; ++i) {
    Vec3Of<T> v = origin + model.leg(i).platform.template cast<T>();
    std::array<Vec3Of<T>, K> local;  // the ball's velocity per unit rate of joint j, before R_<j
    for (int j = K - 1; j >= 0; --j) {
      const ChainJoint& joint = model.joint(j);
      const Vec3Of<T> axis = joint.axis.template cast<T>();
      v = motion[j](v);
      local[j] = motion[j].revolute() ? Vec3Of<T>(axis.cross(v - joint.point.template cast<T>())) : axis;
    }
    const Vec3Of<T> centre = {value<T>(p.centre[i](0)), value<T>(p.centre[i](1)), value<T>(p.centre[i](2))};
    const Vec3Of<T> d = v - centre;
    f[i] = sqr(d(0)) + sqr(d(1)) + sqr(d(2)) - value<T>(p.radius_squared[i]);
    if (!jacobian) continue;
    for (int j = 0; j < K; ++j) {
      Vec3Of<T> velocity = local[j];
      for (int m = j - 1; m >= 0; --m) velocity = motion[m].turn(velocity);
      (*jacobian)[i][j] = 2.0 * d.dot(velocity);
    }
  }
}

// The constants of the leg conditions at `strokes`.
template <int K>
Problem<K> problem(const Model& model, const VecX& strokes) {
  Problem<K> p;
  p.model = &model;
  for (int j = 0; j < K; ++j) {
    p.revolute[j] = model.joint(j).type == JointType::revolute;
    p.scale[j] = p.revolute[j] ? 1.0 : 1.0 / model.characteristic_length();
  }
  for (int i = 0; i < K; ++i) {
    const Leg& leg = model.leg(i);
    const auto sphere = visit(leg, [&](const auto& kind) {
      return stroke_sphere<Interval>(kind, leg, strokes(i), [](double x) { return Interval(x); });
    });
    p.centre[i] = {sphere.centre[0], sphere.centre[1], sphere.centre[2]};
    p.radius_squared[i] = sqr(sphere.radius);
  }
  return p;
}

}  // namespace paradyn::legs
