// A pack of W samples' values of one quantity, one per lane of a vector
// register: the scalar that runs the stages (positions.hpp and the others)
// over W samples at once, structure of arrays. Its arithmetic is the
// compiler's vector extension, lane by lane the doubles' operations; the
// functions the stages call that have no vector form here (cos, sin, atan2)
// run the doubles' lane by lane, so that every lane is the doubles' sample.
//
// A comparison gives a Mask, lane by lane. A stage tests a condition to
// leave its normal path (`if (!(length > degenerate)) return ...`): on a
// pack the test is taken when it holds in some lane, so a pack leaves
// whenever one of its samples would, and the caller evaluates those
// samples one by one. A value chosen by a condition takes select(), lane
// by lane. Internal to the core.
#pragma once

#include <cmath>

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

// The doubles of one vector register of the instruction set compiled for:
// the batch's packs (batch.cpp).
inline constexpr int kPackWidth =
#if defined(__AVX512F__)
    8;
#elif defined(__AVX__)
    4;
#else
    2;
#endif

template <int W>
struct Mask {
  using Lanes = typename VectorOf<W>::Mask;
  Lanes v;

  explicit operator bool() const {  // in some lane
    for (int l = 0; l < W; ++l)
      if (v[l]) return true;
    return false;
  }
  friend Mask operator!(Mask a) { return {~a.v}; }
  friend Mask operator||(Mask a, Mask b) { return {a.v | b.v}; }
  friend Mask operator&&(Mask a, Mask b) { return {a.v & b.v}; }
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
#if defined(__AVX512F__)
    if constexpr (W == 8) return Pack(_mm512_maskz_sqrt_pd(0xFF, a.v));  // _mm512_sqrt_pd warns in GCC 12
#endif
#if defined(__AVX__)
    if constexpr (W == 4) return Pack(_mm256_sqrt_pd(a.v));
#endif
    if constexpr (W == 2) return Pack(_mm_sqrt_pd(a.v));
    return lane_by_lane(a, [](double x) { return std::sqrt(x); });
  }
  friend Pack abs(Pack a) { return Pack(a.v < 0.0 ? -a.v : a.v); }
  friend Pack cos(Pack a) { return lane_by_lane(a, [](double x) { return std::cos(x); }); }
  friend Pack sin(Pack a) { return lane_by_lane(a, [](double x) { return std::sin(x); }); }
  friend Pack atan2(Pack y, Pack x) {
    Pack out;
    for (int l = 0; l < W; ++l) out.v[l] = detail::fast_atan2(y.v[l], x.v[l]);
    return out;
  }

 private:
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
