// The batch: a block of samples through the stages into named outputs, the
// C++ API behind Robot.evaluate and Robot.run. It decides, per status, what
// a sample's outputs are: computed, or NaN for what was not computed (never
// another sample's values). Allocation-free per sample; one Batch per thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "paradyn/algorithms.hpp"
#include "paradyn/diagnostics.hpp"
#include "paradyn/limits.hpp"
#include "paradyn/newton_euler.hpp"

namespace paradyn {

// The axes of an output after the sample axis: the legs (n), the
// coordinates (k), 3 (xyz, or a leg's three joints), or the inertial
// parameters (p, Model::parameter_names).
enum class OutputAxis : std::uint8_t { leg, coordinate, three, parameter };

// What an output needs computed beyond the inverse model. The reactions'
// and the regressor's outputs are computed only when asked for by name;
// the legs' bodies' orientations once a sample for the outputs that read them.
enum class OutputNeeds : std::uint8_t { nothing, diagnostics, reactions, virtual_rates, regressor, orientations };

// The robots an output exists for.
enum class OutputFor : std::uint8_t { every_robot, paper_robot, friction };

// The two methods of the inverse dynamics: virtual powers, and Newton-Euler
// with every joint reaction.
enum class Method : std::uint8_t { virtual_powers, newton_euler };
inline constexpr Method kMethods[] = {Method::virtual_powers, Method::newton_euler};
const char* method_name(Method method);  // "virtual_powers", "newton_euler"
// The method of a name; throws std::invalid_argument naming the choices.
Method method_named(const std::string& name);

// One evaluated sample, as an output reads it.
struct SampleView {
  const Model& model;
  const Data& data;
  const Diagnostics& diagnostics;
  const Reactions& reactions;
  const std::array<LegOrientations, kMaxLegs>& orientations;
};

// The field of Data that an output is a copy of. A batch writes these
// outputs from a pack of samples too (src/pack.hpp): they are what the
// stages up to the inverse dynamics compute.
enum class DataField : std::uint8_t {
  stroke, phi10, phi21, stroke_rate, jacobian, jacobian_condition, leg_condition, stroke_accel,
  generalized_force, force, friction, power
};

// How an output writes one sample's values in C order: a copy of a field of
// Data, or a function of the sample.
struct OutputWriter {
  OutputWriter(DataField copied) : field(copied) {}
  template <typename Function>  // a lambda, to void (*)(const SampleView&, double*)
  OutputWriter(Function function) : function(function) {}

  std::optional<DataField> field;
  void (*function)(const SampleView&, double*) = nullptr;
};

// One named output: its axes, unit and meaning, the stage that computes
// it, how it is written, what else it needs, the robots it exists for (the
// paper's, those with friction).
struct Output {
  const char* name;
  std::vector<OutputAxis> axes;
  const char* unit;
  const char* meaning;
  Stage stage;
  OutputWriter write;
  OutputNeeds needs = OutputNeeds::nothing;
  OutputFor robots = OutputFor::every_robot;

  std::vector<std::size_t> shape(const Model& model) const;
  std::size_t size(const Model& model) const;
  bool available(const Model& model) const;
  // Computed when no names are asked for: with Newton-Euler, all but the
  // regressor; else neither it nor the reactions.
  bool by_default(Method method) const;
};

// Every output, in the order of results.csv.
const std::vector<Output>& outputs();
const Output* find_output(const std::string& name);


// The outputs `names` asks for (null: all of the method's), in table order;
// throws std::invalid_argument naming one unknown for the method or robot.
std::vector<const Output*> select_outputs(const Model& model, Method method, const std::vector<std::string>* names);

// Where an output's values go: sample s at data + s * size.
struct BatchColumn {
  const Output* output = nullptr;
  double* data = nullptr;
  std::size_t size = 0;
  std::size_t first_not_finite = std::numeric_limits<std::size_t>::max();  // of a regular sample
};

// A sample that could not be evaluated, or a singular one with `check`.
struct SampleFailure {
  std::size_t index = std::numeric_limits<std::size_t>::max();
  int leg = -1;
  Status status = Status::ok;
  double measure = std::numeric_limits<double>::quiet_NaN();  // of a singular sample
};

struct BatchOptions {
  bool check = true;               // a singular sample fails; false: it is kept, with its measure
  const Limits* limits = nullptr;  // checked at every sample when set
};

// The stages over packs of samples (batch.cpp).
struct SamplePacks;

class Batch {
 public:
  Batch(const Model& model, std::vector<BatchColumn> columns, BatchOptions options);
  ~Batch();
  Batch(Batch&&) noexcept;

  // Samples [begin, end) of q, qd, qdd (row-major, k values each) into the
  // columns; `violated`, if given, gets a flag per sample (with limits).
  // Stops at the first sample that fails and returns false. When every
  // column copies a field of Data (OutputWriter::field), samples go through
  // the stages in packs (src/pack.hpp), their limits checked lane by lane;
  // a pack where one of them fails or is singular goes again one by one.
  bool run(const double* q, const double* qd, const double* qdd, std::size_t begin, std::size_t end,
           bool* violated = nullptr);

  // One sample into Data; returns its status (singular statuses too) and
  // records a failure as run() does. Then write() gives its outputs.
  Status evaluate(VectorRef q, VectorRef qd, VectorRef qdd, std::size_t index = 0);
  // Whether the last sample evaluated alone was kept (ok, or singular
  // without check): of evaluate(), or of run() one by one; a pack leaves it.
  bool kept() const { return kept_; }
  // An output's values of that sample: NaN where its stage was not reached.
  void write(const Output& output, double* out) const;

  const SampleFailure& failure() const { return failure_; }
  // Forget the failure recorded, to evaluate a new block (or sample) with this Batch.
  void clear_failure() { failure_ = SampleFailure{}; }
  const LimitReport& limit_report() const { return limit_report_; }
  const std::vector<BatchColumn>& columns() const { return columns_; }
  const Data& data() const { return data_; }

 private:
  const Model& model_;
  std::vector<BatchColumn> columns_;
  BatchOptions options_;
  bool reactions_ = false, diagnostics_ = false, virtual_rates_ = false, orientations_ = false;
  Data data_;
  Diagnostics diagnostics_values_;
  Reactions reactions_values_;
  std::array<LegOrientations, kMaxLegs> orientations_values_;
  LimitValues limit_values_;
  LimitReport limit_report_;
  SampleFailure failure_;
  bool kept_ = false;
  bool singular_ = false;
  std::unique_ptr<SamplePacks> packs_;  // null: one sample at a time

  // The limits and the columns' values of sample s, evaluated in data_.
  void finish_sample(std::size_t s, bool* violated);
};

// What a batch of samples found: the first failure (status ok: none), the
// limits' report, and the first sample of a regular pose whose values of
// column c were not all finite (max: none).
struct BatchResult {
  SampleFailure failure;
  LimitReport limits;
  std::vector<std::size_t> first_not_finite;
};

// n samples of q, qd, qdd (row-major, k values each) into the columns, split
// over `threads` threads (0: all cores, parallel.hpp), one Batch each; stops
// handing out samples after a failure. `violated`: a flag per sample, with
// limits.
BatchResult run_batch(const Model& model, const std::vector<BatchColumn>& columns, BatchOptions options,
                      const double* q, const double* qd, const double* qdd, std::size_t n, unsigned threads,
                      bool* violated = nullptr);

}  // namespace paradyn
