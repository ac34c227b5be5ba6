// The fast path's answer to what an intersection test asks: only the
// smallest root of a polynomial of degree 1 to 4 inside [t0, t1].
//
// First the Bernstein signs on [t0, t1] (FastKernels.h): no variation
// proves there is no root, one that there is exactly one, refined at once.
// Otherwise the monotone pieces of p are walked from t0 and the walk stops at
// the first sign change, so only one root is ever refined:
//   degree 2  the cancellation-free quadratic (FastInterval.h), its smaller
//             root inside.
//   degree 3  the closed-form critical points (a quadratic) cut [t0, t1]
//             into monotone pieces; the signs of p at the piece ends, in
//             order, find the first piece with a sign change; the bracket
//             iteration (FastKernels.h) refines that root alone.
//   degree 4  the critical points are the roots of the cubic p', found
//             lazily the same way (p'' is a quadratic: closed form), each
//             only when the walk reaches it and only as precisely as the
//             walk needs (until p's sign is settled on the whole bracket of
//             p''s root); then as the cubic.
// No cube root, arccosine, cosine or resolvent.
//
// Conventions as RootSolver.h (coeffs[i] multiplies t^i); `degree` must be
// the effective degree (nonzero leading coefficient). Returns 1 with *root
// the smallest root in [t0, t1], or 0 when there is none. *trusted is false
// when a decision was within rounding of going the other way (a discriminant
// near zero, p or p' within its rounding bound at a piece end the walk
// reached: a tangent, a double root or a root at an end) or an iteration did
// not converge: the caller then asks the robust path. A trusted answer is
// the smallest root exactly as the full list would give it first.
#pragma once

namespace imagin {

int solveFirstFastInInterval(const double *coeffs, int degree, double t0, double t1, double *root, bool *trusted);

// The same for a cubic (coeffs[0..3]: the surface of revolution's segments)
// and a quartic (coeffs[0..4]: the torus) without the dispatch on the
// degree: what solveFirstInInterval calls for those. A zero leading
// coefficient or a non-finite input is untrusted (*trusted false, 0).
int solveFirstFastCubicInInterval(const double *coeffs, double t0, double t1, double *root, bool *trusted);
int solveFirstFastQuarticInInterval(const double *coeffs, double t0, double t1, double *root, bool *trusted);

} // namespace imagin
