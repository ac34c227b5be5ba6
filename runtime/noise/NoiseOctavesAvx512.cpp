// Eight octaves of unblurred noise at once, one per lane: img_noise_octave
// (Noise.cpp) operation for operation, as the four-lane kernel
// (NoiseOctavesAvx2.cpp) does it. Each lane does the scalar code's IEEE
// operations on the same operands (floor, subtraction, the exact reduction
// modulo 2^32, the 32-bit hash, the exact lattice value, the cosine weight's
// Horner polynomial with separate multiply and add, the three lerps), so each
// octave's value and gradient are the same bits; tests/unit/noise checks them
// against the scalar octave. The project is built with -ffp-contract=off, so
// no multiply and add here is fused. Each function carries its target
// attribute and the project stays baseline x86-64: this code runs only after
// available() checked the CPU.
#include "runtime/noise/NoiseOctavesAvx512.h"

#include "runtime/noise/CosineWeightSeries.h"
#include "runtime/noise/NoiseOctavesAvx2.h"

#include <cmath>
#include <cstdlib>

#if defined(__x86_64__)
// GCC 12's AVX-512 headers start some intrinsics from an "undefined" register
// and then warn that it may be used uninitialised; it is not.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#define IMAGIN_NOISE_AVX512 1
#define IMAGIN_AVX512 __attribute__((target("avx512f,avx2")))
#endif

namespace imagin::noise_avx512 {

#if IMAGIN_NOISE_AVX512

bool available() {
  static const bool yes =
      noise_avx2::available() && __builtin_cpu_supports("avx512f") && !std::getenv("IMAGIN_NO_AVX512");
  return yes;
}

namespace {

// mix32 of Noise.cpp on eight lanes.
IMAGIN_AVX512 inline __m256i mix8(__m256i h) {
  h = _mm256_xor_si256(h, _mm256_srli_epi32(h, 16));
  h = _mm256_mullo_epi32(h, _mm256_set1_epi32(int(0x7feb352dU)));
  h = _mm256_xor_si256(h, _mm256_srli_epi32(h, 15));
  h = _mm256_mullo_epi32(h, _mm256_set1_epi32(int(0x846ca68bU)));
  return _mm256_xor_si256(h, _mm256_srli_epi32(h, 16));
}

// hashToValue: (2 top - (2^24 - 1)) 2^-24 with top = h >> 8, every step exact.
IMAGIN_AVX512 inline __m512d value8(__m256i h) {
  __m512d top = _mm512_cvtepi32_pd(_mm256_srli_epi32(h, 8));   // < 2^24: exact as int32
  return _mm512_mul_pd(_mm512_sub_pd(_mm512_mul_pd(_mm512_set1_pd(2.0), top), _mm512_set1_pd(16777215.0)),
                       _mm512_set1_pd(0x1p-24));
}

// splitAxis: t = X - floor(X) and the cell floor(X) mod 2^32 by the scalar
// code's exact steps; m in [0, 2^32) is an integer, so m - 2^31 converts to
// int32 exactly and flipping the sign bit gives static_cast<uint32_t>(m).
IMAGIN_AVX512 inline void split8(__m512d X, __m512d &t, __m256i &cell) {
  constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
  __m512d f = _mm512_roundscale_pd(X, kFloor);
  t = _mm512_sub_pd(X, f);
  __m512d m = _mm512_sub_pd(
      f, _mm512_mul_pd(_mm512_set1_pd(0x1p32), _mm512_roundscale_pd(_mm512_mul_pd(f, _mm512_set1_pd(0x1p-32)), kFloor)));
  __m256i shifted = _mm512_cvttpd_epi32(_mm512_sub_pd(m, _mm512_set1_pd(0x1p31)));
  cell = _mm256_xor_si256(shifted, _mm256_set1_epi32(int(0x80000000U)));
}

IMAGIN_AVX512 inline __m512d series8(const double (&c)[10], __m512d u) {
  __m512d acc = _mm512_set1_pd(c[9]);
  for (int n = 8; n >= 0; --n) acc = _mm512_add_pd(_mm512_set1_pd(c[n]), _mm512_mul_pd(u, acc));
  return acc;
}

// img_cosine_weight and its derivative on t in [0, 1) (t = X - floor(X) is
// never NaN or outside [0, 1] here, so the clamp is the identity).
IMAGIN_AVX512 inline void cosine8(__m512d t, __m512d &s, __m512d &ds, bool derivative) {
  const __m512d one = _mm512_set1_pd(1.0);
  __m512d x = _mm512_min_pd(_mm512_max_pd(t, _mm512_setzero_pd()), one);
  __mmask8 low = _mm512_cmp_pd_mask(x, _mm512_set1_pd(0.5), _CMP_LE_OQ);
  __m512d r = _mm512_mask_blend_pd(low, _mm512_sub_pd(one, x), x);
  __m512d u = _mm512_mul_pd(r, r);
  __m512d p = _mm512_mul_pd(u, series8(kCosineA, u));
  s = _mm512_mask_blend_pd(low, _mm512_sub_pd(one, p), p);
  ds = derivative ? _mm512_mul_pd(r, series8(kCosineB, u)) : _mm512_setzero_pd();
}

IMAGIN_AVX512 inline __m512d lerp8(__m512d a, __m512d b, __m512d s) {
  return _mm512_add_pd(a, _mm512_mul_pd(s, _mm512_sub_pd(b, a)));
}

IMAGIN_AVX512 inline bool allFinite(__m512d v) {
  // |v| < inf, false for NaN.
  return _mm512_cmp_pd_mask(_mm512_abs_pd(v), _mm512_set1_pd(INFINITY), _CMP_LT_OQ) == 0xff;
}

} // namespace

IMAGIN_AVX512 bool octaves8(const double X[8], const double Y[8], const double Z[8], uint32_t first, bool cosine,
                            double e[8], double grad[24]) {
  __m512d x = _mm512_loadu_pd(X), y = _mm512_loadu_pd(Y), z = _mm512_loadu_pd(Z);
  if (!allFinite(x) || !allFinite(y) || !allFinite(z)) return false;
  __m512d tx, ty, tz;
  __m256i cx, cy, cz;
  split8(x, tx, cx);
  split8(y, ty, cy);
  split8(z, tz, cz);

  // The octave seeds (octave + 1) * 0x9e3779b9, then the lattice values of
  // the cell's 8 corners, coordinate by coordinate as gatherLattice<2> does.
  __m256i octave = _mm256_add_epi32(_mm256_set1_epi32(int(first)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  __m256i seed = _mm256_mullo_epi32(_mm256_add_epi32(octave, _mm256_set1_epi32(1)), _mm256_set1_epi32(int(0x9e3779b9U)));
  const __m256i one = _mm256_set1_epi32(1);
  __m256i hx[2] = {mix8(_mm256_xor_si256(seed, cx)), mix8(_mm256_xor_si256(seed, _mm256_add_epi32(cx, one)))};
  __m256i cyb[2] = {cy, _mm256_add_epi32(cy, one)}, czc[2] = {cz, _mm256_add_epi32(cz, one)};
  __m512d v[2][2][2];
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      __m256i hxy = mix8(_mm256_xor_si256(hx[a], cyb[b]));
      for (int c = 0; c < 2; ++c) v[c][b][a] = value8(mix8(_mm256_xor_si256(hxy, czc[c])));
    }

  __m512d sX, dsX, sY, dsY, sZ, dsZ;
  if (cosine) {
    cosine8(tx, sX, dsX, grad != nullptr);
    cosine8(ty, sY, dsY, grad != nullptr);
    cosine8(tz, sZ, dsZ, grad != nullptr);
  } else {
    sX = tx, sY = ty, sZ = tz;
    dsX = dsY = dsZ = _mm512_set1_pd(1.0);
  }

  // Along x, then y, then z: the scalar code's expressions.
  __m512d dx00 = _mm512_sub_pd(v[0][0][1], v[0][0][0]), x00 = _mm512_add_pd(v[0][0][0], _mm512_mul_pd(sX, dx00));
  __m512d dx10 = _mm512_sub_pd(v[0][1][1], v[0][1][0]), x10 = _mm512_add_pd(v[0][1][0], _mm512_mul_pd(sX, dx10));
  __m512d dx01 = _mm512_sub_pd(v[1][0][1], v[1][0][0]), x01 = _mm512_add_pd(v[1][0][0], _mm512_mul_pd(sX, dx01));
  __m512d dx11 = _mm512_sub_pd(v[1][1][1], v[1][1][0]), x11 = _mm512_add_pd(v[1][1][0], _mm512_mul_pd(sX, dx11));
  __m512d dy0 = _mm512_sub_pd(x10, x00), y0 = _mm512_add_pd(x00, _mm512_mul_pd(sY, dy0));
  __m512d dy1 = _mm512_sub_pd(x11, x01), y1 = _mm512_add_pd(x01, _mm512_mul_pd(sY, dy1));
  __m512d dz = _mm512_sub_pd(y1, y0);
  _mm512_storeu_pd(e, _mm512_add_pd(y0, _mm512_mul_pd(sZ, dz)));

  if (grad) {
    __m512d deX = lerp8(lerp8(dx00, dx10, sY), lerp8(dx01, dx11, sY), sZ);
    __m512d deY = lerp8(dy0, dy1, sZ);
    alignas(64) double gx[8], gy[8], gz[8];
    _mm512_store_pd(gx, _mm512_mul_pd(deX, dsX));
    _mm512_store_pd(gy, _mm512_mul_pd(deY, dsY));
    _mm512_store_pd(gz, _mm512_mul_pd(dz, dsZ));
    for (int i = 0; i < 8; ++i) {
      grad[3 * i] = gx[i];
      grad[3 * i + 1] = gy[i];
      grad[3 * i + 2] = gz[i];
    }
  }
  return true;
}

#else

bool available() { return false; }
bool octaves8(const double *, const double *, const double *, uint32_t, bool, double *, double *) { return false; }

#endif

} // namespace imagin::noise_avx512
