// The polynomial cosine weight against the C library's cosine (which it
// replaces only to be platform-independent), and its exact end values.
#include "runtime/noise/CosineWeight.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(CosineWeight, MatchesTheCosineFormulaToRounding) {
  double worst = 0, worstDerivative = 0;
  for (int i = 0; i <= 100000; ++i) {
    double t = i / 100000.0;
    double expected = (1 - std::cos(kPi * t)) / 2;
    double expectedDerivative = kPi / 2 * std::sin(kPi * t);
    worst = std::fmax(worst, std::fabs(img_cosine_weight(t) - expected));
    worstDerivative = std::fmax(worstDerivative, std::fabs(img_cosine_weight_derivative(t) - expectedDerivative));
  }
  // A few ulps of 1: the series' truncation error is below 1e-17.
  EXPECT_LT(worst, 1e-15);
  EXPECT_LT(worstDerivative, 4e-15);
}

TEST(CosineWeight, EndsAndMiddleAreExact) {
  EXPECT_EQ(img_cosine_weight(0), 0.0);
  EXPECT_EQ(img_cosine_weight(1), 1.0);
  EXPECT_NEAR(img_cosine_weight(0.5), 0.5, 1e-16);
  EXPECT_EQ(img_cosine_weight_derivative(0), 0.0);
  EXPECT_EQ(img_cosine_weight_derivative(1), 0.0);
  EXPECT_NEAR(img_cosine_weight_derivative(0.5), kPi / 2, 1e-15);
}

TEST(CosineWeight, ClampsItsInputAndMapsNaNToZero) {
  EXPECT_EQ(img_cosine_weight(-3), 0.0);
  EXPECT_EQ(img_cosine_weight(7), 1.0);
  EXPECT_EQ(img_cosine_weight(std::nan("")), 0.0);
  EXPECT_EQ(img_cosine_weight_derivative(std::nan("")), 0.0);
}

TEST(CosineWeight, IsMonotoneAndSymmetric) {
  double previous = 0;
  for (int i = 0; i <= 20000; ++i) {
    double t = i / 20000.0;
    double s = img_cosine_weight(t);
    EXPECT_GE(s, previous) << "t = " << t;
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
    previous = s;
    EXPECT_NEAR(s + img_cosine_weight(1 - t), 1.0, 2.3e-16) << "t = " << t;
  }
}

// The four-lane form (noise's three axes at once) must give the scalar
// functions' bits in every lane: noise's regression values depend on it.
TEST(CosineWeight, FourLanesGiveTheScalarBits) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-0.25, 1.25);
  const double special[] = {0, 1, 0.5, std::nextafter(0.5, 0.0), std::nextafter(0.5, 1.0), 1e-300, -0.0,
                            std::nan(""), INFINITY, -INFINITY, 0x1p-1074, std::nextafter(1.0, 0.0)};
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (int round = 0; round < 50000; ++round) {
    double t[4];
    for (int i = 0; i < 4; ++i)
      t[i] = round < 3 ? special[(round * 4 + i) % 12] : (rng() % 16 == 0 ? special[rng() % 12] : unit(rng));
    double s[4], ds[4], sOnly[4];
    imagin::cosineWeights4(t, s, ds);
    imagin::cosineWeights4(t, sOnly, nullptr);
    for (int i = 0; i < 4; ++i) {
      ASSERT_TRUE(same(s[i], img_cosine_weight(t[i]))) << "t = " << t[i];
      ASSERT_TRUE(same(sOnly[i], s[i])) << "t = " << t[i];
      ASSERT_TRUE(same(ds[i], img_cosine_weight_derivative(t[i]))) << "t = " << t[i];
    }
  }
}

} // namespace
