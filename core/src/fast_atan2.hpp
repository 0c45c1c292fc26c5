// atan2 for the per-sample path and for packs of samples: about four
// times faster than the C library's, which spends most of the positions
// stage otherwise, and within two units in the last place of it
// (core/tests/test_fast_atan2.cpp). For finite arguments whose larger
// magnitude lies in [2^-1000, 2^1000] (the callers' are of unit scale):
// beyond, |x| + |y| can overflow or the fold test round.
#pragma once

#include <cmath>

#include "paradyn/types.hpp"

namespace paradyn::detail {

// (atan(t) - t) / t^3 for t^2 in [0, tan^2(pi/8)], a polynomial in t^2 of
// degree 10 by Chebyshev interpolation (error 3e-17); highest power first.
// Made by core/tools/atan2_coefficients.py.
inline constexpr double kAtanCoefficients[] = {
    -0.01917688711906226, 0.03923165829558719, -0.0508544973794026,  0.0585814891280221,
    -0.06664511447381948, 0.07692183190826087, -0.09090904578123903, 0.11111111015256361,
    -0.14285714284666542, 0.1999999999999552,  -0.3333333333333333,
};

// m pi / 4 for m = 0..4 as the sum of two doubles, high then low part.
inline constexpr double kQuarterPiHigh[] = {0.0, 0.7853981633974483, 1.5707963267948966, 2.356194490192345,
                                            3.141592653589793};
inline constexpr double kQuarterPiLow[] = {0.0, 3.061616997868383e-17, 6.123233995736766e-17,
                                           9.184850993605148e-17, 1.2246467991473532e-16};

// Entry m of each is m times entry 1, exactly: a pack of indices multiplies (pack.hpp).
static_assert(2 * kQuarterPiHigh[1] == kQuarterPiHigh[2] && 3 * kQuarterPiHigh[1] == kQuarterPiHigh[3] &&
              4 * kQuarterPiHigh[1] == kQuarterPiHigh[4]);
static_assert(2 * kQuarterPiLow[1] == kQuarterPiLow[2] && 3 * kQuarterPiLow[1] == kQuarterPiLow[3] &&
              4 * kQuarterPiLow[1] == kQuarterPiLow[4]);

inline constexpr double kTanPiOver8 = 0.41421356237309503;

// `look_up(table, m)` is table[m] for an index m held as a T (0 to 4).
inline double look_up(const double (&table)[5], double m) { return table[static_cast<int>(m)]; }

// The algorithm, for doubles and for packs of them (pack.hpp), branch free:
// a condition chooses by select().
template <typename T>
inline T polynomial_atan2(T y, T x) {
  using std::abs;
  using std::signbit;
  // atan(small / large) in [0, pi/4], folded to |t| <= tan(pi/8):
  // atan(s) = pi/4 + atan((s - 1) / (s + 1)) above it.
  const T ax = abs(x), ay = abs(y);
  const auto swap = ay > ax;
  const T small = select(swap, ax, ay), large = select(swap, ay, ax);
  const auto fold = small > kTanPiOver8 * large;
  const T numerator = select(fold, T(small - large), small);
  const T denominator = select(fold, T(small + large), select(large > 0.0, large, T(1.0)));  // atan2(0, 0) = 0
  const T t = numerator / denominator;
  const T z = t * t;
  T p = kAtanCoefficients[0];
  for (int k = 1; k < 11; ++k) p = p * z + kAtanCoefficients[k];
  const T r = t + t * z * p;

  // The angle is m pi/4 + sign r: swapping gives pi/2 - angle, a negative x
  // pi - angle, a negative y -angle.
  const auto negative_x = signbit(x);
  T m = select(fold, T(1.0), T(0.0));
  m = select(swap, T(2.0 - m), m);
  m = select(negative_x, T(4.0 - m), m);
  const T sign = select(swap != negative_x, T(-1.0), T(1.0));
  const T angle = look_up(kQuarterPiHigh, m) + (look_up(kQuarterPiLow, m) + sign * r);
  return select(signbit(y), T(-angle), angle);
}

inline double fast_atan2(double y, double x) { return polynomial_atan2(y, x); }

// Another scalar's own atan2 (a derivative's: its value then differs from
// the doubles' in the last places).
template <typename S>
S fast_atan2(const S& y, const S& x) {
  using std::atan2;
  return atan2(y, x);
}

}  // namespace paradyn::detail
