// The workspace: the poses reachable within the joint limits, and how good
// each pose is (the singularity measure, the static payload).
#pragma once

#include <cstddef>
#include <memory>

#include "paradyn/data.hpp"
#include "paradyn/diagnostics.hpp"
#include "paradyn/limits.hpp"
#include "paradyn/model.hpp"

namespace paradyn {

struct PoseMeasures {
  Diagnostics diagnostics;            // the singularity measure, joint angles, tilt
  double jacobian_determinant = 0.0;  // det J; its sign tells the side of the singular locus
  bool singular = false;              // the singularity measure above the model's singularity_condition
  bool within_limits = false;         // not singular and within every limit (force_max with statics only)
  // With statics only (else NaN):
  VecX static_force;   // N, actuator forces that hold the robot at rest at q
  VecX payload_gain;   // N/N, actuator forces per newton of downward force at G
  double payload = 0.0;  // N, largest downward force at G held within force_max
};

// Static payload, statics f = J^-T grad V (virtual power at rest, eq. 20 with
// no motion): a downward force W at G adds W z_G(q) to the potential, so the
// actuator forces are f = static_force + W payload_gain with payload_gain =
// J^-T grad z_G, exactly linear in W. The capacity is the largest W such
// that every load in [0, W] keeps |f_i| <= force_max; 0 when the robot cannot
// even hold itself. After evaluate(q, 0, 0); fills the statics of `out`.
void static_payload(const Model& model, const Data& data, double force_max, PoseMeasures& out);

// Everything a workspace map shows for one pose: positions() and
// velocities() at rest, diagnostics(), the limits and, with `statics`, the
// inverse dynamics at rest and static_payload(). A singular pose is measured
// too (outside the workspace). Returns the Status of a pose that cannot be
// evaluated (the measures are then incomplete), else ok.
Status measure_pose(const Model& model, Data& data, VectorRef q, const Limits& limits, bool statics,
                    PoseMeasures& out);

// measure_pose() of many poses, several at once: the rows of q (k values
// each) go through the stages in packs of samples (src/pack.hpp) for the
// members of three and of six coordinates, and one by one otherwise or
// where a pack holds a pose that is not regular (one the legs cannot take,
// a singular one, a non-finite force). Each pose's measures equal
// measure_pose()'s to round-off. Make one per thread; it allocates nothing
// per pose.
class PoseBatch {
 public:
  PoseBatch(const Model& model, const Limits& limits, bool statics);
  ~PoseBatch();
  PoseBatch(const PoseBatch&) = delete;
  PoseBatch& operator=(const PoseBatch&) = delete;

  // Pose s of the rows q, of which those before `end` may be measured with
  // it: measure_pose()'s status, its measures in measures() and its strokes
  // in data().stroke (with statics, its forces in data().force). Take the
  // poses of one q in order: each pack is measured once, at its first pose.
  Status measure(const double* q, std::size_t s, std::size_t end);
  const Data& data() const { return data_; }
  const PoseMeasures& measures() const { return measures_; }

 private:
  struct Packs;
  const Model& model_;
  const Limits limits_;
  const bool statics_;
  Data data_;
  PoseMeasures measures_;
  std::unique_ptr<Packs> packs_;  // null: one pose at a time
};

}  // namespace paradyn
