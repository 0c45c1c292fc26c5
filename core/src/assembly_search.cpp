#include "paradyn/assembly_search.hpp"

#include <cmath>

#include "inverse.hpp"
#include "leg_conditions.hpp"
#include "mode_order.hpp"
#include "newton.hpp"
#include "paradyn/algorithms.hpp"
#include "paradyn/forward_kinematics.hpp"

namespace paradyn {
namespace {

constexpr std::array<int, kMaxCoordinates> kBases = {2, 3, 5, 7, 11, 13};

// The radical inverse of `index` in `base`: its digits mirrored about the
// point, in [0, 1).
double radical_inverse(long index, int base) {
  double inverse = 0.0, digit = 1.0 / base;
  for (; index > 0; index /= base, digit /= base) inverse += digit * static_cast<double>(index % base);
  return inverse;
}

// A solution's platform pose, to compare solutions by.
struct Pose {
  Mat3 rotation;
  Vec3 position;
};

double pose_distance(const Model& model, const Pose& a, const Pose& b) {
  return (a.position - b.position).norm() / model.characteristic_length() +
         (a.rotation - b.rotation).cwiseAbs().maxCoeff();
}

// Newton's method on the leg conditions f(q) = 0 from q, each step halved
// while it does not reduce |f|: unlike the strokes (a PUS slider's root is
// real only where its rod reaches the slider's line), f is defined
// everywhere, so that Newton can start anywhere. It runs until no step
// reduces |f| (at a minimum of |f|: a solution to rounding, or none) or
// for max_iterations steps. Leaves q at the last iterate.
template <int K>
void newton_on_leg_conditions(const legs::Problem<K>& p, int max_iterations, Eigen::Matrix<double, K, 1>& q) {
  using Matrix = Eigen::Matrix<double, K, K>;
  using Vector = Eigen::Matrix<double, K, 1>;
  using Jacobian = std::array<std::array<double, K>, K>;
  const auto conditions = [&p](const Vector& x, Vector& f, Jacobian* jacobian) {
    std::array<double, K> at, value;
    Eigen::Map<Vector>(at.data()) = x;
    legs::leg_conditions<K, double>(p, at, value, jacobian);
    f = Eigen::Map<const Vector>(value.data());
  };
  const auto residual = [&](const Vector& x, Vector& f) {
    conditions(x, f, nullptr);
    return true;
  };
  const auto step = [&](const Vector& x, const Vector& f, Vector& dq) {
    Vector again;  // f(x) once more, with its Jacobian
    Jacobian jacobian;
    conditions(x, again, &jacobian);
    Matrix j;
    for (int r = 0; r < K; ++r)
      for (int c = 0; c < K; ++c) j(r, c) = jacobian[r][c];
    dq = detail::inverse<K>(j) * f;
    return dq.allFinite();
  };
  const auto never = [](const Vector&) { return false; };
  Vector f;
  residual(q, f);
  detail::newton(residual, step, never, max_iterations, q, f);
}

template <int K>
Status search(const Model& model, Data& data, const VecX& strokes, FoundModes& out,
              const AssemblySearchOptions& options) {
  const double reach = assembly_reach(model, strokes, out.box_proven);
  const legs::Problem<K> p = legs::problem<K>(model, strokes);
  const double pi = std::acos(-1.0);
  NewtonOptions polish;
  std::array<Pose, FoundModes::kCapacity> poses;
  for (long s = 1; s <= options.starts; ++s) {
    Eigen::Matrix<double, K, 1> q;
    for (int j = 0; j < K; ++j) {
      const double u = radical_inverse(s, kBases[j]);
      q(j) = model.joint(j).type == JointType::revolute ? pi * (2.0 * u - 1.0)
                                                         : model.joint(j).home + reach * (2.0 * u - 1.0);
    }
    ++out.starts;
    newton_on_leg_conditions<K>(p, options.max_iterations, q);
    // Newton on the strokes from there: on the model's branch of every leg
    // it converges at once; a PUS slider's other root is no mode.
    const NewtonReport report = forward_kinematics(model, data, strokes, q, polish);
    if (!report.converged) continue;
    ++out.converged;
    const Pose pose{data.platform_rotation, data.platform_position};
    int same = -1;
    for (int m = 0; m < out.count && same < 0; ++m) {
      if (pose_distance(model, pose, poses[m]) <= kSamePose) same = m;
    }
    if (same >= 0) {
      ++out.hits[same];
      AssemblyMode& known = out.mode[same];
      if (detail::from_home(model, data.q) < detail::from_home(model, known.q)) {
        known = AssemblyMode{data.q, report.residual, false};
      }
      continue;
    }
    if (out.count == FoundModes::kCapacity) {
      out.full = true;
      continue;
    }
    poses[out.count] = pose;
    out.hits[out.count] = 1;
    out.mode[out.count++] = AssemblyMode{data.q, report.residual, false};
  }
  return Status::ok;
}

}  // namespace

Status assembly_search(const Model& model, Data& data, VectorRef strokes, FoundModes& out,
                       const AssemblySearchOptions& options) {
  out.count = 0;
  out.starts = 0;
  out.converged = 0;
  out.full = false;
  out.hits.fill(0);
  if (strokes.size() != model.coordinates()) return Status::wrong_size;
  if (!valid_strokes(model, strokes)) return Status::invalid_stroke;
  const VecX s = strokes;
  const Status status =
      with_coordinates(model.coordinates(), [&](auto K) { return search<decltype(K)::value>(model, data, s, out, options); });
  detail::order_from_home(model, out.mode.data(), out.count, out.hits.data());
  return status;
}

}  // namespace paradyn
