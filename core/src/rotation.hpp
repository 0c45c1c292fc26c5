// Rot(axis, angle) from the angle's cosine and sine, for positions() and the
// kinds whose bodies turn (a RUS crank). Internal to the core.
#pragma once

#include "paradyn/types.hpp"

namespace paradyn::detail {

// Rodrigues: c 1 + s [axis]x + (1 - c) axis axis^T, written in place.
inline void rotation(const Vec3& axis, double c, double s, Mat3& r) {
  const Vec3 sin_axis = s * axis;
  const Vec3 cos1_axis = (1.0 - c) * axis;
  r(0, 1) = cos1_axis(0) * axis(1) - sin_axis(2);
  r(1, 0) = cos1_axis(0) * axis(1) + sin_axis(2);
  r(0, 2) = cos1_axis(0) * axis(2) + sin_axis(1);
  r(2, 0) = cos1_axis(0) * axis(2) - sin_axis(1);
  r(1, 2) = cos1_axis(1) * axis(2) - sin_axis(0);
  r(2, 1) = cos1_axis(1) * axis(2) + sin_axis(0);
  r.diagonal() = cos1_axis.cwiseProduct(axis).array() + c;
}

}  // namespace paradyn::detail
