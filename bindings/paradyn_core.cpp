// Python bindings of the paradyn core: Parameters, Model, and the batch
// evaluation of the inverse model over N samples. No math here.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <nanobind/eigen/dense.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>

#include "paradyn/paradyn.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace paradyn;

namespace {

using Samples = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;

// One evaluated sample, as the output table reads it.
struct Sample {
  const Model& model;
  const Data& data;
  const Diagnostics& diagnostics;
  const Reactions& reactions;
};

// One named output: its shape after the sample axis, whether it needs the
// Newton-Euler reactions, and how to fill one sample's values in C order.
struct Output {
  const char* name;
  std::vector<size_t> shape;
  std::function<void(const Sample&, double*)> write;
  bool reactions = false;
};

void put(double* out, const Vec3& v) { std::memcpy(out, v.data(), 3 * sizeof(double)); }
void put(double* out, const Mat3& m) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
}

// Per-leg vectors (leg, xyz) of the active legs.
template <typename Get>
Output per_leg(const char* name, Get get) {
  return {name, {3, 3}, [get](const Sample& s, double* out) {
            for (int i = 0; i < kActiveLegs; ++i) put(out + 3 * i, get(s.model, s.data, i));
          }};
}

// Reactions of the Newton-Euler method: per active leg (leg, xyz) or one vector.
Output per_leg_reaction(const char* name, const std::array<Vec3, kActiveLegs> Reactions::*member) {
  return {name, {3, 3}, [member](const Sample& s, double* out) {
            for (int i = 0; i < kActiveLegs; ++i) put(out + 3 * i, (s.reactions.*member)[i]);
          }, true};
}
Output reaction(const char* name, const Vec3 Reactions::*member) {
  return {name, {3}, [member](const Sample& s, double* out) { put(out, s.reactions.*member); }, true};
}

const std::vector<Output>& outputs() {
  static const std::vector<Output> table = [] {
    std::vector<Output> t;
    const auto scalar = [&t](const char* name, std::function<double(const Model&, const Data&)> get) {
      t.push_back({name, {}, [get](const Sample& s, double* out) { *out = get(s.model, s.data); }});
    };
    const auto vector = [&t](const char* name, std::function<Vec3(const Data&)> get) {
      t.push_back({name, {3}, [get](const Sample& s, double* out) { put(out, get(s.data)); }});
    };
    const auto matrix = [&t](const char* name, std::function<Mat3(const Data&)> get) {
      t.push_back({name, {3, 3}, [get](const Sample& s, double* out) { put(out, get(s.data)); }});
    };
    const auto leg_joint = [](int k) {
      return [k](const Data& d) { return Vec3(d.leg[0].rate(k), d.leg[1].rate(k), d.leg[2].rate(k)); };
    };
    const auto leg_joint_accel = [](int k) {
      return [k](const Data& d) { return Vec3(d.leg[0].accel(k), d.leg[1].accel(k), d.leg[2].accel(k)); };
    };

    scalar("lambda_D", [](const Model&, const Data& d) { return d.lambda_D; });
    vector("stroke", [](const Data& d) { return d.stroke; });
    vector("stroke_rate", [](const Data& d) { return d.stroke_rate; });
    vector("stroke_accel", [](const Data& d) { return d.stroke_accel; });
    vector("phi10", [](const Data& d) { return d.phi10; });
    vector("phi21", [](const Data& d) { return d.phi21; });
    vector("phi10_rate", leg_joint(0));
    vector("phi21_rate", leg_joint(1));
    vector("phi10_accel", leg_joint_accel(0));
    vector("phi21_accel", leg_joint_accel(1));
    vector("force", [](const Data& d) { return d.force; });
    vector("power", [](const Data& d) { return d.power; });
    matrix("jacobian", [](const Data& d) { return d.jacobian; });
    matrix("platform_rotation", [](const Data& d) { return d.platform_rotation; });
    vector("platform_omega", [](const Data& d) { return d.leg[kLegD].omega[2]; });
    vector("platform_epsilon", [](const Data& d) { return d.leg[kLegD].epsilon[2]; });

    // Joint positions, velocities and accelerations per active leg (leg, xyz).
    t.push_back(per_leg("base_joint", [](const Model& m, const Data&, int i) { return m.base_joint(i); }));
    t.push_back(per_leg("piston_joint", [](const Model&, const Data& d, int i) { return d.leg[i].origin[2]; }));
    t.push_back(per_leg("ball_joint", [](const Model&, const Data& d, int i) { return d.ball_joint[i]; }));
    t.push_back(per_leg("leg_axis", [](const Model&, const Data& d, int i) { return d.leg_axis[i]; }));
    t.push_back(per_leg("piston_joint_velocity",
                        [](const Model&, const Data& d, int i) { return d.leg[i].velocity[2]; }));
    t.push_back(per_leg("piston_joint_acceleration",
                        [](const Model&, const Data& d, int i) { return d.leg[i].acceleration[2]; }));
    t.push_back(per_leg("ball_joint_velocity", [](const Model&, const Data& d, int i) {
      return point_velocity(d.leg[kLegD], 2, d.platform_arm[i]);
    }));
    t.push_back(per_leg("ball_joint_acceleration", [](const Model&, const Data& d, int i) {
      return point_acceleration(d.leg[kLegD], 2, d.platform_arm[i]);
    }));
    // Angular motion of each leg's cross (body 1) and cylinder/piston (bodies 2, 3).
    t.push_back(per_leg("cross_omega", [](const Model&, const Data& d, int i) { return d.leg[i].omega[0]; }));
    t.push_back(per_leg("cross_epsilon", [](const Model&, const Data& d, int i) { return d.leg[i].epsilon[0]; }));
    t.push_back(per_leg("leg_omega", [](const Model&, const Data& d, int i) { return d.leg[i].omega[2]; }));
    t.push_back(per_leg("leg_epsilon", [](const Model&, const Data& d, int i) { return d.leg[i].epsilon[2]; }));
    t.push_back({"cross_rotation", {3, 3, 3}, [](const Sample& s, double* out) {
                   for (int i = 0; i < kActiveLegs; ++i) put(out + 9 * i, s.data.cross_rotation[i]);
                 }});
    t.push_back({"leg_rotation", {3, 3, 3}, [](const Sample& s, double* out) {
                   for (int i = 0; i < kActiveLegs; ++i) put(out + 9 * i, s.data.leg_rotation[i]);
                 }});
    // Virtual velocities, eq. (16): [actuator j, leg joint k] for legs A, B, C, D.
    t.push_back({"virtual_rates", {3, 4, 3}, [](const Sample& s, double* out) {
                   for (int j = 0; j < 3; ++j)
                     for (int c = 0; c < kLegs; ++c)
                       for (int k = 0; k < 3; ++k) out[12 * j + 3 * c + k] = s.data.virtual_rates[c](k, j);
                 }});
    // Diagnostics: closeness to singularities and the angles joint limits bound.
    t.push_back({"jacobian_cond", {}, [](const Sample& s, double* out) { *out = s.diagnostics.jacobian_condition; }});
    t.push_back({"leg_cond", {3}, [](const Sample& s, double* out) { put(out, s.diagnostics.leg_condition); }});
    t.push_back({"hooke_angle", {3}, [](const Sample& s, double* out) { put(out, s.diagnostics.hooke_angle); }});
    t.push_back({"ball_angle", {3}, [](const Sample& s, double* out) { put(out, s.diagnostics.ball_angle); }});
    t.push_back({"platform_tilt", {}, [](const Sample& s, double* out) { *out = s.diagnostics.platform_tilt; }});
    scalar("kinetic_energy", [](const Model&, const Data& d) { return kinetic_energy(d); });
    scalar("potential_energy", [](const Model& m, const Data& d) { return potential_energy(m, d); });
    scalar("mechanical_power", [](const Model& m, const Data& d) { return mechanical_power(m, d); });

    t.push_back(per_leg_reaction("ball_force", &Reactions::ball_force));
    t.push_back(per_leg_reaction("prismatic_force", &Reactions::prismatic_force));
    t.push_back(per_leg_reaction("prismatic_moment", &Reactions::prismatic_moment));
    t.push_back(per_leg_reaction("hooke_force", &Reactions::hooke_force));
    t.push_back(per_leg_reaction("hooke_moment", &Reactions::hooke_moment));
    t.push_back(reaction("passive_prismatic_force", &Reactions::passive_prismatic_force));
    t.push_back(reaction("passive_prismatic_moment", &Reactions::passive_prismatic_moment));
    t.push_back(reaction("platform_hooke_force", &Reactions::platform_hooke_force));
    t.push_back(reaction("platform_hooke_moment", &Reactions::platform_hooke_moment));
    t.push_back({"newton_euler_residual", {}, [](const Sample& s, double* out) {
                   *out = newton_euler_residual(s.model, s.data, s.reactions);
                 }, true});
    return t;
  }();
  return table;
}

size_t size_of(const std::vector<size_t>& shape) {
  size_t n = 1;
  for (size_t s : shape) n *= s;
  return n;
}

struct Failure {
  size_t index = SIZE_MAX;
  int leg = -1;
  Status status = Status::ok;
};

// Evaluates samples [begin, end) into the output buffers; stops at the first
// failure. With Newton-Euler, the actuator forces and powers are that method's.
Failure evaluate_range(const Model& model, const double* q, const double* qd, const double* qdd, size_t begin,
                       size_t end, bool newton, const std::vector<const Output*>& fields,
                       const std::vector<double*>& buffers) {
  Data data(model);
  Diagnostics diag;
  Reactions reactions{};
  const Sample sample{model, data, diag, reactions};
  for (size_t s = begin; s < end; ++s) {
    Status status = evaluate(model, data, Eigen::Map<const Vec3>(q + 3 * s), Eigen::Map<const Vec3>(qd + 3 * s),
                             Eigen::Map<const Vec3>(qdd + 3 * s));
    if (status == Status::ok && newton) {
      status = newton_euler(model, data, reactions);
      data.force = reactions.actuator_force;
      data.power = data.force.cwiseProduct(data.stroke_rate);
    }
    if (status != Status::ok) return {s, data.failed_leg, status};
    diagnostics(model, data, diag);
    for (size_t f = 0; f < fields.size(); ++f) {
      fields[f]->write(sample, buffers[f] + s * size_of(fields[f]->shape));
    }
  }
  return {};
}

// Evaluates every sample, split over `threads` threads (0: all cores); returns
// the named arrays and, when a sample fails, (index, leg, reason) of the
// first failure (the arrays are then incomplete).
nb::tuple evaluate_batch(const Model& model, Samples q, Samples qd, Samples qdd, const std::string& method,
                         unsigned threads) {
  const size_t n = q.shape(0);
  if (qd.shape(0) != n || qdd.shape(0) != n) {
    throw std::invalid_argument("q, qd and qdd must have the same number of samples");
  }
  if (method != "virtual_powers" && method != "newton_euler") {
    throw std::invalid_argument("method must be 'virtual_powers' or 'newton_euler', got '" + method + "'");
  }
  const bool newton = method == "newton_euler";
  std::vector<const Output*> fields;
  std::vector<double*> buffers;
  nb::dict result;
  for (const Output& o : outputs()) {
    if (o.reactions && !newton) continue;
    const size_t count = n * size_of(o.shape);
    double* buffer = new double[count > 0 ? count : 1];
    nb::capsule owner(buffer, [](void* p) noexcept { delete[] static_cast<double*>(p); });
    std::vector<size_t> shape{n};
    shape.insert(shape.end(), o.shape.begin(), o.shape.end());
    result[o.name] = nb::ndarray<nb::numpy, double>(buffer, shape.size(), shape.data(), owner);
    fields.push_back(&o);
    buffers.push_back(buffer);
  }

  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<size_t>(threads, std::max<size_t>(n / 256, 1)));
  std::vector<Failure> failures(threads);
  {
    nb::gil_scoped_release release;
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < threads; ++w) {
      const size_t begin = n * w / threads;
      const size_t end = n * (w + 1) / threads;
      const auto work = [&, w, begin, end] {
        failures[w] = evaluate_range(model, q.data(), qd.data(), qdd.data(), begin, end, newton, fields, buffers);
      };
      if (w + 1 == threads) {
        work();  // the calling thread takes the last share
      } else {
        workers.emplace_back(work);
      }
    }
    for (std::thread& worker : workers) worker.join();
  }
  // Shares are in sample order: the first failing share holds the first failure.
  for (const Failure& f : failures) {
    if (f.status != Status::ok) {
      const std::string leg = f.leg >= 0 ? std::string(1, kLegNames[f.leg]) : std::string();
      return nb::make_tuple(result, nb::make_tuple(f.index, leg, std::string(describe(f.status))));
    }
  }
  return nb::make_tuple(result, nb::none());
}

}  // namespace

void bind_csv_format(nb::module_& m);

NB_MODULE(_core, m) {
  m.doc() = "paradyn's C++ core: the inverse model of the 3-DOF parallel robot with prismatic actuators.";

  nb::class_<Parameters>(m, "Parameters", "Dimensions (m), masses (kg) and inertias (kg m^2); None takes the default.")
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
      .def_rw("platform_inertia", &Parameters::platform_inertia, nb::arg().none());

  nb::class_<Model>(m, "Model", "Validated parameters with every default resolved (immutable).")
      .def(nb::init<const Parameters&>(), "parameters"_a,
           "Raises ValueError naming the offending key, e.g. 'cylinder.mass must be positive (got -1)'.")
      .def_prop_ro("parameters", &Model::parameters, "The parameters as given.")
      .def_prop_ro("base_radius", &Model::base_radius, "l0 (m)")
      .def_prop_ro("platform_radius", &Model::platform_radius, "l4 = l / sqrt(3) (m)")
      .def_prop_ro("home_height", &Model::home_height, "l1 + l6 (m)")
      .def_prop_ro("cylinder_com", [](const Model& model) { return model.cylinder().com; })
      .def_prop_ro("cylinder_inertia_transverse", [](const Model& model) { return model.cylinder().inertia_transverse; })
      .def_prop_ro("piston_com", [](const Model& model) { return model.piston().com; })
      .def_prop_ro("piston_inertia_transverse", [](const Model& model) { return model.piston().inertia_transverse; })
      .def_prop_ro("platform_inertia", &Model::platform_inertia)
      .def("home_elevation", &Model::home_elevation, "leg"_a, "beta_i of active leg 0, 1, 2 (rad)");

  bind_csv_format(m);
  m.def("evaluate_batch", &evaluate_batch, "model"_a, "q"_a, "qd"_a, "qdd"_a, "method"_a = "virtual_powers",
        "threads"_a = 0,
        "Evaluate N samples over `threads` threads (0: all cores); returns (dict of arrays with a leading "
        "sample axis, failure as (index, leg, reason) or None).");
}
