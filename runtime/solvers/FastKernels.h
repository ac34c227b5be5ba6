// Building blocks of the fast path (FastInterval.cpp, FirstRoot.cpp): Horner
// on a fixed degree with its rounding bound, signs beyond rounding, the
// discriminants of a quadratic, the Bernstein sign variations of a cubic or
// quartic on an interval, and a third-order iteration on a bracket holding
// one sign change. Internal to runtime/solvers/ (inline, no state).
//
// Every "is it zero" decision compares a value with the rounding-error bound
// of its own computation: no absolute epsilon.
#pragma once

#include <algorithm>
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
// Householder's step from a good start converges in 1 to 3 steps; a
// bisection step is taken whenever it leaves the bracket (the cap is a
// safety net only: running into it makes the answer untrusted).
constexpr int kMaxSteps = 40;

// p, p', p'' and Higham's running error bound of p (the bound exactly as
// evaluateWithBound in Polynomial.h computes it), fully unrolled.
struct Value {
  double value, first, second, bound;
};

template <int N> [[gnu::always_inline]] inline Value evaluate(const double *c, double t) {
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

// The real roots of a t^2 + b t + c (a != 0) in [t0, t1], ascending, into
// roots[0..1]; the count. `trusted` is cleared (and 0 returned) where the
// robust path must decide: a tangent or near miss, or a leading term that
// underflows when the coefficients are scaled.
inline int quadraticRootsInInterval(double a, double b, double c, double t0, double t1, double *roots,
                                    bool &trusted) {
  // Far outside the unit range b^2 and 4ac would overflow or underflow: scale
  // all three by a power of two (exact; the roots do not change).
  const double largest = std::max(std::fabs(a), std::max(std::fabs(b), std::fabs(c)));
  if (largest > 0x1p480 || largest < 0x1p-480) {
    const int e = std::ilogb(largest);
    a = std::ldexp(a, -e);
    b = std::ldexp(b, -e);
    c = std::ldexp(c, -e);
    if (a == 0) {   // the leading term underflowed: let the robust path decide
      trusted = false;
      return 0;
    }
  }
  bool ambiguous = false;
  const double disc = accurateDiscriminant(a, b, c, ambiguous);
  if (ambiguous) {   // a tangent (double root) or a near miss: the robust path decides
    trusted = false;
    return 0;
  }
  if (disc < 0) return 0;
  // disc > 0 beyond rounding, so sqrt(disc) > 0 and q != 0.
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double r0 = q / a, r1 = c / q;
  if (r0 > r1) std::swap(r0, r1);
  int n = 0;
  if (r0 >= t0 && r0 <= t1) roots[n++] = r0;
  if (r1 >= t0 && r1 <= t1) roots[n++] = r1;
  return n;
}

// Whether the fast paths may take the polynomial at all: a degree they
// handle (up to maxDegree), finite coefficients and interval, and a nonzero
// leading coefficient (degree 0 aside). Finiteness without a branch per
// value: x - x is exactly 0 for a finite x and NaN for an infinity or a NaN,
// so the sum of those differences is 0 exactly when every value is finite.
inline bool fastInputUsable(const double *coeffs, int degree, int maxDegree, double t0, double t1) {
  if (degree < 0 || degree > maxDegree) return false;
  double zero = (t0 - t0) + (t1 - t1);
  for (int i = 0; i <= degree; ++i) zero += coeffs[i] - coeffs[i];
  return zero == 0 && t0 <= t1 && !(degree >= 1 && coeffs[degree] == 0);
}

// The same for a polynomial of exactly degree N (the shapes' cubics and
// quartics), unrolled: the entry check of the degree-specific entry points.
template <int N> [[gnu::always_inline]] inline bool fastInputUsable(const double *coeffs, double t0, double t1) {
  double zero = (t0 - t0) + (t1 - t1);
#pragma GCC unroll 8
  for (int i = 0; i <= N; ++i) zero += coeffs[i] - coeffs[i];
  return zero == 0 && t0 <= t1 && coeffs[N] != 0;
}

// Whether p(x + h) is within p's rounding bound at x, so that the evaluation
// confirming a step h can be skipped. A polynomial of degree <= 4 equals its
// Taylor expansion at x, p(x + h) = f + h (f' + h (f''/2 + h (f'''/6 + h f''''/24))),
// whose terms after a converging step are all small, so this sum is exact to
// a few rounding units of |f| + |h f'|; accepted when that, on top of |sum|,
// stays within the bound (then |p(x + h)| is within twice the bound, as after
// a confirming evaluation that found p zero in this precision).
template <int N> inline bool stepLandsOnZero(const double *c, double x, double h, const Value &v) {
  static_assert(N == 3 || N == 4, "written for cubics and quartics");
  const double third = N == 3 ? 6 * c[3] : 24 * c[4] * x + 6 * c[3];
  const double fourthOver24 = N == 3 ? 0 : c[4];
  const double sum = v.value + h * (v.first + h * (0.5 * v.second + h * (third * (1.0 / 6) + h * fourthOver24)));
  return std::fabs(sum) + 4 * kEps * (std::fabs(v.value) + std::fabs(h * v.first)) <= v.bound;
}

// C(k, i) / C(n, i) for n <= 4: the weights that turn the scaled power
// coefficients a_i h^i of p(t0 + h x) into its Bernstein coefficients on
// x in [0, 1], b_k = sum_{i <= k} C(k, i) / C(n, i) a_i h^i.
struct BernsteinWeights {
  double w[5][5][5];
  constexpr BernsteinWeights() : w{} {
    for (int n = 1; n <= 4; ++n)
      for (int k = 0; k <= n; ++k)
        for (int i = 0; i <= k; ++i) w[n][k][i] = binomial(k, i) / binomial(n, i);
  }
  static constexpr double binomial(int n, int k) {
    double b = 1;
    for (int j = 0; j < k; ++j) b = b * (n - j) / (j + 1);
    return b;
  }
};
inline constexpr BernsteinWeights kBernsteinWeights{};

// The Bernstein coefficients of p (degree N) on [t0, t1] and how many times
// their signs change, or -1 when one of them is within a bound on its
// rounding error (8 (n + 2) eps times the sum of its terms' magnitudes, the
// same test as IntervalRoots.h's certainlyNoRootInInterval, written out for
// one degree: a dozen or two flops; the shapes solve from t0 = 0, where there
// is no Taylor shift to do). By Descartes' rule of signs for the Bernstein
// basis the number of roots in (t0, t1) is the count minus an even number:
// 0 proves there is none, 1 that there is exactly one, with b_0 = p(t0) and
// b_N = p(t1) of opposite signs.
template <int N> struct BernsteinSigns {
  int variations;
  double first, last;   // b_0 and b_N (p at t0 and t1, to rounding)
  // Where the control polygon crosses zero at its last sign change: with one
  // variation, a start for the iteration that uses the interior coefficients.
  double crossing;
};

// The Taylor coefficients a (and their magnitudes m) of p(t0 + h s) from
// those of p(t0 + s): a_i h^i.
template <int N> [[gnu::always_inline]] inline void scaleToInterval(double *a, double *m, double h) {
  double power = h;
#pragma GCC unroll 8
  for (int i = 1; i <= N; ++i) {
    a[i] *= power;
    m[i] *= power;
    power *= h;
  }
}

template <int N> [[gnu::always_inline]] inline BernsteinSigns<N> bernsteinSigns(const double *c, double t0, double t1) {
  double a[N + 1], m[N + 1];
#pragma GCC unroll 8
  for (int i = 0; i <= N; ++i) {
    a[i] = c[i];
    m[i] = std::fabs(c[i]);
  }
  if (t0 != 0) {   // the Taylor shift to t0 (Horner steps), with the magnitudes of the terms
    const double at0 = std::fabs(t0);
#pragma GCC unroll 8
    for (int k = 0; k < N; ++k)
#pragma GCC unroll 8
      for (int i = N - 1; i >= k; --i) {
        a[i] = a[i] + t0 * a[i + 1];
        m[i] = m[i] + at0 * m[i + 1];
      }
  }
  const double h = t1 - t0;
  scaleToInterval<N>(a, m, h);
  const double unit = kEps * 8 * (N + 2);
  BernsteinSigns<N> out{-1, a[0], 0, 0};
  if (!(std::fabs(a[0]) > unit * m[0])) return out;
  bool positive = a[0] > 0;
  int variations = 0, change = 0;
  double b = a[0], previous = a[0], before = 0, after = 0;
#pragma GCC unroll 8
  for (int k = 1; k <= N; ++k) {
    double mb = m[0];
    b = a[0];
#pragma GCC unroll 8
    for (int i = 1; i <= k; ++i) {
      b += kBernsteinWeights.w[N][k][i] * a[i];
      mb += kBernsteinWeights.w[N][k][i] * m[i];
    }
    if (!(std::fabs(b) > unit * mb)) return out;
    if ((b > 0) != positive) {
      ++variations;
      positive = !positive;
      change = k;
      before = previous;
      after = b;
    }
    previous = b;
  }
  out.variations = variations;
  out.last = b;
  // Control point k sits at t0 + h k / N; the polygon's edge from k - 1 to k
  // crosses zero at the fraction before / (before - after) of it.
  if (variations > 0) out.crossing = t0 + h * ((change - 1) + before / (before - after)) * (1.0 / N);
  return out;
}

// Certain signs also prove the input finite: a NaN or an infinity among the
// coefficients or the ends reaches every coefficient or the bound (NaN, or
// an infinite bound no coefficient can exceed), so the degree-specific entry
// points run this before their input check, which only the calls it does not
// settle need.
//
// The cubic's version (the prism's walls and the surface of revolution's
// segments), lean: the Taylor coefficients at t0 as three independent Horner
// chains, one rounding bound for all four Bernstein coefficients, and the
// sign changes counted with selects (no branch on the data before the one
// that dispatches on the count: those calls mix no root and one root). The
// bound: the magnitude the generic loop gives b_k, sum_i w_ki m_i with
// w_ki <= 1, is at most sum_i m_i = sum_j |c_j| (|t0| + h)^j =: S (the
// binomial expansion of the shifted magnitudes), and each b_k is a few
// roundings on terms of at most that size, so |b_k| > 40 eps S is a sign
// beyond rounding; S is one Horner chain on |c| instead of a magnitude per
// coefficient (S bounds every per-coefficient magnitude, so the test is at
// least as strict as the generic one). Measured slower for the
// torus's quartics in the select form, which keep the loop.
template <> [[gnu::always_inline]] inline BernsteinSigns<3> bernsteinSigns<3>(const double *c, double t0, double t1) {
  const double h = t1 - t0;
  double a0 = c[0], a1 = c[1], a2 = c[2];
  if (t0 != 0) {   // the prism's walls, solved on [-margin, 1 + margin]
    a2 = 3 * c[3] * t0 + c[2];                   // p''(t0) / 2
    a1 = (3 * c[3] * t0 + 2 * c[2]) * t0 + c[1]; // p'(t0)
    a0 = ((c[3] * t0 + c[2]) * t0 + c[1]) * t0 + c[0];
  }
  const double h2 = h * h;
  a1 *= h;
  a2 *= h2;
  const double a3 = c[3] * (h2 * h);
  const double reach = std::fabs(t0) + h;
  const double bound = kEps * 40 *
      (((std::fabs(c[3]) * reach + std::fabs(c[2])) * reach + std::fabs(c[1])) * reach + std::fabs(c[0]));
  double b[4];
  b[0] = a0;
  b[1] = a0 + a1 * (1.0 / 3);
  b[2] = a0 + (2 * a1 + a2) * (1.0 / 3);
  b[3] = ((a0 + a1) + a2) + a3;
  BernsteinSigns<3> out{-1, a0, 0, 0};
  const bool certain = (std::fabs(b[0]) > bound) & (std::fabs(b[1]) > bound) & (std::fabs(b[2]) > bound) &
                       (std::fabs(b[3]) > bound);
  if (!certain) return out;
  int variations = 0;
  double before = 0, after = 0, change = 0;
#pragma GCC unroll 8
  for (int k = 1; k <= 3; ++k) {
    const bool flips = (b[k] > 0) != (b[k - 1] > 0);
    variations += flips;
    before = flips ? b[k - 1] : before;   // the last change wins
    after = flips ? b[k] : after;
    change = flips ? double(k) : change;
  }
  out.variations = variations;
  out.last = b[3];
  if (variations > 0) out.crossing = t0 + h * ((change - 1) + before / (before - after)) * (1.0 / 3);
  return out;
}

// The root of p (degree N) in [lo, hi], where p changes sign exactly once
// (monotonic there, or known by the Bernstein signs to hold one root; p(lo) =
// fLo has sign sLo, p(hi) = fHi). From `start` when it lies inside (the
// control polygon's crossing), else the false-position point, Householder's
// third-order step (quartic convergence), kept in the bracket by bisection.
// Stops when p is zero within its rounding bound, when the exact Taylor
// check says the step lands there (stepLandsOnZero), when the bracket is two
// ulps of the root (or floorWidth) wide, or when a step moves less than two
// ulps. `converged` turns false only at the step cap.
template <int N>
inline double monotoneRoot(const double *c, double lo, double hi, double fLo, double fHi, int sLo,
                           double floorWidth, bool &converged, double start = NAN) {
  double x = start > lo && start < hi ? start : lo + (hi - lo) * (fLo / (fLo - fHi));
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int step = 0; step < kMaxSteps; ++step) {
    const Value v = evaluate<N>(c, x);
    if (std::fabs(v.value) <= v.bound) return x;   // p(x) is zero in this precision
    if ((v.value > 0) == (sLo > 0)) lo = x; else hi = x;
    const double width = hi - lo;
    const double magnitude = std::fabs(lo) > std::fabs(hi) ? std::fabs(lo) : std::fabs(hi);
    if (width <= 2 * kEps * magnitude || width <= floorWidth) return lo + 0.5 * width;
    // Householder's third-order step (quartic convergence; p''' is one
    // multiply-add for these degrees): h = -f (6 f'^2 - 3 f f'') /
    // (6 f'^3 - 6 f f' f'' + f^2 f''').
    const double f = v.value, f1 = v.first, f2 = v.second;
    const double f3 = N == 3 ? 6 * c[3] : 24 * c[4] * x + 6 * c[3];
    const double denominator = 6 * f1 * f1 * f1 - 6 * f * f1 * f2 + f * f * f3;
    double next = denominator != 0 ? x - f * (6 * f1 * f1 - 3 * f * f2) / denominator : lo + 0.5 * width;
    if (!(next > lo && next < hi)) {
      next = lo + 0.5 * width;
    } else if (stepLandsOnZero<N>(c, x, next - x, v)) {
      return next;
    }
    if (std::fabs(next - x) <= 2 * kEps * std::fabs(x)) return next;
    x = next;
  }
  converged = false;
  return x;
}

// Householder's third-order step from x, where p has the values v (as in
// monotoneRoot): the next iterate, NaN or infinite when the denominator
// vanishes (the callers' checks then fail).
template <int N> [[gnu::always_inline]] inline double householderStep(const double *c, double x, const Value &v) {
  const double f = v.value, f1 = v.first, f2 = v.second;
  const double f3 = N == 3 ? 6 * c[3] : 24 * c[4] * x + 6 * c[3];
  return x - f * (6 * f1 * f1 - 3 * f * f2) / (6 * f1 * f1 * f1 - 6 * f * f1 * f2 + f * f * f3);
}

// The one root of the cubic p on [t0, t1] when its Bernstein signs b show
// exactly one sign change (the prism's walls and the surface of revolution's
// segments: 40-70 % of their calls). From the control polygon's crossing two
// Householder steps land on the root in ~95 % of those calls, so they are
// taken unconditionally, as straight-line code, and checked once at the
// end: the bracket [t0, t1] narrowed by the signs of p at the two iterates
// (by selects) must hold both iterates and the result, and p at the result,
// by its exact Taylor expansion at the second iterate, must be within the
// rounding bound of that evaluation (stepLandsOnZero's test, its sum grouped
// in two independent halves). What this saves is the loop's per-step
// branches (which side of the root an iterate fell: data-dependent, hard to
// predict; land or go on): measured 52 -> 42 ns per one-root call of the
// prism. When the check fails (a start far off, a denominator near zero, a
// non-finite value) monotoneRoot takes over on [t0, t1] from the last
// iterate, so every answer passes the loop's own acceptance test (a
// pseudo-zero inside the bracket). `converged` as monotoneRoot.
[[gnu::always_inline]] inline double bernsteinRoot(const double *c, double t0, double t1, const BernsteinSigns<3> &b,
                                                   bool &converged) {
  const bool positive = b.first > 0;
  const double x0 = b.crossing;
  const Value v0 = evaluate<3>(c, x0);
  const double x1 = householderStep<3>(c, x0, v0);
  // p has the sign of p(t0) left of the root and the other right of it.
  const bool left0 = (v0.value > 0) == positive;
  double lo = left0 ? x0 : t0, hi = left0 ? t1 : x0;
  const Value v1 = evaluate<3>(c, x1);
  const double x2 = householderStep<3>(c, x1, v1);
  const bool left1 = (v1.value > 0) == positive;
  lo = left1 ? x1 : lo;
  hi = left1 ? hi : x1;
  // p(x1 + h) = f + h f' + h^2 (f''/2 + h f'''/6), exact for a cubic.
  const double h = x2 - x1, hh = h * h;
  const double sum = (v1.value + h * v1.first) + hh * (0.5 * v1.second + h * c[3]);
  const bool landed = std::fabs(sum) + 4 * kEps * (std::fabs(v1.value) + std::fabs(h * v1.first)) <= v1.bound;
  const bool inside = (x0 >= t0) & (x0 <= t1) & (x1 >= t0) & (x1 <= t1) & (x2 >= lo) & (x2 <= hi);
  if (landed & inside) [[likely]]
    return x2;
  const double floorWidth = kEps * std::max(std::fabs(t0), std::fabs(t1));
  return monotoneRoot<3>(c, t0, t1, b.first, b.last, positive ? 1 : -1, floorWidth, converged, x2);
}

} // namespace imagin::fast
