// The cubic's one-root case (FastKernels.h's bernsteinRoot: two unconditional
// Householder steps from the control polygon's crossing, one check, the loop
// when the check fails) and what the degree-specific entries now rely on
// (certain Bernstein signs prove the input finite). Judged against the
// double-double reference and the pseudo-zero set, never against the old
// loop's bits: the two may differ in the last places, both must be roots.
#include "runtime/solvers/FastInterval.h"
#include "runtime/solvers/FastKernels.h"
#include "runtime/solvers/FirstRoot.h"
#include "runtime/solvers/RootSolver.h"

#include "PolynomialTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace imagin {
namespace {

using test::inPseudoZeroSet;
using test::polynomialFromRoots;
using test::pseudoZeroRadius;
using test::TestPolynomial;

// x is the one root the reference lists on [t0, t1]: a pseudo-zero inside,
// within the matching radius of the reference's root (plus a few ulps: the
// reference's root is itself rounded to double).
::testing::AssertionResult isTheRoot(const TestPolynomial &p, double t0, double t1, double x) {
  double reference[3];
  const int m = referenceRootsInInterval(p.coeffs.data(), 3, t0, t1, reference);
  if (m != 1) return ::testing::AssertionFailure() << "the reference lists " << m << " roots";
  if (!(x >= t0 && x <= t1)) return ::testing::AssertionFailure() << x << " is outside the interval";
  if (!inPseudoZeroSet(p.coeffs, x)) return ::testing::AssertionFailure() << x << " is no pseudo-zero";
  const double gap = std::fabs(x - reference[0]);
  if (gap > 2 * pseudoZeroRadius(p.coeffs, reference[0]) + 4 * std::numeric_limits<double>::epsilon() * std::fabs(x))
    return ::testing::AssertionFailure() << x << " vs the reference's " << reference[0];
  return ::testing::AssertionSuccess();
}

// One root inside the interval, the other two outside it (or a complex
// pair): what the prism's walls hand over most of the time. The roots are
// relative to the interval [t0, t0 + w]; `outside` says how far beyond its
// ends the other roots lie, in widths.
TestPolynomial oneRootInside(std::mt19937_64 &rng, double t0, double w, double outside, bool pair) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double inside = t0 + w * (0.02 + 0.96 * unit(rng));
  const double below = t0 - w * outside * (0.05 + unit(rng)), above = t0 + w + w * outside * (0.05 + unit(rng));
  const double leading = (unit(rng) < 0.5 ? -1 : 1) * std::ldexp(1.0, int(40 * unit(rng)) - 20);
  if (pair) return polynomialFromRoots({inside}, {{unit(rng) < 0.5 ? below : above, w * (0.1 + unit(rng))}}, leading);
  return polynomialFromRoots({inside, unit(rng) < 0.3 ? below : above, unit(rng) < 0.5 ? below : above}, {},
                             leading);
}

// Random one-root cubics at scales 1e-8 .. 1e8, on the prism's interval
// shape [-margin, w + margin] and on intervals away from 0: whenever the
// Bernstein signs show one variation, bernsteinRoot returns that root, and
// the entries (all roots, first root) agree with it.
TEST(BernsteinRoot, OneVariationGivesTheRoot) {
  std::mt19937_64 rng(2029);
  std::uniform_real_distribution<double> unit(-1, 1);
  int oneVariation = 0, total = 0;
  for (double scale : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    for (int trial = 0; trial < 400; ++trial) {
      const bool prismShape = trial % 2 == 0;
      const double t0 = prismShape ? -1e-9 * scale : unit(rng) * 3 * scale;
      const double w = prismShape ? scale * (1 + 2e-9) : scale * (0.1 + std::fabs(unit(rng)));
      const double outside = trial % 5 == 0 ? 0.01 : 1.0;   // others close beyond the ends, or well away
      const TestPolynomial p = oneRootInside(rng, t0, w, outside, trial % 3 == 0);
      const double *c = p.coeffs.data();
      const double t1 = t0 + w;
      ++total;
      const fast::BernsteinSigns<3> b = fast::bernsteinSigns<3>(c, t0, t1);
      if (b.variations != 1) continue;   // the critical points decide those: tested elsewhere
      ++oneVariation;
      bool converged = true;
      const double x = fast::bernsteinRoot(c, t0, t1, b, converged);
      ASSERT_TRUE(converged) << p.description;
      ASSERT_TRUE(isTheRoot(p, t0, t1, x)) << p.description << " on [" << t0 << ", " << t1 << "]";
      double roots[3], first = NAN;
      bool trusted = false, firstTrusted = false;
      ASSERT_EQ(solveFastCubicInInterval(c, t0, t1, roots, &trusted), 1) << p.description;
      ASSERT_TRUE(trusted);
      EXPECT_EQ(roots[0], x);
      ASSERT_EQ(solveFirstFastCubicInInterval(c, t0, t1, &first, &firstTrusted), 1) << p.description;
      ASSERT_TRUE(firstTrusted);
      EXPECT_EQ(first, x);
    }
  }
  // The draw is built so that the Bernstein signs settle most of it.
  EXPECT_GE(oneVariation, total / 2) << oneVariation << " of " << total;
}

// A start anywhere (the polygon's crossing far off, at an end, outside the
// interval, NaN): the straight-line steps then miss their check and the loop
// takes over, so the answer is still the root.
TEST(BernsteinRoot, AnyStartStillGivesTheRoot) {
  std::mt19937_64 rng(17);
  for (double scale : {1e-8, 1.0, 1e8}) {
    for (int trial = 0; trial < 60; ++trial) {
      const double t0 = -1e-9 * scale, t1 = scale * (1 + 1e-9);
      const TestPolynomial p = oneRootInside(rng, t0, t1 - t0, 1.0, trial % 2 == 1);
      const double *c = p.coeffs.data();
      fast::BernsteinSigns<3> b = fast::bernsteinSigns<3>(c, t0, t1);
      if (b.variations != 1) continue;
      for (double start : {t0, t1, 0.5 * (t0 + t1), t0 - scale, t1 + scale, double(NAN),
                           std::numeric_limits<double>::infinity()}) {
        b.crossing = start;
        bool converged = true;
        const double x = fast::bernsteinRoot(c, t0, t1, b, converged);
        ASSERT_TRUE(converged);
        EXPECT_TRUE(isTheRoot(p, t0, t1, x)) << p.description << " from " << start;
      }
    }
  }
}

// Hard one-root cases: the root inside next to an end, a near-double pair
// straddling an end (one root in, its twin just out, gaps 1e-6 .. 1e-12), a
// cluster of three with one inside, a near-real complex pair beside the
// root: a trusted answer of the entries is the root; declining is allowed.
TEST(BernsteinRoot, AdversarialOneRootNeverLies) {
  int trusted = 0, total = 0;
  for (double s : {1e-8, 1.0, 1e8}) {
    const double t0 = -1e-9 * s, t1 = s * (1 + 1e-9);
    std::vector<TestPolynomial> polys;
    for (double gap : {1e-6, 1e-9, 1e-12}) {
      polys.push_back(polynomialFromRoots({s * (1 - gap), s * (1 + 2e-9 + gap), 3 * s}, {}));
      polys.push_back(polynomialFromRoots({-s * gap - 2e-9 * s, s * gap, -3 * s}, {}));
      polys.push_back(polynomialFromRoots({0.5 * s}, {{0.5 * s * (1 + 1e3 * gap), s * gap}}));
    }
    polys.push_back(polynomialFromRoots({s * 1e-12, -2 * s, 5 * s}, {}));
    polys.push_back(polynomialFromRoots({s * (1 - 1e-12), -2 * s, 5 * s}, {}));
    polys.push_back(polynomialFromRoots({0.9 * s, 1.05 * s, 1.1 * s}, {}));
    polys.push_back(polynomialFromRoots({0.3 * s}, {{0.7 * s, 1e-7 * s}}));
    for (const TestPolynomial &p : polys) {
      const double *c = p.coeffs.data();
      double reference[3];
      if (referenceRootsInInterval(c, 3, t0, t1, reference) != 1) continue;   // the one-root case only
      ++total;
      double roots[3], first = NAN;
      bool ok = false, firstOk = false;
      const int n = solveFastCubicInInterval(c, t0, t1, roots, &ok);
      const int f = solveFirstFastCubicInInterval(c, t0, t1, &first, &firstOk);
      if (ok) {
        ++trusted;
        ASSERT_EQ(n, 1) << p.description;
        EXPECT_TRUE(isTheRoot(p, t0, t1, roots[0])) << p.description;
      }
      if (firstOk) {
        ASSERT_EQ(f, 1) << p.description;
        EXPECT_TRUE(isTheRoot(p, t0, t1, first)) << p.description;
      }
    }
  }
  EXPECT_GT(total, 0);
  EXPECT_GT(trusted, 0);
}

// What the degree-specific entries rely on to check finiteness only on the
// calls the Bernstein signs do not settle: a NaN or an infinity in any
// coefficient or end never gives certain signs.
TEST(BernsteinRoot, NonFiniteInputIsNeverCertain) {
  const double inf = std::numeric_limits<double>::infinity();
  const double base[4] = {-0.25, 0.5, -1, 1};
  for (int k = 0; k < 4; ++k)
    for (double bad : {inf, -inf, double(NAN)}) {
      double c[4] = {base[0], base[1], base[2], base[3]};
      c[k] = bad;
      for (auto [t0, t1] : {std::pair{0.0, 1.0}, std::pair{-1e-9, 1 + 1e-9}, std::pair{0.0, 0.0}})
        EXPECT_EQ(fast::bernsteinSigns<3>(c, t0, t1).variations, -1) << "coefficient " << k << " = " << bad;
      double r[3], x;
      bool trusted = true;
      EXPECT_EQ(solveFastCubicInInterval(c, 0, 1, r, &trusted), 0);
      EXPECT_FALSE(trusted);
      trusted = true;
      EXPECT_EQ(solveFirstFastCubicInInterval(c, 0, 1, &x, &trusted), 0);
      EXPECT_FALSE(trusted);
    }
  for (auto [t0, t1] : {std::pair{0.0, inf}, std::pair{-inf, 1.0}, std::pair{-inf, inf}, std::pair{0.0, double(NAN)},
                        std::pair{double(NAN), 1.0}}) {
    EXPECT_EQ(fast::bernsteinSigns<3>(base, t0, t1).variations, -1) << "[" << t0 << ", " << t1 << "]";
    double r[3], x;
    bool trusted = true;
    EXPECT_EQ(solveFastCubicInInterval(base, t0, t1, r, &trusted), 0);
    EXPECT_FALSE(trusted);
    trusted = true;
    EXPECT_EQ(solveFirstFastCubicInInterval(base, t0, t1, &x, &trusted), 0);
    EXPECT_FALSE(trusted);
  }
  // A reversed interval is declined before the signs (it would read as its mirror).
  double r[3], x;
  bool trusted = true;
  EXPECT_EQ(solveFastCubicInInterval(base, 1, 0, r, &trusted), 0);
  EXPECT_FALSE(trusted);
  trusted = true;
  EXPECT_EQ(solveFirstFastCubicInInterval(base, 1, 0, &x, &trusted), 0);
  EXPECT_FALSE(trusted);
}

} // namespace
} // namespace imagin
