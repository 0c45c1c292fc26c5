// The workspace: the poses reachable within the joint limits, and how good
// each pose is (conditioning, distance to singularities, static payload).
#pragma once

#include <limits>

#include "paradyn/data.hpp"
#include "paradyn/diagnostics.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

// Joint limits. Angles as in Diagnostics: the Hooke angle of a leg is the
// angle of its axis n from its home axis n0_i, the ball angle the angle
// between n and the platform normal R z0, the tilt the angle between R z0 and
// z0. An infinite bound is no bound.
struct JointLimits {
  double stroke_min = -std::numeric_limits<double>::infinity();  // m
  double stroke_max = std::numeric_limits<double>::infinity();   // m
  double hooke_angle_max = std::numeric_limits<double>::infinity();  // rad
  double ball_angle_max = std::numeric_limits<double>::infinity();   // rad
  double platform_tilt_max = std::numeric_limits<double>::infinity();  // rad

  // The defaults where a user sets no limit (docs/workspace.md): strokes within
  // +-50 % of the home leg length l3 + l5, Hooke angles up to 45 deg, ball
  // angles up to 90 deg (the leg meets the platform from below), no tilt limit.
  static JointLimits defaults(const Model& model);
};

// Default actuator force bound for the payload (N): about a 50 mm bore
// pneumatic cylinder at 5 bar.
inline constexpr double kDefaultForceMax = 1000.0;

struct PoseMeasures {
  Diagnostics diagnostics;            // Jacobian condition number, joint angles, tilt
  Vec3 hooke_sine = Vec3::Zero();     // sin psi_i = det(eq. 14 matrix) / |A4 - A1|^2; 0: Hooke joint singular
  double jacobian_determinant = 0.0;  // det J (m^2/rad^2); 0: the platform Jacobian is singular
  bool within_limits = false;
  // With statics only (else NaN):
  Vec3 static_force = Vec3::Zero();   // N, actuator forces that hold the robot at rest at q
  Vec3 payload_gain = Vec3::Zero();   // N/N, actuator forces per newton of downward force at G
  double payload = 0.0;               // N, largest downward force at G held within force_max
};

// Whether the pose of positions() with its Diagnostics is within `limits`.
bool within_limits(const JointLimits& limits, const Data& data, const Diagnostics& diagnostics);

// Static payload, statics f = J^-T grad V (virtual power at rest, eq. 20 with
// no motion): a downward force W at G adds W z to the potential, so the
// actuator forces are f = static_force + W payload_gain with payload_gain =
// J^-T (1, 0, 0), exactly linear in W. The capacity is the largest W such that
// every load in [0, W] keeps |f_i| <= force_max; 0 when the robot cannot even
// hold itself. After evaluate(q, 0, 0); fills the statics of `out`.
void static_payload(const Data& data, double force_max, PoseMeasures& out);

// Everything a workspace map shows for one pose: positions(), velocities()
// and virtual_velocities() at rest, diagnostics(), the limits and, with
// `statics`, the inverse dynamics at rest and static_payload(). Returns the
// first failing stage's Status (the measures are then incomplete).
Status measure_pose(const Model& model, Data& data, const Vec3& q, const JointLimits& limits, bool statics,
                    double force_max, PoseMeasures& out);

}  // namespace paradyn
