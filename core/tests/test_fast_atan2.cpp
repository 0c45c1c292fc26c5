#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "../src/fast_atan2.hpp"
#include "testing.hpp"

namespace paradyn {
namespace {

using detail::fast_atan2;
using testing::ulps;

TEST(FastAtan2, WithinTwoUlpsOfTheLibraryInEveryQuadrantAndScale) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-40.0, 40.0);
  std::int64_t worst = 0;
  int equal = 0;
  constexpr int kPairs = 2000000;
  for (int k = 0; k < kPairs; ++k) {
    // Ratios near 1 (the fold at tan(pi/8) and the swap at 1) and far from it.
    const double y = unit(engine) * (k % 2 ? 1.0 : std::exp2(exponent(engine)));
    const double x = unit(engine) * (k % 3 ? 1.0 : std::exp2(exponent(engine)));
    const std::int64_t d = ulps(fast_atan2(y, x), std::atan2(y, x));
    worst = std::max(worst, d);
    equal += d == 0;
  }
  EXPECT_LE(worst, 2);
  EXPECT_GT(equal, kPairs * 8 / 10);  // most agree to the last bit
}

TEST(FastAtan2, AxesZerosAndBranchEdges) {
  const double pi = std::acos(-1.0);
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, 0.41421356237309503,
                           2.414213562373095, -0.41421356237309503};
  for (double y : values) {
    for (double x : values) {
      EXPECT_LE(ulps(fast_atan2(y, x), std::atan2(y, x)), 2) << "y = " << y << ", x = " << x;
    }
  }
  EXPECT_EQ(fast_atan2(0.0, -1.0), pi);
  EXPECT_EQ(fast_atan2(1.0, 0.0), pi / 2);
  EXPECT_TRUE(std::signbit(fast_atan2(-0.0, 1.0)));
}

}  // namespace
}  // namespace paradyn
