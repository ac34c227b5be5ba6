// PixelSampler keeps the pairs' scramble seeds between the
// samples of one pixel. The cache must never change a sample: every draw,
// whatever the order of pixels, pairs, seeds and indices, equals the sample
// computed from scratch.
#include "runtime/render/PixelSampler.h"

#include <gtest/gtest.h>

#include <random>

using namespace imagin;

namespace {

Sample2 fromScratch(uint64_t seed, uint32_t px, uint32_t py, uint32_t pair, uint32_t index) {
  return sampleOwenSobol2(index, hash32(seed, (uint64_t(py) << 32) | px, pair));
}

} // namespace

TEST(PixelSamplerCache, EveryDrawEqualsTheUncachedSample) {
  std::mt19937 rng(7);
  PixelSampler s;
  // Light pairs that share a cache slot ((light + bounce) mod 4) as well as
  // pairs of their own.
  const uint32_t pairs[] = {PixelSampler::kPixelPair,     PixelSampler::kLensPair,
                            PixelSampler::kTimePair,      PixelSampler::lightPair(0, 0),
                            PixelSampler::lightPair(2, 1), PixelSampler::lightPair(0, 3),
                            PixelSampler::lightPair(1, 2), PixelSampler::lightPair(0, 4),
                            PixelSampler::lightPair(7, 9)};
  int checked = 0;
  for (int step = 0; step < 20000; ++step) {
    // Mostly the same pixel (the cached case), sometimes a new pixel, a new
    // seed, or a pixel that differs from the cached one in one coordinate.
    switch (rng() % 8) {
    case 0: s.px = rng() % 64; break;
    case 1: s.py = rng() % 64; break;
    case 2: s.seed = rng() % 3; break;
    default: break;
    }
    uint32_t pair = pairs[rng() % 9], index = rng() % 256;
    Sample2 got = s.get(pair, index), want = fromScratch(s.seed, s.px, s.py, pair, index);
    ASSERT_EQ(got.x, want.x) << "step " << step;
    ASSERT_EQ(got.y, want.y) << "step " << step;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

TEST(PixelSamplerCache, CopiesDrawTheSameSamples) {
  PixelSampler a;
  a.seed = 11;
  a.px = 3;
  a.py = 4;
  Sample2 first = a.get(PixelSampler::kPixelPair, 0);
  PixelSampler b = a;   // carries a filled cache
  b.px = 5;             // which no longer matches
  Sample2 moved = b.get(PixelSampler::kPixelPair, 0);
  EXPECT_EQ(moved.x, fromScratch(11, 5, 4, PixelSampler::kPixelPair, 0).x);
  EXPECT_EQ(first.x, fromScratch(11, 3, 4, PixelSampler::kPixelPair, 0).x);
  EXPECT_NE(moved.x, first.x);
}
