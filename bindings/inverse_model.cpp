// Python bindings of the inverse model: the core's batch (batch.hpp) over
// threads into numpy arrays, the single sample behind Robot.evaluate_one,
// and the table of named outputs. No math here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include "batch.hpp"
#include "output_buffers.hpp"
#include "paradyn/paradyn.hpp"

namespace nb = nanobind;
using namespace nb::literals;
using namespace paradyn;

namespace {

using bindings::Samples;

std::string leg_name(const Model& model, int leg) { return leg >= 0 ? model.leg(leg).name : std::string(); }

// The core checks its forces and powers; an output that overflowed elsewhere
// (a Newton-Euler residual, an energy) fails the sample too.
std::string not_finite(const char* name) { return std::string(name) + " not finite (inputs or parameters too large)"; }

// (index, leg, status, reason, measure) of a failure, as Python reads it.
nb::tuple failure_tuple(const Model& model, size_t index, int leg, Status status, double measure) {
  return nb::make_tuple(index, leg_name(model, leg), std::string(status_name(status)), std::string(describe(status)),
                        std::isnan(measure) ? nb::none() : nb::cast(measure));
}

// Evaluates every sample, split over `threads` threads (0: all cores), into
// the named outputs (None: all of the method's). Returns (arrays, failure,
// limits): failure (index, leg, status, reason, measure) of the first failing sample
// or None (the arrays then hold stale values, from reused buffers, where
// samples were not evaluated); with `limits`, the LimitReport and the
// arrays' "limit_violated" (a bool per sample). With check false a singular
// sample is evaluated, its values possibly huge or not finite, its
// singularity measure in jacobian_cond and leg_cond.
nb::tuple evaluate_batch(const Model& model, Samples q, Samples qd, Samples qdd, const std::string& method,
                         unsigned threads, std::optional<std::vector<std::string>> names, bool check,
                         std::optional<Limits> limits) {
  const size_t n = q.shape(0);
  const size_t k = static_cast<size_t>(model.coordinates());
  bindings::require_samples("q", q, k);
  bindings::require_samples("qd", qd, k, n);
  bindings::require_samples("qdd", qdd, k, n);
  const Method chosen = method_named(method);
  if (limits) validate(*limits);
  std::vector<BatchColumn> columns;
  nb::dict result;
  for (const Output* o : select_outputs(model, chosen, names ? &*names : nullptr)) {
    std::vector<size_t> shape{n};
    const std::vector<size_t> axes = o->shape(model);
    shape.insert(shape.end(), axes.begin(), axes.end());
    const bindings::OutputArray<double> output(shape);
    result[o->name] = output.array;
    columns.push_back({o, output.data, o->size(model)});
  }
  bool* violated = nullptr;
  if (limits) {
    const bindings::OutputArray<bool> flags({n});
    result["limit_violated"] = flags.array;
    violated = flags.data;
  }

  BatchResult found;
  {
    nb::gil_scoped_release release;
    found = run_batch(model, columns, BatchOptions{check, limits ? &*limits : nullptr}, q.data(), qd.data(),
                      qdd.data(), n, threads, violated);
  }
  const nb::object report = limits ? nb::cast(found.limits) : nb::none();
  const SampleFailure& f = found.failure;
  if (f.status != Status::ok) return nb::make_tuple(result, failure_tuple(model, f.index, f.leg, f.status, f.measure), report);
  for (size_t c = 0; c < columns.size(); ++c) {
    if (found.first_not_finite[c] != SIZE_MAX) {
      return nb::make_tuple(result,
                            nb::make_tuple(found.first_not_finite[c], std::string(), std::string("non_finite_result"),
                                           not_finite(columns[c].output->name), nb::none()),
                            report);
    }
  }
  return nb::make_tuple(result, nb::none(), report);
}

// Where each key of one sample's values lies: t, q, qd, qdd and the outputs
// of a method, as the batch's keys without the sample axis.
struct SampleLayout {
  struct Entry {
    const char* name;
    std::vector<size_t> shape;
    const Output* output;  // null for t, q, qd, qdd
    size_t offset;
    size_t size;
  };

  SampleLayout(const Model& model, Method method) {
    const size_t k = static_cast<size_t>(model.coordinates());
    entries = {{"t", {}, nullptr, 0, 1}, {"q", {k}, nullptr, 1, k}, {"qd", {k}, nullptr, 1 + k, k},
               {"qdd", {k}, nullptr, 1 + 2 * k, k}};
    size = 1 + 3 * k;
    for (const Output* o : select_outputs(model, method, nullptr)) {
      entries.push_back({o->name, o->shape(model), o, size, o->size(model)});
      size += o->size(model);
    }
  }

  std::vector<Entry> entries;
  size_t size = 0;
};

// One sample's values, read like a dict of the batch's keys. Its values are
// written once, flat; an array is made only when it is read, then kept:
// making them all would cost more than evaluating the sample.
class OneSample {
 public:
  OneSample(std::shared_ptr<const SampleLayout> layout)
      : layout_(std::move(layout)), values_(layout_->size), cache_(layout_->entries.size()) {}

  double* values() { return values_.data(); }
  const SampleLayout& layout() const { return *layout_; }

  nb::object get(const std::string& name) {
    const auto& entries = layout_->entries;
    const auto found = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return name == e.name; });
    if (found == entries.end()) throw nb::key_error(name.c_str());
    nb::object& cached = cache_[static_cast<size_t>(found - entries.begin())];
    if (!cached.is_valid()) cached = make(*found);
    return cached;
  }

  size_t size() const { return layout_->entries.size(); }

  nb::object iter() const {
    std::vector<const char*> names;
    for (const auto& e : layout_->entries) names.push_back(e.name);
    return nb::iter(nb::cast(names));
  }

 private:
  nb::object make(const SampleLayout::Entry& e) const {
    // Scalars as numpy.float64, as a batch's arrays give them. Released, not
    // owned: nothing to destroy after the interpreter has gone.
    static const nb::handle float64 = nb::object(nb::module_::import_("numpy").attr("float64")).release();
    if (e.shape.empty()) return float64(values_[e.offset]);
    double* values = new double[e.size];
    nb::capsule owner(values, [](void* p) noexcept { delete[] static_cast<double*>(p); });
    std::memcpy(values, &values_[e.offset], e.size * sizeof(double));
    return nb::cast(nb::ndarray<nb::numpy, double>(values, e.shape.size(), e.shape.data(), owner));
  }

  std::shared_ptr<const SampleLayout> layout_;
  std::vector<double> values_;
  std::vector<nb::object> cache_;
};

// The single sample behind Robot.evaluate_one: a Batch per method and check,
// made on first use and kept with its layout, so that a call allocates only
// its sample's values. Called with the GIL held, one call at a time.
class SampleEvaluator {
 public:
  using Vector = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

  explicit SampleEvaluator(const Model& model) : model_(model) {}

  // (OneSample, None), or (None, (leg, status, reason, measure)) when the sample fails.
  nb::tuple evaluate(Vector q_in, Vector qd_in, Vector qdd_in, bool newton, bool check) {
    const Eigen::Index k = model_.coordinates();
    for (const Vector* v : {&q_in, &qd_in, &qdd_in}) {
      if (static_cast<Eigen::Index>(v->shape(0)) != k) {
        throw std::invalid_argument("expected " + std::to_string(k) + " values per sample");
      }
    }
    const Eigen::Map<const Eigen::VectorXd> q(q_in.data(), k), qd(qd_in.data(), k), qdd(qdd_in.data(), k);
    Batch& batch = batch_for(newton, check);
    batch.clear_failure();
    const Status status = batch.evaluate(q, qd, qdd);
    if (!batch.kept()) {
      const SampleFailure& f = batch.failure();
      return nb::make_tuple(nb::none(), nb::make_tuple(leg_name(model_, f.leg), std::string(status_name(status)),
                                                       std::string(describe(status)),
                                                       std::isnan(f.measure) ? nb::none() : nb::cast(f.measure)));
    }
    // A singular sample kept has no reactions: its keys are the virtual powers'.
    const bool singular = status != Status::ok;
    auto* one = new OneSample(layout_for(newton && !singular));
    nb::object owner = nb::cast(one, nb::rv_policy::take_ownership);
    const Data& data = batch.data();
    double* values = one->values();
    values[0] = 0.0;  // t
    Eigen::Map<Eigen::VectorXd>(values + 1, k) = data.q;
    Eigen::Map<Eigen::VectorXd>(values + 1 + k, k) = data.qd;
    Eigen::Map<Eigen::VectorXd>(values + 1 + 2 * k, k) = data.qdd;
    for (const auto& e : one->layout().entries) {
      if (!e.output) continue;
      double* out = values + e.offset;
      batch.write(*e.output, out);
      if (!singular && !std::all_of(out, out + e.size, [](double x) { return std::isfinite(x); })) {
        return nb::make_tuple(nb::none(), nb::make_tuple(std::string(), std::string("non_finite_result"),
                                                         not_finite(e.output->name), nb::none()));
      }
    }
    return nb::make_tuple(owner, nb::none());
  }

 private:
  // The Batch computes the method's outputs, those of its layout.
  Batch& batch_for(bool newton, bool check) {
    std::unique_ptr<Batch>& batch = batches_[2 * newton + check];
    if (!batch) {
      std::vector<BatchColumn> every;
      for (const auto& e : layout_for(newton)->entries) {
        if (e.output) every.push_back({e.output, nullptr, e.size});
      }
      batch = std::make_unique<Batch>(model_, std::move(every), BatchOptions{check, nullptr});
    }
    return *batch;
  }

  const std::shared_ptr<const SampleLayout>& layout_for(bool newton) {
    std::shared_ptr<const SampleLayout>& layout = layouts_[newton];
    if (!layout) layout = std::make_shared<const SampleLayout>(model_, newton ? Method::newton_euler : Method::virtual_powers);
    return layout;
  }

  const Model& model_;
  std::unique_ptr<Batch> batches_[4];
  std::shared_ptr<const SampleLayout> layouts_[2];
};

const char* axis_name(OutputAxis axis) {
  switch (axis) {
    case OutputAxis::leg: return "leg";
    case OutputAxis::coordinate: return "coordinate";
    case OutputAxis::three: return "3";
    case OutputAxis::parameter: return "parameter";
  }
  return "";
}

const char* needs_name(OutputNeeds needs) {
  switch (needs) {
    case OutputNeeds::nothing:
    case OutputNeeds::virtual_rates:
    case OutputNeeds::orientations: return "";
    case OutputNeeds::diagnostics: return "diagnostics";
    case OutputNeeds::reactions: return "reactions";
    case OutputNeeds::regressor: return "regressor";
  }
  return "";
}

const char* robots_name(OutputFor robots) {
  switch (robots) {
    case OutputFor::every_robot: return "";
    case OutputFor::paper_robot: return "the paper's robot";
    case OutputFor::friction: return "a robot with friction";
  }
  return "";
}

// The output table for Python: name -> (axes, unit, meaning, needs, the robots it is for; "": every one).
nb::dict output_table() {
  nb::dict out;
  for (const Output& o : outputs()) {
    std::vector<std::string> axes;
    for (OutputAxis a : o.axes) axes.push_back(axis_name(a));
    out[o.name] = nb::make_tuple(axes, std::string(o.unit), std::string(o.meaning), std::string(needs_name(o.needs)),
                                 std::string(robots_name(o.robots)));
  }
  return out;
}

}  // namespace

void bind_inverse_model(nb::module_& m) {
  nb::class_<OneSample>(m, "OneSample", "One evaluated sample: its outputs by name, each array made when first read.")
      .def("__getitem__", &OneSample::get)
      .def("__len__", &OneSample::size)
      .def("__iter__", &OneSample::iter);
  nb::class_<SampleEvaluator>(m, "SampleEvaluator", "One sample at a time on a model, its workspace kept between calls.")
      .def(nb::init<const Model&>(), "model"_a, nb::keep_alive<1, 2>())
      .def("evaluate", &SampleEvaluator::evaluate, "q"_a.noconvert(), "qd"_a.noconvert(), "qdd"_a.noconvert(),
           "newton_euler"_a = false, "check"_a = true,
           "Evaluate one sample (float64 arrays of k values, no conversion); returns (OneSample, None), or (None, "
           "(leg, status, reason, measure)) when it fails.");
  m.def("evaluate_batch", &evaluate_batch, "model"_a, "q"_a, "qd"_a, "qdd"_a, "method"_a = "virtual_powers",
        "threads"_a = 0, "outputs"_a = nb::none(), "check"_a = true, "limits"_a = nb::none(),
        "Evaluate N samples over `threads` threads (0: all cores) into the named outputs (None: all); returns "
        "(dict of arrays with a leading sample axis, failure as (index, leg, status, reason, measure) or None, "
        "LimitReport or None).");
  std::vector<std::string> methods;
  for (Method method : kMethods) methods.push_back(method_name(method));
  m.attr("METHODS") = nb::tuple(nb::cast(methods));
  m.def("output_table", &output_table,
        "Every output: name -> (axes after the sample axis, unit, meaning, what it needs, paper's robot only).");
}
