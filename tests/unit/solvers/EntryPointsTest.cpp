// The degree-specific entry points of the fast path (FastInterval.h's
// solveFastCubicInInterval, FirstRoot.h's solveFirstFastCubicInInterval and
// solveFirstFastQuarticInInterval: what RootSolver.h calls for the prism's
// walls, the surface of revolution's segments and the torus): the same
// answer and verdict as the generic entries, every trusted answer right
// against the double-double reference, and unusable input declined.
#include "runtime/solvers/FastInterval.h"
#include "runtime/solvers/FirstRoot.h"
#include "runtime/solvers/RootSolver.h"

#include "PolynomialTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace imagin {
namespace {

using test::inPseudoZeroSet;
using test::polynomialFromRoots;
using test::pseudoZeroRadius;
using test::randomSeparatedPolynomial;
using test::rootsAcceptable;
using test::TestPolynomial;

// Checks one polynomial on one interval through the entry point of its
// degree; counts the trusted answers.
::testing::AssertionResult entryAgrees(const TestPolynomial &p, double t0, double t1, int &trustedCount) {
  const int degree = int(p.coeffs.size()) - 1;
  const double *c = p.coeffs.data();
  double reference[4];
  const int m = referenceRootsInInterval(c, degree, t0, t1, reference);
  if (degree == 3) {
    double roots[3], generic[3];
    bool ok = false, genericOk = false;
    const int n = solveFastCubicInInterval(c, t0, t1, roots, &ok);
    const int g = solveFastInInterval(c, 3, t0, t1, generic, &genericOk);
    if (ok != genericOk || n != g) return ::testing::AssertionFailure() << "all roots: differs from the generic entry";
    for (int i = 0; i < n; ++i)
      if (roots[i] != generic[i]) return ::testing::AssertionFailure() << "all roots: root " << i << " differs";
    if (ok) {
      ++trustedCount;
      ::testing::AssertionResult right = rootsAcceptable(p, t0, t1, roots, n);
      if (!right) return right;
      if (!p.nearRealComplexPair && n != m)
        return ::testing::AssertionFailure() << "all roots: " << n << " roots, the reference lists " << m;
    }
  }
  double x = NAN, generic = NAN;
  bool ok = false, genericOk = false;
  const int n = degree == 3 ? solveFirstFastCubicInInterval(c, t0, t1, &x, &ok)
                            : solveFirstFastQuarticInInterval(c, t0, t1, &x, &ok);
  const int g = solveFirstFastInInterval(c, degree, t0, t1, &generic, &genericOk);
  if (ok != genericOk || n != g || (n == 1 && x != generic))
    return ::testing::AssertionFailure() << "first root: differs from the generic entry";
  if (!ok) return ::testing::AssertionSuccess();
  ++trustedCount;
  if (p.nearRealComplexPair) {   // counts near the pair's real part are ambiguous: the residual only
    if (n == 1 && !inPseudoZeroSet(p.coeffs, x)) return ::testing::AssertionFailure() << "first root: no pseudo-zero";
    return ::testing::AssertionSuccess();
  }
  if (n != (m > 0 ? 1 : 0))
    return ::testing::AssertionFailure() << "first root: " << n << " found, the reference lists " << m;
  if (n == 1) {
    if (!inPseudoZeroSet(p.coeffs, x)) return ::testing::AssertionFailure() << "first root " << x << ": no pseudo-zero";
    if (std::fabs(x - reference[0]) > 2 * pseudoZeroRadius(p.coeffs, reference[0]) + 4e-16 * std::fabs(x))
      return ::testing::AssertionFailure() << "first root " << x << ", the reference's " << reference[0];
  }
  return ::testing::AssertionSuccess();
}

struct Case {
  int degree;
  int complexPairs;
};
class EntryPointsRandom : public ::testing::TestWithParam<Case> {};

// Random roots at every scale on random intervals, on the prism's
// [-margin, 1 + margin] shape of interval and on intervals from 0 (the
// surface of revolution and the torus solve from the moved origin).
TEST_P(EntryPointsRandom, SameAsTheGenericEntryAndRight) {
  const Case c = GetParam();
  std::mt19937_64 rng(733 + c.degree * 10 + c.complexPairs);
  std::uniform_real_distribution<double> unit(-1, 1);
  int trusted = 0, total = 0;
  for (double scale : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    for (int trial = 0; trial < 300; ++trial) {
      TestPolynomial p = randomSeparatedPolynomial(rng, c.degree, c.complexPairs, scale);
      double a = unit(rng) * 1.2 * scale, b = unit(rng) * 1.2 * scale;
      if (a > b) std::swap(a, b);
      const double margin = 1e-9 * scale;
      for (auto [t0, t1] : {std::pair{a, b}, std::pair{-margin, scale + margin}, std::pair{0.0, std::fabs(b)}}) {
        ++total;
        ASSERT_TRUE(entryAgrees(p, t0, t1, trusted)) << "scale " << scale << " trial " << trial << " on [" << t0
                                                     << ", " << t1 << "]";
      }
    }
  }
  // Two verdicts (all roots, first root) per cubic case, one per quartic case.
  EXPECT_GE(trusted, (c.degree == 3 ? 2 : 1) * total * 95 / 100) << trusted << " trusted of " << total << " cases";
}

INSTANTIATE_TEST_SUITE_P(Degrees, EntryPointsRandom,
                         ::testing::Values(Case{3, 0}, Case{3, 1}, Case{4, 0}, Case{4, 1}, Case{4, 2}),
                         [](const auto &info) {
                           return "degree" + std::to_string(info.param.degree) + "_pairs" +
                                  std::to_string(info.param.complexPairs);
                         });

// Double, triple and near-double roots, clusters and near-real complex
// pairs: the entries may decline, never lie, and agree with the generic ones.
TEST(EntryPoints, AdversarialTrustNeverLies) {
  int trusted = 0, total = 0;
  for (double s : {1e-8, 1.0, 1e8}) {
    std::vector<TestPolynomial> polys;
    polys.push_back(polynomialFromRoots({s, s, s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-6), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-12), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-7), s * (1 + 2e-7)}, {}));
    polys.push_back(polynomialFromRoots({-s, s * 1e-4, s * 1e4}, {}));
    polys.push_back(polynomialFromRoots({s, s, s * 2, s * 2}, {}));
    polys.push_back(polynomialFromRoots({s, s, s, s}, {}));
    polys.push_back(polynomialFromRoots({s * 0.5, s * (1 + 1e-10), s * (1 + 2e-10), s * 3}, {}));
    polys.push_back(polynomialFromRoots({2 * s}, {{s, s * 1e-7}}));
    polys.back().nearRealComplexPair = true;
    polys.push_back(polynomialFromRoots({s * 0.9, s}, {{s * 1.1, s * 1e-7}}));
    polys.back().nearRealComplexPair = true;
    for (const TestPolynomial &p : polys)
      for (auto [a, b] : {std::pair{0.0, 4 * s}, std::pair{-2 * s, 2 * s}, std::pair{s * 0.5, s * (1 + 5e-7)},
                          std::pair{s * (1 + 5e-10), 4 * s}, std::pair{-1e-9 * s, s * (1 + 1e-9)}}) {
        ++total;
        EXPECT_TRUE(entryAgrees(p, a, b, trusted)) << p.description << " on [" << a << ", " << b << "]";
      }
  }
  EXPECT_GT(trusted, 0);
}

TEST(EntryPoints, DeclineUnusableInput) {
  const double inf = std::numeric_limits<double>::infinity();
  const double noCubic[4] = {1, -2, 1, 0}, nanCubic[4] = {1, NAN, 1, 1}, infCubic[4] = {-1, 0, 0, inf};
  const double noQuartic[5] = {1, 0, -2, 1, 0}, nanQuartic[5] = {-1, 0, 0, 0, NAN};
  const double cubic[4] = {-0.25, 0, 0, 1}, quartic[5] = {-0.0625, 0, 0, 0, 1};
  double r[3], x;
  bool trusted = true;
  for (const double *c : {noCubic, nanCubic, infCubic}) {
    trusted = true;
    EXPECT_EQ(solveFastCubicInInterval(c, 0, 1, r, &trusted), 0);
    EXPECT_FALSE(trusted);
    trusted = true;
    EXPECT_EQ(solveFirstFastCubicInInterval(c, 0, 1, &x, &trusted), 0);
    EXPECT_FALSE(trusted);
  }
  for (const double *c : {noQuartic, nanQuartic}) {
    trusted = true;
    EXPECT_EQ(solveFirstFastQuarticInInterval(c, 0, 1, &x, &trusted), 0);
    EXPECT_FALSE(trusted);
  }
  // A non-finite or reversed interval.
  trusted = true;
  EXPECT_EQ(solveFastCubicInInterval(cubic, 0, inf, r, &trusted), 0);
  EXPECT_FALSE(trusted);
  trusted = true;
  EXPECT_EQ(solveFirstFastQuarticInInterval(quartic, 1, 0, &x, &trusted), 0);
  EXPECT_FALSE(trusted);
  // The usable versions: t^3 = 1/4 and t^4 = 1/16 on [0, 1].
  ASSERT_EQ(solveFastCubicInInterval(cubic, 0, 1, r, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(r[0], std::cbrt(0.25), 1e-15);
  ASSERT_EQ(solveFirstFastQuarticInInterval(quartic, 0, 1, &x, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(x, 0.5, 1e-15);
}

} // namespace
} // namespace imagin
