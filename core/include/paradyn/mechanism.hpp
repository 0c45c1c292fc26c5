// A member of the family as a user describes it (docs/mechanisms.md): a
// passive serial chain of revolute and prismatic joints from the base to the
// platform, whose joint coordinates are the robot's coordinates q, and as
// many actuated legs, UPS, PUS or RUS, each ending in a ball joint on the
// platform. SI units; every vector in the base frame at the home pose unless
// it says otherwise. Field names are the config file's keys; an empty
// optional takes the documented default. Model validates it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "paradyn/types.hpp"

namespace paradyn {

// One joint of the passive chain, and the body it moves.
struct ChainJointParameters {
  std::string name;  // the coordinate's name: "z", "alpha1", "yaw"...
  JointType joint = JointType::revolute;
  Vec3 axis = Vec3::UnitZ();  // normalised by Model
  // On the axis of a revolute joint (required). The reference point of the
  // body the joint moves, about which its reaction moment is given; for a
  // prismatic joint, default the previous joint's point (the base origin
  // for the first joint).
  std::optional<Vec3> point;
  double home = 0.0;  // q_j at the home pose
  double mass = 0.0;
  std::optional<Vec3> com;       // default: the joint's point
  Mat3 inertia = Mat3::Zero();   // about the centre of mass, base axes at home
};

// Mass properties of a body that is axisymmetric about its leg's axis.
struct AxialBodyParameters {
  double mass = 0.0;
  std::optional<double> com;                 // along the axis; its origin depends on the body
  std::optional<double> inertia_transverse;  // default: slender rod, mass length^2 / 12
  double inertia_axial = 0.0;
  std::optional<double> length;              // cylinder, piston: default the closed length
};

// An actuator's friction (docs/identification.md): the actuator force is the
// bodies' plus viscous * rate + coulomb * sign(rate), sign(0) = 0; forward
// dynamics smooths sign(rate) as tanh(rate / velocity_scale). Units of a
// prismatic actuator: N s/m, N, m/s.
struct FrictionParameters {
  double viscous = 0.0;
  double coulomb = 0.0;
  double velocity_scale = 1e-3;
};

// The kinds of leg; each has its kernels in core/src/legs/ (legs.hpp).
// A rigid body's mass properties as a config gives them (a RUS crank).
struct RigidBodyParameters {
  double mass = 0.0;
  std::optional<Vec3> com;      // base frame at home; default the body's reference point
  Mat3 inertia = Mat3::Zero();  // about the centre of mass, base axes at home
};

// The kinds of leg; each has its kernels in core/src/legs/ (legs.hpp).
enum class LegKind { ups, pus, rus };
inline constexpr LegKind kLegKinds[] = {LegKind::ups, LegKind::pus, LegKind::rus};

struct LegParameters {
  std::string name;  // "A", "B"...: columns, errors
  LegKind kind = LegKind::ups;
  // UPS: the Hooke joint's centre; PUS: the Hooke centre at zero stroke; RUS: a point on the motor axis
  Vec3 base = Vec3::Zero();
  Vec3 platform = Vec3::Zero();  // the ball joint's centre from G, platform axes
  Vec3 hooke_axis = Vec3::UnitX();        // the Hooke joint's first axis (normalised)
  std::optional<Vec3> axis;               // PUS: the slider's direction; RUS: the motor axis (normalised)
  std::optional<Vec3> crank_tip;          // RUS only: the Hooke centre at home
  std::optional<double> closed_length;    // UPS only: the length at zero stroke; default the length at home
  std::optional<double> rod_length;       // PUS, RUS: the rod's length; default its length at home (zero stroke there)
  std::optional<Vec3> ball_axis;          // platform axes, for the ball-joint angle; default the platform normal
  AxialBodyParameters cylinder;  // UPS: com from the base along the leg
  AxialBodyParameters piston;    // UPS: com from the ball joint back along the leg
  double slider_mass = 0.0;      // PUS
  AxialBodyParameters rod;       // PUS, RUS: com from the Hooke centre along the rod
  std::optional<RigidBodyParameters> crank;  // RUS: turns with the motor
  FrictionParameters friction;   // of its actuator
};

struct PlatformParameters {
  Vec3 origin = Vec3::Zero();  // G at home
  double mass = 0.0;
  Vec3 com = Vec3::Zero();     // from G, platform axes
  std::optional<Mat3> inertia;  // about the centre of mass, platform axes; required when mass > 0
};

struct Mechanism {
  double gravity = 9.81;  // m/s^2, along -z
  PlatformParameters platform;
  std::vector<ChainJointParameters> chain;  // from the base; 1 to 6 joints
  std::vector<LegParameters> legs;          // as many as chain joints
  // Above this singularity measure (docs/method.md) a pose is singular.
  double singularity_condition = kSingularityCondition;
};

}  // namespace paradyn
