// The shading model's powers: whole exponents by squaring stay within
// e / 2 + 6 ulps of std::pow; the edge cases follow the shading model's conventions.
#include "runtime/math/MaterialPow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace imagin;

TEST(MaterialPow, WholeExponentsAgreeWithPowWithinAFewUlps) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int e = 1; e <= 64; ++e) {
    for (int k = 0; k < 2000; ++k) {
      double b = k < 1000 ? u(rng) : 1 - 1e-3 * u(rng);   // near 1: the highlights
      double want = std::pow(b, double(e));
      double got = materialPow(b, double(e));
      if (want < 1e-290) continue;                        // underflow: both tiny
      double ulps = std::fabs(got - want) / want / 0x1p-52;
      EXPECT_LE(ulps, e / 2.0 + 6) << b << "^" << e;
      worst = std::fmax(worst, ulps);
    }
  }
  EXPECT_LT(worst, 40);
  EXPECT_GT(worst, 0);   // it is not std::pow itself
}

TEST(MaterialPow, EdgeCasesAndOtherExponents) {
  EXPECT_EQ(materialPow(0.3, 0), 1);
  EXPECT_EQ(materialPow(0, 0), 1);
  EXPECT_EQ(materialPow(0, 20), 0);
  EXPECT_EQ(materialPow(-0.5, 3), 0);
  EXPECT_EQ(materialPow(std::nan(""), 3), 0);
  EXPECT_EQ(materialPow(0.7, 1), 0.7);
  EXPECT_EQ(materialPow(0.5, 10), std::ldexp(1.0, -10));   // powers of two are exact
  EXPECT_EQ(materialPow(0.7, 2.5), std::pow(0.7, 2.5));    // fractional: pow itself
  EXPECT_EQ(materialPow(0.7, 65), std::pow(0.7, 65.0));    // beyond 64: pow itself
  EXPECT_EQ(materialPow(0.7, 0.5), std::pow(0.7, 0.5));
}
