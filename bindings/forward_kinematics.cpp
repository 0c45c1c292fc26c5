// Python bindings of the forward kinematics, the assembly-mode search and the
// workspace measures: batches of N samples in, arrays out. No math here.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <nanobind/nanobind.h>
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
using bindings::Samples;
using bindings::thread_count;

Eigen::Map<const Vec3> row(const Samples& a, size_t s) { return Eigen::Map<const Vec3>(a.data() + 3 * s); }

void require_samples(const char* name, const Samples& a, size_t n) {
  if (a.shape(0) != n) {
    throw std::invalid_argument(std::string(name) + ": expected " + std::to_string(n) + " samples, got " +
                                std::to_string(a.shape(0)));
  }
}

// Newton from q0[s] for each sample s, or, with `continuation`, from the
// previous sample's solution (q0[0] for the first): a trajectory in order.
nb::dict forward_kinematics_batch(const Model& model, Samples strokes, Samples q0, bool continuation,
                                  double tolerance, int max_iterations, unsigned threads) {
  const size_t n = strokes.shape(0);
  if (continuation ? q0.shape(0) < 1 : q0.shape(0) != n) {
    throw std::invalid_argument("q0: expected " + std::string(continuation ? "at least 1" : std::to_string(n)) +
                                " samples, got " + std::to_string(q0.shape(0)));
  }
  const NewtonOptions options{max_iterations, tolerance};
  OutputArray<double> q({n, 3}), residual({n});
  OutputArray<std::int32_t> iterations({n});
  OutputArray<std::uint8_t> status({n});
  const auto work = [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    for (size_t s = begin; s < end; ++s) {
      const Vec3 start = continuation ? (s == 0 ? Vec3(row(q0, 0)) : Vec3(data.q)) : Vec3(row(q0, s));
      const NewtonReport report = forward_kinematics(model, data, row(strokes, s), start, options);
      put(q.data + 3 * s, data.q);
      residual.data[s] = report.residual;
      iterations.data[s] = report.iterations;
      status.data[s] = static_cast<std::uint8_t>(report.status);
    }
  };
  // A trajectory in order runs on one thread: each sample starts from the last.
  parallel_for(n, continuation ? 1 : thread_count(n, threads), work);
  nb::dict out;
  out["q"] = q.array;
  out["residual"] = residual.array;
  out["iterations"] = iterations.array;
  out["status"] = status.array;
  return out;
}

nb::dict assembly_modes_one(const Model& model, Samples strokes, double min_width, long max_boxes) {
  if (strokes.shape(0) != 1) throw std::invalid_argument("strokes: expected one sample");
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
  const size_t m = static_cast<size_t>(modes.count);
  OutputArray<double> q({m, 3}), residual({m});
  OutputArray<bool> certified({m});
  for (size_t k = 0; k < m; ++k) {
    put(q.data + 3 * k, modes.mode[k].q);
    residual.data[k] = modes.mode[k].residual;
    certified.data[k] = modes.mode[k].certified;
  }
  nb::dict out;
  out["q"] = q.array;
  out["residual"] = residual.array;
  out["certified"] = certified.array;
  out["boxes"] = modes.boxes;
  out["undecided"] = modes.undecided;
  out["exhausted"] = modes.exhausted;
  return out;
}

nb::dict forward_rates_batch(const Model& model, Samples q, Samples stroke_rate, Samples stroke_accel,
                             unsigned threads) {
  const size_t n = q.shape(0);
  require_samples("stroke_rate", stroke_rate, n);
  require_samples("stroke_accel", stroke_accel, n);
  OutputArray<double> qd({n, 3}), qdd({n, 3});
  OutputArray<std::uint8_t> status({n});
  parallel_for(n, thread_count(n, threads), [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    for (size_t s = begin; s < end; ++s) {
      Status st = positions(model, data, row(q, s));
      if (st == Status::ok) st = forward_velocity(model, data, row(stroke_rate, s));
      if (st == Status::ok) st = forward_acceleration(model, data, row(stroke_accel, s));
      put(qd.data + 3 * s, st == Status::ok ? data.qd : Vec3::Constant(NAN));
      put(qdd.data + 3 * s, st == Status::ok ? data.qdd : Vec3::Constant(NAN));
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
nb::dict measure_poses_batch(const Model& model, Samples q, double stroke_min, double stroke_max,
                             double hooke_angle_max, double ball_angle_max, double platform_tilt_max, bool statics,
                             double force_max, unsigned threads) {
  const JointLimits limits{stroke_min, stroke_max, hooke_angle_max, ball_angle_max, platform_tilt_max};
  const size_t n = q.shape(0);
  OutputArray<std::uint8_t> status({n});
  OutputArray<bool> within({n});
  OutputArray<double> stroke({n, 3}), hooke({n, 3}), ball({n, 3}), tilt({n}), sine({n, 3}), det({n}), cond({n});
  OutputArray<double> static_force({n, 3}), gain({n, 3}), payload({n});
  parallel_for(n, thread_count(n, threads), [&](unsigned, size_t begin, size_t end) {
    Data data(model);
    PoseMeasures m;
    for (size_t s = begin; s < end; ++s) {
      const Status st = measure_pose(model, data, row(q, s), limits, statics, force_max, m);
      status.data[s] = static_cast<std::uint8_t>(st);
      if (st != Status::ok) {
        m = PoseMeasures();
        const Vec3 nan = Vec3::Constant(NAN);
        m.diagnostics.hooke_angle = m.diagnostics.ball_angle = m.hooke_sine = m.static_force = m.payload_gain = nan;
        m.diagnostics.platform_tilt = m.jacobian_determinant = m.diagnostics.jacobian_condition = m.payload = NAN;
        data.stroke = nan;
      }
      within.data[s] = m.within_limits;
      put(stroke.data + 3 * s, data.stroke);
      put(hooke.data + 3 * s, m.diagnostics.hooke_angle);
      put(ball.data + 3 * s, m.diagnostics.ball_angle);
      tilt.data[s] = m.diagnostics.platform_tilt;
      put(sine.data + 3 * s, m.hooke_sine);
      det.data[s] = m.jacobian_determinant;
      cond.data[s] = m.diagnostics.jacobian_condition;
      put(static_force.data + 3 * s, m.static_force);
      put(gain.data + 3 * s, m.payload_gain);
      payload.data[s] = m.payload;
    }
  });
  nb::dict out;
  out["status"] = status.array;
  out["within_limits"] = within.array;
  out["stroke"] = stroke.array;
  out["hooke_angle"] = hooke.array;
  out["ball_angle"] = ball.array;
  out["platform_tilt"] = tilt.array;
  out["hooke_sine"] = sine.array;
  out["jacobian_det"] = det.array;
  out["jacobian_cond"] = cond.array;
  out["static_force"] = static_force.array;
  out["payload_gain"] = gain.array;
  out["payload"] = payload.array;
  return out;
}

nb::dict default_limits(const Model& model) {
  const JointLimits limits = JointLimits::defaults(model);
  nb::dict out;
  out["stroke_min"] = limits.stroke_min;
  out["stroke_max"] = limits.stroke_max;
  out["hooke_angle_max"] = limits.hooke_angle_max;
  out["ball_angle_max"] = limits.ball_angle_max;
  out["platform_tilt_max"] = limits.platform_tilt_max;
  out["force_max"] = kDefaultForceMax;
  return out;
}

}  // namespace

void bind_forward_kinematics(nb::module_& m) {
  m.def("forward_kinematics_batch", &forward_kinematics_batch, "model"_a, "strokes"_a, "q0"_a,
        "continuation"_a = false, "tolerance"_a = NewtonOptions().tolerance,
        "max_iterations"_a = NewtonOptions().max_iterations, "threads"_a = 0,
        "Newton forward kinematics of N stroke samples; dict of q (N, 3), residual, iterations, status (N,).");
  m.def("assembly_modes", &assembly_modes_one, "model"_a, "strokes"_a, "min_width"_a = AssemblyModeOptions().min_width,
        "max_boxes"_a = AssemblyModeOptions().max_boxes,
        "Every assembly mode of one stroke sample (shape (1, 3)); dict of q (M, 3), residual, certified, and "
        "the search's boxes, undecided, exhausted.");
  m.def("forward_rates_batch", &forward_rates_batch, "model"_a, "q"_a, "stroke_rate"_a, "stroke_accel"_a,
        "threads"_a = 0, "Platform rates and accelerations of N samples; dict of qd, qdd (N, 3), status (N,).");
  m.def("measure_poses_batch", &measure_poses_batch, "model"_a, "q"_a, "stroke_min"_a, "stroke_max"_a,
        "hooke_angle_max"_a, "ball_angle_max"_a, "platform_tilt_max"_a, "statics"_a, "force_max"_a,
        "threads"_a = 0, "Workspace measures of N poses; dict of arrays with a leading axis of N.");
  m.def("default_limits", &default_limits, "model"_a, "The default joint limits (m, rad) and force_max (N).");
  m.def("describe_status", [](int code) { return std::string(describe(static_cast<Status>(code))); }, "code"_a,
        "One line of English for a status code of the batch functions.");
  m.attr("STATUS_SINGULAR_HOOKE_JOINT") = static_cast<int>(Status::singular_hooke_joint);
}
