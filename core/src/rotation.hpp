// Rot(axis, angle) from the angle's cosine and sine, for positions(), the
// kinds whose bodies turn (a RUS crank) and the assembly search's
// intervals. Internal to the core.
#pragma once

#include <type_traits>

#include "paradyn/types.hpp"

namespace paradyn::detail {

// Whether S encloses a set of values (interval.hpp): its rotation's
// diagonal is then written for tight enclosures.
template <typename S>
struct is_enclosure : std::false_type {};

// Rodrigues, c 1 + s [axis]x + (1 - c) axis axis^T, written in place: a_k
// a_l (1 - c) -+ a_m s off the diagonal. On it, a_k^2 (1 - c) + c, from the
// products the other entries share; for an enclosure a_k^2 + (1 - a_k^2) c,
// with c once, so that an interval's entry is as tight as its product
// allows (exactly 1 along a base axis).
template <typename S>
EIGEN_STRONG_INLINE void rotation(const Vec3& axis, S c, S s, Mat3Of<S>& r) {
  const auto& a = axis.cast<S>();  // axis itself for doubles
  const Vec3Of<S> sin_axis = s * a;
  const Vec3Of<S> cos1_axis = (S(1.0) - c) * a;
  r(0, 1) = cos1_axis(0) * a(1) - sin_axis(2);
  r(1, 0) = cos1_axis(0) * a(1) + sin_axis(2);
  r(0, 2) = cos1_axis(0) * a(2) + sin_axis(1);
  r(2, 0) = cos1_axis(0) * a(2) - sin_axis(1);
  r(1, 2) = cos1_axis(1) * a(2) - sin_axis(0);
  r(2, 1) = cos1_axis(1) * a(2) + sin_axis(0);
  if constexpr (!is_enclosure<S>::value) {
    r.diagonal() = cos1_axis.cwiseProduct(a).array() + c;
  } else {
    for (int k = 0; k < 3; ++k) {
      const S along = a(k) * a(k);
      r(k, k) = along + (S(1.0) - along) * c;
    }
  }
}

}  // namespace paradyn::detail
