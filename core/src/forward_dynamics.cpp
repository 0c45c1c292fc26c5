#include <Eigen/Cholesky>

#include "paradyn/algorithms.hpp"
#include "paradyn/dynamics.hpp"
#include "paradyn/friction.hpp"

namespace paradyn {

void bias_force(const Model& model, Data& data) {
  const VecX rest = VecX::Zero(model.coordinates());
  accelerations(model, data, rest);
  inverse_dynamics(model, data);
  data.bias_force = data.generalized_force;
}

double smoothed_friction(const Model& model, const Data& data, int i) {
  const FrictionParameters& friction = model.leg(i).friction;
  return has_friction(friction) ? smooth_friction_force(friction, data.stroke_rate(i)) : 0.0;
}

namespace {

// qdd = M^-1 (J^T f - h) in `Matrix`, k x k: fixed-size up to three
// coordinates, where unrolling pays; above, in the matrices of at most
// kMaxCoordinates rows (no allocation), as fast there and one instantiation
// of the factorisation instead of three, which took a fifth of the core's
// compile time.
template <typename Matrix>
Status solve(const Model& model, const Data& data, VectorRef force, VecX& qdd) {
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, 0, Matrix::MaxRowsAtCompileTime, 1>;
  const Eigen::LLT<Matrix> cholesky(Matrix(data.mass_matrix));
  if (cholesky.info() != Eigen::Success) return Status::singular_mass_matrix;
  // What reaches the bodies: the actuator forces less their friction, its
  // sign smoothed so that the motion stays continuous through rest.
  Vector driving = force;
  for (int i = 0; i < model.legs(); ++i) driving(i) -= smoothed_friction(model, data, i);  // x - 0 is x, bit for bit
  // Coefficient by coefficient, as a fixed-size product (not a matrix-vector kernel).
  const Vector generalized = Matrix(data.jacobian).transpose().lazyProduct(driving) - Vector(data.bias_force);
  const Vector result = cholesky.solve(generalized);
  if (!result.allFinite()) return Status::non_finite_result;
  qdd = result;
  return Status::ok;
}

}  // namespace

Status forward_dynamics(const Model& model, Data& data, VectorRef q, VectorRef qd, VectorRef force, VecX& qdd) {
  if (force.size() != model.legs()) return Status::wrong_size;
  if (!force.allFinite()) return Status::non_finite_input;
  Status status = positions(model, data, q);
  if (status == Status::ok) status = velocities(model, data, qd);
  if (status != Status::ok) return status;
  bias_force(model, data);
  mass_matrix(model, data);
  switch (model.coordinates()) {
    case 1: return solve<Eigen::Matrix<double, 1, 1>>(model, data, force, qdd);
    case 2: return solve<Eigen::Matrix2d>(model, data, force, qdd);
    case 3: return solve<Eigen::Matrix3d>(model, data, force, qdd);
    default: return solve<MatX>(model, data, force, qdd);
  }
}

}  // namespace paradyn
