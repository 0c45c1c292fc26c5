#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// The ball joint's offset from the leg's last body's reference point.
Vec3 tip(const Data& data, int i) { return data.ball_joint[i] - data.leg[i].origin[kLegBodies - 1]; }

template <int K>
Status accelerations_k(const Model& model, Data& data, VectorRef qdd) {
  data.failed_leg = -1;
  if (qdd.size() != K) return Status::wrong_size;
  const Eigen::Matrix<double, K, 1> accel = fixed<K, 1>(qdd);
  if (!accel.allFinite()) return Status::non_finite_input;
  fixed<K, 1>(data.qdd) = accel;

  PassiveChain& chain = data.chain;
  chain.accel.template head<K>() = accel;
  chain_accelerations<K>(chain);

  // eq. (17): the leg's relative accelerations make its tip follow the
  // platform's ball joint. The tip's acceleration is the eq. (14) matrix
  // times them plus the velocity-product terms, found at zero relative
  // acceleration; eq. (18) is then completed by its part linear in them.
  // Each step for every leg before the next, so that they overlap.
  for (int i = 0; i < K; ++i) {
    data.leg[i].accel.setZero();
    chain_accelerations<kLegBodies>(data.leg[i]);
  }
  for (int i = 0; i < K; ++i) {
    LegChain& c = data.leg[i];
    const Vec3 ball = point_acceleration(chain, K - 1, data.ball_joint[i] - chain.origin[K - 1]);
    const Vec3 missing = ball - point_acceleration(c, kLegBodies - 1, tip(data, i));
    chain_add_accelerations<kLegBodies>(c, data.leg_system_inverse[i] * missing);
    fixed<K, 1>(data.stroke_accel)(i) = c.accel(model.leg(i).layout.actuated);
  }
  return Status::ok;
}

}  // namespace

Status accelerations(const Model& model, Data& data, VectorRef qdd) {
  return with_coordinates(model.coordinates(),
                          [&](auto K) { return accelerations_k<decltype(K)::value>(model, data, qdd); });
}

}  // namespace paradyn
