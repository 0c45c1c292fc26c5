#include "paradyn/batch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "accelerations.hpp"
#include "checked_input.hpp"
#include "inverse_dynamics.hpp"
#include "joint_angles.hpp"
#include "paradyn/energy.hpp"
#include "paradyn/parallel.hpp"
#include "paradyn/regressor.hpp"
#include "positions.hpp"
#include "sample_packs.hpp"
#include "velocities.hpp"

namespace paradyn {
namespace {

using S = const SampleView&;
constexpr auto L = OutputAxis::leg, K = OutputAxis::coordinate, X = OutputAxis::three, P = OutputAxis::parameter;

// Writes the values of a vector or matrix (row by row) to out.
template <typename Matrix>
void put(double* out, const Matrix& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) *out++ = m(r, c);
}

// Per leg, get(i) of every leg one after the other.
template <typename Get>
void per_leg(S s, double* out, Get get) {
  for (int i = 0; i < s.model.legs(); ++i) {
    const auto value = get(i);
    put(out, value);
    out += value.size();
  }
}

template <typename Get>
void per_leg_scalar(S s, double* out, Get get) {
  for (int i = 0; i < s.model.legs(); ++i) out[i] = get(i);
}

// The index in leg i's chain of its Hooke joint's cross, and the body after
// it, on which the Hooke joint's reaction acts.
int cross(const Model& model, int i) { return model.leg(i).layout.cross; }
int hooke_reaction(const Model& model, int i) { return cross(model, i) + 1; }

const PassiveChain& chain(S s) { return s.data.chain; }
int last(S s) { return s.model.coordinates() - 1; }


}  // namespace

const std::vector<Output>& outputs() {
  static const std::vector<Output> table = {
      {"lambda_D", {}, "m", "passive leg's stroke, z - l1 - l6 (eq. 8)",
       Stage::positions,
       [](S s, double* o) { *o = s.data.q(0) - s.model.home()(0); }, OutputNeeds::nothing, OutputFor::paper_robot},
      {"stroke", {L}, "m (RUS: rad)",
       "actuator stroke: UPS |A4 - A1| - closed length (eq. 9-10); PUS the slider's travel; RUS the crank angle",
       Stage::positions,
       DataField::stroke},
      {"stroke_rate", {L}, "m/s (RUS: rad/s)", "stroke rate (v32)", Stage::velocities,
       DataField::stroke_rate},
      {"stroke_accel", {L}, "m/s^2 (RUS: rad/s^2)", "stroke acceleration (gamma32)",
       Stage::accelerations,
       DataField::stroke_accel},
      {"phi10", {L}, "rad", "the Hooke joint's first angle, about its first axis (zero at home)",
       Stage::positions,
       DataField::phi10},
      {"phi21", {L}, "rad", "the Hooke joint's second angle (zero at home)",
       Stage::positions,
       DataField::phi21},
      {"phi10_rate", {L}, "rad/s", "omega10",
       Stage::velocities,
       [](S s, double* o) { per_leg_scalar(s, o, [&](int i) { return s.data.leg[i].rate(cross(s.model, i)); }); }},
      {"phi21_rate", {L}, "rad/s", "omega21",
       Stage::velocities,
       [](S s, double* o) { per_leg_scalar(s, o, [&](int i) { return s.data.leg[i].rate(cross(s.model, i) + 1); }); }},
      {"phi10_accel", {L}, "rad/s^2", "epsilon10",
       Stage::accelerations,
       [](S s, double* o) { per_leg_scalar(s, o, [&](int i) { return s.data.leg[i].accel(cross(s.model, i)); }); }},
      {"phi21_accel", {L}, "rad/s^2", "epsilon21",
       Stage::accelerations,
       [](S s, double* o) { per_leg_scalar(s, o, [&](int i) { return s.data.leg[i].accel(cross(s.model, i) + 1); }); }},
      {"force", {L}, "N (RUS: N m)",
       "actuator force by virtual powers (eq. 19-21): UPS along +n on the piston, PUS along +axis on the slider, RUS "
       "the torque about +axis on the crank",
       Stage::dynamics,
       DataField::force},
      {"friction", {L}, "N (RUS: N m)", "the actuator friction's share of force: viscous * stroke_rate + coulomb * sign(stroke_rate)",
       Stage::dynamics,
       DataField::friction, OutputNeeds::nothing, OutputFor::friction},
      {"power", {L}, "W", "actuator power f * stroke_rate (p32 = f32 v32)", Stage::dynamics,
       DataField::power},
      {"jacobian", {L, K}, "m/m, m/rad", "stroke rates = jacobian @ qd",
       Stage::velocities,
       DataField::jacobian},
      {"regressor", {L, P}, "N per parameter",
       "Y, force = Y @ pi: [actuator, parameter] for Robot.inertial_parameters (regressor.hpp)",
       Stage::accelerations,
       [](S s, double* o) {
         regressor(s.model, s.data,
                   Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                       o, s.model.legs(), s.model.parameter_count()));
       },
       OutputNeeds::regressor},
      {"generalized_force", {K}, "N, N m", "the bodies' inertia and weight in the coordinates: M(q) qdd + h(q, qd)",
       Stage::dynamics,
       DataField::generalized_force},
      {"platform_position", {X}, "m", "G, the platform's origin", Stage::positions,
       [](S s, double* o) { put(o, s.data.platform_position); }},
      {"chain_joint", {K, X}, "m", "each chain joint's moved body's reference point (the paper's D1, G, G)",
       Stage::positions,
       [](S s, double* o) {
         for (int j = 0; j < s.model.coordinates(); ++j) put(o + 3 * j, chain(s).origin[j]);
       }},
      {"chain_axis", {K, X}, "-", "each chain joint's unit axis",
       Stage::positions,
       [](S s, double* o) {
         for (int j = 0; j < s.model.coordinates(); ++j) put(o + 3 * j, chain(s).axis[j]);
       }},
      {"platform_rotation", {X, X}, "-", "R, platform to base axes (the paper's a^T)",
       Stage::positions,
       [](S s, double* o) { put(o, s.data.platform_rotation); }},
      {"platform_velocity", {X}, "m/s", "velocity of G",
       Stage::velocities,
       [](S s, double* o) {
         put(o, point_velocity(chain(s), last(s), s.data.platform_position - chain(s).origin[last(s)]));
       }},
      {"platform_acceleration", {X}, "m/s^2", "acceleration of G",
       Stage::accelerations,
       [](S s, double* o) {
         put(o, point_acceleration(chain(s), last(s), s.data.platform_position - chain(s).origin[last(s)]));
       }},
      {"platform_omega", {X}, "rad/s", "platform's angular velocity",
       Stage::velocities,
       [](S s, double* o) { put(o, chain(s).omega[last(s)]); }},
      {"platform_epsilon", {X}, "rad/s^2", "platform's angular acceleration",
       Stage::accelerations,
       [](S s, double* o) { put(o, chain(s).epsilon[last(s)]); }},

      // Joint positions, velocities and accelerations per leg (leg, xyz).
      {"base_joint", {L, X}, "m", "the Hooke joint's centre: UPS A1; PUS on the slider; RUS the crank tip",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.hooke_centre[i]; }); }},
      {"piston_joint", {L, X}, "m", "the actuated body's reference point: UPS A3, the piston's lower end; PUS the Hooke centre; RUS base, on the motor axis",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg[i].origin[s.model.leg(i).layout.actuated]; }); }},
      {"ball_joint", {L, X}, "m", "A4, centre of the ball joint",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.ball_joint[i]; }); }},
      {"leg_axis", {L, X}, "-", "unit leg (rod) axis n, from the Hooke centre to A4",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg_axis[i]; }); }},
      {"piston_joint_velocity", {L, X}, "m/s", "velocity of piston_joint",
       Stage::velocities,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.data.leg[i].velocity[s.model.leg(i).layout.actuated]; });
       }},
      {"piston_joint_acceleration", {L, X}, "m/s^2", "acceleration of piston_joint",
       Stage::accelerations,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.data.leg[i].acceleration[s.model.leg(i).layout.actuated]; });
       }},
      {"ball_joint_velocity", {L, X}, "m/s", "velocity of A4",
       Stage::velocities,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) {
           return point_velocity(chain(s), last(s), s.data.ball_joint[i] - chain(s).origin[last(s)]);
         });
       }},
      {"ball_joint_acceleration", {L, X}, "m/s^2", "acceleration of A4",
       Stage::accelerations,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) {
           return point_acceleration(chain(s), last(s), s.data.ball_joint[i] - chain(s).origin[last(s)]);
         });
       }},
      {"cross_omega", {L, X}, "rad/s", "angular velocity of the Hooke joint's cross",
       Stage::velocities,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg[i].omega[cross(s.model, i)]; }); }},
      {"cross_epsilon", {L, X}, "rad/s^2", "angular acceleration of the cross",
       Stage::accelerations,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg[i].epsilon[cross(s.model, i)]; }); }},
      {"leg_omega", {L, X}, "rad/s", "angular velocity of the cylinder and piston (PUS, RUS: the rod)",
       Stage::velocities,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg[i].omega[2]; }); }},
      {"leg_epsilon", {L, X}, "rad/s^2", "angular acceleration of the cylinder and piston (PUS, RUS: the rod)",
       Stage::accelerations,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.data.leg[i].epsilon[2]; }); }},
      {"cross_rotation", {L, X, X}, "-", "orientation of the cross, C Rot(u, phi10)",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.orientations[i].cross; }); },
       OutputNeeds::orientations},
      {"leg_rotation", {L, X, X}, "-", "orientation of the cylinder and piston (PUS, RUS: the rod), C Rot(u, phi10) Rot(w0, phi21), C the crank's (RUS) or 1",
       Stage::positions,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.orientations[i].leg; }); }, OutputNeeds::orientations},
      // Virtual velocities, eq. (16): [actuator j, ...] for a unit rate of actuator j alone.
      {"virtual_rates", {L, L, X}, "per m/s", "eq. (16): [actuator, leg, joint] the leg joints' rates",
       Stage::velocities,
       [](S s, double* o) {
         const int n = s.model.legs();
         for (int j = 0; j < n; ++j)
           for (int i = 0; i < n; ++i)
             for (int m = 0; m < kLegBodies; ++m) *o++ = s.data.virtual_rates[i](m, j);
       },
       OutputNeeds::virtual_rates},
      {"virtual_coordinate_rates", {L, K}, "per m/s", "eq. (16): [actuator, coordinate] the coordinates' rates",
       Stage::velocities,
       [](S s, double* o) { put(o, s.data.jacobian_inverse.transpose()); }},
      // Diagnostics: closeness to singularities and the angles joint limits bound.
      {"jacobian_cond", {}, "-", "the singularity measure of the Jacobian (docs/method.md)",
       Stage::positions,
       DataField::jacobian_condition},
      {"leg_cond", {L}, "-", "the singularity measure of each leg's eq. (14) matrix (Hooke-joint system)",
       Stage::positions,
       DataField::leg_condition},
      {"hooke_angle", {L}, "rad", "tilt of the leg axis n from its home axis n0",
       Stage::positions,
       [](S s, double* o) { put(o, s.diagnostics.hooke_angle); }, OutputNeeds::diagnostics},
      {"ball_angle", {L}, "rad", "angle between the leg axis n and the ball joint's axis (default the platform normal)",
       Stage::positions,
       [](S s, double* o) { put(o, s.diagnostics.ball_angle); }, OutputNeeds::diagnostics},
      {"platform_tilt", {}, "rad", "angle between the platform normal and z0",
       Stage::positions,
       [](S s, double* o) { *o = s.diagnostics.platform_tilt; }, OutputNeeds::diagnostics},
      {"kinetic_energy", {}, "J", "kinetic energy of the whole mechanism",
       Stage::velocities,
       [](S s, double* o) { *o = kinetic_energy(s.model, s.data); }},
      {"potential_energy", {}, "J", "potential energy, sum of m g z_com",
       Stage::positions,
       [](S s, double* o) { *o = potential_energy(s.model, s.data); }},
      {"mechanical_power", {}, "W", "d/dt (kinetic + potential); equals the sum of the powers less the friction's",
       Stage::accelerations,
       [](S s, double* o) { *o = mechanical_power(s.model, s.data); }},

      // Reactions of the Newton-Euler method, base axes; each is what the
      // first-named body applies to the second.
      {"ball_force", {L, X}, "N", "on the platform by the leg, at A4",
       Stage::dynamics,
       [](S s, double* o) { per_leg(s, o, [&](int i) { return s.reactions.ball_force[i]; }); }, OutputNeeds::reactions},
      {"prismatic_force", {L, X}, "N",
       "at the actuated joint: UPS on the piston by the cylinder, PUS on the slider by the base, RUS on the crank by "
       "the base (the motor's bearing); along (RUS: about) its axis the actuator force",
       Stage::dynamics,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.reactions.leg_joint_force[i][s.model.leg(i).layout.actuated]; });
       },
       OutputNeeds::reactions},
      {"prismatic_moment", {L, X}, "N m", "the same joint's moment, about piston_joint",
       Stage::dynamics,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.reactions.leg_joint_moment[i][s.model.leg(i).layout.actuated]; });
       },
       OutputNeeds::reactions},
      {"hooke_force", {L, X}, "N", "through the Hooke joint: on the cylinder (PUS, RUS: the rod) by the base (PUS: the slider, RUS: the crank)",
       Stage::dynamics,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.reactions.leg_joint_force[i][hooke_reaction(s.model, i)]; });
       },
       OutputNeeds::reactions},
      {"hooke_moment", {L, X}, "N m", "the same, about the Hooke centre; none along either Hooke axis",
       Stage::dynamics,
       [](S s, double* o) {
         per_leg(s, o, [&](int i) { return s.reactions.leg_joint_moment[i][hooke_reaction(s.model, i)]; });
       },
       OutputNeeds::reactions},
      {"chain_force", {K, X}, "N", "at each chain joint: on the body it moves by the one before (the base first)",
       Stage::dynamics,
       [](S s, double* o) {
         for (int j = 0; j < s.model.coordinates(); ++j) put(o + 3 * j, s.reactions.chain_joint_force[j]);
       },
       OutputNeeds::reactions},
      {"chain_moment", {K, X}, "N m", "the same, about the moved body's reference point; none along a revolute axis",
       Stage::dynamics,
       [](S s, double* o) {
         for (int j = 0; j < s.model.coordinates(); ++j) put(o + 3 * j, s.reactions.chain_joint_moment[j]);
       },
       OutputNeeds::reactions},
      {"passive_prismatic_force", {X}, "N", "on link 1 by the base; horizontal (none along z)",
       Stage::dynamics,
       [](S s, double* o) { put(o, s.reactions.chain_joint_force[0]); }, OutputNeeds::reactions, OutputFor::paper_robot},
      {"passive_prismatic_moment", {X}, "N m", "on link 1 by the base, about D1",
       Stage::dynamics,
       [](S s, double* o) { put(o, s.reactions.chain_joint_moment[0]); }, OutputNeeds::reactions, OutputFor::paper_robot},
      {"platform_hooke_force", {X}, "N", "on the platform by link 1, at G",
       Stage::dynamics,
       [](S s, double* o) { put(o, s.reactions.chain_joint_force[2]); }, OutputNeeds::reactions, OutputFor::paper_robot},
      {"platform_hooke_moment", {X}, "N m", "on the platform by link 1, about G; none along x0 nor the platform's y",
       Stage::dynamics,
       [](S s, double* o) { put(o, s.reactions.chain_joint_moment[2]); }, OutputNeeds::reactions, OutputFor::paper_robot},
      {"newton_euler_force", {L}, "N (RUS: N m)", "the actuator forces by Newton-Euler: prismatic_force along (RUS: prismatic_moment about) the actuated axis",
       Stage::dynamics,
       [](S s, double* o) { put(o, s.reactions.actuator_force); }, OutputNeeds::reactions},
      {"newton_euler_residual", {}, "N, N m", "largest residual of every body's Newton-Euler equations",
       Stage::dynamics,
       [](S s, double* o) { *o = newton_euler_residual(s.model, s.data, s.reactions); }, OutputNeeds::reactions},
  };
  return table;
}


namespace {
std::size_t extent(OutputAxis axis, const Model& model) {
  switch (axis) {
    case OutputAxis::leg:
    case OutputAxis::coordinate: return static_cast<std::size_t>(model.coordinates());
    case OutputAxis::three: return 3;
    case OutputAxis::parameter: return static_cast<std::size_t>(model.parameter_count());
  }
  return 0;
}
}  // namespace

bool Output::available(const Model& model) const {
  switch (robots) {
    case OutputFor::every_robot: return true;
    case OutputFor::paper_robot: return model.paper().has_value();
    case OutputFor::friction: return model.has_friction();
  }
  return false;
}

bool Output::by_default(Method method) const {
  return needs != OutputNeeds::regressor && (method == Method::newton_euler || needs != OutputNeeds::reactions);
}

std::vector<std::size_t> Output::shape(const Model& model) const {
  std::vector<std::size_t> out;
  for (OutputAxis a : axes) out.push_back(extent(a, model));
  return out;
}

std::size_t Output::size(const Model& model) const {  // without shape()'s vector: per sample
  std::size_t n = 1;
  for (OutputAxis a : axes) n *= extent(a, model);
  return n;
}

const Output* find_output(const std::string& name) {
  for (const Output& o : outputs()) {
    if (name == o.name) return &o;
  }
  return nullptr;
}

const char* method_name(Method method) {
  switch (method) {
    case Method::virtual_powers: return "virtual_powers";
    case Method::newton_euler: return "newton_euler";
  }
  return "";
}

Method method_named(const std::string& name) {
  std::string choices;
  for (Method method : kMethods) {
    if (name == method_name(method)) return method;
    choices += std::string(choices.empty() ? "'" : " or '") + method_name(method) + "'";
  }
  throw std::invalid_argument("method must be " + choices + ", got '" + name + "'");
}

std::vector<const Output*> select_outputs(const Model& model, Method method, const std::vector<std::string>* names) {
  const bool newton = method == Method::newton_euler;
  const char* method_text = method_name(method);
  if (names) {
    for (const std::string& name : *names) {
      const Output* found = find_output(name);
      if (!found || !found->available(model) || (found->needs == OutputNeeds::reactions && !newton)) {
        throw std::invalid_argument("outputs: unknown output '" + name + "' for method '" + method_text +
                                    (found && !found->available(model) ? "' and this robot" : "'"));
      }
    }
  }
  std::vector<const Output*> wanted;
  for (const Output& o : outputs()) {
    if (!o.available(model)) continue;
    const bool asked = names ? std::find(names->begin(), names->end(), o.name) != names->end() : o.by_default(method);
    if (asked) wanted.push_back(&o);
  }
  return wanted;
}

namespace {

// A sample's values of a column: the stages' rule (checked_input.hpp).
bool all_finite(const double* values, std::size_t count) {
  return detail::all_finite(Eigen::Map<const Eigen::ArrayXd>(values, static_cast<Eigen::Index>(count)));
}

// No reaction is defined at a singular pose.
void undefined_reactions(int legs, Reactions& reactions) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto* forces : {&reactions.ball_force, &reactions.chain_joint_force, &reactions.chain_joint_moment}) {
    for (Vec3& f : *forces) f.setConstant(nan);
  }
  for (auto* joints : {&reactions.leg_joint_force, &reactions.leg_joint_moment}) {
    for (auto& leg : *joints)
      for (Vec3& f : leg) f.setConstant(nan);
  }
  reactions.actuator_force.setConstant(legs, nan);
}

// A field of Data as rows x cols values, (r, c) at r * row_step + c * col_step.
template <typename S>
struct FieldValues {
  const S* values;
  Eigen::Index rows, cols, row_step, col_step;
  const S& operator()(Eigen::Index r, Eigen::Index c) const { return values[r * row_step + c * col_step]; }
};

template <typename S>
FieldValues<S> field_values(const DataOf<S>& data, DataField field) {
  const auto vector = [](const VecXOf<S>& v) { return FieldValues<S>{v.data(), v.size(), 1, 1, 0}; };
  switch (field) {
    case DataField::stroke: return vector(data.stroke);
    case DataField::phi10: return vector(data.phi10);
    case DataField::phi21: return vector(data.phi21);
    case DataField::stroke_rate: return vector(data.stroke_rate);
    case DataField::jacobian:  // column-major
      return {data.jacobian.data(), data.jacobian.rows(), data.jacobian.cols(), 1, data.jacobian.outerStride()};
    case DataField::jacobian_condition: return {&data.jacobian_condition, 1, 1, 0, 0};
    case DataField::leg_condition: return vector(data.leg_condition);
    case DataField::stroke_accel: return vector(data.stroke_accel);
    case DataField::generalized_force: return vector(data.generalized_force);
    case DataField::force: return vector(data.force);
    case DataField::friction: return vector(data.friction);
    case DataField::power: return vector(data.power);
  }
  __builtin_unreachable();  // the switch names every field
}

}  // namespace

// The samples of a batch through the stages W at a time, one per lane of a
// pack, for the outputs that copy a field of Data, and the limits.
struct SamplePacks {
  static constexpr int kWidth = kPackWidth;
  using P = detail::SamplePack;
  static bool serves(const Model& model, const Output& output) {
    return detail::packs_serve(model) && output.write.field;
  }

  explicit SamplePacks(const Model& model) : data(model), lane(model) {
    for (VecX* v : {&lane_diagnostics.hooke_angle, &lane_diagnostics.ball_angle}) v->setZero(model.legs());
  }
  DataOf<P> data;
  VecXOf<P> hooke_angle, ball_angle;
  P platform_tilt;
  Data lane;  // what limit_values() reads of one lane's sample
  Diagnostics lane_diagnostics;

  // limit_values() of the W samples s..s+W-1, none singular, into the
  // report and `violated`.
  void check_limits(const Model& model, const Limits& limits, std::size_t s, LimitValues& values,
                    LimitReport& report, bool* violated) {
    detail::joint_angles(model, data, hooke_angle, ball_angle, platform_tilt);
    for (int l = 0; l < kWidth; ++l) {
      take_lane(data.stroke, l, lane.stroke);
      take_lane(data.force, l, lane.force);
      take_lane(hooke_angle, l, lane_diagnostics.hooke_angle);
      take_lane(ball_angle, l, lane_diagnostics.ball_angle);
      lane_diagnostics.platform_tilt = platform_tilt[l];
      limit_values(model, limits, lane, lane_diagnostics, true, values);
      const std::size_t sample = s + static_cast<std::size_t>(l);
      report.add(static_cast<long>(sample), values);
      if (violated) violated[sample] = values.violated;
    }
  }

  bool run(const Model& model, const double* q, const double* qd, const double* qdd, std::size_t s) {
    return detail::evaluate_pack(model, data, q, qd, qdd, s, Stage::dynamics);
  }

  // The W samples' values of a field, lane l's at out + l * size; whether
  // they are all finite.
  bool write(DataField field, double* out, std::size_t size) const {
    const FieldValues<P> values = field_values(data, field);
    Mask<kWidth> finite = P(0.0) == P(0.0);  // in every lane
    for (Eigen::Index r = 0; r < values.rows; ++r) {
      for (Eigen::Index c = 0; c < values.cols; ++c, ++out) {
        const P& value = values(r, c);
        finite = finite && isfinite(value);
        for (int l = 0; l < kWidth; ++l) out[l * size] = value[l];
      }
    }
    return !bool(!finite);
  }
};

namespace detail {
namespace {

template <int K>
bool evaluate_pack_k(const Model& model, DataOf<SamplePack>& data, const double* q, const double* qd,
                     const double* qdd, std::size_t s, Stage last) {
  using Vector = Eigen::Matrix<SamplePack, K, 1>;
  Vector pq, pqd = Vector::Zero(), pqdd = Vector::Zero();
  for (int l = 0; l < kPackWidth; ++l) {
    const std::size_t offset = (s + static_cast<std::size_t>(l)) * K;
    for (int j = 0; j < K; ++j) {
      pq(j).set(l, q[offset + j]);
      if (qd) pqd(j).set(l, qd[offset + j]);
      if (qdd) pqdd(j).set(l, qdd[offset + j]);
    }
  }
  if (!all_finite(pq) || !all_finite(pqd) || !all_finite(pqdd) ||
      stages::positions<SamplePack, K>(model, data, pq) != Status::ok ||
      stages::velocities<SamplePack, K>(model, data, pqd) != Status::ok) {
    return false;
  }
  if (last < Stage::dynamics) return true;
  if (stages::accelerations<SamplePack, K>(model, data, pqdd) != Status::ok) return false;
  stages::inverse_dynamics<SamplePack, K>(model, data);
  return finite_results(data);
}

}  // namespace

bool evaluate_pack(const Model& model, DataOf<SamplePack>& data, const double* q, const double* qd,
                   const double* qdd, std::size_t s, Stage last) {
  return model.coordinates() == 3 ? evaluate_pack_k<3>(model, data, q, qd, qdd, s, last)
                                  : evaluate_pack_k<6>(model, data, q, qd, qdd, s, last);
}

}  // namespace detail

Batch::Batch(const Model& model, std::vector<BatchColumn> columns, BatchOptions options)
    : model_(model), columns_(std::move(columns)), options_(options), data_(model) {
  bool packed = true;
  for (const BatchColumn& c : columns_) {
    reactions_ |= c.output->needs == OutputNeeds::reactions;
    diagnostics_ |= c.output->needs == OutputNeeds::diagnostics;
    orientations_ |= c.output->needs == OutputNeeds::orientations;
    virtual_rates_ |= c.output->needs == OutputNeeds::virtual_rates || c.output->needs == OutputNeeds::regressor;
    packed &= SamplePacks::serves(model_, *c.output);
  }
  if (packed) packs_ = std::make_unique<SamplePacks>(model_);
}

Batch::~Batch() = default;
Batch::Batch(Batch&&) noexcept = default;

Status Batch::evaluate(VectorRef q, VectorRef qd, VectorRef qdd, std::size_t index) {
  Status status = paradyn::evaluate(model_, data_, q, qd, qdd);
  singular_ = is_singular(status);
  if (reactions_ && status == Status::ok) status = newton_euler(model_, data_, reactions_values_);
  kept_ = status == Status::ok || (singular_ && !options_.check);
  if (!kept_) {
    if (index < failure_.index) {
      const int leg = data_.failed_leg;
      const double measure = !singular_ ? std::numeric_limits<double>::quiet_NaN()
                             : leg >= 0 ? data_.leg_condition(leg)
                                        : data_.jacobian_condition;
      failure_ = {index, leg, status, measure};
    }
    return status;
  }
  if (reactions_ && singular_) undefined_reactions(model_.legs(), reactions_values_);
  if (virtual_rates_ && data_.stage >= Stage::velocities) virtual_velocities(model_, data_);
  if (diagnostics_ || options_.limits) diagnostics(model_, data_, diagnostics_values_);
  if (orientations_) {
    for (int i = 0; i < model_.legs(); ++i) orientations_values_[i] = leg_orientations(model_, data_, i);
  }
  return status;
}

void Batch::write(const Output& output, double* out) const {
  if (data_.stage < output.stage) {
    std::fill(out, out + output.size(model_), std::numeric_limits<double>::quiet_NaN());
  } else if (output.write.field) {
    const FieldValues<double> values = field_values(data_, *output.write.field);
    for (Eigen::Index r = 0; r < values.rows; ++r)
      for (Eigen::Index c = 0; c < values.cols; ++c) *out++ = values(r, c);
  } else {
    output.write.function({model_, data_, diagnostics_values_, reactions_values_, orientations_values_}, out);
  }
}

bool Batch::run(const double* q, const double* qd, const double* qdd, std::size_t begin, std::size_t end,
                bool* violated) {
  const Eigen::Index k = model_.coordinates();
  using Row = Eigen::Map<const Eigen::VectorXd>;
  constexpr std::size_t width = SamplePacks::kWidth;
  for (std::size_t s = begin; s < end;) {
    const bool whole_pack = packs_ && end - s >= width;
    if (whole_pack && packs_->run(model_, q, qd, qdd, s)) {
      for (BatchColumn& c : columns_) {
        double* values = c.data + s * c.size;
        if (packs_->write(*c.output->write.field, values, c.size)) continue;
        for (std::size_t l = 0; l < width; ++l) {
          if (c.first_not_finite > s + l && !all_finite(values + l * c.size, c.size)) c.first_not_finite = s + l;
        }
      }
      if (options_.limits) packs_->check_limits(model_, *options_.limits, s, limit_values_, limit_report_, violated);
      s += width;
      continue;
    }
    for (const std::size_t stop = whole_pack ? s + width : s + 1; s < stop; ++s) {
      const std::size_t offset = s * static_cast<std::size_t>(k);
      evaluate(Row(q + offset, k), Row(qd + offset, k), Row(qdd + offset, k), s);
      if (!kept_) return false;
      finish_sample(s, violated);
    }
  }
  return true;
}

void Batch::finish_sample(std::size_t s, bool* violated) {
  if (options_.limits) {
    limit_values(model_, *options_.limits, data_, diagnostics_values_, !singular_, limit_values_);
    limit_report_.add(static_cast<long>(s), limit_values_);
    if (violated) violated[s] = limit_values_.violated;
  }
  for (BatchColumn& c : columns_) {
    double* values = c.data + s * c.size;
    write(*c.output, values);
    if (!singular_ && c.first_not_finite > s && !all_finite(values, c.size)) c.first_not_finite = s;
  }
}

BatchResult run_batch(const Model& model, const std::vector<BatchColumn>& columns, BatchOptions options,
                      const double* q, const double* qd, const double* qdd, std::size_t n, unsigned threads,
                      bool* violated) {
  const unsigned count = thread_count(n, threads);
  std::vector<Batch> batches;
  batches.reserve(count);
  for (unsigned t = 0; t < count; ++t) batches.emplace_back(model, columns, options);
  parallel_for(n, count, [&](unsigned thread, std::size_t begin, std::size_t end) {
    return batches[thread].run(q, qd, qdd, begin, end, violated);
  });
  // Every chunk before a failing one was evaluated: the first failure is the
  // earliest of the threads' first ones.
  BatchResult result;
  result.first_not_finite.assign(columns.size(), std::numeric_limits<std::size_t>::max());
  for (const Batch& batch : batches) {
    if (batch.failure().index < result.failure.index) result.failure = batch.failure();
    result.limits.merge(batch.limit_report());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      result.first_not_finite[c] = std::min(result.first_not_finite[c], batch.columns()[c].first_not_finite);
    }
  }
  return result;
}

}  // namespace paradyn
