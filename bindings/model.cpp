// Python bindings of the descriptions and the Model: the paper's Parameters,
// a member's Mechanism, the validated Model and the joint Limits. No math
// here.
#include <string>
#include <vector>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/variant.h>
#include <nanobind/stl/vector.h>

#include "paradyn/paradyn.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace paradyn;

namespace {

const char* joint_name(JointType type) { return type == JointType::revolute ? "revolute" : "prismatic"; }

template <typename Get>
std::vector<std::string> per_leg(const Model& model, Get get) {
  std::vector<std::string> out;
  for (int i = 0; i < model.legs(); ++i) out.push_back(get(model.leg(i)));
  return out;
}

// (n, 3) of a per-leg vector of the Model.
template <typename Get>
Eigen::MatrixX3d leg_rows(const Model& model, Get get) {
  Eigen::MatrixX3d out(model.legs(), 3);
  for (int i = 0; i < model.legs(); ++i) out.row(i) = get(model.leg(i)).transpose();
  return out;
}

const char* inertial_kind_name(InertialKind kind) {
  switch (kind) {
    case InertialKind::rigid: return "rigid";
    case InertialKind::axial: return "axial";
    case InertialKind::point_mass: return "point_mass";
    case InertialKind::friction: return "friction";
  }
  return "";
}

int checked_index(int index, int count) {
  if (index < 0 || index >= count) throw nb::index_error(("index " + std::to_string(index) + " of " +
                                                          std::to_string(count)).c_str());
  return index;
}

}  // namespace

void bind_model(nb::module_& m) {
  nb::class_<Parameters>(m, "Parameters",
                         "The paper's robot: dimensions (m), masses (kg) and inertias (kg m^2); None takes the default.")
      .def(nb::init<>())
      .def_rw("gravity", &Parameters::gravity)
      .def_rw("platform_edge", &Parameters::platform_edge)
      .def_rw("passive_link_length", &Parameters::passive_link_length)
      .def_rw("cylinder_length", &Parameters::cylinder_length)
      .def_rw("piston_length", &Parameters::piston_length)
      .def_rw("cylinder_offset", &Parameters::cylinder_offset)
      .def_rw("base_offset", &Parameters::base_offset)
      .def_rw("base_radius", &Parameters::base_radius, nb::arg().none())
      .def_rw("passive_link_mass", &Parameters::passive_link_mass)
      .def_rw("cylinder_mass", &Parameters::cylinder_mass)
      .def_rw("cylinder_com", &Parameters::cylinder_com, nb::arg().none())
      .def_rw("cylinder_inertia_transverse", &Parameters::cylinder_inertia_transverse, nb::arg().none())
      .def_rw("cylinder_inertia_axial", &Parameters::cylinder_inertia_axial)
      .def_rw("piston_mass", &Parameters::piston_mass)
      .def_rw("piston_com", &Parameters::piston_com, nb::arg().none())
      .def_rw("piston_inertia_transverse", &Parameters::piston_inertia_transverse, nb::arg().none())
      .def_rw("piston_inertia_axial", &Parameters::piston_inertia_axial)
      .def_rw("platform_mass", &Parameters::platform_mass)
      .def_rw("platform_com", &Parameters::platform_com)
      .def_rw("platform_inertia", &Parameters::platform_inertia, nb::arg().none())
      // friction.viscous... by flat names, as the paper's other keys.
      .def_prop_rw(
          "friction_viscous", [](const Parameters& p) { return p.friction.viscous; },
          [](Parameters& p, double v) { p.friction.viscous = v; })
      .def_prop_rw(
          "friction_coulomb", [](const Parameters& p) { return p.friction.coulomb; },
          [](Parameters& p, double v) { p.friction.coulomb = v; })
      .def_prop_rw(
          "friction_velocity_scale", [](const Parameters& p) { return p.friction.velocity_scale; },
          [](Parameters& p, double v) { p.friction.velocity_scale = v; })
      .def_rw("singularity_condition", &Parameters::singularity_condition);

  nb::class_<FrictionParameters>(m, "FrictionParameters",
                                 "An actuator's friction: viscous * rate + coulomb * sign(rate) (docs/identification.md).")
      .def(nb::init<>())
      .def_rw("viscous", &FrictionParameters::viscous)
      .def_rw("coulomb", &FrictionParameters::coulomb)
      .def_rw("velocity_scale", &FrictionParameters::velocity_scale);

  nb::class_<ChainJointParameters>(m, "ChainJointParameters", "One joint of the passive chain (config [[chain]]).")
      .def(nb::init<>())
      .def_rw("name", &ChainJointParameters::name)
      .def_prop_rw(
          "joint", [](const ChainJointParameters& j) { return std::string(joint_name(j.joint)); },
          [](ChainJointParameters& j, const std::string& name) {
            if (name != "revolute" && name != "prismatic") throw std::invalid_argument("joint: revolute or prismatic");
            j.joint = name == "revolute" ? JointType::revolute : JointType::prismatic;
          })
      .def_rw("axis", &ChainJointParameters::axis)
      .def_rw("point", &ChainJointParameters::point, nb::arg().none())
      .def_rw("home", &ChainJointParameters::home)
      .def_rw("mass", &ChainJointParameters::mass)
      .def_rw("com", &ChainJointParameters::com, nb::arg().none())
      .def_rw("inertia", &ChainJointParameters::inertia);

  nb::class_<AxialBodyParameters>(m, "AxialBodyParameters", "A leg's body, axisymmetric about the leg.")
      .def(nb::init<>())
      .def_rw("mass", &AxialBodyParameters::mass)
      .def_rw("com", &AxialBodyParameters::com, nb::arg().none())
      .def_rw("inertia_transverse", &AxialBodyParameters::inertia_transverse, nb::arg().none())
      .def_rw("inertia_axial", &AxialBodyParameters::inertia_axial)
      .def_rw("length", &AxialBodyParameters::length, nb::arg().none());

  nb::class_<RigidBodyParameters>(m, "RigidBodyParameters", "A rigid body of a leg (a RUS crank).")
      .def(nb::init<>())
      .def_rw("mass", &RigidBodyParameters::mass)
      .def_rw("com", &RigidBodyParameters::com, nb::arg().none())
      .def_rw("inertia", &RigidBodyParameters::inertia);

  nb::class_<LegParameters>(m, "LegParameters", "One actuated leg (config [[leg]]).")
      .def(nb::init<>())
      .def_rw("name", &LegParameters::name)
      .def_prop_rw(
          "kind", [](const LegParameters& l) { return std::string(kind_name(l.kind)); },
          [](LegParameters& l, const std::string& name) {
            const std::optional<LegKind> kind = kind_named(name);
            if (!kind) {
              std::string names;
              for (LegKind k : kLegKinds) names += std::string(names.empty() ? "" : " or ") + kind_name(k);
              throw std::invalid_argument("kind: " + names);
            }
            l.kind = *kind;
          })
      .def_rw("base", &LegParameters::base)
      .def_rw("platform", &LegParameters::platform)
      .def_rw("hooke_axis", &LegParameters::hooke_axis)
      .def_rw("axis", &LegParameters::axis, nb::arg().none())
      .def_rw("closed_length", &LegParameters::closed_length, nb::arg().none())
      .def_rw("rod_length", &LegParameters::rod_length, nb::arg().none())
      .def_rw("ball_axis", &LegParameters::ball_axis, nb::arg().none())
      .def_rw("cylinder", &LegParameters::cylinder)
      .def_rw("piston", &LegParameters::piston)
      .def_rw("slider_mass", &LegParameters::slider_mass)
      .def_rw("rod", &LegParameters::rod)
      .def_rw("crank_tip", &LegParameters::crank_tip, nb::arg().none())
      .def_rw("crank", &LegParameters::crank, nb::arg().none())
      .def_rw("friction", &LegParameters::friction);

  nb::class_<PlatformParameters>(m, "PlatformParameters", "The platform (config [platform]).")
      .def(nb::init<>())
      .def_rw("origin", &PlatformParameters::origin)
      .def_rw("mass", &PlatformParameters::mass)
      .def_rw("com", &PlatformParameters::com)
      .def_rw("inertia", &PlatformParameters::inertia, nb::arg().none());

  nb::class_<Mechanism>(m, "Mechanism", "A member of the family as described: chain, legs, platform.")
      .def(nb::init<>())
      .def_rw("gravity", &Mechanism::gravity)
      .def_rw("platform", &Mechanism::platform)
      .def_rw("chain", &Mechanism::chain)
      .def_rw("legs", &Mechanism::legs)
      .def_rw("singularity_condition", &Mechanism::singularity_condition);

  nb::class_<PaperRobot>(m, "PaperRobot", "The paper's robot: its parameters resolved and derived geometry.")
      .def_ro("parameters", &PaperRobot::parameters)
      .def_ro("platform_radius", &PaperRobot::platform_radius, "l4 = l / sqrt(3) (m)")
      .def_ro("base_radius", &PaperRobot::base_radius, "l0 (m)")
      .def_ro("home_height", &PaperRobot::home_height, "l1 + l6 (m)");

  // The Model's resolved parts, read-only (docs/mechanism.md): what an
  // exporter or a drawing needs beyond the per-leg arrays below.
  nb::class_<Body>(m, "Body", "Mass properties about a reference point, base axes at home.")
      .def_ro("mass", &Body::mass, "kg")
      .def_ro("com", &Body::com, "centre of mass - reference point (m)")
      .def_ro("inertia", &Body::inertia, "about the centre of mass (kg m^2)");

  nb::class_<AxialBody>(m, "AxialBody", "A leg's body, axisymmetric about the leg.")
      .def_ro("mass", &AxialBody::mass, "kg")
      .def_ro("com", &AxialBody::com, "along the leg from the body's reference point (m)")
      .def_ro("inertia_transverse", &AxialBody::inertia_transverse, "kg m^2")
      .def_ro("inertia_axial", &AxialBody::inertia_axial, "kg m^2");

  nb::class_<ChainJoint>(m, "ChainJoint", "A joint of the passive chain at home and the body it moves.")
      .def_ro("name", &ChainJoint::name)
      .def_prop_ro("joint", [](const ChainJoint& j) { return std::string(joint_name(j.type)); })
      .def_ro("axis", &ChainJoint::axis)
      .def_ro("point", &ChainJoint::point, "the moved body's reference point (m)")
      .def_ro("home", &ChainJoint::home)
      .def_ro("link", &ChainJoint::link, "the moved body alone")
      .def_ro("body", &ChainJoint::body, "the same; the last joint's with the platform");

  nb::class_<UpsLeg>(m, "UpsLeg", "A UPS leg's own parameters, resolved.")
      .def_ro("closed_length", &UpsLeg::closed_length, "the length at zero stroke (m)")
      .def_ro("cylinder_length", &UpsLeg::cylinder_length)
      .def_ro("piston_length", &UpsLeg::piston_length)
      .def_ro("cylinder", &UpsLeg::cylinder, "com from the base")
      .def_ro("piston", &UpsLeg::piston, "com from A3, the piston's end inside the cylinder");

  nb::class_<PusLeg>(m, "PusLeg", "A PUS leg's own parameters, resolved.")
      .def_ro("slider_axis", &PusLeg::slider_axis)
      .def_ro("rod_length", &PusLeg::rod_length)
      .def_ro("slider_mass", &PusLeg::slider_mass)
      .def_ro("rod", &PusLeg::rod, "com from the Hooke centre");

  nb::class_<RusLeg>(m, "RusLeg", "A RUS leg's own parameters, resolved.")
      .def_ro("motor_axis", &RusLeg::motor_axis)
      .def_ro("crank_tip", &RusLeg::crank_tip, "the Hooke centre at home")
      .def_ro("crank_radius", &RusLeg::crank_radius, "the crank tip's distance from the motor axis (m)")
      .def_ro("rod_length", &RusLeg::rod_length)
      .def_ro("crank", &RusLeg::crank_body, "com from the base point")
      .def_ro("rod", &RusLeg::rod, "com from the Hooke centre");

  nb::class_<Leg>(m, "Leg", "An actuated leg, resolved.")
      .def_ro("name", &Leg::name)
      .def_prop_ro("kind", [](const Leg& l) { return std::string(l.layout.kind); })
      .def_ro("parameters", &Leg::type, "the kind's own parameters: UpsLeg, PusLeg or RusLeg")
      .def_prop_ro("bodies",
                   [](const Leg& l) {
                     nb::list out;
                     for (const LegBody& b : l.layout.bodies) {
                       out.append(nb::make_tuple(std::string(b.name), std::string(joint_name(b.joint)),
                                                 std::string(b.joint_name)));
                     }
                     return out;
                   },
                   "[(body, joint type, joint)] of the leg's chain, from the base: joint m moves body m")
      .def_prop_ro("cross", [](const Leg& l) { return l.layout.cross; }, "index of the Hooke joint's cross")
      .def_prop_ro("actuated", [](const Leg& l) { return l.layout.actuated; }, "index of the actuated joint")
      .def_ro("base", &Leg::base)
      .def_ro("platform", &Leg::platform, "the ball joint from G, platform axes")
      .def_ro("ball_axis", &Leg::ball_axis)
      .def_ro("hooke_axis", &Leg::hooke_axis, "u")
      .def_ro("hooke_second_axis", &Leg::hooke_second_axis, "w0 = unit(n0 x u)")
      .def_ro("home_axis", &Leg::home_axis, "n0")
      .def_ro("friction", &Leg::friction, "its actuator's");

  nb::class_<Model>(m, "Model", "A validated member of the family (immutable).")
      .def(nb::init<const Parameters&>(), "parameters"_a,
           "The paper's robot. Raises ValueError naming the key, e.g. 'cylinder.mass must be positive (got -1)'.")
      .def(nb::init<const Mechanism&>(), "mechanism"_a,
           "A member. Raises ValueError naming the key, e.g. 'leg.C.axis must be a non-zero vector'.")
      .def_prop_ro("coordinates", &Model::coordinates, "k, the number of coordinates (and of legs)")
      .def_prop_ro("coordinate_names",
                   [](const Model& model) {
                     std::vector<std::string> names;
                     for (int j = 0; j < model.coordinates(); ++j) names.push_back(model.joint(j).name);
                     return names;
                   })
      .def_prop_ro("joint_types",
                   [](const Model& model) {
                     std::vector<std::string> types;
                     for (int j = 0; j < model.coordinates(); ++j) types.push_back(joint_name(model.joint(j).type));
                     return types;
                   })
      .def_prop_ro("chain_masses",
                   [](const Model& model) {
                     Eigen::VectorXd out(model.coordinates());
                     for (int j = 0; j < model.coordinates(); ++j) out(j) = model.mechanism().chain[j].mass;
                     return out;
                   },
                   "(k,): the mass of the body each chain joint moves, as given (the platform's not included)")
      .def_prop_ro("chain_points",
                   [](const Model& model) {
                     Eigen::MatrixX3d out(model.coordinates(), 3);
                     for (int j = 0; j < model.coordinates(); ++j) out.row(j) = model.joint(j).point.transpose();
                     return out;
                   },
                   "(k, 3): each chain joint's point at home (m)")
      .def_prop_ro("leg_names", [](const Model& model) { return per_leg(model, [](const Leg& l) { return l.name; }); })
      .def_prop_ro("leg_kinds",
                   [](const Model& model) { return per_leg(model, [](const Leg& l) { return std::string(l.layout.kind); }); })
      .def_prop_ro("home", [](const Model& model) { return Eigen::VectorXd(model.home()); }, "q at home (k,)")
      .def_prop_ro("gravity", &Model::gravity)
      .def_prop_ro("platform_origin", &Model::platform_origin, "G at home (m)")
      .def_prop_ro("characteristic_length", &Model::characteristic_length,
                   "L_c of the singularity measure: rms distance of the ball joints from G (m)")
      .def_prop_ro("singularity_condition", &Model::singularity_condition)
      .def_prop_ro("leg_base", [](const Model& model) { return leg_rows(model, [](const Leg& l) { return l.base; }); },
                   "(n, 3): each leg's base point (UPS: the Hooke centre; PUS: the Hooke centre at zero stroke)")
      .def_prop_ro("leg_platform",
                   [](const Model& model) { return leg_rows(model, [](const Leg& l) { return l.platform; }); },
                   "(n, 3): each ball joint from G, platform axes")
      .def("joint", [](const Model& model, int j) { return model.joint(checked_index(j, model.coordinates())); },
           "j"_a, nb::rv_policy::reference_internal, "The chain's joint j (0-based), resolved.")
      .def("leg", [](const Model& model, int i) { return model.leg(checked_index(i, model.legs())); }, "i"_a,
           nb::rv_policy::reference_internal, "Leg i (0-based), resolved.")
      .def_prop_ro("platform", &Model::platform, nb::rv_policy::reference_internal,
                   "The platform alone, about G in base axes at home.")
      .def_prop_ro("mechanism", [](const Model& model) { return model.mechanism(); },
                   "A copy of the description the model was built from (the paper's robot's as a family member).")
      .def_prop_ro("has_friction", &Model::has_friction, "Whether some actuator has friction.")
      .def_prop_ro("parameter_names", &Model::parameter_names,
                   "The inertial and friction parameters pi, force = Y pi (docs/identification.md).")
      .def_prop_ro("inertial_groups",
                   [](const Model& model) {
                     nb::list out;
                     for (const InertialGroup& g : model.inertial_groups()) {
                       out.append(nb::make_tuple(g.name, inertial_kind_name(g.kind), g.first, parameter_count(g.kind)));
                     }
                     return out;
                   },
                   "[(name, kind, first, count)]: the groups of pi, kind 'rigid', 'axial', 'point_mass' or 'friction'.")
      .def_prop_ro("inertial_parameters", [](const Model& model) { return Eigen::VectorXd(model.inertial_parameters()); },
                   "(p,): their values, the model's.")
      .def_prop_ro("paper", [](const Model& model) { return model.paper(); },
                   "The paper's robot's own parameters and geometry, or None for another member.");

  // The core's rules and defaults, which the Python schema states and does not repeat.
  m.attr("MAX_COORDINATES") = kMaxCoordinates;
  m.def("is_identifier", &is_identifier, "name"_a,
        "Whether name can name a coordinate or a leg: letters, digits and underscores, not starting with a digit.");
  m.attr("SINGULARITY_CONDITION") = kSingularityCondition;
  m.def("validate_singularity_condition", &validate_singularity_condition, "value"_a,
        "Raises ValueError unless value can be limits.singularity_condition (above 1).");
  std::vector<std::string> kinds;
  for (LegKind kind : kLegKinds) kinds.push_back(kind_name(kind));
  m.attr("LEG_KINDS") = nb::tuple(nb::cast(kinds));

  nb::class_<Limits>(m, "Limits", "Joint limits; an infinite bound is not checked.")
      .def(nb::init<>())
      .def_rw("stroke_min", &Limits::stroke_min)
      .def_rw("stroke_max", &Limits::stroke_max)
      .def_rw("force_max", &Limits::force_max)
      .def_rw("hooke_angle_max", &Limits::hooke_angle_max)
      .def_rw("ball_angle_max", &Limits::ball_angle_max)
      .def_rw("platform_tilt_max", &Limits::platform_tilt_max)
      .def("validate", [](const Limits& limits) { validate(limits); },
           "Raises ValueError naming the key (limits.force_max must be positive...).");

  nb::class_<LimitReport>(m, "LimitReport", "The samples of a run that pass each limit, per leg.")
      .def(nb::init<>())
      .def("merge", &LimitReport::merge, "other"_a, "offset"_a = 0,
           "Adds `other`, whose sample numbers start at `offset` in this report's.")
      .def("records",
           [](const LimitReport& report) {
             // (limit, leg, count, first, first value, worst, worst value) of each record with samples.
             nb::list out;
             for (int l = 0; l < kLimitCount; ++l) {
               for (int i = 0; i < kMaxLegs; ++i) {
                 const LimitRecord& r = report.record[l][i];
                 if (r.count == 0) continue;
                 out.append(nb::make_tuple(std::string(limit_name(static_cast<Limit>(l))), i, r.count, r.first,
                                           r.first_value, r.worst, r.worst_value));
               }
             }
             return out;
           },
           "[(limit, leg index, count, first sample, its value, worst sample, its value)], in the order of the "
           "limits then the legs.");
}
