// The sample stream of one pixel: every 2D dimension pair (pixel position,
// lens, time (its x alone: Exposure.h), the extent of each light at each
// bounce) is an Owen-scrambled Sobol' sequence of its own (LowDiscrepancy.h),
// scrambled by a hash of the seed, the pixel and the pair, so the picture
// depends on nothing else.
#pragma once

#include "runtime/math/Hash.h"
#include "runtime/math/LowDiscrepancy.h"

#include <cstdint>

namespace imagin {

struct PixelSampler {
  uint64_t seed = 0;
  uint32_t px = 0, py = 0;

  static constexpr uint32_t kPixelPair = 0, kLensPair = 1, kTimePair = 2;
  // The pair of light `light` at bounce `depth`.
  static uint32_t lightPair(int depth, int light) { return 16 + uint32_t(depth) * 4096 + uint32_t(light); }

  Sample2 get(uint32_t pair, uint32_t index) const {
    // A pair's seeds (four 64-bit hashes) are the same for every sample of the
    // pixel: they are kept for the pixel's later samples, the pixel, lens and
    // time pairs in slots of their own, the lights' in a few slots keyed by
    // (light + bounce). The pixel and lens pairs' were about 8% of a Whitted
    // render at 4 spp; a soft light's, hashed afresh for every shadow sample,
    // 6-7% of bench/scenes/soft_dof_fog.img at 64 spp. The cache only skips
    // work: the samples are the same bits.
    Cached &c = cached_[slotOf(pair)];
    if (!c.valid || c.pair != pair || c.seed != seed || c.px != px || c.py != py) {
      c = {seed, px, py, pair, true, scrambleOf(pair)};
    }
    return sampleOwenSobol2(index, c.scramble);
  }

private:
  OwenSobolScramble scrambleOf(uint32_t pair) const {
    return owenSobolScramble(hash32(seed, (uint64_t(py) << 32) | px, pair));
  }

  static constexpr uint32_t kLightSlots = 4;
  static constexpr uint32_t kFirstLightSlot = kTimePair + 1;
  static uint32_t slotOf(uint32_t pair) {
    if (pair <= kTimePair) return pair;
    const uint32_t light = pair - 16;
    return kFirstLightSlot + ((light + (light >> 12)) & (kLightSlots - 1));
  }

  // Only `valid` is set when a sampler is made: the rest is read only once
  // it is true. (Subdivision makes a sampler for every point it traces;
  // zeroing all its bytes (240 then) was a visible part of a point's cost.)
  struct Cached {
    uint64_t seed;
    uint32_t px, py, pair;
    bool valid = false;
    OwenSobolScramble scramble;
  };
  mutable Cached cached_[kFirstLightSlot + kLightSlots];
};

} // namespace imagin
