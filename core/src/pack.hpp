// A pack of W samples' values of one quantity, one per lane of a vector
// register: the scalar that runs the stages (positions.hpp and the others)
// over W samples at once, structure of arrays. Its arithmetic is the
// compiler's vector extension, lane by lane the doubles' operations. The
// functions the stages call have vector forms: sqrt the instruction, atan2
// the doubles' polynomial (fast_atan2.hpp), cos and sin polynomials of
// their own, within two units in the last place of the C library's.
//
// A comparison gives a Mask, lane by lane. A stage tests a condition to
// leave its normal path (`if (!(length > degenerate)) return ...`): on a
// pack the test is taken when it holds in some lane, so a pack leaves
// whenever one of its samples would, and the caller evaluates those
// samples one by one. A value chosen by a condition takes select(), lane
// by lane. Internal to the core.
#pragma once

#include <cmath>
#include <limits>

#include <immintrin.h>

#include "fast_atan2.hpp"
#include "paradyn/types.hpp"

namespace paradyn {

// The vector types of W doubles and of W lane masks (GCC and Clang's
// vector extension, which takes no size that depends on a template).
template <int W>
struct VectorOf;
#define PARADYN_VECTOR_OF(W)                                             \
  template <>                                                            \
  struct VectorOf<W> {                                                   \
    typedef double Lanes __attribute__((vector_size(8 * W)));            \
    typedef long Mask __attribute__((vector_size(8 * W)));               \
  };
PARADYN_VECTOR_OF(2)
PARADYN_VECTOR_OF(4)
PARADYN_VECTOR_OF(8)
#undef PARADYN_VECTOR_OF

// The batch's packs (batch.cpp): the doubles of an AVX register (4), or of
// an SSE2 register (2) in the baseline build. AVX-512 builds take 4 too: GCC
// stops inlining Eigen's fixed-size loops over 8-wide packs, which then
// took 1.6 times as long per sample (docs/performance.md).
inline constexpr int kPackWidth =
#if defined(__AVX__)
    4;
#else
    2;
#endif

template <int W>
struct Mask {
  using Lanes = typename VectorOf<W>::Mask;
  Lanes v;

  explicit operator bool() const {  // in some lane: a lane's mask is all ones or all zeros
#if defined(__AVX__)
    if constexpr (W == 4) return _mm256_movemask_pd(__m256d(v)) != 0;
#endif
    if constexpr (W == 2) return _mm_movemask_pd(__m128d(v)) != 0;
    for (int l = 0; l < W; ++l)
      if (v[l]) return true;
    return false;
  }
  friend Mask operator!(Mask a) { return {~a.v}; }
  friend Mask operator||(Mask a, Mask b) { return {a.v | b.v}; }
  friend Mask operator&&(Mask a, Mask b) { return {a.v & b.v}; }
  friend Mask operator!=(Mask a, Mask b) { return {a.v ^ b.v}; }
};

template <int W>
struct Pack {
  using Lanes = typename VectorOf<W>::Lanes;
  static constexpr int kWidth = W;
  Lanes v;

  Pack() = default;
  Pack(double x) : v(Lanes{} + x) {}  // every lane x; implicit, as a double's literal
  explicit Pack(Lanes lanes) : v(lanes) {}

  double operator[](int lane) const { return v[lane]; }
  void set(int lane, double x) { v[lane] = x; }

  Pack& operator+=(Pack b) { v += b.v; return *this; }
  Pack& operator-=(Pack b) { v -= b.v; return *this; }
  Pack& operator*=(Pack b) { v *= b.v; return *this; }
  Pack& operator/=(Pack b) { v /= b.v; return *this; }
  friend Pack operator-(Pack a) { return Pack(-a.v); }
  friend Pack operator+(Pack a, Pack b) { return Pack(a.v + b.v); }
  friend Pack operator-(Pack a, Pack b) { return Pack(a.v - b.v); }
  friend Pack operator*(Pack a, Pack b) { return Pack(a.v * b.v); }
  friend Pack operator/(Pack a, Pack b) { return Pack(a.v / b.v); }
  friend Mask<W> operator<(Pack a, Pack b) { return {a.v < b.v}; }
  friend Mask<W> operator<=(Pack a, Pack b) { return {a.v <= b.v}; }
  friend Mask<W> operator>(Pack a, Pack b) { return {a.v > b.v}; }
  friend Mask<W> operator>=(Pack a, Pack b) { return {a.v >= b.v}; }
  friend Mask<W> operator==(Pack a, Pack b) { return {a.v == b.v}; }

  // The lanes where `m` holds take a, the others b.
  friend Pack select(Mask<W> m, Pack a, Pack b) { return Pack(m.v ? a.v : b.v); }

  friend Pack sqrt(Pack a) {  // the instruction where there is one, correctly rounded as std::sqrt
#if defined(__AVX__)
    if constexpr (W == 4) return Pack(_mm256_sqrt_pd(a.v));
#endif
    if constexpr (W == 2) return Pack(_mm_sqrt_pd(a.v));
    return lane_by_lane(a, [](double x) { return std::sqrt(x); });
  }
  friend Pack abs(Pack a) { return Pack(a.v < 0.0 ? -a.v : a.v); }
  friend Pack cos(Pack a) { return sine_or_cosine(a, 1); }
  friend Pack sin(Pack a) { return sine_or_cosine(a, 0); }
  friend Pack atan2(Pack y, Pack x) { return detail::polynomial_atan2(y, x); }
  friend Mask<W> isfinite(Pack a) { return abs(a) <= Pack(std::numeric_limits<double>::max()); }
  friend Mask<W> signbit(Pack a) { return {reinterpret_cast<MaskLanes>(a.v) < 0}; }
  // table[m] in each lane, for m = 0 to 4, of fast_atan2.hpp's tables: m table[1].
  friend Pack look_up(const double (&table)[5], Pack m) { return m * table[1]; }

 private:
  using MaskLanes = typename VectorOf<W>::Mask;

  // sin(a) (quarter_turns 0) or cos(a) = sin(a + pi/2) (quarter_turns 1): a
  // reduced to r = a - n pi/2 in [-pi/4, pi/4] (pi/2 in three parts,
  // exact products for |n| < 2^20), then sin(r) = r + r^3 S(r^2) or
  // cos(r) = 1 - r^2/2 + r^4 C(r^2), chosen and signed by the quarter turns
  // n + quarter_turns modulo 4. Within two units in the last place of the C
  // library's (core/tests/test_pack.cpp); a pack with a lane beyond 1e5 in
  // magnitude, or not finite, takes the C library's lane by lane.
  static Pack sine_or_cosine(Pack a, long quarter_turns) {
    if (!(abs(a) <= Pack(1e5))) {
      return lane_by_lane(a, [quarter_turns](double x) { return quarter_turns ? std::cos(x) : std::sin(x); });
    }
    // Made by core/tools/sincos_coefficients.py: highest power first.
    constexpr double kSine[] = {1.5918129294866608e-10, -2.5051131845003624e-08, 2.755731610255244e-06,
                                -0.00019841269836758574, 0.008333333333330948, -0.16666666666666666};
    constexpr double kCosine[] = {-1.1382632425521717e-11, 2.08761462684032e-09, -2.7557317271729793e-07,
                                  2.480158729876569e-05, -0.0013888888888887398, 0.041666666666666664};
    constexpr double kTwoOverPi = 0.6366197723675814, kHalfPi1 = 1.5707963267341256,
                     kHalfPi2 = 6.077100506303966e-11, kHalfPi3 = 2.0222662487959506e-21;
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: x + it rounds x to an integer
    const Lanes shifted = a.v * kTwoOverPi + kRound;
    const Lanes n = shifted - kRound;
    const Lanes r = ((a.v - n * kHalfPi1) - n * kHalfPi2) - n * kHalfPi3;
    const Lanes z = r * r;
    Lanes sine = Lanes{} + kSine[0], cosine = Lanes{} + kCosine[0];
    for (int k = 1; k < 6; ++k) {
      sine = sine * z + kSine[k];
      cosine = cosine * z + kCosine[k];
    }
    sine = r + r * z * sine;
    cosine = (1.0 - 0.5 * z) + z * z * cosine;
    // The low bits of `shifted` are n's (two's complement, as 2^51 + n).
    const MaskLanes turns = reinterpret_cast<MaskLanes>(shifted) + quarter_turns;
    const Lanes value = (turns & 1) ? cosine : sine;
    return Pack((turns & 2) ? -value : value);
  }

  template <typename F>
  static Pack lane_by_lane(Pack a, F f) {
    Pack out;
    for (int l = 0; l < W; ++l) out.v[l] = f(a.v[l]);
    return out;
  }
};

// sign(rate), 0 at rest, lane by lane (friction.hpp).
template <int W>
Pack<W> friction_sign(const Pack<W>& rate) {
  return select(rate > 0.0, Pack<W>(1.0), select(rate < 0.0, Pack<W>(-1.0), Pack<W>(0.0)));
}

// Lane l of a matrix of packs, into the doubles' matrix of the same size.
template <typename Packs, typename Doubles>
void take_lane(const Packs& packs, int l, Doubles& doubles) {
  for (Eigen::Index c = 0; c < doubles.cols(); ++c)
    for (Eigen::Index r = 0; r < doubles.rows(); ++r) doubles(r, c) = packs(r, c)[l];
}

}  // namespace paradyn

namespace Eigen {

template <int W>
struct NumTraits<paradyn::Pack<W>> : GenericNumTraits<double> {
  using Real = paradyn::Pack<W>;
  using NonInteger = paradyn::Pack<W>;
  using Nested = paradyn::Pack<W>;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 1,
         MulCost = 1 };
};

// A pack and the model's doubles mix, as a double and a double.
template <int W, typename BinaryOp>
struct ScalarBinaryOpTraits<paradyn::Pack<W>, double, BinaryOp> {
  using ReturnType = paradyn::Pack<W>;
};
template <int W, typename BinaryOp>
struct ScalarBinaryOpTraits<double, paradyn::Pack<W>, BinaryOp> {
  using ReturnType = paradyn::Pack<W>;
};

}  // namespace Eigen
