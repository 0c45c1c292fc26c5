// Python bindings of the forward kinematics, the assembly-mode search and the
// workspace measures: batches of N samples in, arrays out. No math here.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/eigen/dense.h>
#include <nanobind/ndarray.h>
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

// Newton from q0[s] for each sample s, or, with `continuation`, from the
// previous sample's solution (q0[0] for the first): a trajectory in order.
nb::dict forward_kinematics_batch(const Model& model, Samples strokes, Samples q0, bool continuation,
                                  double tolerance, int max_iterations, unsigned threads) {
  const size_t n = strokes.shape(0);
  const size_t k = static_cast<size_t>(model.coordinates());
  bindings::require_samples("strokes", strokes, k);
  bindings::require_samples("q0", q0, k, continuation ? 1 : n);
  const NewtonOptions options{max_iterations, tolerance};
  OutputArray<double> q({n, k}), residual({n}), measure({n});
  OutputArray<std::int32_t> iterations({n}), rejected({n});
  OutputArray<std::uint8_t> status({n});
  OutputArray<bool> converged({n});
  const auto work = [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    VecX start(k);
    for (size_t s = begin; s < end; ++s) {
      start = continuation && s > 0 ? data.q : VecX(row(q0, continuation ? 0 : s));
      const NewtonReport report = forward_kinematics(model, data, row(strokes, s), start, options);
      put(q.data + k * s, data.q);
      residual.data[s] = report.residual;
      measure.data[s] = report.measure;
      iterations.data[s] = report.iterations;
      rejected.data[s] = report.rejected_trials;
      status.data[s] = static_cast<std::uint8_t>(report.status);
      converged.data[s] = report.converged;
    }
  };
  // A trajectory in order runs on one thread: each sample starts from the last.
  parallel_for(n, continuation ? 1 : thread_count(n, threads), work);
  nb::dict out;
  out["q"] = q.array;
  out["residual"] = residual.array;
  out["measure"] = measure.array;
  out["iterations"] = iterations.array;
  out["rejected_trials"] = rejected.array;
  out["status"] = status.array;
  out["converged"] = converged.array;
  return out;
}

// The listed modes as arrays: q (M, k), residual (M,), certified (M,).
template <typename Modes>
void put_modes(const Model& model, const Modes& modes, nb::dict& out) {
  const size_t m = static_cast<size_t>(modes.count);
  const size_t k = static_cast<size_t>(model.coordinates());
  OutputArray<double> q({m, k}), residual({m});
  OutputArray<bool> certified({m});
  for (size_t i = 0; i < m; ++i) {
    put(q.data + k * i, modes.mode[i].q);
    residual.data[i] = modes.mode[i].residual;
    certified.data[i] = modes.mode[i].certified;
  }
  out["q"] = q.array;
  out["residual"] = residual.array;
  out["certified"] = certified.array;
}

nb::dict assembly_modes_one(const Model& model, Samples strokes, double min_width, long max_boxes) {
  bindings::require_samples("strokes", strokes, static_cast<size_t>(model.legs()), 1);
  if (model.coordinates() > kMaxProvenCoordinates) {
    throw std::invalid_argument("the proven search takes members with up to " +
                                std::to_string(kMaxProvenCoordinates) + " coordinates");
  }
  Data data(model);
  AssemblyModes modes;
  AssemblyModeOptions options;
  options.min_width = min_width;
  options.max_boxes = max_boxes;
  Status status;
  {
    nb::gil_scoped_release release;
    status = assembly_modes(model, data, row(strokes, 0), modes, options);
  }
  if (status != Status::ok) throw std::invalid_argument(describe(status));
  nb::dict out;
  put_modes(model, modes, out);
  out["boxes"] = modes.boxes;
  out["undecided"] = modes.undecided;
  out["exhausted"] = modes.exhausted;
  out["bounded"] = modes.bounded;
  return out;
}

nb::dict assembly_search_one(const Model& model, Samples strokes, int starts, int max_iterations) {
  bindings::require_samples("strokes", strokes, static_cast<size_t>(model.legs()), 1);
  Data data(model);
  FoundModes found;
  AssemblySearchOptions options;
  options.starts = starts;
  options.max_iterations = max_iterations;
  Status status;
  {
    nb::gil_scoped_release release;
    status = assembly_search(model, data, row(strokes, 0), found, options);
  }
  if (status != Status::ok) throw std::invalid_argument(describe(status));
  nb::dict out;
  put_modes(model, found, out);
  const size_t m = static_cast<size_t>(found.count);
  OutputArray<std::int32_t> hits({m});
  std::copy(found.hits.begin(), found.hits.begin() + found.count, hits.data);
  out["hits"] = hits.array;
  out["starts"] = found.starts;
  out["converged"] = found.converged;
  out["full"] = found.full;
  out["box_proven"] = found.box_proven;
  return out;
}

nb::dict forward_rates_batch(const Model& model, Samples q, Samples stroke_rate, Samples stroke_accel,
                             unsigned threads) {
  const size_t n = q.shape(0);
  const size_t k = static_cast<size_t>(model.coordinates());
  bindings::require_samples("q", q, k);
  bindings::require_samples("stroke_rate", stroke_rate, k, n);
  bindings::require_samples("stroke_accel", stroke_accel, k, n);
  OutputArray<double> qd({n, k}), qdd({n, k});
  OutputArray<std::uint8_t> status({n});
  parallel_for(n, thread_count(n, threads), [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    const VecX nan = VecX::Constant(k, NAN);
    for (size_t s = begin; s < end; ++s) {
      Status st = positions(model, data, row(q, s));
      if (st == Status::ok) st = forward_velocity(model, data, row(stroke_rate, s));
      if (st == Status::ok) st = forward_acceleration(model, data, row(stroke_accel, s));
      put(qd.data + k * s, st == Status::ok ? data.qd : nan);
      put(qdd.data + k * s, st == Status::ok ? data.qdd : nan);
      status.data[s] = static_cast<std::uint8_t>(st);
    }
  });
  nb::dict out;
  out["qd"] = qd.array;
  out["qdd"] = qdd.array;
  out["status"] = status.array;
  return out;
}

// The workspace measures of N poses; a pose the legs cannot take has status
// != 0, within_limits false and NaN measures.
nb::dict measure_poses_batch(const Model& model, Samples q, const Limits& limits, bool statics, unsigned threads) {
  validate(limits);
  const size_t n = q.shape(0);
  const size_t k = static_cast<size_t>(model.coordinates());
  bindings::require_samples("q", q, k);
  OutputArray<std::uint8_t> status({n});
  OutputArray<bool> within({n}), singular({n});
  OutputArray<double> stroke({n, k}), hooke({n, k}), ball({n, k}), tilt({n}), leg_cond({n, k}), det({n}), cond({n});
  OutputArray<double> static_force({n, k}), payload({n});
  parallel_for(n, thread_count(n, threads), [&](unsigned, size_t begin, size_t end) {
    PoseBatch poses(model, limits, statics);
    const Data& data = poses.data();
    const PoseMeasures& m = poses.measures();
    const VecX nan = VecX::Constant(k, NAN);
    for (size_t s = begin; s < end; ++s) {
      const Status st = poses.measure(q.data(), s, end);
      status.data[s] = static_cast<std::uint8_t>(st);
      const bool measured = st == Status::ok;
      within.data[s] = measured && m.within_limits;
      singular.data[s] = measured && m.singular;
      put(stroke.data + k * s, measured ? data.stroke : nan);
      put(hooke.data + k * s, measured ? m.diagnostics.hooke_angle : nan);
      put(ball.data + k * s, measured ? m.diagnostics.ball_angle : nan);
      put(leg_cond.data + k * s, measured ? m.diagnostics.leg_condition : nan);
      put(static_force.data + k * s, measured ? m.static_force : nan);
      tilt.data[s] = measured ? m.diagnostics.platform_tilt : NAN;
      det.data[s] = measured ? m.jacobian_determinant : NAN;
      cond.data[s] = measured ? m.diagnostics.jacobian_condition : NAN;
      payload.data[s] = measured ? m.payload : NAN;
    }
  });
  nb::dict out;
  out["status"] = status.array;
  out["within_limits"] = within.array;
  out["singular"] = singular.array;
  out["stroke"] = stroke.array;
  out["hooke_angle"] = hooke.array;
  out["ball_angle"] = ball.array;
  out["platform_tilt"] = tilt.array;
  out["leg_cond"] = leg_cond.array;
  out["jacobian_det"] = det.array;
  out["jacobian_cond"] = cond.array;
  out["static_force"] = static_force.array;
  out["payload"] = payload.array;
  return out;
}

}  // namespace

void bind_forward_kinematics(nb::module_& m) {
  m.def("forward_kinematics_batch", &forward_kinematics_batch, "model"_a, "strokes"_a, "q0"_a,
        "continuation"_a = false, "tolerance"_a = NewtonOptions().tolerance,
        "max_iterations"_a = NewtonOptions().max_iterations, "threads"_a = 0,
        "Newton forward kinematics of N stroke samples; dict of q (N, k), residual, measure, iterations, "
        "rejected_trials, status, converged (N,).");
  m.def("assembly_modes", &assembly_modes_one, "model"_a, "strokes"_a, "min_width"_a = AssemblyModeOptions().min_width,
        "max_boxes"_a = AssemblyModeOptions().max_boxes,
        "Every assembly mode of one stroke sample (shape (1, n)), k <= 3, by the proven interval search; dict "
        "of q (M, k), residual, certified, and the search's boxes, undecided, exhausted, bounded.");
  m.def("assembly_search", &assembly_search_one, "model"_a, "strokes"_a, "starts"_a = AssemblySearchOptions().starts,
        "max_iterations"_a = AssemblySearchOptions().max_iterations,
        "The assembly modes of one stroke sample (shape (1, n)) found by Newton from many starts; dict of q "
        "(M, k), residual, certified (all false), hits (M,), and the search's starts, converged, full, "
        "box_proven.");
  m.def("forward_rates_batch", &forward_rates_batch, "model"_a, "q"_a, "stroke_rate"_a, "stroke_accel"_a,
        "threads"_a = 0, "Coordinate rates and accelerations of N samples; dict of qd, qdd (N, k), status (N,).");
  m.def("measure_poses_batch", &measure_poses_batch, "model"_a, "q"_a, "limits"_a, "statics"_a, "threads"_a = 0,
        "Workspace measures of N poses; dict of arrays with a leading axis of N.");
  m.def(
      "stroke_problem",
      [](const Model& model, const Eigen::VectorXd& strokes) -> nb::object {
        const StrokeProblem problem = stroke_problem(model, strokes);
        if (problem.leg < 0) return nb::none();
        return nb::make_tuple(problem.leg, problem.what);
      },
      "model"_a, "strokes"_a,
      "None, or (leg, why) of the first leg whose stroke (one per leg) it cannot take: 'is not a finite number', "
      "'shortens the leg to -0.5 m, ...'.");
  m.def("describe_status", [](int code) { return std::string(describe(static_cast<Status>(code))); }, "code"_a,
        "One line of English for a status code of the batch functions.");
  m.attr("STATUS_SINGULAR_HOOKE_JOINT") = static_cast<int>(Status::singular_hooke_joint);
  m.attr("STATUS_SINGULAR_JACOBIAN") = static_cast<int>(Status::singular_jacobian);
  m.attr("STATUS_SINGULAR_SLIDER") = static_cast<int>(Status::singular_slider);
  m.attr("MAX_PROVEN_COORDINATES") = kMaxProvenCoordinates;
  m.attr("ASSEMBLY_SEARCH_STARTS") = AssemblySearchOptions().starts;
  // Every status by name, and those of a singular pose (is_singular), whose
  // results are kept with their measure.
  nb::dict codes;
  nb::list singular;
  for (int code = 0; code < 256; ++code) {  // every value of the uint8_t Status
    const Status status = static_cast<Status>(code);
    if (std::string(status_name(status)) != "unknown") codes[status_name(status)] = code;
    if (is_singular(status)) singular.append(code);
  }
  m.attr("STATUS_CODES") = codes;
  m.attr("SINGULAR_STATUSES") = nb::tuple(singular);
}
