// Python bindings of the equations of motion in q and of simulation: the
// mass matrix, bias force and forward dynamics of N samples over threads,
// one forward dynamics for an adaptive integrator, and a fixed-step run
// under a controller of the core. No math here: the loop reads sensors,
// calls the core's controller and RK4 step, and records.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>

#include "batch.hpp"
#include "output_buffers.hpp"
#include "paradyn/paradyn.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace paradyn;

namespace {

using bindings::OutputArray;
using bindings::parallel_for;
using bindings::put;
using bindings::row;
using bindings::Samples;
using bindings::thread_count;

// M(q) (N, k, k), h(q, qd) (N, k) and, with forces, qdd (N, k); status (N,):
// 0, or why the sample could not be evaluated (its values then NaN).
nb::dict dynamics_batch(const Model& model, Samples q, Samples qd, std::optional<Samples> force, unsigned threads) {
  const size_t n = q.shape(0);
  const size_t k = static_cast<size_t>(model.coordinates());
  bindings::require_samples("q", q, k);
  bindings::require_samples("qd", qd, k, n);
  if (force) bindings::require_samples("force", *force, static_cast<size_t>(model.legs()), n);
  OutputArray<double> mass({n, k, k}), bias({n, k}), qdd({n, force ? k : 0});
  OutputArray<std::uint8_t> status({n});
  parallel_for(n, thread_count(n, threads), [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    VecX acceleration(k);
    const VecX nan = VecX::Constant(k, NAN);
    for (size_t s = begin; s < end; ++s) {
      Status st;
      if (force) {
        st = forward_dynamics(model, data, row(q, s), row(qd, s), row(*force, s), acceleration);
      } else {
        st = positions(model, data, row(q, s));
        if (st == Status::ok) st = velocities(model, data, row(qd, s));
        if (st == Status::ok) {
          bias_force(model, data);
          mass_matrix(model, data);
        }
      }
      status.data[s] = static_cast<std::uint8_t>(st);
      const bool ok = st == Status::ok || (!force && is_singular(st) && data.mass_matrix.allFinite());
      put(mass.data + k * k * s, ok ? MatX(data.mass_matrix) : MatX::Constant(k, k, NAN));
      put(bias.data + k * s, ok ? data.bias_force : nan);
      if (force) put(qdd.data + k * s, st == Status::ok ? acceleration : nan);
    }
  });
  nb::dict out;
  out["mass_matrix"] = mass.array;
  out["bias_force"] = bias.array;
  if (force) out["qdd"] = qdd.array;
  out["status"] = status.array;
  return out;
}

using Vector = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

// One forward dynamics: (qdd, status), for an adaptive integrator's calls.
nb::tuple forward_dynamics_one(const Model& model, Vector q, Vector qd, Vector force) {
  const Eigen::Index k = model.coordinates();
  if (static_cast<Eigen::Index>(q.shape(0)) != k || static_cast<Eigen::Index>(qd.shape(0)) != k ||
      static_cast<Eigen::Index>(force.shape(0)) != model.legs()) {
    throw std::invalid_argument("expected " + std::to_string(k) + " values of q and qd and one force per leg");
  }
  Data data(model);
  VecX qdd(k);
  const Status status =
      forward_dynamics(model, data, Eigen::Map<const Eigen::VectorXd>(q.data(), k),
                       Eigen::Map<const Eigen::VectorXd>(qd.data(), k),
                       Eigen::Map<const Eigen::VectorXd>(force.data(), model.legs()), qdd);
  return nb::make_tuple(Eigen::VectorXd(qdd), static_cast<int>(status));
}

// A fixed-step run of `steps` steps of dt from (q0, qd0): the plant's
// equations of motion by RK4 under the forces of `controller`: "open_loop"
// (forces at the steps' ends, steps + 1 rows, linear over each step),
// "computed_torque" or "stroke_pd" (held over each step)
// (on `controller_model`, with the reference q, qd, qdd at each step's
// start). The controllers see the state `delay` steps old plus Gaussian
// noise of the given standard deviations per coordinate. Returns the states
// (steps + 1, k), the forces (steps, n), and (step, status, leg) of the
// failure that stopped the run (step -1: none).
nb::dict simulate(const Model& plant, const Model& controller_model, const std::string& controller,
                  const ControlGains& gains, double dt, Samples forces, Samples q_ref, Samples qd_ref,
                  Samples qdd_ref, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                  const Eigen::VectorXd& position_noise, const Eigen::VectorXd& velocity_noise, int delay,
                  unsigned seed) {
  const size_t k = static_cast<size_t>(plant.coordinates());
  const bool open_loop = controller == "open_loop";
  if (!open_loop && controller != "computed_torque" && controller != "stroke_pd") {
    throw std::invalid_argument("controller must be 'open_loop', 'computed_torque' or 'stroke_pd', got '" +
                                controller + "'");
  }
  if (controller_model.coordinates() != plant.coordinates()) {
    throw std::invalid_argument("the controller's model must have the plant's coordinates");
  }
  const size_t steps = open_loop ? std::max<size_t>(forces.shape(0), 1) - 1 : q_ref.shape(0);
  if (open_loop) bindings::require_samples("forces", forces, static_cast<size_t>(plant.legs()));
  if (!open_loop) {
    bindings::require_samples("q_ref", q_ref, k);
    bindings::require_samples("qd_ref", qd_ref, k, steps);
    bindings::require_samples("qdd_ref", qdd_ref, k, steps);
  }
  for (const auto* v : {&q0, &qd0, &position_noise, &velocity_noise}) {
    if (static_cast<size_t>(v->size()) != k) throw std::invalid_argument("q0, qd0 and the noises: k values each");
  }
  if (!(dt > 0.0) || delay < 0) throw std::invalid_argument("dt must be positive and delay not negative");
  validate(gains);
  const ComputedTorque computed_torque(controller_model, gains);
  const StrokePD stroke_pd(controller_model, gains);

  OutputArray<double> q_out({steps + 1, k}), qd_out({steps + 1, k}), f_out({steps, static_cast<size_t>(plant.legs())});
  long failed_step = -1;
  Status failure = Status::ok;
  int failed_leg = -1;
  {
    nb::gil_scoped_release release;
    Data data(plant), scratch(controller_model);
    std::mt19937_64 engine(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    VecX q = q0, qd = qd0, f(plant.legs()), f_middle(plant.legs()), f_end(plant.legs()), measured_q(k),
        measured_qd(k), stroke_ref(k), rate_ref(k);
    put(q_out.data, q);
    put(qd_out.data, qd);
    for (size_t s = 0; s < steps; ++s) {
      Status status = Status::ok;
      if (open_loop) {
        f = row(forces, s);
        f_end = row(forces, s + 1);
        f_middle = 0.5 * (f + f_end);
      } else {
        // What the sensors give: the state `delay` steps ago, and noise.
        const size_t seen = s >= static_cast<size_t>(delay) ? s - delay : 0;
        measured_q = Eigen::Map<const Eigen::VectorXd>(q_out.data + k * seen, k);
        measured_qd = Eigen::Map<const Eigen::VectorXd>(qd_out.data + k * seen, k);
        for (size_t j = 0; j < k; ++j) {
          measured_q(j) += position_noise(j) * normal(engine);
          measured_qd(j) += velocity_noise(j) * normal(engine);
        }
        if (controller == "computed_torque") {
          status = computed_torque.force(scratch, measured_q, measured_qd, row(q_ref, s), row(qd_ref, s),
                                         row(qdd_ref, s), f);
        } else {
          status = positions(controller_model, scratch, row(q_ref, s));
          if (status == Status::ok) status = velocities(controller_model, scratch, row(qd_ref, s));
          stroke_ref = scratch.stroke;
          rate_ref = scratch.stroke_rate;
          if (status == Status::ok) status = stroke_pd.force(scratch, measured_q, measured_qd, stroke_ref, rate_ref, f);
        }
      }
      if (status == Status::ok) {
        status = open_loop ? rk4_step(plant, data, q, qd, f, f_middle, f_end, dt) : rk4_step(plant, data, q, qd, f, dt);
      }
      if (status != Status::ok) {
        failed_step = static_cast<long>(s);
        failure = status;
        failed_leg = open_loop || data.failed_leg >= 0 ? data.failed_leg : scratch.failed_leg;
        break;
      }
      put(f_out.data + plant.legs() * s, f);
      put(q_out.data + k * (s + 1), q);
      put(qd_out.data + k * (s + 1), qd);
    }
  }
  nb::dict out;
  out["q"] = q_out.array;
  out["qd"] = qd_out.array;
  out["force"] = f_out.array;
  out["failed_step"] = failed_step;
  out["status"] = static_cast<int>(failure);
  out["leg"] = failed_leg >= 0 ? nb::cast(plant.leg(failed_leg).name) : nb::none();
  return out;
}

}  // namespace

void bind_dynamics(nb::module_& m) {
  nb::class_<ControlGains>(m, "ControlGains", "The closed loop's e'' + 2 zeta w e' + w^2 e = 0.")
      .def(nb::init<>(), "The core's default gains.")
      .def(nb::init<double, double>(), "bandwidth"_a, "damping"_a)
      .def_rw("bandwidth", &ControlGains::bandwidth)
      .def_rw("damping", &ControlGains::damping);
  m.def("dynamics_batch", &dynamics_batch, "model"_a, "q"_a, "qd"_a, "force"_a = nb::none(), "threads"_a = 0,
        "M (N, k, k), h (N, k), with forces qdd (N, k), and status (N,) of N samples.");
  m.def("forward_dynamics_one", &forward_dynamics_one, "model"_a, "q"_a.noconvert(), "qd"_a.noconvert(),
        "force"_a.noconvert(), "qdd of one sample (float64 arrays), and the status code.");
  m.def("simulate", &simulate, "plant"_a, "controller_model"_a, "controller"_a, "gains"_a, "dt"_a, "forces"_a,
        "q_ref"_a, "qd_ref"_a, "qdd_ref"_a, "q0"_a, "qd0"_a, "position_noise"_a, "velocity_noise"_a, "delay"_a,
        "seed"_a, "A fixed-step RK4 run under open-loop forces or a controller of the core.");
}
