#include <cmath>
#include <limits>

#include "paradyn/workspace.hpp"

namespace paradyn {

void static_payload(const Data& data, double force_max, PoseMeasures& out) {
  out.static_force = data.force;  // at rest: the robot's own weight only
  // J^-T (1, 0, 0) is the first row of J^-1.
  out.payload_gain = data.jacobian_inverse.row(0).transpose();
  double capacity = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kActiveLegs; ++i) {
    const double f = out.static_force(i);
    const double gain = out.payload_gain(i);
    if (std::abs(f) > force_max) {
      capacity = 0.0;
      break;
    }
    // f + W gain reaches +force_max (gain > 0) or -force_max (gain < 0).
    if (gain > 0.0) capacity = std::min(capacity, (force_max - f) / gain);
    if (gain < 0.0) capacity = std::min(capacity, (force_max + f) / -gain);
  }
  out.payload = capacity;
}

}  // namespace paradyn
