
#include "paradyn/algorithms.hpp"

namespace paradyn {

void virtual_velocities(const Model& /*model*/, Data& data) {
  // eq. (16): a unit rate of actuator j and none of the others moves the
  // platform at column j of J^-1; every leg's joint rates follow from it
  // through the same velocity relations as the real motion.
  data.jacobian_inverse = data.jacobian.inverse();
  for (int c = 0; c < kLegs; ++c) data.virtual_rates[c] = data.rate_map[c] * data.jacobian_inverse;
}

}  // namespace paradyn
