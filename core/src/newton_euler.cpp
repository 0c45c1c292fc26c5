#include "paradyn/newton_euler.hpp"

#include <algorithm>

#include "paradyn/algorithms.hpp"

namespace paradyn {
namespace {

// The inertia-and-weight wrench of body k of a chain: force m (a_C - g) and
// moment J eps + omega x J omega about the centre of mass C.
struct Wrench {
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

template <int N>
Wrench effective_wrench(const Chain<N>& c, const ChainMasses<N>& masses, int k, const Vec3& gravity) {
  const Vec3& omega = c.omega[k];
  return {masses.mass[k] * (point_acceleration(c, k, c.com[k]) - gravity),
          c.inertia[k] * c.epsilon[k] + omega.cross(c.inertia[k] * omega)};
}

// The effective wrenches of bodies k, k+1, ... summed, the moment about
// body k's reference point: what joint k must transmit to move them,
// without the ball-joint forces.
template <int N, size_t M>
void outer_wrenches(const Chain<N>& c, const ChainMasses<N>& masses, int bodies, const Vec3& gravity,
                    std::array<Wrench, M>& out) {
  Wrench sum;
  for (int k = bodies - 1; k >= 0; --k) {
    if (k + 1 < bodies) sum.moment += (c.origin[k + 1] - c.origin[k]).cross(sum.force);
    const Wrench w = effective_wrench(c, masses, k, gravity);
    sum.force += w.force;
    sum.moment += w.moment + c.com[k].cross(w.force);
    out[k] = sum;
  }
}

template <int N>
Vec3 free_part(const Chain<N>& c, int k, const Wrench& w) {
  return c.joint_type[k] == JointType::revolute ? w.moment : w.force;
}

template <int K>
Status newton_euler_k(const Model& model, const Data& data, Reactions& out) {
  using MatN = Eigen::Matrix<double, 3 * K, 3 * K>;
  using VecN = Eigen::Matrix<double, 3 * K, 1>;
  const Vec3 gravity(0.0, 0.0, -model.gravity());

  // Unknowns: the ball-joint forces B_i on the platform. Joint m of leg i
  // transmits its outer bodies' wrench plus B_i at the ball joint A4:
  //   R = F_out + B_i,  M = M_out + (A4 - A_m) x B_i;
  // joint j of the passive chain its outer bodies' less every B_i:
  //   R = F_out - sum B_i,  M = M_out - sum (A4_i - A_j) x B_i.
  // A passive joint transmits nothing along its free direction (u . M for a
  // revolute joint, u . R for a prismatic one), and u . (r x B) = (u x r) . B:
  // two equations per leg, one per chain joint, 3K in all.
  MatN a = MatN::Zero();
  VecN b = VecN::Zero();
  std::array<std::array<Wrench, kLegBodies>, K> leg_outer;
  int row = 0;
  for (int i = 0; i < K; ++i) {
    const LegChain& c = data.leg[i];
    outer_wrenches(c, model.leg(i).masses, kLegBodies, gravity, leg_outer[i]);
    for (int m = 0; m < kLegBodies; ++m) {
      if (m == model.leg(i).layout.actuated) continue;
      a.template block<1, 3>(row, 3 * i) = data.leg_system[i].col(m).transpose();
      b(row++) = -c.axis[m].dot(free_part(c, m, leg_outer[i][m]));
    }
  }
  std::array<Wrench, kMaxCoordinates> chain_outer;
  const PassiveChain& chain = data.chain;
  outer_wrenches(chain, model.chain_masses(), K, gravity, chain_outer);
  for (int j = 0; j < K; ++j, ++row) {
    for (int i = 0; i < K; ++i) a.template block<1, 3>(row, 3 * i) = data.ball_velocity_map[i].col(j).transpose();
    b(row) = chain.axis[j].dot(free_part(chain, j, chain_outer[j]));
  }

  // Singular exactly where the inverse model is, which the caller checked.
  const Eigen::PartialPivLU<MatN> lu(a);
  const VecN ball = lu.solve(b);

  out.actuator_force.resize(K);
  for (int i = 0; i < K; ++i) {
    const LegChain& c = data.leg[i];
    const Vec3 B = ball.template segment<3>(3 * i);
    out.ball_force[i] = B;
    for (int m = 0; m < kLegBodies; ++m) {
      out.leg_joint_force[i][m] = leg_outer[i][m].force + B;
      out.leg_joint_moment[i][m] = leg_outer[i][m].moment + (data.ball_joint[i] - c.origin[m]).cross(B);
    }
    const int actuated = model.leg(i).layout.actuated;
    const Wrench at_actuator{out.leg_joint_force[i][actuated], out.leg_joint_moment[i][actuated]};
    out.actuator_force(i) = c.axis[actuated].dot(free_part(c, actuated, at_actuator));
  }
  for (int j = 0; j < K; ++j) {
    Wrench r = chain_outer[j];
    for (int i = 0; i < K; ++i) {
      r.force -= out.ball_force[i];
      r.moment -= (data.ball_joint[i] - chain.origin[j]).cross(out.ball_force[i]);
    }
    out.chain_joint_force[j] = r.force;
    out.chain_joint_moment[j] = r.moment;
  }
  return Status::ok;
}

// How far body k of chain c is from its Newton-Euler equations under the
// reaction (force, moment about its reference point) from the body before,
// that (at the next reference point) of the body after, and extra point forces.
template <int N, typename Extra>
double body_residual(const Chain<N>& c, const ChainMasses<N>& masses, int k, const Vec3& gravity, const Vec3& force,
                     const Vec3& moment, const Vec3* next_force, const Vec3* next_moment, const Vec3& next_origin,
                     Extra extra) {
  const Wrench w = effective_wrench(c, masses, k, gravity);
  const Vec3 C = c.origin[k] + c.com[k];
  Vec3 sum_force = force - w.force;
  Vec3 sum_moment = moment + (c.origin[k] - C).cross(force) - w.moment;
  if (next_force) {
    sum_force -= *next_force;
    sum_moment -= *next_moment + (next_origin - C).cross(*next_force);
  }
  extra(C, sum_force, sum_moment);
  return std::max(sum_force.norm(), sum_moment.norm());
}

}  // namespace

Status newton_euler(const Model& model, const Data& data, Reactions& reactions) {
  const Status singular = singularity(model, data).status;
  if (singular != Status::ok) return singular;
  return with_coordinates(model.coordinates(),
                          [&](auto K) { return newton_euler_k<decltype(K)::value>(model, data, reactions); });
}

double newton_euler_residual(const Model& model, const Data& data, const Reactions& r) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  const auto none = [](const Vec3&, Vec3&, Vec3&) {};
  double worst = 0.0;
  const int k = model.coordinates();
  for (int i = 0; i < k; ++i) {
    const LegChain& c = data.leg[i];
    const LegMasses& masses = model.leg(i).masses;
    for (int m = 0; m < kLegBodies; ++m) {
      const bool last = m + 1 == kLegBodies;
      const auto ball = [&](const Vec3& C, Vec3& force, Vec3& moment) {
        force -= r.ball_force[i];
        moment -= (data.ball_joint[i] - C).cross(r.ball_force[i]);
      };
      const double residual =
          last ? body_residual(c, masses, m, gravity, r.leg_joint_force[i][m], r.leg_joint_moment[i][m], nullptr,
                               nullptr, Vec3::Zero(), ball)
               : body_residual(c, masses, m, gravity, r.leg_joint_force[i][m], r.leg_joint_moment[i][m],
                               &r.leg_joint_force[i][m + 1], &r.leg_joint_moment[i][m + 1], c.origin[m + 1], none);
      worst = std::max(worst, residual);
    }
  }
  const PassiveChain& chain = data.chain;
  const PassiveChainMasses& masses = model.chain_masses();
  for (int j = 0; j < k; ++j) {
    const bool last = j + 1 == k;
    const auto balls = [&](const Vec3& C, Vec3& force, Vec3& moment) {
      for (int i = 0; i < k; ++i) {
        force += r.ball_force[i];
        moment += (data.ball_joint[i] - C).cross(r.ball_force[i]);
      }
    };
    const double residual =
        last ? body_residual(chain, masses, j, gravity, r.chain_joint_force[j], r.chain_joint_moment[j], nullptr,
                             nullptr, Vec3::Zero(), balls)
             : body_residual(chain, masses, j, gravity, r.chain_joint_force[j], r.chain_joint_moment[j],
                             &r.chain_joint_force[j + 1], &r.chain_joint_moment[j + 1], chain.origin[j + 1], none);
    worst = std::max(worst, residual);
  }
  return worst;
}

}  // namespace paradyn
