// Ground truth for the solver tests: polynomials built from chosen roots in
// double-double (then rounded to double coefficients, as a shape would hand
// them over), and an acceptance check based on the polynomial's pseudo-zero
// set rather than on one fixed tolerance.
//
// Why pseudo-zeros: rounded coefficients move every root by an amount set by
// its conditioning (tiny for a simple root, ~sqrt(eps) for a double root), so
// "within 1e-9 of the true root" is either too strict or too lax. A found root
// x is accepted when |p(x)| <= C eps sum |a_i| |x|^i evaluated exactly (in
// double-double), and a true root r must be matched within the radius
// delta(r) at which the Taylor expansion of p around r can first reach that
// level — sqrt-sized for double roots, eps-sized for simple ones.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include <string>
#include <utility>
#include <vector>

namespace imagin::test {

struct TestPolynomial {
  std::vector<double> coeffs;           // coeffs[i] multiplies t^i
  std::vector<double> realRoots;        // as constructed, with multiplicity
  bool nearRealComplexPair = false;     // counts near its real part are ambiguous
  std::string description;
};

// leading * prod (t - r) * prod ((t - re)^2 + im^2), expanded in double-double.
TestPolynomial polynomialFromRoots(const std::vector<double> &realRoots,
                                   const std::vector<std::pair<double, double>> &complexPairs,
                                   double leading = 1);

// A random polynomial of `degree` with `complexPairs` complex root pairs, the
// draw of the random tests: real roots uniform in [-scale, scale] and at least
// 2% of the scale apart, pairs with real parts in that range and imaginary
// parts in [0.1, 1.1) x scale, a leading coefficient of random sign and
// magnitude 2^[-20, 20]. Draws uniform values in [-1, 1] from `rng` in a fixed
// order (real roots, pairs, leading coefficient).
TestPolynomial randomSeparatedPolynomial(std::mt19937_64 &rng, int degree, int complexPairs, double scale);

// p(x) evaluated in double-double, then rounded (the sign is reliable far
// below double's resolution).
double evaluateAccurately(const std::vector<double> &coeffs, double x);

// The pseudo-zero factor C of the header comment, for a polynomial of degree n.
double pseudoZeroFactor(int degree);

// |p(x)| <= C eps sum |a_i| |x|^i, with p(x) evaluated in double-double.
bool inPseudoZeroSet(const std::vector<double> &coeffs, double x);

// The matching radius delta(r) around a root r known in double precision.
double pseudoZeroRadius(const std::vector<double> &coeffs, double r);

// Distinct real roots in (t0, t1] by a Sturm sequence in double-double (an
// independent count for well-conditioned polynomials).
int sturmCount(const std::vector<double> &coeffs, double t0, double t1);

// The acceptance check: every found root in [t0, t1] and in the pseudo-zero
// set, sorted; every isolated simple true root strictly inside matched exactly
// once; clusters of true roots matched with a count of the right parity and
// no more roots than their multiplicity; the total count's parity equal to the
// sign change of p over the interval when the ends are clearly nonzero.
::testing::AssertionResult rootsAcceptable(const TestPolynomial &poly, double t0, double t1,
                                           const double *found, int numFound);

} // namespace imagin::test
