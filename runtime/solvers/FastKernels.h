// Building blocks of the fast path (FastInterval.cpp, FirstRoot.cpp): Horner
// on a fixed degree with its rounding bound, signs beyond rounding, the
// quarter discriminant of a quadratic, and Halley's iteration on a monotone
// bracket. Internal to runtime/solvers/ (inline, no state).
//
// Every "is it zero" decision compares a value with the rounding-error bound
// of its own computation: no absolute epsilon.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

namespace imagin::fast {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A discriminant closer to zero than this many rounding units (squared: the
// error-free discriminant is accurate to eps^2 of its terms) could have the
// other sign.
constexpr double kDiscriminantUnits = 64;
// p at an approximate critical point must clear its rounding bound by this
// factor: the critical point is off by a few ulps, and near a flat extremum
// that could hide a pair of roots only where p is within ~its bound of zero.
constexpr double kCriticalUnits = 4;
// Halley from the false-position point of a monotone bracket converges in 2
// or 3 steps; a bisection step is taken whenever it leaves the bracket (the
// cap is a safety net only).
constexpr int kMaxSteps = 40;

// p, p', p'' and Higham's running error bound of p (the bound exactly as
// evaluateWithBound in Polynomial.h computes it), fully unrolled.
struct Value {
  double value, first, second, bound;
};

template <int N> inline Value evaluate(const double *c, double t) {
  double y = c[N], d1 = 0, d2 = 0, mu = std::fabs(y) * 0.5;
  const double at = std::fabs(t);
#pragma GCC unroll 8
  for (int i = N - 1; i >= 0; --i) {
    d2 = d2 * t + d1;
    d1 = d1 * t + y;
    y = y * t + c[i];
    mu = mu * at + std::fabs(y);
  }
  return {y, d1, 2 * d2, kEps * (2 * mu - std::fabs(y))};
}

// -1, +1, or 0 when |value| is within `units` times its rounding bound
// (also NaN and overflow: inf <= inf).
inline int signBeyond(const Value &v, double units) {
  if (!(std::fabs(v.value) > units * v.bound)) return 0;
  return v.value > 0 ? 1 : -1;
}

// The rounding error of x * y, exactly: a fused multiply-add where the target
// has one (without it std::fma is a library call, the fast path's largest
// cost), else Dekker's product by Veltkamp's split (exact while |x|, |y| stay
// below ~1e300; the callers scale to the unit range first).
inline double productError(double x, double y, double product) {
#if defined(__FMA__) || defined(__aarch64__)
  return std::fma(x, y, -product);
#else
  constexpr double kSplit = 134217729.0;   // 2^27 + 1
  const double cx = kSplit * x, xh = cx - (cx - x), xl = x - xh;
  const double cy = kSplit * y, yh = cy - (cy - y), yl = y - yh;
  return ((xh * yh - product) + xh * yl + xl * yh) + xl * yl;
#endif
}

// b^2 - 4ac accurate to eps^2 of its terms (Kahan: the products' rounding
// errors recovered exactly). `ambiguous` when its sign is not certain.
inline double accurateDiscriminant(double a, double b, double c, bool &ambiguous) {
  const double bb = b * b, ac4 = 4 * a * c;
  const double disc = (bb - ac4) + (productError(b, b, bb) - productError(4 * a, c, ac4));
  if (!(std::fabs(disc) > kDiscriminantUnits * kEps * kEps * (bb + std::fabs(ac4)))) ambiguous = true;
  return disc;
}

// The quarter discriminant B^2 - A C of A t^2 + 2 B t + C, for critical
// points (which need not be exact to the ulp: see kCriticalUnits). Plain
// products when the difference keeps at least 2^-20 of its terms (its
// relative error is then below 1e-10, which moves a critical point by far
// less than the 4x margin allows for); the error-free form otherwise, with
// the same ambiguity rule as accurateDiscriminant.
inline double quarterDiscriminant(double A, double B, double C, bool &ambiguous) {
  const double bb = B * B, ac = A * C;
  const double plain = bb - ac;
  if (std::fabs(plain) > 0x1p-20 * (bb + std::fabs(ac))) return plain;
  return 0.25 * accurateDiscriminant(A, 2 * B, C, ambiguous);
}

// The roots e0 <= e1 of A t^2 + 2 B t + C (A != 0) given its quarter
// discriminant disc > 0, without cancellation.
inline void quadraticPair(double A, double B, double C, double disc, double &e0, double &e1) {
  const double q = -(B + std::copysign(std::sqrt(disc), B));
  e0 = q / A;
  e1 = C / q;
  if (e0 > e1) std::swap(e0, e1);
}

// The root of p (degree N) in [lo, hi], where p is monotonic and changes
// sign (p(lo) = fLo has sign sLo, p(hi) = fHi). Halley's iteration (cubic
// convergence: from the false-position point, typically two steps and a
// confirming evaluation), kept in the bracket by bisection. Stops when p is
// zero within its rounding bound, the bracket is two ulps of the root (or
// floorWidth) wide, or a step moves less than two ulps.
template <int N>
inline double monotoneRoot(const double *c, double lo, double hi, double fLo, double fHi, int sLo,
                           double floorWidth, bool &converged) {
  double x = lo + (hi - lo) * (fLo / (fLo - fHi));
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int step = 0; step < kMaxSteps; ++step) {
    const Value v = evaluate<N>(c, x);
    if (std::fabs(v.value) <= v.bound) return x;   // p(x) is zero in this precision
    if ((v.value > 0) == (sLo > 0)) lo = x; else hi = x;
    const double width = hi - lo;
    const double magnitude = std::fabs(lo) > std::fabs(hi) ? std::fabs(lo) : std::fabs(hi);
    if (width <= 2 * kEps * magnitude || width <= floorWidth) return lo + 0.5 * width;
    // Halley's step 2 f f' / (2 f'^2 - f f'').
    const double denominator = 2 * v.first * v.first - v.value * v.second;
    double next = denominator != 0 ? x - 2 * v.value * v.first / denominator : lo + 0.5 * width;
    if (!(next > lo && next < hi)) next = lo + 0.5 * width;
    if (std::fabs(next - x) <= 2 * kEps * std::fabs(x)) return next;
    x = next;
  }
  converged = false;
  return x;
}

} // namespace imagin::fast
