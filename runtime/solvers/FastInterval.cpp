// The fast path for degrees 1 to 3 on an interval (see FastInterval.h). Every
// "is it zero" decision compares with the rounding-error bound of the value's
// own computation: no absolute epsilon.
#include "runtime/solvers/FastInterval.h"

#include "runtime/solvers/FastKernels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imagin {
namespace {

using namespace fast;

// The calls the Bernstein signs do not settle (two or three variations, or
// a coefficient within rounding): by the critical points.
int cubicByPieces(const double *c, double t0, double t1, double *roots, bool &trusted) {
  // Critical points: p'(t) = 3 c3 t^2 + 2 c2 t + c1 = A t^2 + 2 B t + C, whose
  // quarter discriminant B^2 - A C is Kahan's with (a, b, c) = (A, 2B, C) / 4.
  const double A = 3 * c[3], B = c[2], C = c[1];
  bool ambiguous = false;
  const double disc = quarterDiscriminant(A, B, C, ambiguous);
  if (ambiguous) {   // an inflection with a (nearly) horizontal tangent
    trusted = false;
    return 0;
  }
  double points[4];
  int m = 0;
  points[m++] = t0;
  if (disc > 0) {
    double e0, e1;
    quadraticPair(A, B, C, disc, e0, e1);
    if (e0 > t0 && e0 < t1) points[m++] = e0;
    if (e1 > t0 && e1 < t1) points[m++] = e1;
  }
  points[m++] = t1;

  Value values[4];
  int signs[4];
  for (int j = 0; j < m; ++j) {
    values[j] = evaluate<3>(c, points[j]);
    // The interval ends need only beat rounding; the approximate critical
    // points a little more (see kCriticalUnits).
    signs[j] = signBeyond(values[j], j == 0 || j == m - 1 ? 1 : kCriticalUnits);
    if (signs[j] == 0) {   // a root at an end, or a tangent: the robust path lists those
      trusted = false;
      return 0;
    }
  }
  const double floorWidth = kEps * std::max(std::fabs(t0), std::fabs(t1));
  int n = 0;
  bool converged = true;
  for (int j = 0; j + 1 < m; ++j)
    if (signs[j] != signs[j + 1])
      roots[n++] = monotoneRoot<3>(c, points[j], points[j + 1], values[j].value, values[j + 1].value, signs[j],
                                floorWidth, converged);
  if (!converged) trusted = false;
  return n;
}

int cubicInInterval(const double *c, double t0, double t1, double *roots, bool &trusted) {
  // The Bernstein signs settle most calls in a few dozen flops, before the
  // square root and the evaluations at the critical points: no root, or
  // exactly one (refined on the whole interval, where it is the only sign
  // change).
  const BernsteinSigns<3> b = bernsteinSigns<3>(c, t0, t1);
  if (b.variations == 0) return 0;
  if (b.variations == 1) {
    bool converged = true;
    roots[0] = bernsteinRoot(c, t0, t1, b, converged);
    if (!converged) trusted = false;
    return 1;
  }
  return cubicByPieces(c, t0, t1, roots, trusted);
}

} // namespace

int solveFastCubicInInterval(const double *coeffs, double t0, double t1, double *roots, bool *trusted) {
  // The ends' order (a reversed interval would read as its mirror) and the
  // leading coefficient first; finiteness is proven by the Bernstein signs
  // when they settle the call (FastKernels.h), checked only when they do not.
  if (!(t0 <= t1) || coeffs[3] == 0) {
    *trusted = false;
    return 0;
  }
  const BernsteinSigns<3> b = bernsteinSigns<3>(coeffs, t0, t1);
  if (b.variations == 0) {
    *trusted = true;
    return 0;
  }
  if (b.variations == 1) {
    bool converged = true;
    roots[0] = bernsteinRoot(coeffs, t0, t1, b, converged);
    *trusted = converged;
    return converged ? 1 : 0;
  }
  bool good = fastInputUsable<3>(coeffs, t0, t1);
  const int n = good ? cubicByPieces(coeffs, t0, t1, roots, good) : 0;
  *trusted = good;
  return good ? n : 0;
}

int solveFastInInterval(const double *coeffs, int degree, double t0, double t1, double *roots, bool *trusted) {
  bool good = true;
  int n = 0;
  if (!fastInputUsable(coeffs, degree, 3, t0, t1)) {
    good = false;
  } else if (degree == 0) {
    good = coeffs[0] != 0;   // the zero polynomial has no answer to give
  } else if (degree == 1) {
    const double r = -coeffs[0] / coeffs[1];
    if (!std::isfinite(r)) good = false;
    else if (r >= t0 && r <= t1) roots[n++] = r;
  } else if (degree == 2) {
    n = quadraticRootsInInterval(coeffs[2], coeffs[1], coeffs[0], t0, t1, roots, good);
  } else {
    n = cubicInInterval(coeffs, t0, t1, roots, good);
  }
  if (trusted) *trusted = good;
  return good ? n : 0;
}

} // namespace imagin
