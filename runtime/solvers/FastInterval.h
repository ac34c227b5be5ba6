// The fast path's solvers for the roots inside [t0, t1] of polynomials of
// degree 1, 2 and 3 (what the prism's walls and the surface of revolution's
// segments ask; the quartic goes through ClosedForm.h's Ferrari).
//
//   degree 1  the one root, -c0 / c1.
//   degree 2  the cancellation-free quadratic, q = -(b + sign(b) sqrt(disc)) / 2,
//             roots q / a and c / q, disc by Kahan's fma correction: each root is
//             within a few ulps, so no polish is needed.
//   degree 3  the closed-form critical points (the same quadratic on p') cut
//             [t0, t1] into pieces on which p is monotonic; the sign of p at the
//             piece ends (each beyond the rounding bound of its evaluation)
//             says exactly which pieces hold a root, and each such root is
//             Newton's from the piece's false-position point, kept in the
//             bracket. No cube root, arccosine or cosine, and no separate
//             exclusion test: a ray that misses costs one square root and a
//             few evaluations.
//
// Conventions as RootSolver.h (coeffs[i] multiplies t^i, roots sorted, inside
// [t0, t1]); `degree` must be the effective degree (nonzero leading
// coefficient). *trusted is false when a decision was within rounding of
// going the other way (a discriminant near zero, p within its rounding bound
// at a piece end, which is where a tangent or a double root lives) or an
// iteration did not converge: the caller then runs the robust path. A trusted
// answer lists every root in [t0, t1] exactly once.
#pragma once

namespace imagin {

int solveFastInInterval(const double *coeffs, int degree, double t0, double t1, double *roots, bool *trusted);

// The same for a cubic (coeffs[0..3]) without the dispatch on the degree:
// what solveInInterval calls for the prism's walls. A zero leading
// coefficient or a non-finite input is untrusted (*trusted false, 0 roots).
int solveFastCubicInInterval(const double *coeffs, double t0, double t1, double *roots, bool *trusted);

} // namespace imagin
