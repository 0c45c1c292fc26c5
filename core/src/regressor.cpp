#include "paradyn/regressor.hpp"

#include "paradyn/friction.hpp"

namespace paradyn {
namespace {

template <int K>
using Twists = Eigen::Matrix<double, 3, K>;

// A body's motion as the regressor needs it: the acceleration of its
// reference point less gravity, its angular velocity and acceleration, and
// per unit rate of each actuator (eq. 16) the velocity of that point and
// the body's angular velocity.
template <int K>
struct BodyMotion {
  Vec3 acceleration, omega, epsilon;
  Twists<K> velocity, angular;
};

template <int K, int Joints, int N, typename Rates>
BodyMotion<K> body_motion(const Chain<N>& c, int body, const Vec3& point, const Rates& rates, const Vec3& gravity) {
  Eigen::Matrix<double, 3, Joints> linear, angular;
  body_jacobian<Joints>(c, body, point, linear, angular);
  BodyMotion<K> m;
  m.acceleration = point_acceleration(c, body, point - c.origin[body]) - gravity;
  m.omega = c.omega[body];
  m.epsilon = c.epsilon[body];
  m.velocity.noalias() = linear * rates;
  m.angular.noalias() = angular * rates;
  return m;
}

// The columns of a first moment h along `e` and of an inertia `inertia`
// (both per unit parameter), from F = eps x h + omega x (omega x h),
// M = h x a and M = I eps + omega x I omega (about the reference point).
template <int K>
Eigen::Matrix<double, K, 1> first_moment_column(const BodyMotion<K>& m, const Vec3& e) {
  const Vec3 force = m.epsilon.cross(e) + m.omega.cross(m.omega.cross(e));
  const Vec3 moment = e.cross(m.acceleration);
  return m.velocity.transpose() * force + m.angular.transpose() * moment;
}

template <int K>
Eigen::Matrix<double, K, 1> inertia_column(const BodyMotion<K>& m, const Mat3& inertia) {
  const Vec3 moment = inertia * m.epsilon + m.omega.cross(inertia * m.omega);
  return m.angular.transpose() * moment;
}

// A rigid body's ten columns, in its own axes R: the motion turned into them.
template <int K>
void rigid_columns(BodyMotion<K> m, const Mat3& rotation, RegressorRef y, int first) {
  const Mat3 to_body = rotation.transpose();
  m.acceleration = to_body * m.acceleration;
  m.omega = to_body * m.omega;
  m.epsilon = to_body * m.epsilon;
  m.velocity = to_body * m.velocity;
  m.angular = to_body * m.angular;
  y.col(first) = m.velocity.transpose() * m.acceleration;
  for (int a = 0; a < 3; ++a) y.col(first + 1 + a) = first_moment_column(m, Vec3::Unit(a));
  int column = first + 4;
  for (int a = 0; a < 3; ++a) {
    for (int b = a; b < 3; ++b) {
      Mat3 unit = Mat3::Zero();
      unit(a, b) = unit(b, a) = 1.0;
      y.col(column++) = inertia_column(m, unit);
    }
  }
}

// An axisymmetric body's four, about its axis d: m, m c along d, the
// transverse inertia (1 - d d^T) and the axial one (d d^T).
template <int K>
void axial_columns(const BodyMotion<K>& m, const Vec3& d, RegressorRef y, int first) {
  const Mat3 axial = d * d.transpose();
  y.col(first) = m.velocity.transpose() * m.acceleration;
  y.col(first + 1) = first_moment_column(m, d);
  y.col(first + 2) = inertia_column(m, Mat3(Mat3::Identity() - axial));
  y.col(first + 3) = inertia_column(m, axial);
}

template <int K>
void regressor_k(const Model& model, const Data& data, RegressorRef y) {
  const Vec3 gravity(0.0, 0.0, -model.gravity());
  y.setZero();
  for (const InertialGroup& group : model.inertial_groups()) {
    const int leg = group.leg;
    if (group.kind == InertialKind::friction) {  // f_i = Fv rate_i + Fc sign(rate_i)
      y(leg, group.first) = data.stroke_rate(leg);
      y(leg, group.first + 1) = friction_sign(data.stroke_rate(leg));
      continue;
    }
    const Vec3& point = group.reference == ReferencePoint::platform     ? data.platform_position
                        : group.reference == ReferencePoint::ball_joint ? data.ball_joint[leg]
                        : leg >= 0                                      ? data.leg[leg].origin[group.body]
                                                                        : data.chain.origin[group.body];
    const BodyMotion<K> motion =
        leg >= 0 ? body_motion<K, kLegBodies>(data.leg[leg], group.body, point, fixed<3, K>(data.virtual_rates[leg]),
                                              gravity)
                 : body_motion<K, K>(data.chain, group.body, point, fixed<K, K>(data.jacobian_inverse), gravity);
    switch (group.kind) {
      case InertialKind::rigid:
        // A leg's rigid body carries its Hooke joint (legs.hpp).
        rigid_columns(motion,
                      group.reference == ReferencePoint::platform ? data.platform_rotation
                      : leg >= 0                                  ? data.carrier_rotation[leg]
                                                                  : data.chain_rotation[group.body],
                      y, group.first);
        break;
      case InertialKind::axial:
        axial_columns(motion, Vec3(group.direction * data.leg_axis[leg]), y, group.first);
        break;
      case InertialKind::point_mass:
        y.col(group.first) = motion.velocity.transpose() * motion.acceleration;
        break;
      case InertialKind::friction:
        break;
    }
  }
}

}  // namespace

void regressor(const Model& model, const Data& data, RegressorRef y) {
  with_coordinates(model.coordinates(), [&](auto K) { regressor_k<decltype(K)::value>(model, data, y); });
}

}  // namespace paradyn
