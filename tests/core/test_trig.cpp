// sin_cos (core/trig.h) against the C library's sin and cos.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/trig.h"

namespace anthroplan {
namespace {

/// The largest |sin_cos - std| over n uniform angles in [-range, range] (fixed seed).
double max_error(double range, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-range, range);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = angle(rng);
    double s, c;
    sin_cos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  return worst;
}

TEST(SinCos, AgreesWithTheLibraryOnJointAngles) {
  EXPECT_LE(max_error(7.0, 1'000'000, 1), 4.5e-16);
}

TEST(SinCos, AgreesWithTheLibraryUpToTheEndOfItsRange) {
  EXPECT_LE(max_error(kSinCosFastRange, 1'000'000, 2), 4.5e-16);
}

TEST(SinCos, IsExactAtZeroAndKeepsSignsAtQuarterTurns) {
  double s, c;
  sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  const double quarter = std::acos(0.0);
  for (int k = -8; k <= 8; ++k) {
    sin_cos(k * quarter, s, c);
    EXPECT_NEAR(s, std::sin(k * quarter), 4.5e-16) << k;
    EXPECT_NEAR(c, std::cos(k * quarter), 4.5e-16) << k;
  }
}

TEST(SinCos, BeyondItsRangeIsTheLibrary) {
  for (double x : {2e5, -3.5e7, 1e300, std::numeric_limits<double>::infinity()}) {
    double s, c;
    sin_cos(x, s, c);
    if (std::isfinite(x)) {
      EXPECT_EQ(s, std::sin(x)) << x;
      EXPECT_EQ(c, std::cos(x)) << x;
    } else {
      EXPECT_TRUE(std::isnan(s) && std::isnan(c));
    }
  }
  double s, c;
  sin_cos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace anthroplan
