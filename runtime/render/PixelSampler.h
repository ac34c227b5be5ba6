// The sample stream of one pixel: every 2D dimension pair (pixel position,
// lens, the extent of each light at each bounce) is an Owen-scrambled Sobol'
// sequence of its own (LowDiscrepancy.h), scrambled by a hash of the seed,
// the pixel and the pair, so the picture depends on nothing else.
#pragma once

#include "runtime/math/Hash.h"
#include "runtime/math/LowDiscrepancy.h"

#include <cstdint>

namespace imagin {

struct PixelSampler {
  uint64_t seed = 0;
  uint32_t px = 0, py = 0;

  static constexpr uint32_t kPixelPair = 0, kLensPair = 1;
  // The pair of light `light` at bounce `depth`.
  static uint32_t lightPair(int depth, int light) { return 16 + uint32_t(depth) * 4096 + uint32_t(light); }

  Sample2 get(uint32_t pair, uint32_t index) const {
    if (pair > kLensPair) return sampleOwenSobol2(index, scrambleOf(pair));
    // The pixel and lens pairs are drawn once per sample of the same pixel:
    // their seeds (four 64-bit hashes, about 8% of a Whitted render at 4 spp)
    // are kept for the pixel's later samples. The cache only skips work: the
    // samples are the same bits.
    Cached &c = cached_[pair];
    if (!c.valid || c.seed != seed || c.px != px || c.py != py) {
      c = {seed, px, py, true, scrambleOf(pair)};
    }
    return sampleOwenSobol2(index, c.scramble);
  }

private:
  OwenSobolScramble scrambleOf(uint32_t pair) const {
    return owenSobolScramble(hash32(seed, (uint64_t(py) << 32) | px, pair));
  }

  struct Cached {
    uint64_t seed = 0;
    uint32_t px = 0, py = 0;
    bool valid = false;
    OwenSobolScramble scramble{};
  };
  mutable Cached cached_[2];
};

} // namespace imagin
