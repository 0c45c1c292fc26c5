#include "paradyn/assembly_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "interval.hpp"
#include "leg_conditions.hpp"
#include "legs/dispatch.hpp"
#include "mode_order.hpp"
#include "paradyn/algorithms.hpp"
#include "paradyn/forward_kinematics.hpp"

namespace paradyn {
namespace {

using interval::Interval;
using namespace legs;

// The revolute coordinates' search interval starts at an arbitrary offset
// from -pi, and boxes are cut off-centre, so that the cuts miss the exact
// poses that symmetric strokes have solutions at (an angle 0 or pi...): a
// solution on a cut could never be certified.
constexpr double kSeam = 0.3183098861837907;
constexpr double kCut = 0.4637;
constexpr int kStackDepth = 512;    // depth-first: one box per level, far more than the levels needed
constexpr int kContractions = 8;    // Krawczyk iterations that shrink a certified box onto its solution
constexpr double kSameSolution = 1e-8;  // scaled distance under which two listed poses are one
constexpr double kSameCluster = 1e-4;   // same, for two uncertified poses near one singular solution
// A solution whose strokes, on the model's branch, miss the given ones by
// more than this (times the characteristic length) is one of a PUS slider's
// other root: not a mode.
constexpr double kOtherRoot = 1e-9;

template <int K>
double max_scaled_width(const Problem<K>& p, const Box<K>& x) {
  double width = 0.0;
  for (int k = 0; k < K; ++k) width = std::max(width, x[k].width() * p.scale[k]);
  return width;
}

enum class Test { no_solution, one_solution, undecided };

// Krawczyk's operator, K = m - Y f(m) + (I - Y J(X)) (X - m) with m the centre
// of X and Y ~ J(m)^-1: every solution in X lies in K; K inside the interior
// of X proves X holds exactly one. Unless there is none, X is replaced by X ∩ K.
// `jacobian`: the enclosure of df/dq over X as given.
template <int K>
Test krawczyk(const Problem<K>& p, Box<K>& x, IJacobian<K>& jacobian) {
  Box<K> f;
  leg_conditions<K, Interval>(p, x, f, &jacobian);
  for (const Interval& fi : f) {
    if (!fi.contains(0.0)) return Test::no_solution;
  }
  Box<K> m, fm;
  std::array<double, K> m_value, f_value;
  std::array<std::array<double, K>, K> j_value;
  for (int k = 0; k < K; ++k) m_value[k] = x[k].mid();
  for (int k = 0; k < K; ++k) m[k] = Interval(m_value[k]);
  leg_conditions<K, Interval>(p, m, fm, nullptr);
  leg_conditions<K, double>(p, m_value, f_value, &j_value);
  Eigen::Matrix<double, K, K> j_mid;
  for (int i = 0; i < K; ++i)
    for (int k = 0; k < K; ++k) j_mid(i, k) = j_value[i][k];
  const Eigen::Matrix<double, K, K> y = j_mid.inverse();
  if (!y.allFinite()) return Test::undecided;

  Box<K> k_box;
  bool inside = true;
  for (int r = 0; r < K; ++r) {
    Interval k = m[r];
    for (int j = 0; j < K; ++j) k = k - y(r, j) * fm[j];
    for (int c = 0; c < K; ++c) {
      Interval row(r == c ? 1.0 : 0.0);
      for (int j = 0; j < K; ++j) row = row - y(r, j) * jacobian[j][c];
      k = k + row * (x[c] - m[c]);
    }
    if (k.hi < x[r].lo || k.lo > x[r].hi) return Test::no_solution;
    inside = inside && x[r].lo < k.lo && k.hi < x[r].hi;
    k_box[r] = k;
  }
  for (int r = 0; r < K; ++r) x[r] = {std::max(x[r].lo, k_box[r].lo), std::min(x[r].hi, k_box[r].hi)};
  return inside ? Test::one_solution : Test::undecided;
}

template <int K>
Test krawczyk(const Problem<K>& p, Box<K>& x) {
  IJacobian<K> jacobian;
  return krawczyk(p, x, jacobian);
}

// The coordinate whose width spreads f the most over the box ("maximal
// smear"), with `jacobian` enclosing df/dq over it (or over a box it lies in).
template <int K>
int cut_coordinate(const Problem<K>& p, const Box<K>& x, const IJacobian<K>& jacobian) {
  int best = 0;
  double best_smear = -1.0;
  for (int k = 0; k < K; ++k) {
    double smear = 0.0;
    for (int i = 0; i < K; ++i) smear = std::max(smear, jacobian[i][k].magnitude() * x[k].width());
    if (!std::isfinite(smear)) smear = x[k].width() * p.scale[k];
    if (smear > best_smear) {
      best_smear = smear;
      best = k;
    }
  }
  return best;
}

template <int K>
double distance(const Problem<K>& p, const VecX& a, const VecX& b) {
  double sum = 0.0;
  for (int k = 0; k < K; ++k) {
    const double d = a(k) - b(k);
    sum += p.revolute[k] ? std::abs(wrap_angle(d)) : std::abs(d) * p.scale[k];
  }
  return sum;
}

template <int K>
VecX centre(const Box<K>& x) {
  VecX q(K);
  for (int k = 0; k < K; ++k) q(k) = x[k].mid();
  return q;
}

template <int K>
class Search {
 public:
  Search(const Model& model, Data& data, const VecX& strokes, const Problem<K>& problem, AssemblyModes& out,
         const AssemblyModeOptions& options)
      : model_(model), data_(data), strokes_(strokes), problem_(problem), out_(out), options_(options) {}

  // False when the search stopped early (box budget, stack or capacity).
  bool run(const Box<K>& domain) {
    int top = 0;
    stack_[top++] = domain;
    while (top > 0) {
      Box<K> x = stack_[--top];
      if (++out_.boxes > options_.max_boxes) return false;
      const double width = max_scaled_width(problem_, x);
      IJacobian<K> jacobian;
      const Test test = krawczyk(problem_, x, jacobian);
      if (test == Test::no_solution) continue;
      if (test == Test::one_solution) {
        if (!add_certified(x)) return false;
        continue;
      }
      if (max_scaled_width(problem_, x) < 0.5 * width) {  // Krawczyk shrank it well: test it again
        stack_[top++] = x;
        continue;
      }
      if (max_scaled_width(problem_, x) < options_.min_width) {
        ++out_.undecided;
        if (!add_undecided(x)) return false;
        continue;
      }
      if (top + 2 > kStackDepth) return false;
      const int k = cut_coordinate(problem_, x, jacobian);
      const double cut = x[k].lo + kCut * x[k].width();
      Box<K> left = x, right = x;
      left[k].hi = cut;
      right[k].lo = cut;
      stack_[top++] = right;
      stack_[top++] = left;
    }
    return true;
  }

 private:
  // The box holds exactly one solution: shrink it onto the solution, polish it
  // with Newton (the polished pose must stay in the box), and list it.
  bool add_certified(Box<K> x) {
    for (int i = 0; i < kContractions; ++i) {
      const double width = max_scaled_width(problem_, x);
      Box<K> shrunk = x;
      if (krawczyk(problem_, shrunk) == Test::no_solution) break;  // cannot happen: x holds a solution
      x = shrunk;
      if (max_scaled_width(problem_, x) > 0.5 * width) break;  // down to rounding
    }
    VecX q = centre<K>(x);
    const NewtonReport newton = forward_kinematics(model_, data_, strokes_, q);
    if (newton.converged && within(x, data_.q)) q = data_.q;
    return add(q, true);
  }

  // Whether q lies in the box (to 1e-12 scaled), revolute coordinates modulo 2 pi.
  bool within(const Box<K>& x, const VecX& q) const {
    for (int k = 0; k < K; ++k) {
      const double d = q(k) - x[k].mid();
      const double apart = problem_.revolute[k] ? std::abs(wrap_angle(d)) : std::abs(d);
      if (!(apart * problem_.scale[k] <= 0.5 * x[k].width() * problem_.scale[k] + 1e-12)) return false;
    }
    return true;
  }

  // No proof either way at the smallest width: list what Newton finds nearby.
  bool add_undecided(const Box<K>& x) {
    const VecX q = centre<K>(x);
    const NewtonReport newton = forward_kinematics(model_, data_, strokes_, q);
    if (!newton.converged || distance(problem_, data_.q, q) > 1e-6) return true;
    return add(data_.q, false);
  }

  // Lists q unless it is on a PUS slider's other root, or a solution already
  // listed: a certified one met again (only possible on the angles' seam),
  // or, for an uncertified one, another point of the same cluster. Near a
  // singular solution the residual is flat to rounding over a stretch of
  // about sqrt(epsilon): Newton from each undecided box stops at a different
  // point of it.
  bool add(const VecX& q_unwrapped, bool certified) {
    const VecX q = wrap_coordinates(model_, q_unwrapped);
    const Status status = positions(model_, data_, q);
    const bool placed = status == Status::ok || status == Status::singular_hooke_joint;  // strokes computed
    const double residual = placed ? (data_.stroke - strokes_).cwiseAbs().maxCoeff()
                                   : std::numeric_limits<double>::infinity();
    if (!(residual <= kOtherRoot * model_.characteristic_length())) return true;
    for (int m = 0; m < out_.count; ++m) {
      AssemblyMode& known = out_.mode[m];
      const double apart = distance(problem_, known.q, q);
      if (apart < kSameSolution || (!certified && !known.certified && apart < kSameCluster)) {
        if (residual < known.residual && !known.certified) {
          known.q = q;
          known.residual = residual;
        }
        known.certified = known.certified || certified;
        return true;
      }
    }
    if (out_.count == AssemblyModes::kCapacity) return false;
    out_.mode[out_.count++] = AssemblyMode{q, residual, certified};
    return true;
  }

  const Model& model_;
  Data& data_;
  const VecX& strokes_;
  const Problem<K>& problem_;
  AssemblyModes& out_;
  const AssemblyModeOptions& options_;
  std::array<Box<K>, kStackDepth> stack_;
};

template <int K>
void search(const Model& model, Data& data, const VecX& strokes, double reach, AssemblyModes& out,
            const AssemblyModeOptions& options) {
  const Problem<K> p = problem<K>(model, strokes);
  const double pi = std::acos(-1.0);
  Box<K> domain;
  for (int j = 0; j < K; ++j) {
    const double home = model.joint(j).home;
    domain[j] = p.revolute[j] ? Interval{-pi + kSeam, pi + kSeam}
                            : Interval{interval::down(home - reach), interval::up(home + reach)};
  }
  Search<K> s(model, data, strokes, p, out, options);
  out.exhausted = s.run(domain);
}

// The largest |u_j . u_l| over every angle of the revolute joints between
// prismatic joints j < l (u the axes as the chain moves them).
double largest_alignment(const Model& model, int j, int l) {
  const Vec3& a = model.joint(j).axis;
  const Vec3& b = model.joint(l).axis;
  int turns = 0;
  Vec3 e = Vec3::Zero();
  for (int m = j + 1; m < l; ++m) {
    if (model.joint(m).type == JointType::revolute) {
      ++turns;
      e = model.joint(m).axis;
    }
  }
  if (turns == 0) return std::abs(a.dot(b));
  if (turns > 1) return 1.0;
  // a . Rot(e, theta) b = A + B cos theta + C sin theta
  const double along = a.dot(e) * b.dot(e);
  return std::abs(along) + std::hypot(a.dot(b) - along, a.dot(e.cross(b)));
}

}  // namespace

double assembly_reach(const Model& model, VectorRef strokes, bool& proven) {
  const int k = model.coordinates();
  const Vec3& o = model.platform_origin();
  double leg_reach = std::numeric_limits<double>::infinity();
  for (int i = 0; i < k; ++i) {
    const Leg& leg = model.leg(i);
    const auto sphere = legs::visit(leg, [&](const auto& kind) {
      return legs::stroke_sphere<double>(kind, leg, strokes(i), [](double x) { return x; });
    });
    const Vec3 centre(sphere.centre[0], sphere.centre[1], sphere.centre[2]);
    leg_reach = std::min(leg_reach, (centre - o).norm() + sphere.radius + leg.platform.norm());
  }
  double turns = 0.0;  // sum of 2 dist(o, axis) over the revolute joints
  double gram = std::numeric_limits<double>::infinity();  // Gershgorin's bound on the eigenvalues
  bool prismatic = false;
  for (int j = 0; j < k; ++j) {
    const ChainJoint& joint = model.joint(j);
    if (joint.type == JointType::revolute) {
      const Vec3 r = o - joint.point;
      turns += 2.0 * (r - joint.axis.dot(r) * joint.axis).norm();
      continue;
    }
    prismatic = true;
    double row = joint.axis.squaredNorm();
    for (int l = 0; l < k; ++l) {
      if (l == j || model.joint(l).type != JointType::prismatic) continue;
      row -= largest_alignment(model, std::min(j, l), std::max(j, l));
    }
    gram = std::min(gram, row);
  }
  proven = gram > 1e-12;
  if (!prismatic) return 0.0;
  const double reach = proven ? (leg_reach + turns) / std::sqrt(gram) : leg_reach + turns;
  return reach * (1.0 + 1e-9) + 1e-12 * model.characteristic_length();
}

Status assembly_modes(const Model& model, Data& data, VectorRef strokes_in, AssemblyModes& out,
                      const AssemblyModeOptions& options) {
  out.count = 0;
  out.boxes = 0;
  out.undecided = 0;
  out.exhausted = false;
  out.bounded = true;
  const int k = model.coordinates();
  if (k > kMaxProvenCoordinates || strokes_in.size() != k) return Status::wrong_size;
  if (!valid_strokes(model, strokes_in)) return Status::invalid_stroke;
  const VecX strokes = strokes_in;
  const double reach = assembly_reach(model, strokes, out.bounded);
  if (!out.bounded) return Status::ok;
  switch (k) {
    case 1: search<1>(model, data, strokes, reach, out, options); break;
    case 2: search<2>(model, data, strokes, reach, out, options); break;
    default: search<3>(model, data, strokes, reach, out, options); break;
  }
  detail::order_from_home(model, out.mode.data(), out.count);
  return Status::ok;
}

}  // namespace paradyn
