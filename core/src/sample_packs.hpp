// The stages over packs of samples (pack.hpp), for the members of three
// and of six coordinates: compiled once (batch.cpp) for the batch and for
// the workspace measures (workspace.cpp). Internal to the core.
#pragma once

#include <cstddef>

#include "pack.hpp"
#include "paradyn/data.hpp"

namespace paradyn::detail {

using SamplePack = Pack<kPackWidth>;

// Whether the member's samples go in packs: those of k = 3 or 6, compiled for it.
inline bool packs_serve(const Model& model) {
  const int k = model.coordinates();
  return k == 3 || k == 6;
}

// Rows s..s+W-1 of q, qd, qdd (k values each; qd and qdd null: at rest)
// through positions and velocities, and with `last` Stage::dynamics the
// accelerations and the inverse dynamics too. False where one of them would
// not be a regular sample of evaluate() (non-finite input, a failure, a
// singularity, a non-finite force or power): those go one by one.
bool evaluate_pack(const Model& model, DataOf<SamplePack>& data, const double* q, const double* qd,
                   const double* qdd, std::size_t s, Stage last);

}  // namespace paradyn::detail
