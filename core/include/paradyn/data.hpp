// Data: the preallocated workspace that every algorithm writes into. Fields
// are grouped by the stage that computes them, each sized for the Model it
// was made for (k coordinates, n = k legs); make one Data per thread.
#pragma once

#include <cstdint>

#include "paradyn/chain.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// Why a stage could not finish; Data::failed_leg names the leg when relevant.
// The singular ones leave every result of the stage in Data (they may be
// huge or not finite): a caller may read them with the singularity measure.
enum class Status : std::uint8_t {
  ok,
  non_finite_input,      // q, qd or qdd holds a NaN or an infinity
  degenerate_leg,        // ball joint on the Hooke joint's centre: the leg axis is undefined
  singular_hooke_joint,  // a leg's eq. (14) matrix singular (leg axis along its Hooke joint's first axis)
  singular_jacobian,     // the strokes do not determine the platform's motion
  non_finite_result,     // finite inputs overflowed to a NaN or an infinity
  invalid_stroke,        // a stroke is NaN or infinite, or shortens a UPS leg to zero
  no_convergence,        // forward kinematics: Newton did not reach its tolerance
  unreachable_leg,       // a PUS leg's rod cannot reach its ball joint from the slider's line
  wrong_size,            // an input does not hold the model's k values
  singular_mass_matrix,  // forward dynamics: a coordinate moves no mass (M not positive definite)
  outside_stroke,        // a stroke outside its cylinder's travel (stiffness.hpp)
  singular_slider,       // a PUS leg's eq. (14) matrix singular (rod perpendicular to its slider)
  unreachable_crank,     // a RUS leg's rod cannot reach its ball joint from the crank tip's circle
  singular_crank,        // a RUS leg's eq. (14) matrix singular (rod perpendicular to the crank tip's path)
};

// The stages of the inverse model, in order (algorithms.hpp).
enum class Stage : std::uint8_t { none, positions, velocities, accelerations, dynamics };

// One line of English for a Status, e.g. "Hooke joint singular".
const char* describe(Status status);
// Its name as written here, e.g. "singular_hooke_joint".
const char* status_name(Status status);

// Whether `status` is a singularity (the results are in Data) rather than a
// pose or input that could not be evaluated at all.
inline bool is_singular(Status status) {
  return status == Status::singular_hooke_joint || status == Status::singular_slider ||
         status == Status::singular_crank || status == Status::singular_jacobian;
}

// Written once for a scalar S, as the stages that fill it (positions.hpp and
// the others in src/): Data is the doubles' workspace, the one the library's
// algorithms take; another scalar (a derivative's) gets its own DataOf.
template <typename S>
struct DataOf {
  using Scalar = S;
  using Vec3 = Vec3Of<S>;
  using Mat3 = Mat3Of<S>;
  using VecX = VecXOf<S>;
  using MatX = MatXOf<S>;
  using Mat3X = Mat3XOf<S>;
  using LegChain = ChainOf<S, kLegBodies>;
  using PassiveChain = ChainOf<S, kMaxCoordinates>;

  explicit DataOf(const Model& model);

  int coordinates;  // k, and the number of legs

  // Inputs of the last evaluation: q and its derivatives.
  VecX q, qd, qdd;

  // positions() -- eq. (6)-(10)
  PassiveChain chain;                           // k bodies; the last carries the platform
  std::array<Mat3, kMaxCoordinates> chain_rotation;  // each chain body's axes (base axes at home) in base axes
  Mat3 platform_rotation = Mat3::Identity();    // R (the paper's a^T)
  Vec3 platform_position = Vec3::Zero();        // G
  std::array<LegChain, kMaxLegs> leg;
  std::array<Vec3, kMaxLegs> platform_arm;      // G -> ball joint = R platform_i
  std::array<Vec3, kMaxLegs> ball_joint;        // A4
  std::array<Vec3, kMaxLegs> hooke_centre;      // UPS: the base; PUS: base + stroke slider axis; RUS: the crank tip
  // The axes of the body that carries the Hooke joint's first axis (base axes
  // at home): the identity but for a RUS leg's crank, Rot(motor axis, stroke).
  std::array<Mat3, kMaxLegs> carrier_rotation;
  std::array<Vec3, kMaxLegs> leg_axis;          // n, from the Hooke centre to the ball joint
  VecX stroke;                                  // lambda
  // A RUS leg's crank angle's cosine and sine (its stroke's arctangent).
  std::array<Vec2Of<S>, kMaxLegs> stroke_direction;
  VecX phi10, phi21;                            // the Hooke joint's angles, zero at home
  VecX hooke_sine;                              // sin psi = |n x u|: 0 where the leg lies along its Hooke axis

  // velocities() -- eq. (11)-(15)
  std::array<Mat3, kMaxLegs> leg_system;          // a leg's eq. (14) matrix: its tip's velocity per joint rate
  std::array<Mat3, kMaxLegs> leg_system_inverse;
  std::array<Mat3X, kMaxLegs> ball_velocity_map;  // the ball joint's velocity per coordinate rate (3 x k)
  MatX jacobian;                                  // stroke rates = jacobian * qd (n x k)
  MatX jacobian_inverse;                          // column j: qd for a unit rate of actuator j alone, eq. (16)
  VecX stroke_rate;
  // The singularity measure (docs/method.md): of the length-scaled Jacobian,
  // and of each leg's length-scaled eq. (14) matrix; infinite when singular.
  S jacobian_condition = S(1.0);
  VecX leg_condition;

  // accelerations() -- eq. (17)-(18)
  VecX stroke_accel;

  // virtual_velocities() -- eq. (16): column j, a leg's joint rates for a
  // unit rate of actuator j alone (3 x n), L^-1 P J^-1 with L the leg's
  // eq. (14) matrix and P its ball velocity map; the coordinates' are the
  // columns of jacobian_inverse.
  std::array<Mat3X, kMaxLegs> virtual_rates;

  // inverse_dynamics() -- eq. (19)-(21)
  VecX generalized_force;  // the inertia and weight forces in the coordinates: M(q) qdd + h(q, qd)
  VecX force;              // actuator forces, along +n (UPS) or +slider axis (PUS), torques about +motor axis (RUS), friction included
  VecX friction;           // its friction's share (friction.hpp)
  VecX power;              // p = f * stroke_rate

  // mass_matrix(), bias_force() -- the equations of motion in q (dynamics.hpp)
  MatX mass_matrix;  // M(q), k x k
  VecX bias_force;   // h(q, qd), k

  // The last stage evaluate() completed, its results in Data (a singular
  // pose's included); the later stages' fields are another sample's.
  Stage stage = Stage::none;

  int failed_leg = -1;  // the failing leg's index when a stage returned a leg's failure, else -1
};

template <typename S>
DataOf<S>::DataOf(const Model& model) : coordinates(model.coordinates()) {
  const int k = coordinates;
  for (VecX* v : {&q, &qd, &qdd, &stroke, &phi10, &phi21, &hooke_sine, &stroke_rate, &leg_condition, &stroke_accel,
                  &generalized_force, &force, &friction, &power, &bias_force}) {
    v->setZero(k);
  }
  jacobian.setZero(k, k);
  jacobian_inverse.setZero(k, k);
  mass_matrix.setZero(k, k);
  leg_condition.setOnes(k);
  for (Mat3& r : chain_rotation) r.setIdentity();
  for (int j = 0; j < k; ++j) {
    const ChainJoint& joint = model.joint(j);
    chain.joint_type[j] = joint.type;
    // A revolute joint whose axis passes through the previous joint's point
    // keeps the moved body's reference point on it.
    chain.at_previous_origin[j] =
        j > 0 && joint.type == JointType::revolute && joint.point == model.joint(j - 1).point;
  }
  for (int i = 0; i < kMaxLegs; ++i) {
    if (i < k) {
      const Leg& l = model.leg(i);
      LegChain& c = leg[i];
      for (int m = 0; m < kLegBodies; ++m) c.joint_type[m] = l.layout.bodies[m].joint;
      c.at_previous_origin = l.layout.at_previous_origin;
    }
    for (Vec3* v : {&platform_arm[i], &ball_joint[i], &hooke_centre[i], &leg_axis[i]}) v->setZero();
    carrier_rotation[i].setIdentity();
    stroke_direction[i] = Vec2Of<S>(S(1.0), S(0.0));
    leg_system[i].setZero();
    leg_system_inverse[i].setZero();
    ball_velocity_map[i].setZero(3, k);
    virtual_rates[i].setZero(3, k);
  }
}

using Data = DataOf<double>;
extern template struct DataOf<double>;

}  // namespace paradyn
