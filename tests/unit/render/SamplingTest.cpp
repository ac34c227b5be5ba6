// The low-discrepancy sampler: stratification, decorrelation, determinism and
// faster convergence than independent random samples.
#include "runtime/math/Hash.h"
#include "runtime/math/LowDiscrepancy.h"
#include "runtime/math/Sampling.h"
#include "runtime/math/SinCosSmall.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

using namespace imagin;

TEST(Sampling, OwenSobolIsA02Sequence) {
  // Every block of 2^m samples has exactly one point in each elementary
  // interval of area 2^-m (all shapes 2^a × 2^b with a + b = m).
  for (uint32_t seed : {1u, 77u, 123456u}) {
    const int m = 6, n = 1 << m;
    for (int block = 0; block < 3; ++block) {
      std::vector<Sample2> s;
      for (int i = 0; i < n; ++i) s.push_back(sampleOwenSobol2(uint32_t(block * n + i), seed));
      for (int a = 0; a <= m; ++a) {
        int cx = 1 << a, cy = 1 << (m - a);
        std::set<int> cells;
        for (const Sample2 &p : s) cells.insert(int(p.x * cx) * cy + int(p.y * cy));
        EXPECT_EQ(int(cells.size()), n) << "seed " << seed << " block " << block << " a " << a;
      }
    }
  }
}

TEST(Sampling, DeterministicAndDecorrelated) {
  EXPECT_EQ(sampleOwenSobol2(5, 42).x, sampleOwenSobol2(5, 42).x);
  // Different scramble seeds give different point sets.
  int same = 0;
  for (uint32_t i = 0; i < 64; ++i) same += sampleOwenSobol2(i, 1).x == sampleOwenSobol2(i, 2).x;
  EXPECT_LT(same, 4);
}

TEST(Sampling, ErrorFallsFasterThanRandom) {
  // Integrate a smooth function over the square: mean squared error over many
  // scrambles at 256 samples, low-discrepancy against independent uniform.
  auto f = [](double x, double y) { return std::exp(-(x * x + y * y)) * std::cos(3 * x * y); };
  // Reference by a fine midpoint rule.
  double ref = 0;
  const int g = 2000;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) ref += f((i + 0.5) / g, (j + 0.5) / g);
  ref /= double(g) * g;
  const int n = 256, trials = 200;
  double errLd = 0, errRandom = 0;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int t = 0; t < trials; ++t) {
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) {
      Sample2 s = sampleOwenSobol2(uint32_t(i), hash32(uint64_t(t)));
      a += f(s.x, s.y);
      b += f(u(rng), u(rng));
    }
    errLd += std::pow(a / n - ref, 2);
    errRandom += std::pow(b / n - ref, 2);
  }
  EXPECT_LT(errLd * 20, errRandom);   // Owen scrambling: O(n^-3) against O(n^-1) for smooth f
}

// The inline forms (bswap-based reversal, the superset transform for the
// second dimension, the cancelled reversals) against their definitions: the
// bit loop over the direction numbers and the scramble written out in full.
namespace {
uint32_t reverseByBits(uint32_t x) {
  uint32_t r = 0;
  for (int b = 0; b < 32; ++b) r |= ((x >> b) & 1u) << (31 - b);
  return r;
}
uint32_t sobolDim1ByDirections(uint32_t i) {
  uint32_t r = 0;
  for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
    if (i & 1) r ^= v;
  return r;
}
uint32_t owenByDefinition(uint32_t x, uint32_t seed) {
  x = reverseByBits(x);
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return reverseByBits(x);
}
} // namespace

TEST(Sampling, InlineFormsEqualTheirDefinitions) {
  uint64_t state = 12345;
  auto next = [&] { return uint32_t((state = state * 6364136223846793005ull + 1442695040888963407ull) >> 32); };
  std::vector<uint32_t> values = {0u, 1u, 2u, 3u, 0x80000000u, 0xffffffffu, 0x7fffffffu, 0xaaaaaaaau};
  for (int k = 0; k < 20000; ++k) values.push_back(next());
  for (uint32_t v : values) {
    ASSERT_EQ(reverseBits32(v), reverseByBits(v));
    ASSERT_EQ(sobolDim1(v), sobolDim1ByDirections(v)) << v;
    uint32_t seed = next();
    ASSERT_EQ(owenScramble(v, seed), owenByDefinition(v, seed));
    Sample2 s = sampleOwenSobol2(v, seed);
    uint32_t i = owenByDefinition(v, hash32(seed, 0x5bd1e995u));
    EXPECT_EQ(s.x, owenByDefinition(reverseByBits(i), hash32(seed, 1)) / 4294967296.0);
    EXPECT_EQ(s.y, owenByDefinition(sobolDim1ByDirections(i), hash32(seed, 2)) / 4294967296.0);
  }
}

// sinCosSmall, the maps' sine and cosine on [-pi/4, pi/4], against the C
// library's (correctly rounded to within an ulp) on a fine grid and the
// interval's ends: within three units of 2^-53.
TEST(Sampling, SmallAngleSineAndCosineMatchTheLibrary) {
  constexpr double kPiOver4 = 0.78539816339744830962;
  double worstSin = 0, worstCos = 0;
  const int n = 200000;
  for (int i = -n; i <= n; ++i) {
    double t = kPiOver4 * i / n, s, c;
    sinCosSmall(t, s, c);
    worstSin = std::max(worstSin, std::fabs(s - std::sin(t)));
    worstCos = std::max(worstCos, std::fabs(c - std::cos(t)));
  }
  for (double t : {1e-300, -1e-300, 0.0, -0.0, 1e-9, std::nextafter(kPiOver4, 0.0)}) {
    double s, c;
    sinCosSmall(t, s, c);
    worstSin = std::max(worstSin, std::fabs(s - std::sin(t)));
    worstCos = std::max(worstCos, std::fabs(c - std::cos(t)));
  }
  EXPECT_LE(worstSin, 3 * 0x1p-53);
  EXPECT_LE(worstCos, 3 * 0x1p-53);
  double s, c;
  sinCosSmall(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

// The disk and cone maps give the points of their textbook forms (with the
// library's sine and cosine) to rounding, for random samples and for samples
// on the boundaries of their cases: the square's diagonals and the quarter
// turns of the cone's angle.
TEST(Sampling, DiskAndConeMapsAreTheirDefinitions) {
  constexpr double kPi = 3.14159265358979323846;
  std::mt19937 rng(3);
  std::vector<Sample2> samples;
  for (int i = 0; i < 20000; ++i) samples.push_back({(rng() >> 5) * 0x1p-27, (rng() >> 5) * 0x1p-27});
  for (double q = 0; q < 1; q += 0.0625) samples.push_back({q, q}), samples.push_back({q, 1 - q}), samples.push_back({0.3, q});
  samples.push_back({0.5, 0.5});
  for (const Sample2 &p : samples) {
    double dx, dy;
    squareToDisk(p, dx, dy);
    double a = 2 * p.x - 1, b = 2 * p.y - 1, r, phi;
    if (a == 0 && b == 0) r = 0, phi = 0;
    else if (std::fabs(a) > std::fabs(b)) r = a, phi = kPi / 4 * (b / a);
    else r = b, phi = kPi / 2 - kPi / 4 * (a / b);
    EXPECT_NEAR(dx, r * std::cos(phi), 1e-15) << p.x << " " << p.y;
    EXPECT_NEAR(dy, r * std::sin(phi), 1e-15) << p.x << " " << p.y;
    for (double cosMax : {0.0, 0.5, 0.999}) {
      Vec3 d = squareToCone(p, cosMax);
      double z = 1 - p.x * (1 - cosMax), rr = std::sqrt(std::max(0.0, 1 - z * z)), ang = 2 * kPi * p.y;
      EXPECT_NEAR(d.x, rr * std::cos(ang), 1e-15) << p.y;
      EXPECT_NEAR(d.y, rr * std::sin(ang), 1e-15) << p.y;
      EXPECT_EQ(d.z, z);
    }
  }
}
