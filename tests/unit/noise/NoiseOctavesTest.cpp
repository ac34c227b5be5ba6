// img_noise_octaves (all octaves at once, four or eight side by side on an
// AVX2 or AVX-512 CPU)
// must give exactly the bits of img_noise_octave octave by octave: values and
// gradients, linear and cosine, blurred or not, at coordinates that cross
// cell boundaries, wrap the 2^32 lattice, or are not finite.
#include "runtime/noise/Noise.h"
#include "runtime/noise/NoiseOctavesAvx2.h"
#include "runtime/noise/NoiseOctavesAvx512.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double randomCoordinate(std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  switch (rng() % 8) {
  case 0: return std::ldexp(unit(rng), int(rng() % 80));                 // up to 2^80: wraps mod 2^32
  case 1: return std::floor(unit(rng) * 1000) + (rng() % 2 ? 1e-17 : -1e-17); // next to a lattice plane
  case 2: return -1e-300;                                                 // X - floor(X) rounds to 1
  case 3: return std::floor(unit(rng) * 50);                              // on a lattice plane
  default: return unit(rng) * 20;
  }
}

void expectSameAsOctaveByOctave(double x, double y, double z, double f0, uint32_t count, int32_t interpolation,
                                int32_t blur) {
  double e[20], g[60];
  img_noise_octaves(x, y, z, f0, count, interpolation, blur, e, g);
  double eOnly[20];
  img_noise_octaves(x, y, z, f0, count, interpolation, blur, eOnly, nullptr);
  double freq = f0;
  for (uint32_t k = 0; k < count; ++k, freq = freq * 2) {
    double want[3];
    double v = img_noise_octave(x * freq, y * freq, z * freq, k, interpolation, blur, want);
    ASSERT_TRUE(sameBits(e[k], v)) << "octave " << k << " at " << x << ", " << y << ", " << z << " f0 " << f0;
    ASSERT_TRUE(sameBits(eOnly[k], v)) << "octave " << k;
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(sameBits(g[3 * k + i], want[i])) << "octave " << k << " axis " << i;
  }
}

TEST(NoiseOctaves, EqualTheScalarOctavesBitForBit) {
  std::mt19937_64 rng(11);
  for (int round = 0; round < 20000; ++round) {
    double x = randomCoordinate(rng), y = randomCoordinate(rng), z = randomCoordinate(rng);
    double f0 = std::ldexp(1.0 + double(rng() % 1000) / 1000, int(rng() % 12) - 6);
    uint32_t count = 1 + uint32_t(rng() % 20);
    expectSameAsOctaveByOctave(x, y, z, f0, count, int32_t(rng() % 2), round % 5 == 0 ? 1 : 0);
  }
}

TEST(NoiseOctaves, NonFiniteCoordinatesGiveTheScalarZeros) {
  const double bad[] = {NAN, INFINITY, -INFINITY};
  for (double b : bad) {
    expectSameAsOctaveByOctave(b, 0.5, 0.25, 1, 8, 1, 0);
    expectSameAsOctaveByOctave(0.5, b, 0.25, 1, 8, 0, 0);
    expectSameAsOctaveByOctave(0.5, 0.25, b, 1, 8, 1, 0);
  }
  // Finite at the first octaves, overflowing to infinity at later ones.
  expectSameAsOctaveByOctave(1e307, 3.5, 2.25, 1, 12, 1, 0);
}

// The four-lane kernel on its own, where the CPU has it (the dispatcher's
// test above then covers it too; this pins that it is really taken).
TEST(NoiseOctaves, FourLaneKernelMatchesTheScalarOctave) {
  if (!imagin::noise_avx2::available()) GTEST_SKIP() << "no AVX2 on this CPU (or IMAGIN_NO_AVX2 set)";
  std::mt19937_64 rng(5);
  for (int round = 0; round < 20000; ++round) {
    double X[4], Y[4], Z[4], e[4], g[12];
    for (int i = 0; i < 4; ++i) X[i] = randomCoordinate(rng), Y[i] = randomCoordinate(rng), Z[i] = randomCoordinate(rng);
    uint32_t first = uint32_t(rng() % 17);
    bool cosine = rng() % 2;
    ASSERT_TRUE(imagin::noise_avx2::octaves4(X, Y, Z, first, cosine, e, g));
    for (int i = 0; i < 4; ++i) {
      double want[3];
      double v = img_noise_octave(X[i], Y[i], Z[i], first + uint32_t(i), cosine ? IMG_NOISE_COSINE : IMG_NOISE_LINEAR,
                                  0, want);
      ASSERT_TRUE(sameBits(e[i], v)) << "lane " << i << " X " << X[i];
      for (int a = 0; a < 3; ++a) ASSERT_TRUE(sameBits(g[3 * i + a], want[a])) << "lane " << i << " axis " << a;
    }
  }
  double X[4] = {0, 1, NAN, 3}, Y[4] = {0, 0, 0, 0}, Z[4] = {0, 0, 0, 0}, e[4];
  EXPECT_FALSE(imagin::noise_avx2::octaves4(X, Y, Z, 0, true, e, nullptr));
}

// The eight-lane kernel on its own, where the CPU has it.
TEST(NoiseOctaves, EightLaneKernelMatchesTheScalarOctave) {
  if (!imagin::noise_avx512::available()) GTEST_SKIP() << "no AVX-512 on this CPU (or IMAGIN_NO_AVX512 set)";
  std::mt19937_64 rng(7);
  for (int round = 0; round < 20000; ++round) {
    double X[8], Y[8], Z[8], e[8], g[24];
    for (int i = 0; i < 8; ++i) X[i] = randomCoordinate(rng), Y[i] = randomCoordinate(rng), Z[i] = randomCoordinate(rng);
    uint32_t first = uint32_t(rng() % 13);
    bool cosine = rng() % 2;
    bool withGradient = rng() % 4 != 0;
    ASSERT_TRUE(imagin::noise_avx512::octaves8(X, Y, Z, first, cosine, e, withGradient ? g : nullptr));
    for (int i = 0; i < 8; ++i) {
      double want[3];
      double v = img_noise_octave(X[i], Y[i], Z[i], first + uint32_t(i), cosine ? IMG_NOISE_COSINE : IMG_NOISE_LINEAR,
                                  0, want);
      ASSERT_TRUE(sameBits(e[i], v)) << "lane " << i << " X " << X[i];
      if (withGradient)
        for (int a = 0; a < 3; ++a) ASSERT_TRUE(sameBits(g[3 * i + a], want[a])) << "lane " << i << " axis " << a;
    }
  }
  double X[8] = {0, 1, 2, 3, 4, 5, INFINITY, 7}, Y[8] = {}, Z[8] = {}, e[8];
  EXPECT_FALSE(imagin::noise_avx512::octaves8(X, Y, Z, 0, true, e, nullptr));
  X[6] = 6;
  Z[2] = NAN;
  EXPECT_FALSE(imagin::noise_avx512::octaves8(X, Y, Z, 0, false, e, nullptr));
}

} // namespace
