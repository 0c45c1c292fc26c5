#include "paradyn/workspace.hpp"

#include <limits>

#include "inverse.hpp"
#include "joint_angles.hpp"
#include "paradyn/algorithms.hpp"
#include "sample_packs.hpp"

namespace paradyn {
namespace {

// The limits and the statics of a pose, after its stages (velocities() at
// rest, and with `forces` the inverse dynamics at rest), with its
// diagnostics and out.singular in `out`.
void finish_measures(const Model& model, const Data& data, const Limits& limits, bool statics, bool forces,
                     PoseMeasures& out) {
  const int k = model.coordinates();
  LimitValues values;
  limit_values(model, limits, data, out.diagnostics, forces, values);
  out.within_limits = !out.singular && !values.violated;
  if (forces) {
    static_payload(model, data, limits.force_max, out);
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.static_force.setConstant(k, nan);
    out.payload_gain.setConstant(k, nan);
    out.payload = statics ? 0.0 : nan;  // a singular pose holds no payload
  }
}

// det J of k = K coordinates.
template <int K, typename S>
S jacobian_determinant(const DataOf<S>& data) {
  return detail::determinant<K>(Eigen::Matrix<S, K, K>(fixed<K, K>(data.jacobian)));
}

}  // namespace

Status measure_pose(const Model& model, Data& data, VectorRef q, const Limits& limits, bool statics,
                    PoseMeasures& out) {
  const VecX rest = VecX::Zero(model.coordinates());
  // A pose the legs cannot take, exactly singular ones included, has no measures.
  Status status = positions(model, data, q);
  if (status != Status::ok) return status;
  // A singular pose is a pose of the map too (on the singular locus):
  // measured, and outside the workspace.
  status = velocities(model, data, rest);
  out.singular = is_singular(status);
  if (status != Status::ok && !out.singular) return status;
  const bool forces = statics && !out.singular;
  if (forces) {
    status = accelerations(model, data, rest);
    if (status != Status::ok) return status;
    inverse_dynamics(model, data);
  }
  diagnostics(model, data, out.diagnostics);
  out.jacobian_determinant =
      with_coordinates(model.coordinates(), [&](auto K) { return jacobian_determinant<K()>(data); });
  finish_measures(model, data, limits, statics, forces, out);
  return Status::ok;
}

// The poses of one pack: their stages' results and joint angles, and which
// poses they are.
struct PoseBatch::Packs {
  using P = detail::SamplePack;
  explicit Packs(const Model& model) : data(model) {}
  DataOf<P> data;
  VecXOf<P> hooke_angle, ball_angle;
  P platform_tilt, jacobian_determinant;
  std::size_t begin = std::numeric_limits<std::size_t>::max();  // the first pose of the pack last tried
  bool regular = false;                                         // whether its poses are in data
};

PoseBatch::PoseBatch(const Model& model, const Limits& limits, bool statics)
    : model_(model), limits_(limits), statics_(statics), data_(model) {
  Diagnostics& diagnostics = measures_.diagnostics;  // sized for the lanes' values
  for (VecX* v : {&diagnostics.leg_condition, &diagnostics.hooke_angle, &diagnostics.ball_angle}) {
    v->setZero(model.legs());
  }
  if (detail::packs_serve(model)) packs_ = std::make_unique<Packs>(model);
}

PoseBatch::~PoseBatch() = default;

Status PoseBatch::measure(const double* q, std::size_t s, std::size_t end) {
  constexpr std::size_t width = kPackWidth;
  const int k = model_.coordinates();
  if (packs_ && !(s >= packs_->begin && s - packs_->begin < width)) {
    Packs& p = *packs_;
    p.begin = s;
    p.regular = end - s >= width && detail::evaluate_pack(model_, p.data, q, nullptr, nullptr, s,
                                                          statics_ ? Stage::dynamics : Stage::velocities);
    if (p.regular) {
      detail::joint_angles(model_, p.data, p.hooke_angle, p.ball_angle, p.platform_tilt);
      p.jacobian_determinant = k == 3 ? jacobian_determinant<3>(p.data) : jacobian_determinant<6>(p.data);
    }
  }
  if (!packs_ || !packs_->regular) {
    return measure_pose(model_, data_, Eigen::Map<const Eigen::VectorXd>(q + s * k, k), limits_, statics_,
                        measures_);
  }
  // The pose's lane: its diagnostics, and what finish_measures() and the
  // caller read of Data.
  const Packs& p = *packs_;
  const int l = static_cast<int>(s - p.begin);
  Diagnostics& diagnostics = measures_.diagnostics;
  diagnostics.jacobian_condition = p.data.jacobian_condition[l];
  take_lane(p.data.leg_condition, l, diagnostics.leg_condition);
  take_lane(p.hooke_angle, l, diagnostics.hooke_angle);
  take_lane(p.ball_angle, l, diagnostics.ball_angle);
  diagnostics.platform_tilt = p.platform_tilt[l];
  measures_.jacobian_determinant = p.jacobian_determinant[l];
  take_lane(p.data.stroke, l, data_.stroke);
  if (statics_) {
    take_lane(p.data.force, l, data_.force);
    take_lane(p.data.jacobian_inverse, l, data_.jacobian_inverse);
    take_lane(p.data.platform_position, l, data_.platform_position);
    for (int j = 0; j < k; ++j) {
      take_lane(p.data.chain.axis[j], l, data_.chain.axis[j]);
      take_lane(p.data.chain.origin[j], l, data_.chain.origin[j]);
    }
  }
  measures_.singular = false;
  finish_measures(model_, data_, limits_, statics_, statics_, measures_);
  return Status::ok;
}

}  // namespace paradyn
