// Low-discrepancy 2D samples shared by the pixel, lens and light dimensions.
//
// Each 2D dimension pair (pixel position, lens position, the extent of light
// k at bounce b, ...) draws from the Sobol' (0,2)-sequence in base 2 (its first
// two dimensions), Owen-scrambled with a hash-based nested uniform scramble and
// index-shuffled per pixel and per pair (Burley 2020, "Practical Hash-based
// Owen Scrambling"). So every pair is stratified on its own (any 2^k
// consecutive samples fill every elementary interval of area 2^-k), different
// pairs are decorrelated, and neighbouring pixels do not share a pattern. The
// samples depend only on (seed, pixel, pair, index): never on the thread that
// computes them.
//
// Everything here is inline: a sample is drawn for every pixel sample, lens
// sample and light sample, and as calls these functions took a fifth of a
// Whitted render's time.
#pragma once

#include "runtime/math/Hash.h"

#include <cstdint>

namespace imagin {

struct Sample2 { double x, y; };

// Reverses the order of the 32 bits of x.
inline uint32_t reverseBits32(uint32_t x) {
  x = __builtin_bswap32(x);   // bytes reversed; then the bits within each byte
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  return ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
}

// The hash of an Owen scramble, acting on a bit-reversed value: in reversed-bit
// order the most significant digit is the lowest bit, and a multiplication by
// an even constant only propagates information upwards, so each output bit
// depends on that bit and the bits below it here (above it in the original
// order): exactly a nested uniform (Owen) scramble. Constants from the
// Laine-Karras style hash improved by Burley / Vegdahl.
inline uint32_t owenHashReversed(uint32_t x, uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

// Nested uniform scramble of a 32-bit fixed-point value (an Owen scramble:
// each bit is flipped by a hash of the bits above it).
inline uint32_t owenScramble(uint32_t x, uint32_t seed) {
  return reverseBits32(owenHashReversed(reverseBits32(x), seed));
}

// The second Sobol' dimension in bit-reversed order. Its direction numbers
// are v_k = v_{k-1} ^ (v_{k-1} >> 1) from v_0 = 2^31, so (Lucas) bit j from the
// top of v_k is C(k, j) mod 2, set exactly when the bits of j are a subset of
// those of k. Bit j of the reversed point is then the XOR of the index bits i_k
// over every k that is a superset of j: a superset transform over the 5-bit
// bit positions, one shift-XOR per position bit.
inline uint32_t sobolDim1Reversed(uint32_t i) {
  i ^= (i & 0xaaaaaaaau) >> 1;
  i ^= (i & 0xccccccccu) >> 2;
  i ^= (i & 0xf0f0f0f0u) >> 4;
  i ^= (i & 0xff00ff00u) >> 8;
  i ^= (i & 0xffff0000u) >> 16;
  return i;
}

// The unscrambled Sobol' point of index i in dimension 1, as 32-bit fixed
// point (dimension 0 is reverseBits32(i)).
inline uint32_t sobolDim1(uint32_t i) { return reverseBits32(sobolDim1Reversed(i)); }

// The three scramble seeds of one 2D dimension pair (index shuffle, x axis,
// y axis), hashed from the pair's `scrambleSeed`. They depend on the pair
// only, not on the sample index, so a pixel's samples can share them.
struct OwenSobolScramble {
  uint32_t index, x, y;
};

inline OwenSobolScramble owenSobolScramble(uint32_t scrambleSeed) {
  return {hash32(scrambleSeed, 0x5bd1e995u), hash32(scrambleSeed, 1), hash32(scrambleSeed, 2)};
}

// Sample `index` of the 2D dimension pair whose seeds are `s`. In [0, 1)^2.
inline Sample2 sampleOwenSobol2(uint32_t index, const OwenSobolScramble &s) {
  // Shuffle the order of the points (an Owen scramble of the index keeps every
  // power-of-two prefix a union of stratified blocks), then scramble each axis.
  // owenScramble(reverseBits32(i)) (dimension 0) = reverse(hash(i)) and owenScramble(sobolDim1(i))
  // = reverse(hash(sobolDim1Reversed(i))): the reversals in between cancel.
  uint32_t i = owenScramble(index, s.index);
  uint32_t x = reverseBits32(owenHashReversed(i, s.x));
  uint32_t y = reverseBits32(owenHashReversed(sobolDim1Reversed(i), s.y));
  constexpr double k = 1.0 / 4294967296.0;
  return {x * k, y * k};
}

// Sample `index` of the 2D dimension pair identified by `scrambleSeed`
// (a hash of seed, pixel and pair). In [0, 1)^2.
inline Sample2 sampleOwenSobol2(uint32_t index, uint32_t scrambleSeed) {
  return sampleOwenSobol2(index, owenSobolScramble(scrambleSeed));
}

} // namespace imagin
