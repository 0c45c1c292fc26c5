// How close a sample is to the limits of the mechanism: the Jacobian's
// condition number and the joint angles that joint limits bound.
#pragma once

#include "paradyn/data.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

struct Diagnostics {
  double jacobian_condition = 1.0;  // 2-norm condition number of Data::jacobian
  Vec3 leg_condition = Vec3::Ones();  // same, of each leg's eq. (14) matrix (Hooke-joint system)
  Vec3 hooke_angle = Vec3::Zero();  // angle of each leg axis n from its home axis n0_i (rad)
  Vec3 ball_angle = Vec3::Zero();   // angle between n and the platform normal R z0 (rad)
  double platform_tilt = 0.0;       // angle between R z0 and z0 (rad)
};

// After virtual_velocities().
void diagnostics(const Model& model, const Data& data, Diagnostics& out);

}  // namespace paradyn
