// The cosine weight by its Taylor polynomial (docs/noise.md, "Cosine weight").
//
// On [0, 1/2], s(t) = (1 - cos(pi t)) / 2 = sum_{n=1..10} a_n t^(2n) with
// a_n = (-1)^(n+1) pi^(2n) / (2 (2n)!); the first omitted term is below 1e-17
// there. On (1/2, 1] the symmetry s(t) = 1 - s(1 - t) is used (1 - t is exact
// there), so the polynomial is only ever evaluated where it converges fast.
// The coefficients are the nearest doubles to the exact values (computed with
// 200-bit arithmetic), written in hexadecimal so that no decimal conversion
// can change them.
#include "runtime/noise/CosineWeight.h"
#include "runtime/noise/CosineWeightSeries.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace {

using imagin::kCosineA;
using imagin::kCosineB;

// Horner in u = t^2, highest coefficient first.
double series(const double (&c)[10], double u) {
  double acc = c[9];
  for (int n = 8; n >= 0; --n) acc = c[n] + u * acc;
  return acc;
}

double clampUnit(double t) {
  // NaN goes to 0 (non-finite inputs count as 0 in per-hit code).
  if (!(t > 0)) return 0;
  if (t > 1) return 1;
  return t;
}

} // namespace

extern "C" double img_cosine_weight(double t) {
  t = clampUnit(t);
  if (t <= 0.5) return t * t * series(kCosineA, t * t);
  double r = 1 - t;   // exact for t in [1/2, 1]
  return 1 - r * r * series(kCosineA, r * r);
}

extern "C" double img_cosine_weight_derivative(double t) {
  t = clampUnit(t);
  // The derivative is symmetric: s'(t) = s'(1 - t).
  double r = t <= 0.5 ? t : 1 - t;
  return r * series(kCosineB, r * r);
}

namespace imagin {

#if defined(__SSE2__)
namespace {
// Two lanes of SSE2 (baseline x86-64), each rounding as the scalar code does:
// separate multiply and add, the same operands in the same order.
struct Weights2 {
  __m128d s, ds;
};

__attribute__((always_inline)) inline __m128d series2(const double (&c)[10], __m128d u) {
  __m128d acc = _mm_set1_pd(c[9]);
  for (int n = 8; n >= 0; --n) acc = _mm_add_pd(_mm_set1_pd(c[n]), _mm_mul_pd(u, acc));
  return acc;
}

__m128d select2(__m128d mask, __m128d a, __m128d b) {
  return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}

__attribute__((always_inline)) inline Weights2 weights2(__m128d t, bool derivative) {
  const __m128d one = _mm_set1_pd(1.0);
  // clampUnit: maxpd returns its second operand when the first is NaN or not
  // greater, so NaN and t <= 0 give +0; then minpd caps at 1.
  __m128d x = _mm_min_pd(_mm_max_pd(t, _mm_setzero_pd()), one);
  __m128d low = _mm_cmple_pd(x, _mm_set1_pd(0.5));
  __m128d r = select2(low, x, _mm_sub_pd(one, x));   // 1 - x is exact for x in [1/2, 1]
  __m128d u = _mm_mul_pd(r, r);
  __m128d p = _mm_mul_pd(u, series2(kCosineA, u));
  Weights2 w;
  w.s = select2(low, p, _mm_sub_pd(one, p));
  w.ds = derivative ? _mm_mul_pd(r, series2(kCosineB, u)) : _mm_setzero_pd();
  return w;
}
} // namespace

void cosineWeights4(const double t[4], double s[4], double ds[4]) {
  Weights2 a = weights2(_mm_loadu_pd(t), ds != nullptr), b = weights2(_mm_loadu_pd(t + 2), ds != nullptr);
  _mm_storeu_pd(s, a.s);
  _mm_storeu_pd(s + 2, b.s);
  if (ds) {
    _mm_storeu_pd(ds, a.ds);
    _mm_storeu_pd(ds + 2, b.ds);
  }
}
#else
void cosineWeights4(const double t[4], double s[4], double ds[4]) {
  for (int i = 0; i < 4; ++i) {
    s[i] = img_cosine_weight(t[i]);
    if (ds) ds[i] = img_cosine_weight_derivative(t[i]);
  }
}
#endif

} // namespace imagin
