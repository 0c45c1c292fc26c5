// The stages compiled for a forward-mode derivative scalar (Eigen's
// AutoDiffScalar), on random members of every kind: their values are the
// doubles' to round-off, and their derivatives are the quantities other
// stages compute by other routes -- the strokes' in q the Jacobian (eq.
// 14), the stroke rates' in q the acceleration's velocity products (eq.
// 17-18), the bodies' forces in qdd the mass matrix (body by body) -- and
// the forces' in q a finite difference of the doubles' pipeline.
#include <cmath>

#include <gtest/gtest.h>
#include <unsupported/Eigen/AutoDiff>

#include "../src/accelerations.hpp"
#include "../src/inverse_dynamics.hpp"
#include "../src/positions.hpp"
#include "../src/velocities.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using testing::kind_name;
using testing::kKinds;
using testing::Random;

template <int K>
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;

// x as K constants of the scalar, or as the K variables it differentiates in.
template <int K>
Eigen::Matrix<Dual<K>, K, 1> constants(const VecX& x) {
  return x.head<K>().template cast<Dual<K>>();
}
template <int K>
Eigen::Matrix<Dual<K>, K, 1> variables(const VecX& x) {
  Eigen::Matrix<Dual<K>, K, 1> v;
  for (int j = 0; j < K; ++j) v(j) = Dual<K>(x(j), K, j);
  return v;
}

// The values of a vector of the scalar, and their derivatives (row i: of value i).
template <int K, typename Vector>
VecX values(const Vector& v) {
  VecX out(v.size());
  for (int i = 0; i < v.size(); ++i) out(i) = v(i).value();
  return out;
}
template <int K, typename Vector>
MatX derivatives(const Vector& v) {
  MatX out(v.size(), K);
  for (int i = 0; i < v.size(); ++i) out.row(i) = v(i).derivatives().transpose();
  return out;
}

// The whole pipeline in the scalar at (q, qd, qdd), each given as constants or variables.
template <int K>
DataOf<Dual<K>> pipeline(const Model& model, const Eigen::Matrix<Dual<K>, K, 1>& q,
                         const Eigen::Matrix<Dual<K>, K, 1>& qd, const Eigen::Matrix<Dual<K>, K, 1>& qdd) {
  using D = Dual<K>;
  DataOf<D> data(model);
  EXPECT_EQ((stages::positions<D, K>(model, data, q)), Status::ok);
  EXPECT_EQ((stages::velocities<D, K>(model, data, qd)), Status::ok);
  EXPECT_EQ((stages::accelerations<D, K>(model, data, qdd)), Status::ok);
  stages::inverse_dynamics<D, K>(model, data);
  return data;
}

double scale(const MatX& m) { return 1.0 + m.cwiseAbs().maxCoeff(); }

template <int K>
void check(const Model& model, const testing::Motion& motion, const std::string& name) {
  const VecX& q = motion.q0;
  const VecX& qd = motion.qd0;
  const VecX& qdd = motion.qdd0;
  Data data = testing::evaluated(model, motion, 0.0);

  // In q: the values are the doubles', to round-off.
  const DataOf<Dual<K>> in_q = pipeline<K>(model, variables<K>(q), constants<K>(qd), constants<K>(qdd));
  EXPECT_LE((values<K>(in_q.stroke) - data.stroke).norm(), 1e-14 * scale(data.stroke)) << name;
  EXPECT_LE((values<K>(in_q.force) - data.force).norm(), 1e-13 * scale(data.force)) << name;

  // d stroke / dq = J.
  EXPECT_LE((derivatives<K>(in_q.stroke) - data.jacobian).norm(), 1e-13 * scale(data.jacobian)) << name;
  // d/dt (J qd) = J qdd + (d stroke_rate / dq) qd: the stroke accelerations.
  const VecX accel = data.jacobian * qdd + derivatives<K>(in_q.stroke_rate) * qd;
  EXPECT_LE((accel - data.stroke_accel).norm(), 1e-13 * scale(data.stroke_accel)) << name;

  // d force / dq against a central difference of the doubles' pipeline.
  const double h = 1e-6;
  MatX difference(K, K);
  for (int j = 0; j < K; ++j) {
    testing::Motion plus = motion, minus = motion;
    plus.q0(j) += h;
    minus.q0(j) -= h;
    difference.col(j) = (testing::evaluated(model, plus, 0.0).force - testing::evaluated(model, minus, 0.0).force) /
                        (2.0 * h);
  }
  const MatX force_in_q = derivatives<K>(in_q.force);
  EXPECT_LE((force_in_q - difference).norm(), 1e-7 * scale(force_in_q)) << name;

  // In qdd: the bodies' generalised forces M qdd + h have the derivative M.
  const DataOf<Dual<K>> in_qdd = pipeline<K>(model, constants<K>(q), constants<K>(qd), variables<K>(qdd));
  mass_matrix(model, data);
  EXPECT_LE((derivatives<K>(in_qdd.generalized_force) - data.mass_matrix).norm(), 1e-13 * scale(data.mass_matrix))
      << name;
}

TEST(Derivatives, OfTheStagesAreTheQuantitiesOtherStagesCompute) {
  Random random(61);
  for (const auto kind : kKinds) {
    for (int trial = 0; trial < 4; ++trial) {
      const Model model(random.member(kind));
      const testing::Motion motion = testing::random_motion(random, model);
      const std::string name = kind_name(kind) + " #" + std::to_string(trial);
      testing::with_member_coordinates(model.coordinates(),
                                       [&](auto k) { check<decltype(k)::value>(model, motion, name); });
    }
  }
}

}  // namespace
}  // namespace paradyn
