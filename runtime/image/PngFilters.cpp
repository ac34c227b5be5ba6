// PNG row filters and their choice (PngFilters.h).
#include "runtime/image/PngFilters.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

#if defined(__SSE2__) && defined(__x86_64__)
#include <emmintrin.h>
#define IMAGIN_PNG_SSE2 1
#endif

namespace imagin::png {

namespace {

inline int paeth(int a, int b, int c) {
  int p = a + b - c;
  int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// The predictor of byte i: a is the byte a pixel to the left, b the one
// above, c the one above a (zero outside the row).
inline int predict(int type, const unsigned char *cur, const unsigned char *prev, size_t i, int bpp) {
  const bool left = i >= size_t(bpp);
  const int a = left ? cur[i - bpp] : 0, b = prev[i], c = left ? prev[i - bpp] : 0;
  switch (type) {
  case 0: return 0;
  case 1: return a;
  case 2: return b;
  case 3: return (a + b) >> 1;
  default: return paeth(a, b, c);
  }
}

inline unsigned magnitude(unsigned char v) { return unsigned(std::abs(int(int8_t(v)))); }

// Bytes [from, to) one at a time.
uint64_t filterBytes(int type, const unsigned char *cur, const unsigned char *prev, size_t from, size_t to, int bpp,
                     unsigned char *out) {
  uint64_t sum = 0;
  for (size_t i = from; i < to; ++i) {
    out[i] = (unsigned char)(cur[i] - predict(type, cur, prev, i, bpp));
    sum += magnitude(out[i]);
  }
  return sum;
}

#ifdef IMAGIN_PNG_SSE2

inline __m128i load(const unsigned char *p) { return _mm_loadu_si128(reinterpret_cast<const __m128i *>(p)); }

// |int8(v)| is the smaller of v and -v as unsigned bytes (128 for -128);
// psadbw adds them up in two 64-bit halves.
inline __m128i addMagnitudes(__m128i acc, __m128i v) {
  const __m128i zero = _mm_setzero_si128();
  return _mm_add_epi64(acc, _mm_sad_epu8(_mm_min_epu8(v, _mm_sub_epi8(zero, v)), zero));
}

// The Paeth predictor of eight bytes widened to 16 bits: a choice by masks
// of the scalar rule (a where pa <= pb and pa <= pc, else b where pb <= pc,
// else c).
inline __m128i paeth16(__m128i a, __m128i b, __m128i c) {
  const __m128i bc = _mm_sub_epi16(b, c), ac = _mm_sub_epi16(a, c);
  const __m128i sum = _mm_add_epi16(bc, ac);
  const __m128i zero = _mm_setzero_si128();
  const __m128i pa = _mm_max_epi16(bc, _mm_sub_epi16(zero, bc));
  const __m128i pb = _mm_max_epi16(ac, _mm_sub_epi16(zero, ac));
  const __m128i pc = _mm_max_epi16(sum, _mm_sub_epi16(zero, sum));
  const __m128i notA = _mm_or_si128(_mm_cmpgt_epi16(pa, pb), _mm_cmpgt_epi16(pa, pc));
  const __m128i cOverB = _mm_cmpgt_epi16(pb, pc);
  const __m128i bOrC = _mm_or_si128(_mm_andnot_si128(cOverB, b), _mm_and_si128(cOverB, c));
  return _mm_or_si128(_mm_andnot_si128(notA, a), _mm_and_si128(notA, bOrC));
}

// Sixteen bytes at i >= bpp of filter `type`.
inline __m128i filter16(int type, const unsigned char *cur, const unsigned char *prev, size_t i, int bpp) {
  const __m128i x = load(cur + i);
  switch (type) {
  case 0: return x;
  case 1: return _mm_sub_epi8(x, load(cur + i - bpp));
  case 2: return _mm_sub_epi8(x, load(prev + i));
  case 3: {
    // floor((a + b) / 2): pavgb rounds up, by one where a + b is odd.
    const __m128i a = load(cur + i - bpp), b = load(prev + i);
    const __m128i up = _mm_avg_epu8(a, b);
    return _mm_sub_epi8(x, _mm_sub_epi8(up, _mm_and_si128(_mm_xor_si128(a, b), _mm_set1_epi8(1))));
  }
  default: {
    const __m128i zero = _mm_setzero_si128();
    const __m128i a = load(cur + i - bpp), b = load(prev + i), c = load(prev + i - bpp);
    const __m128i lo = paeth16(_mm_unpacklo_epi8(a, zero), _mm_unpacklo_epi8(b, zero), _mm_unpacklo_epi8(c, zero));
    const __m128i hi = paeth16(_mm_unpackhi_epi8(a, zero), _mm_unpackhi_epi8(b, zero), _mm_unpackhi_epi8(c, zero));
    return _mm_sub_epi8(x, _mm_packus_epi16(lo, hi));
  }
  }
}

#endif

} // namespace

uint64_t filterRowScalar(int type, const unsigned char *cur, const unsigned char *prev, size_t n, int bpp,
                         unsigned char *out) {
  return filterBytes(type, cur, prev, 0, n, bpp, out);
}

uint64_t filterRow(int type, const unsigned char *cur, const unsigned char *prev, size_t n, int bpp,
                   unsigned char *out) {
#ifdef IMAGIN_PNG_SSE2
  // The first pixel has no left neighbour: its bytes go one at a time, as do
  // the last fewer than sixteen.
  const size_t head = std::min(n, size_t(bpp));
  uint64_t sum = filterBytes(type, cur, prev, 0, head, bpp, out);
  size_t i = head;
  __m128i acc = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16) {
    const __m128i v = filter16(type, cur, prev, i, bpp);
    _mm_storeu_si128(reinterpret_cast<__m128i *>(out + i), v);
    acc = addMagnitudes(acc, v);
  }
  sum += uint64_t(_mm_cvtsi128_si64(acc)) + uint64_t(_mm_cvtsi128_si64(_mm_unpackhi_epi64(acc, acc)));
  return sum + filterBytes(type, cur, prev, i, n, bpp, out);
#else
  return filterRowScalar(type, cur, prev, n, bpp, out);
#endif
}

int chooseFilter(const unsigned char *cur, const unsigned char *prev, size_t n, int bpp, unsigned char *out,
                 unsigned char *scratch) {
  int best = 0;
  uint64_t bestSum = UINT64_MAX;
  unsigned char *trial = scratch, *kept = out;
  for (int type = 0; type < 5; ++type) {
    const uint64_t sum = filterRow(type, cur, prev, n, bpp, trial);
    if (sum < bestSum) {
      bestSum = sum, best = type;
      std::swap(trial, kept);
    }
  }
  if (kept != out) std::memcpy(out, kept, n);
  return best;
}

} // namespace imagin::png
