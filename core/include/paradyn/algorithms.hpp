// The inverse model, stage by stage. Each stage reads what the stages before
// it wrote into Data and allocates nothing; evaluate() chains them. Inputs
// hold the member's k values (q and its derivatives, in chain order): pass
// plain vectors (Vec3, VecX, an Eigen::Map), as an expression would be
// evaluated into a temporary on the heap.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// Inverse kinematics, eq. (6)-(10): the passive chain's pose, the platform's
// pose, and each leg's stroke, Hooke angles and bodies.
Status positions(const Model& model, Data& data, VectorRef q);

// The axes of leg `leg`'s cross, carrier Rot(u, phi10), and of its cylinder
// and piston (PUS, RUS: its rod), carrier Rot(u, phi10) Rot(w0, phi21), in
// base axes, the carrier the crank's turn for a RUS leg and else the
// identity. After positions(), from what it left in Data (no stage needs
// them); NaN where the leg's Hooke joint is singular.
struct LegOrientations {
  Mat3 cross;
  Mat3 leg;
};
LegOrientations leg_orientations(const Model& model, const Data& data, int leg);

// Velocities, eq. (11)-(15): every leg's relative joint rates, every body's
// absolute angular velocity and the velocity of its reference point, the
// n x k Jacobian from qd to the stroke rates, its inverse and the
// singularity measure. After positions(). Returns singular_jacobian,
// singular_hooke_joint or singular_slider (with Data complete) above the
// model's singularity_condition.
Status velocities(const Model& model, Data& data, VectorRef qd);

// The verdict of the singularity measure that velocities() left in Data,
// against the model's singularity_condition: the first leg whose eq. (14)
// matrix is singular (singular_hooke_joint, or singular_slider for a PUS
// rod perpendicular to its slider), else the Jacobian
// (singular_jacobian), else ok; with the leg (-1 for none) and the measure.
template <typename S>
struct SingularityOf {
  Status status = Status::ok;
  int leg = -1;
  S measure = S(1.0);
};
using Singularity = SingularityOf<double>;
Singularity singularity(const Model& model, const Data& data);

// Accelerations, eq. (17)-(18): each leg's relative joint accelerations and
// every body's angular and linear accelerations. After velocities().
Status accelerations(const Model& model, Data& data, VectorRef qdd);

// Virtual velocities, eq. (16): every leg joint's rate for a unit rate of
// one actuator and none of the others. After velocities(); inverse_dynamics
// does not need it.
void virtual_velocities(const Model& model, Data& data);

// Inverse dynamics by virtual powers, eq. (19)-(21): the actuator forces,
// each actuator's friction added (friction.hpp), and their powers
// p = f * stroke_rate. After accelerations().
void inverse_dynamics(const Model& model, Data& data);

// The whole pipeline for one sample. Stops at a pose that cannot be
// evaluated; at a singular one it goes on and returns the singularity, so
// that the results and the measure are in Data.
Status evaluate(const Model& model, Data& data, VectorRef q, VectorRef qd, VectorRef qdd);

}  // namespace paradyn
