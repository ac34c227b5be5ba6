// The low-discrepancy sampler: stratification, decorrelation, determinism and
// faster convergence than independent random samples.
#include "runtime/math/Hash.h"
#include "runtime/math/LowDiscrepancy.h"

#include <gtest/gtest.h>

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
