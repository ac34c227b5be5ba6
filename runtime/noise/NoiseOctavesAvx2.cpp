// Four octaves of unblurred noise at once, one per lane: img_noise_octave
// (Noise.cpp) operation for operation. Every lane does the scalar code's IEEE
// operations on the same operands (floor, subtraction, the exact reduction
// modulo 2^32, the 32-bit hash, the exact lattice value, the cosine weight's
// Horner polynomial with separate multiply and add, the three lerps), so each
// octave's value and gradient are the same bits; tests/unit/noise checks them
// against the scalar octave. As in runtime/accel/SphereSetAvx2.cpp, each
// function carries the target attribute itself and the project stays
// baseline x86-64: this code runs only after available() checked the CPU.
#include "runtime/noise/NoiseOctavesAvx2.h"

#include "runtime/noise/CosineWeightSeries.h"

#include <cmath>
#include <cstdlib>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IMAGIN_NOISE_AVX2 1
#define IMAGIN_AVX2 __attribute__((target("avx2")))
#endif

namespace imagin::noise_avx2 {

#if IMAGIN_NOISE_AVX2

bool available() {
  static const bool yes = __builtin_cpu_supports("avx2") && !std::getenv("IMAGIN_NO_AVX2");
  return yes;
}

namespace {

// mix32 of Noise.cpp on four lanes.
IMAGIN_AVX2 inline __m128i mix4(__m128i h) {
  h = _mm_xor_si128(h, _mm_srli_epi32(h, 16));
  h = _mm_mullo_epi32(h, _mm_set1_epi32(int(0x7feb352dU)));
  h = _mm_xor_si128(h, _mm_srli_epi32(h, 15));
  h = _mm_mullo_epi32(h, _mm_set1_epi32(int(0x846ca68bU)));
  return _mm_xor_si128(h, _mm_srli_epi32(h, 16));
}

// hashToValue: (2 top - (2^24 - 1)) 2^-24 with top = h >> 8, every step exact.
IMAGIN_AVX2 inline __m256d value4(__m128i h) {
  __m256d top = _mm256_cvtepi32_pd(_mm_srli_epi32(h, 8));   // < 2^24: exact as int32
  return _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(_mm256_set1_pd(2.0), top), _mm256_set1_pd(16777215.0)),
                       _mm256_set1_pd(0x1p-24));
}

// splitAxis: t = X - floor(X) and the cell floor(X) mod 2^32 by the scalar
// code's exact steps; m in [0, 2^32) is an integer, so m - 2^31 converts to
// int32 exactly and flipping the sign bit gives static_cast<uint32_t>(m).
IMAGIN_AVX2 inline void split4(__m256d X, __m256d &t, __m128i &cell) {
  __m256d f = _mm256_floor_pd(X);
  t = _mm256_sub_pd(X, f);
  __m256d m = _mm256_sub_pd(
      f, _mm256_mul_pd(_mm256_set1_pd(0x1p32), _mm256_floor_pd(_mm256_mul_pd(f, _mm256_set1_pd(0x1p-32)))));
  __m128i shifted = _mm256_cvttpd_epi32(_mm256_sub_pd(m, _mm256_set1_pd(0x1p31)));
  cell = _mm_xor_si128(shifted, _mm_set1_epi32(int(0x80000000U)));
}

IMAGIN_AVX2 inline __m256d series4(const double (&c)[10], __m256d u) {
  __m256d acc = _mm256_set1_pd(c[9]);
  for (int n = 8; n >= 0; --n) acc = _mm256_add_pd(_mm256_set1_pd(c[n]), _mm256_mul_pd(u, acc));
  return acc;
}

// img_cosine_weight and its derivative on t in [0, 1) (t = X - floor(X) is
// never NaN or outside [0, 1] here, so the clamp is the identity).
IMAGIN_AVX2 inline void cosine4(__m256d t, __m256d &s, __m256d &ds, bool derivative) {
  const __m256d one = _mm256_set1_pd(1.0);
  __m256d x = _mm256_min_pd(_mm256_max_pd(t, _mm256_setzero_pd()), one);
  __m256d low = _mm256_cmp_pd(x, _mm256_set1_pd(0.5), _CMP_LE_OQ);
  __m256d r = _mm256_blendv_pd(_mm256_sub_pd(one, x), x, low);
  __m256d u = _mm256_mul_pd(r, r);
  __m256d p = _mm256_mul_pd(u, series4(kCosineA, u));
  s = _mm256_blendv_pd(_mm256_sub_pd(one, p), p, low);
  ds = derivative ? _mm256_mul_pd(r, series4(kCosineB, u)) : _mm256_setzero_pd();
}

IMAGIN_AVX2 inline __m256d lerp4(__m256d a, __m256d b, __m256d s) {
  return _mm256_add_pd(a, _mm256_mul_pd(s, _mm256_sub_pd(b, a)));
}

IMAGIN_AVX2 inline bool allFinite(__m256d v) {
  // |v| < inf, false for NaN.
  __m256d a = _mm256_andnot_pd(_mm256_set1_pd(-0.0), v);
  return _mm256_movemask_pd(_mm256_cmp_pd(a, _mm256_set1_pd(INFINITY), _CMP_LT_OQ)) == 0xf;
}

} // namespace

IMAGIN_AVX2 bool octaves4(const double X[4], const double Y[4], const double Z[4], uint32_t first, bool cosine,
                          double e[4], double grad[12]) {
  __m256d x = _mm256_loadu_pd(X), y = _mm256_loadu_pd(Y), z = _mm256_loadu_pd(Z);
  if (!allFinite(x) || !allFinite(y) || !allFinite(z)) return false;
  __m256d tx, ty, tz;
  __m128i cx, cy, cz;
  split4(x, tx, cx);
  split4(y, ty, cy);
  split4(z, tz, cz);

  // The octave seeds (octave + 1) * 0x9e3779b9, then the lattice values of
  // the cell's 8 corners, coordinate by coordinate as gatherLattice<2> does.
  __m128i octave = _mm_add_epi32(_mm_set1_epi32(int(first)), _mm_setr_epi32(0, 1, 2, 3));
  __m128i seed = _mm_mullo_epi32(_mm_add_epi32(octave, _mm_set1_epi32(1)), _mm_set1_epi32(int(0x9e3779b9U)));
  const __m128i one = _mm_set1_epi32(1);
  __m128i hx[2] = {mix4(_mm_xor_si128(seed, cx)), mix4(_mm_xor_si128(seed, _mm_add_epi32(cx, one)))};
  __m128i cyb[2] = {cy, _mm_add_epi32(cy, one)}, czc[2] = {cz, _mm_add_epi32(cz, one)};
  __m256d v[2][2][2];
  for (int b = 0; b < 2; ++b)
    for (int a = 0; a < 2; ++a) {
      __m128i hxy = mix4(_mm_xor_si128(hx[a], cyb[b]));
      for (int c = 0; c < 2; ++c) v[c][b][a] = value4(mix4(_mm_xor_si128(hxy, czc[c])));
    }

  __m256d sX, dsX, sY, dsY, sZ, dsZ;
  if (cosine) {
    cosine4(tx, sX, dsX, grad != nullptr);
    cosine4(ty, sY, dsY, grad != nullptr);
    cosine4(tz, sZ, dsZ, grad != nullptr);
  } else {
    sX = tx, sY = ty, sZ = tz;
    dsX = dsY = dsZ = _mm256_set1_pd(1.0);
  }

  // Along x, then y, then z: the scalar code's expressions.
  __m256d dx00 = _mm256_sub_pd(v[0][0][1], v[0][0][0]), x00 = _mm256_add_pd(v[0][0][0], _mm256_mul_pd(sX, dx00));
  __m256d dx10 = _mm256_sub_pd(v[0][1][1], v[0][1][0]), x10 = _mm256_add_pd(v[0][1][0], _mm256_mul_pd(sX, dx10));
  __m256d dx01 = _mm256_sub_pd(v[1][0][1], v[1][0][0]), x01 = _mm256_add_pd(v[1][0][0], _mm256_mul_pd(sX, dx01));
  __m256d dx11 = _mm256_sub_pd(v[1][1][1], v[1][1][0]), x11 = _mm256_add_pd(v[1][1][0], _mm256_mul_pd(sX, dx11));
  __m256d dy0 = _mm256_sub_pd(x10, x00), y0 = _mm256_add_pd(x00, _mm256_mul_pd(sY, dy0));
  __m256d dy1 = _mm256_sub_pd(x11, x01), y1 = _mm256_add_pd(x01, _mm256_mul_pd(sY, dy1));
  __m256d dz = _mm256_sub_pd(y1, y0);
  _mm256_storeu_pd(e, _mm256_add_pd(y0, _mm256_mul_pd(sZ, dz)));

  if (grad) {
    __m256d deX = lerp4(lerp4(dx00, dx10, sY), lerp4(dx01, dx11, sY), sZ);
    __m256d deY = lerp4(dy0, dy1, sZ);
    alignas(32) double gx[4], gy[4], gz[4];
    _mm256_store_pd(gx, _mm256_mul_pd(deX, dsX));
    _mm256_store_pd(gy, _mm256_mul_pd(deY, dsY));
    _mm256_store_pd(gz, _mm256_mul_pd(dz, dsZ));
    for (int i = 0; i < 4; ++i) {
      grad[3 * i] = gx[i];
      grad[3 * i + 1] = gy[i];
      grad[3 * i + 2] = gz[i];
    }
  }
  return true;
}

#else

bool available() { return false; }
bool octaves4(const double *, const double *, const double *, uint32_t, bool, double *, double *) { return false; }

#endif

} // namespace imagin::noise_avx2
