// Interval arithmetic, just what the assembly-mode search needs. Internal to
// the core (not installed).
//
// Every operation rounds its bounds outwards (one ulp for + - *, whose
// round-to-nearest results are within half an ulp; two ulps for sin and cos,
// which glibc computes to within one ulp), so that the result encloses the
// exact result for all reals in the operands. This makes the exclusion and
// Krawczyk tests of assembly_modes.cpp proofs, not estimates.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/Core>

#include "rotation.hpp"

namespace paradyn::interval {

// Bounds smaller than this in magnitude are rounded out to it: it keeps
// subnormal numbers, a hundred times slower on most processors, out of the
// arithmetic, at no cost to the enclosures (the search's scales are above 1e-16).
inline constexpr double kTiny = 1e-200;

// The next double above x (below, for down()): std::nextafter, inline.
inline double up(double x) {
  if (!(std::abs(x) >= kTiny)) return std::isnan(x) ? x : kTiny;
  if (std::isinf(x)) return x;
  std::int64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits += x > 0.0 ? 1 : -1;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
inline double down(double x) { return -up(-x); }

struct Interval {
  double lo = 0.0;
  double hi = 0.0;

  Interval() = default;
  // A double is an exact real: the core's templated stages lift the model's
  // constants to their scalar, and a constant's products are then enclosed.
  Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor)
  Interval(double lo_, double hi_) : lo(lo_), hi(hi_) {}

  double mid() const { return 0.5 * (lo + hi); }
  double width() const { return hi - lo; }
  double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
  bool contains(double x) const { return lo <= x && x <= hi; }
};

// A point zero: an exact term or factor of the templated stages (a base
// axis's components, a rotation's entries that are zero at every angle).
inline bool is_zero(Interval a) { return a.lo == 0.0 && a.hi == 0.0; }

inline Interval operator+(Interval a, Interval b) {
  if (is_zero(b)) return a;  // exact, as the sum is
  if (is_zero(a)) return b;
  return {down(a.lo + b.lo), up(a.hi + b.hi)};
}
inline Interval operator-(Interval a, Interval b) {
  if (is_zero(b)) return a;
  return {down(a.lo - b.hi), up(a.hi - b.lo)};
}

inline Interval operator-(Interval a) { return {-a.hi, -a.lo}; }

inline Interval operator*(double k, Interval a) {
  if (k == 1.0) return a;  // exact, as the product is
  return k >= 0.0 ? Interval{down(k * a.lo), up(k * a.hi)} : Interval{down(k * a.hi), up(k * a.lo)};
}

inline Interval operator*(Interval a, Interval b) {
  // A point factor (most are: the model's constants) takes two products,
  // and a zero or a one none: the product is exact.
  if (a.lo == a.hi) return is_zero(a) ? Interval() : a.lo * b;
  if (b.lo == b.hi) return is_zero(b) ? Interval() : b.lo * a;
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {down(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
}

inline Interval& operator+=(Interval& a, Interval b) { return a = a + b; }
inline Interval& operator-=(Interval& a, Interval b) { return a = a - b; }
inline Interval& operator*=(Interval& a, Interval b) { return a = a * b; }

// x^2, tighter than x * x: both factors are the same number.
inline Interval sqr(Interval a) {
  const double l = a.lo * a.lo;
  const double h = a.hi * a.hi;
  if (a.lo >= 0.0) return {down(l), up(h)};
  if (a.hi <= 0.0) return {down(h), up(l)};
  return {0.0, up(std::max(l, h))};
}

// cos over [lo, hi]: the endpoint values, widened to 1 if the interval holds
// a multiple of 2 pi and to -1 if it holds an odd multiple of pi.
inline Interval cos(Interval a) {
  const double two_pi = 2.0 * std::acos(-1.0);
  if (a.width() >= two_pi) return {-1.0, 1.0};
  const double c_lo = std::cos(a.lo);
  const double c_hi = std::cos(a.hi);
  Interval r{down(down(std::min(c_lo, c_hi))), up(up(std::max(c_lo, c_hi)))};
  if (std::ceil(a.lo / two_pi) * two_pi <= a.hi) r.hi = 1.0;
  if (std::ceil(a.lo / two_pi - 0.5) * two_pi + 0.5 * two_pi <= a.hi) r.lo = -1.0;
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

// sin over [lo, hi], likewise: maxima at pi/2 + 2 k pi, minima at -pi/2 + 2 k pi.
inline Interval sin(Interval a) {
  const double two_pi = 2.0 * std::acos(-1.0);
  if (a.width() >= two_pi) return {-1.0, 1.0};
  const double s_lo = std::sin(a.lo);
  const double s_hi = std::sin(a.hi);
  Interval r{down(down(std::min(s_lo, s_hi))), up(up(std::max(s_lo, s_hi)))};
  if (std::ceil(a.lo / two_pi - 0.25) * two_pi + 0.25 * two_pi <= a.hi) r.hi = 1.0;
  if (std::ceil(a.lo / two_pi + 0.25) * two_pi - 0.25 * two_pi <= a.hi) r.lo = -1.0;
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

}  // namespace paradyn::interval

// An interval encloses its values (rotation.hpp writes its diagonal for it).
template <>
struct paradyn::detail::is_enclosure<paradyn::interval::Interval> : std::true_type {};

// Intervals as an Eigen scalar, for the stages templated on theirs: no
// vectorisation, and only the arithmetic above.
template <>
struct Eigen::NumTraits<paradyn::interval::Interval> : Eigen::GenericNumTraits<paradyn::interval::Interval> {
  using Real = paradyn::interval::Interval;
  using NonInteger = Real;
  using Literal = Real;
  using Nested = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8,
  };
};
