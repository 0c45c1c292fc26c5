// The immutable, validated Model of a member of the family, built from its
// Mechanism (or from the paper's Parameters): every default resolved and the
// constant geometry derived. Share one Model between threads freely.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "paradyn/chain.hpp"
#include "paradyn/legs.hpp"
#include "paradyn/mechanism.hpp"
#include "paradyn/paper.hpp"

namespace paradyn {

// One joint of the passive chain at the home pose, and the body it moves.
struct ChainJoint {
  std::string name;
  JointType type = JointType::revolute;
  Vec3 axis = Vec3::UnitZ();    // unit
  Vec3 point = Vec3::Zero();    // the moved body's reference point
  double home = 0.0;
  Body link;                    // the moved body alone
  Body body;                    // the same; the last one with the platform too
};

// An actuated leg: what every kind has, and its kind's own parameters.
struct Leg {
  std::string name;
  LegType type;       // the kind's parameters: UpsLeg, PusLeg or RusLeg (legs.hpp)
  LegLayout layout;   // its bodies in its chain
  LegMasses masses;   // their masses, and which of their terms are zeros
  Vec3 base = Vec3::Zero();        // UPS: the Hooke centre; PUS: the Hooke centre at zero stroke; RUS: on the motor axis
  Vec3 platform = Vec3::Zero();    // ball joint from G, platform axes
  Vec3 ball_axis = Vec3::UnitZ();  // platform axes, unit
  // The Hooke joint: first axis u, second axis w0 = unit(n0 x u) at home,
  // v = u x w0; the home axis n0 = -cos(beta) u + sin(beta) v.
  Vec3 hooke_axis = Vec3::UnitX();
  Vec3 hooke_second_axis = Vec3::UnitY();
  Vec3 hooke_normal = Vec3::UnitZ();
  Vec3 home_axis = Vec3::UnitZ();
  double home_elevation = 0.0;  // beta, in (0, pi)
  double cos_beta = 0.0, sin_beta = 1.0;
  FrictionParameters friction;  // of its actuator, checked
};

// Throws std::invalid_argument unless `value` can be the singularity measure
// above which a pose is singular (limits.singularity_condition): above 1.
void validate_singularity_condition(double value);

// A name of a coordinate or a leg, which columns and keys are made of:
// letters, digits and underscores, not starting with a digit.
bool is_identifier(const std::string& name);

// A kind's name in a config ("UPS"), and the kind of a name, if any.
const char* kind_name(LegKind kind);
std::optional<LegKind> kind_named(const std::string& name);

class Model {
 public:
  // Throws std::invalid_argument with one line naming the offending key,
  // e.g. "leg.C.axis must be a non-zero vector".
  explicit Model(const Mechanism& mechanism);
  // The paper's robot (docs/mechanism.md); the default is its example.
  explicit Model(const Parameters& parameters = Parameters());

  int coordinates() const { return coordinates_; }  // k
  int legs() const { return coordinates_; }         // n = k
  double gravity() const { return gravity_; }
  const ChainJoint& joint(int j) const { return chain_[j]; }
  const Leg& leg(int i) const { return legs_[i]; }
  const VecX& home() const { return home_; }
  const Vec3& platform_origin() const { return platform_origin_; }  // G at home
  // The platform alone, about G in base axes at home (the chain's last
  // body carries it too).
  const Body& platform() const { return platform_; }
  // The passive chain's masses, and which of its bodies' terms are zeros.
  const PassiveChainMasses& chain_masses() const { return chain_masses_; }

  // The singularity measure's characteristic length L_c: the rms distance
  // of the ball joints from G. `column_scale`: 1 for a prismatic
  // coordinate, 1 / L_c for a revolute one (docs/method.md).
  double characteristic_length() const { return characteristic_length_; }
  const VecX& column_scale() const { return column_scale_; }
  double singularity_condition() const { return singularity_condition_; }

  // Whether some actuator has friction (FrictionParameters).
  bool has_friction() const { return has_friction_; }

  // The parameters the actuator forces are linear in (inertial.hpp): their
  // groups in order, a name for each ("leg.A.piston.mc") and their values
  // pi, the config's; Y pi is the force (regressor.hpp).
  const std::vector<InertialGroup>& inertial_groups() const { return inertial_groups_; }
  const std::vector<std::string>& parameter_names() const { return parameter_names_; }
  const Eigen::VectorXd& inertial_parameters() const { return inertial_parameters_; }
  int parameter_count() const { return static_cast<int>(parameter_names_.size()); }

  // As given, and for the paper's robot its own parameters.
  const Mechanism& mechanism() const { return mechanism_; }
  const std::optional<PaperRobot>& paper() const { return paper_; }

 private:
  explicit Model(const PaperRobot& paper);
  Model(const Mechanism& mechanism, std::optional<PaperRobot> paper);

  Mechanism mechanism_;
  std::optional<PaperRobot> paper_;
  double gravity_ = 9.81;
  int coordinates_ = 0;
  std::array<ChainJoint, kMaxCoordinates> chain_;
  std::array<Leg, kMaxLegs> legs_;
  VecX home_;
  Vec3 platform_origin_ = Vec3::Zero();
  Body platform_;
  PassiveChainMasses chain_masses_;
  double characteristic_length_ = 1.0;
  VecX column_scale_;
  double singularity_condition_ = kSingularityCondition;
  bool has_friction_ = false;
  std::vector<InertialGroup> inertial_groups_;
  std::vector<std::string> parameter_names_;
  Eigen::VectorXd inertial_parameters_;

  void add_group(InertialGroup group, const std::vector<double>& values);
};

}  // namespace paradyn
