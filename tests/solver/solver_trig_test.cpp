// The per-frame sine/cosine must agree with the C library to a few ulp over every angle a
// walk can produce (and fall back to it outside that range).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "fast_trig.h"

using namespace gaitscope::solver;

using gaitscope::solver::detail::sinCos;

TEST(FastTrig, AgreesWithTheLibraryToAFewUlp) {
  double worst = 0.0;
  for (double x = -40.0; x <= 40.0; x += 1.0e-4) {
    const auto value = sinCos(x);
    worst = std::max({worst, std::abs(value.sin - std::sin(x)), std::abs(value.cos - std::cos(x))});
  }
  EXPECT_LE(worst, 4.0 * std::numeric_limits<double>::epsilon());
}

TEST(FastTrig, IsExactAtZeroAndFallsBackForHugeOrNonFiniteAngles) {
  EXPECT_EQ(sinCos(0.0).sin, 0.0);
  EXPECT_EQ(sinCos(0.0).cos, 1.0);
  EXPECT_EQ(sinCos(1e9).sin, std::sin(1e9));
  EXPECT_TRUE(std::isnan(sinCos(std::numeric_limits<double>::quiet_NaN()).sin));
}
