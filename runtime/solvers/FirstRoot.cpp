// The smallest root inside [t0, t1], walking the monotone pieces lazily (see
// FirstRoot.h). Every "is it zero" decision compares with the rounding-error
// bound of the value's own computation: no absolute epsilon.
#include "runtime/solvers/FirstRoot.h"

#include "runtime/solvers/FastKernels.h"

#include <algorithm>
#include <cmath>

namespace imagin {
namespace {

using namespace fast;

// The walk over the monotone pieces of p (degree N) from t0: `start` is the
// first piece's left end with its value and sign, and each call to next(x)
// hands the next critical point (or t1, last) in increasing order. The first
// piece whose ends differ in sign holds the answer.
template <int N> struct FirstRootWalk {
  const double *c;
  double floorWidth;
  double left, leftValue;
  int leftSign;
  bool trusted = true, found = false;
  double root = 0;

  // x is a critical point (isEnd false: its sign must clear kCriticalUnits
  // times its bound) or t1 (isEnd true). Returns true when the walk is over
  // (a root found, or a decision too close to call).
  bool next(double x, bool isEnd) {
    const Value v = evaluate<N>(c, x);
    const int s = signBeyond(v, isEnd ? 1 : kCriticalUnits);
    if (s == 0) {   // a root at t1, a tangent or a double root: the robust path lists those
      trusted = false;
      return true;
    }
    return reach(x, v.value, s);
  }

  // The same with p(x) = value of certain sign s already known.
  bool reach(double x, double value, int s) {
    if (s != leftSign) {
      bool converged = true;
      root = monotoneRoot<N>(c, left, x, leftValue, value, leftSign, floorWidth, converged);
      trusted = converged;
      found = true;
      return true;
    }
    left = x;
    leftValue = value;
    return false;
  }
};

// Where a quartic's walk turns: the root c* of p' in [lo, hi] (p' monotonic
// there, changing sign; dLo = p'(lo) of sign sLo), found only as precisely as
// the walk needs. The iteration on p' as monotoneRoot, with p evaluated
// at each iterate x too (independent work, in parallel): x is good enough as
// soon as the sign of p is the same on the whole current bracket, which
// holds c*: |p(x) - p(c*)| <= |x - c*| |p'(x)| (p' is monotonic and zero at
// c*), so |p(x)| beyond its rounding bound plus (hi - lo)(|p'(x)| + its
// bound) settles it, usually one or two iterations before c* itself would
// be resolved to the ulp. When the iteration does converge first, the usual
// rule at an approximate critical point applies (kCriticalUnits).
// Returns the sign of p there (0: too close to call) with x and p(x).
int criticalSplit(const double *c, const double *d, double lo, double hi, double dLo, double dHi, int sLo,
                  double floorWidth, double &x, double &value) {
  x = lo + (hi - lo) * (dLo / (dLo - dHi));
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int step = 0; step < kMaxSteps; ++step) {
    const Value v = evaluate<3>(d, x);
    const Value p = evaluate<4>(c, x);
    value = p.value;
    const double reach = std::fabs(p.value) - p.bound;
    if (std::fabs(v.value) <= v.bound) return signBeyond(p, kCriticalUnits);   // x is c* in this precision
    if ((v.value > 0) == (sLo > 0)) lo = x; else hi = x;
    if (reach > (hi - lo) * (std::fabs(v.value) + v.bound)) return p.value > 0 ? 1 : -1;
    const double width = hi - lo;
    const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
    if (width <= 2 * kEps * magnitude || width <= floorWidth) return signBeyond(p, kCriticalUnits);
    // Householder's third-order step on p' (as monotoneRoot).
    const double f = v.value, f1 = v.first, f2 = v.second, f3 = 6 * d[3];
    const double denominator = 6 * f1 * f1 * f1 - 6 * f * f1 * f2 + f * f * f3;
    double next = denominator != 0 ? x - f * (6 * f1 * f1 - 3 * f * f2) / denominator : lo + 0.5 * width;
    if (!(next > lo && next < hi)) next = lo + 0.5 * width;
    if (std::fabs(next - x) <= 2 * kEps * std::fabs(x)) return signBeyond(p, kCriticalUnits);
    x = next;
  }
  return 0;   // no convergence: let the robust path decide
}

// A start for the root left of x, where p(x) = value has the other sign
// than at the walk's left end and x is near p's extremum c*: the left root
// of p's quadratic Taylor model at x, p(x) + p'(x) h + p''(x)/2 h^2 (at a
// well's bottom p(x) and p''(x) differ in sign, so its two roots straddle
// x and the left one is taken without cancellation), corrected
// by one Newton step on the whole expansion (exact for a quartic); third and
// second are p'''(x)/6 and p''(x)/2. Only a start: monotoneRoot keeps the
// bracket [left, x] and its own acceptance test, and takes the
// false-position point when this one falls outside or is not finite (a
// negative square root or a zero divisor give NaN).
[[gnu::always_inline]] inline double wellStart(const double *c, double x, double value, double third,
                                               double second) {
  const double first = (((4 * c[4] * x + 3 * c[3]) * x + 2 * c[2]) * x + c[1]);
  const double s = second > 0 ? 1 : -1;
  const double P0 = s * value, P1 = s * first, P2 = std::fabs(second);
  const double sq = std::sqrt(P1 * P1 - 4 * P0 * P2);
  double h = P1 >= 0 ? -(P1 + sq) / (2 * P2) : 2 * P0 / (sq - P1);
  const double g = value + h * (first + h * (second + h * (third + h * c[4])));
  const double g1 = first + h * (2 * second + h * (3 * third + h * 4 * c[4]));
  h -= g / g1;
  return x + h;
}

// The walk from t0. When the Bernstein signs were all certain (b.variations
// >= 0), b_0 = p(t0) already has a certain sign: no evaluation.
template <int N>
bool startWalk(FirstRootWalk<N> &walk, const double *c, double t0, double t1, const BernsteinSigns<N> &b) {
  walk.c = c;
  walk.floorWidth = kEps * std::max(std::fabs(t0), std::fabs(t1));
  walk.left = t0;
  if (b.variations >= 0) {
    walk.leftValue = b.first;
    walk.leftSign = b.first > 0 ? 1 : -1;
    return true;
  }
  const Value v = evaluate<N>(c, t0);
  walk.leftValue = v.value;
  walk.leftSign = signBeyond(v, 1);
  if (walk.leftSign == 0) walk.trusted = false;   // a root at t0
  return walk.leftSign != 0;
}

// The walk's last piece, ending at t1 (b_N = p(t1) when its sign is certain).
template <int N> void endWalk(FirstRootWalk<N> &walk, double t1, const BernsteinSigns<N> &b) {
  if (b.variations >= 0) walk.reach(t1, b.last, b.last > 0 ? 1 : -1);
  else walk.next(t1, true);
}

// No root or exactly one in [t0, t1] by the Bernstein signs
// (FastKernels.h): then `count` is the answer (the one root refined on the
// whole interval, where it is the only sign change) and true is returned.
template <int N>
bool settledByBernstein(const double *c, double t0, double t1, double *root, bool &trusted, int &count,
                        BernsteinSigns<N> &b) {
  b = bernsteinSigns<N>(c, t0, t1);
  if (b.variations == 0) {
    count = 0;
    return true;
  }
  if (b.variations != 1) return false;
  bool converged = true;
  if constexpr (N == 3) {
    *root = bernsteinRoot(c, t0, t1, b, converged);
  } else {
    const double floorWidth = kEps * std::max(std::fabs(t0), std::fabs(t1));
    *root = monotoneRoot<N>(c, t0, t1, b.first, b.last, b.first > 0 ? 1 : -1, floorWidth, converged,
                            b.crossing);
  }
  trusted = converged;
  count = converged ? 1 : 0;
  return true;
}

int finish(const FirstRootWalk<3> &w, double *root, bool &trusted) {
  trusted = w.trusted;
  if (!w.trusted || !w.found) return 0;
  *root = w.root;
  return 1;
}

int quadraticFirst(double a, double b, double c, double t0, double t1, double *root, bool &trusted) {
  double roots[2];
  if (quadraticRootsInInterval(a, b, c, t0, t1, roots, trusted) == 0) return 0;
  *root = roots[0];   // ascending: the first
  return 1;
}

int cubicWalk(const double *c, double t0, double t1, double *root, bool &trusted, const BernsteinSigns<3> &b);

int cubicFirst(const double *c, double t0, double t1, double *root, bool &trusted) {
  // The Bernstein signs settle most calls in a dozen flops: none (a bound
  // crossed without meeting the surface, a third of the surface of
  // revolution's segment boxes) or exactly one root, refined at once.
  int settled = 0;
  BernsteinSigns<3> b;
  if (settledByBernstein<3>(c, t0, t1, root, trusted, settled, b)) return settled;
  return cubicWalk(c, t0, t1, root, trusted, b);
}

// The calls the Bernstein signs b do not settle: the walk over the pieces.
int cubicWalk(const double *c, double t0, double t1, double *root, bool &trusted, const BernsteinSigns<3> &b) {
  FirstRootWalk<3> walk;
  if (!startWalk(walk, c, t0, t1, b)) return finish(walk, root, trusted);
  // Critical points: the roots of p' = A t^2 + 2 B t + C.
  const double A = 3 * c[3], B = c[2], C = c[1];
  bool ambiguous = false;
  const double disc = quarterDiscriminant(A, B, C, ambiguous);
  if (ambiguous) {   // an inflection with a (nearly) horizontal tangent
    trusted = false;
    return 0;
  }
  if (disc > 0) {
    double e0, e1;
    quadraticPair(A, B, C, disc, e0, e1);
    if (e0 > t0 && e0 < t1 && walk.next(e0, false)) return finish(walk, root, trusted);
    if (e1 > t0 && e1 < t1 && walk.next(e1, false)) return finish(walk, root, trusted);
  }
  endWalk(walk, t1, b);
  return finish(walk, root, trusted);
}

int quarticFirst(const double *c, double t0, double t1, double *root, bool &trusted) {
  // Most bound crossings of a thin torus hold no root, or one: settled by
  // the Bernstein signs in two dozen flops.
  int settled = 0;
  BernsteinSigns<4> b;
  if (settledByBernstein<4>(c, t0, t1, root, trusted, settled, b)) return settled;
  FirstRootWalk<4> walk;
  auto done = [&] {
    trusted = walk.trusted;
    if (!walk.trusted || !walk.found) return 0;
    *root = walk.root;
    return 1;
  };
  if (!startWalk(walk, c, t0, t1, b)) return done();
  // p' (a cubic) and the pieces on which it is monotonic, split at the roots
  // of p'' = A t^2 + 2 B t + C.
  const double d[4] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4]};
  const double A = 3 * d[3], B = d[2], C = d[1];
  bool ambiguous = false;
  const double disc = quarterDiscriminant(A, B, C, ambiguous);
  if (ambiguous) {
    trusted = false;
    return 0;
  }
  double points[3];
  int m = 0;
  if (disc > 0) {
    double e0, e1;
    quadraticPair(A, B, C, disc, e0, e1);
    if (e0 > t0 && e0 < t1) points[m++] = e0;
    if (e1 > t0 && e1 < t1) points[m++] = e1;
  }
  points[m++] = t1;
  // Walk the pieces of p'; where p' changes sign, its root is the next
  // critical point of p, handed to the walk over p.
  double dLeft = t0;
  Value dv = evaluate<3>(d, t0);
  int dSign = signBeyond(dv, 1);
  if (dSign == 0) {   // p is flat at t0: whether it turns just inside is not certain
    trusted = false;
    return 0;
  }
  const double floorWidth = walk.floorWidth;
  for (int j = 0; j < m; ++j) {
    const double x = points[j];
    const bool isEnd = j == m - 1;
    const Value w = evaluate<3>(d, x);
    const int s = signBeyond(w, isEnd ? 1 : kCriticalUnits);
    if (s == 0) {
      trusted = false;
      return 0;
    }
    if (s != dSign) {
      double critical, value;
      const int sign = criticalSplit(c, d, dLeft, x, dv.value, w.value, dSign, floorWidth, critical, value);
      if (sign == 0) {   // a tangent, a double root or a flat extremum at zero height
        trusted = false;
        return 0;
      }
      if (sign != walk.leftSign) {
        // The first sign change: one root in [left, critical] (p keeps its
        // sign between critical and c*, so there is no other).
        bool converged = true;
        // The model's start where its cubic term is small against the
        // quadratic one over the whole bracket (|p'''| span / 3 below a
        // forty-eighth of |p''|: the thin tori's narrow wells, where it
        // saves 1.3 of 2.3 iterations); elsewhere (the thick torus's wide
        // wells) it saves too little to repay its square root and two
        // divisions, and the false-position start is kept.
        const double span = critical - walk.left;
        const double third = 4 * c[4] * critical + c[3];   // p'''(critical) / 6
        const double second = (6 * c[4] * critical + 3 * c[3]) * critical + c[2];   // p''(critical) / 2
        double start = NAN;
        if (48 * std::fabs(third) * span < std::fabs(second)) start = wellStart(c, critical, value, third, second);
        walk.root = monotoneRoot<4>(c, walk.left, critical, walk.leftValue, value, walk.leftSign, floorWidth,
                                    converged, start);
        walk.found = true;
        walk.trusted = converged;
        return done();
      }
      walk.left = critical;
      walk.leftValue = value;
    }
    dLeft = x;
    dv = w;
    dSign = s;
  }
  endWalk(walk, t1, b);
  return done();
}

} // namespace

int solveFirstFastCubicInInterval(const double *coeffs, double t0, double t1, double *root, bool *trusted) {
  // As solveFastCubicInInterval: the ends' order and the leading coefficient
  // first, finiteness proven by the Bernstein signs when they settle the
  // call and checked only when they do not.
  if (!(t0 <= t1) || coeffs[3] == 0) {
    *trusted = false;
    return 0;
  }
  bool good = true;
  int settled = 0;
  BernsteinSigns<3> b;
  if (settledByBernstein<3>(coeffs, t0, t1, root, good, settled, b)) {
    *trusted = good;
    return good ? settled : 0;
  }
  good = fastInputUsable<3>(coeffs, t0, t1);
  const int n = good ? cubicWalk(coeffs, t0, t1, root, good, b) : 0;
  *trusted = good;
  return good ? n : 0;
}

int solveFirstFastQuarticInInterval(const double *coeffs, double t0, double t1, double *root, bool *trusted) {
  bool good = fastInputUsable<4>(coeffs, t0, t1);
  const int n = good ? quarticFirst(coeffs, t0, t1, root, good) : 0;
  *trusted = good;
  return good ? n : 0;
}

int solveFirstFastInInterval(const double *coeffs, int degree, double t0, double t1, double *root, bool *trusted) {
  bool good = true;
  int n = 0;
  if (!fastInputUsable(coeffs, degree, 4, t0, t1)) {
    good = false;
  } else if (degree == 0) {
    good = coeffs[0] != 0;   // the zero polynomial has no answer to give
  } else if (degree == 1) {
    const double r = -coeffs[0] / coeffs[1];
    if (!std::isfinite(r)) good = false;
    else if (r >= t0 && r <= t1) *root = r, n = 1;
  } else if (degree == 2) {
    n = quadraticFirst(coeffs[2], coeffs[1], coeffs[0], t0, t1, root, good);
  } else if (degree == 3) {
    n = cubicFirst(coeffs, t0, t1, root, good);
  } else {
    n = quarticFirst(coeffs, t0, t1, root, good);
  }
  if (trusted) *trusted = good;
  return good ? n : 0;
}

} // namespace imagin
