// The fast path for degrees 1 to 3 on an interval (FastInterval.h): a trusted
// answer is never wrong (every root in the interval, counted right), and the
// verdict is "trusted" for nearly every well-separated case.
#include "runtime/solvers/FastInterval.h"

#include "runtime/solvers/FastKernels.h"

#include "runtime/solvers/IntervalRoots.h"

#include "PolynomialTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace imagin {
namespace {

using test::randomSeparatedPolynomial;
using test::polynomialFromRoots;
using test::rootsAcceptable;
using test::TestPolynomial;

int solveFast(const TestPolynomial &p, double t0, double t1, double *roots, bool *trusted) {
  return solveFastInInterval(p.coeffs.data(), int(p.coeffs.size()) - 1, t0, t1, roots, trusted);
}

TEST(FastInterval, QuadraticKeepsOnlyTheRootsInTheInterval) {
  TestPolynomial p = polynomialFromRoots({0.25, 3}, {}, -2);
  double r[3];
  bool trusted = false;
  ASSERT_EQ(solveFast(p, 0, 1, r, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_TRUE(rootsAcceptable(p, 0, 1, r, 1));
  ASSERT_EQ(solveFast(p, -1, 4, r, &trusted), 2);
  EXPECT_TRUE(rootsAcceptable(p, -1, 4, r, 2));
}

TEST(FastInterval, QuadraticWithoutCancellation) {
  // Roots 1e-8 and 1e8: the textbook formula loses the small one entirely.
  const double c[3] = {1, -(1e8 + 1e-8), 1};
  double r[3];
  bool trusted = false;
  ASSERT_EQ(solveFastInInterval(c, 2, 0, 1, r, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(r[0], 1e-8, 1e-8 * 4e-16);
}

TEST(FastInterval, CubicMissIsProvenWithoutRoots) {
  // Three roots, none in [4, 5]; and a cubic with one real root outside.
  TestPolynomial p = polynomialFromRoots({0.5, 1.5, 2.5}, {});
  double r[3];
  bool trusted = false;
  EXPECT_EQ(solveFast(p, 4, 5, r, &trusted), 0);
  EXPECT_TRUE(trusted);
  TestPolynomial q = polynomialFromRoots({-3}, {{1, 0.5}});
  EXPECT_EQ(solveFast(q, 0, 2, r, &trusted), 0);
  EXPECT_TRUE(trusted);
}

TEST(FastInterval, DeclinesTangentsAndRootsAtTheEnds) {
  double r[3];
  bool trusted = true;
  // (t - 1)^2 (t - 3): a double root at 1 (a grazing ray).
  TestPolynomial p = polynomialFromRoots({1, 1, 3}, {});
  solveFast(p, 0, 2, r, &trusted);
  EXPECT_FALSE(trusted);
  // A root exactly at the interval's start.
  TestPolynomial q = polynomialFromRoots({0, 2, 5}, {});
  trusted = true;
  solveFast(q, 0, 3, r, &trusted);
  EXPECT_FALSE(trusted);
  // The zero polynomial and non-finite input.
  const double zero[3] = {0, 0, 0}, bad[3] = {1, NAN, 1};
  trusted = true;
  EXPECT_EQ(solveFastInInterval(zero, 0, 0, 1, r, &trusted), 0);
  EXPECT_FALSE(trusted);
  trusted = true;
  EXPECT_EQ(solveFastInInterval(bad, 2, 0, 1, r, &trusted), 0);
  EXPECT_FALSE(trusted);
}

TEST(FastInterval, BernsteinSignsCountRootsUpToAnEvenNumber) {
  // (t - 0.4)(t^2 + 1): one root in [0, 1], none in [0.6, 3].
  TestPolynomial one = polynomialFromRoots({0.4}, {{0, 1}});
  EXPECT_EQ(fast::bernsteinSigns<3>(one.coeffs.data(), 0, 1).variations, 1);
  EXPECT_EQ(fast::bernsteinSigns<3>(one.coeffs.data(), 0.6, 3).variations, 0);
  // b_0 and b_N are p at the ends.
  const auto ends = fast::bernsteinSigns<3>(one.coeffs.data(), -1, 2);
  EXPECT_NEAR(ends.first, -1.4 * 2, 1e-14);
  EXPECT_NEAR(ends.last, 1.6 * 5, 1e-14);
  // Two roots inside: an even number of changes (never 0 or 1).
  TestPolynomial two = polynomialFromRoots({0.3, 0.7, -5}, {});
  EXPECT_EQ(fast::bernsteinSigns<3>(two.coeffs.data(), 0, 1).variations, 2);
  // Quartic: (t - 1)(t - 2)(t - 3)(t - 4) on [0, 2.5] holds two, on [3.5, 5] one.
  TestPolynomial four = polynomialFromRoots({1, 2, 3, 4}, {});
  const int v = fast::bernsteinSigns<4>(four.coeffs.data(), 0, 2.5).variations;
  EXPECT_TRUE(v == 2 || v == 4) << v;
  EXPECT_EQ(fast::bernsteinSigns<4>(four.coeffs.data(), 3.5, 5).variations, 1);
  // A root exactly at the start: b_0 is zero, nothing can be said.
  TestPolynomial atStart = polynomialFromRoots({0, 2, 5}, {});
  EXPECT_EQ(fast::bernsteinSigns<3>(atStart.coeffs.data(), 0, 1).variations, -1);
}

// A single root in an interval where p is not monotonic (a wiggle beside it):
// the Bernstein shortcut refines it on the whole interval.
TEST(FastInterval, SingleRootBesideAWiggle) {
  // (t - 0.9)((t - 0.3)^2 + 0.01): p turns twice near 0.3 without crossing.
  TestPolynomial p = polynomialFromRoots({0.9}, {{0.3, 0.1}});
  double r[3];
  bool trusted = false;
  ASSERT_EQ(solveFast(p, 0, 1, r, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(r[0], 0.9, 1e-14);
}

struct Case {
  int degree;
  int complexPairs;
};
class FastIntervalRandom : public ::testing::TestWithParam<Case> {};

// Random roots at every scale, random sub-intervals (some cutting between
// roots, some holding none): trusted answers must be acceptable and match
// the robust path's count.
TEST_P(FastIntervalRandom, TrustedAnswersAreRightAndCommon) {
  const Case c = GetParam();
  std::mt19937_64 rng(99 + c.degree * 10 + c.complexPairs);
  std::uniform_real_distribution<double> unit(-1, 1);
  int trusted = 0, total = 0;
  for (double scale : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    for (int trial = 0; trial < 400; ++trial) {
      TestPolynomial p = randomSeparatedPolynomial(rng, c.degree, c.complexPairs, scale);
      double a = unit(rng) * 1.2 * scale, b = unit(rng) * 1.2 * scale;
      if (a > b) std::swap(a, b);
      double r[3], robust[3];
      bool ok = false;
      int n = solveFast(p, a, b, r, &ok);
      ++total;
      if (!ok) continue;
      ++trusted;
      ASSERT_TRUE(rootsAcceptable(p, a, b, r, n)) << "scale " << scale << " trial " << trial;
      int m = findRootsInInterval(p.coeffs.data(), c.degree, a, b, robust);
      EXPECT_EQ(n, m) << "scale " << scale << " trial " << trial;
    }
  }
  EXPECT_GE(trusted, total * 95 / 100) << trusted << " of " << total << " trusted";
}

INSTANTIATE_TEST_SUITE_P(Degrees, FastIntervalRandom,
                         ::testing::Values(Case{1, 0}, Case{2, 0}, Case{2, 1}, Case{3, 0}, Case{3, 1}),
                         [](const auto &info) {
                           return "degree" + std::to_string(info.param.degree) + "_pairs" +
                                  std::to_string(info.param.complexPairs);
                         });

// Double, near-double, triple roots and near-real complex pairs, on intervals
// around them and cutting through them: the fast path may decline, never lie.
TEST(FastInterval, AdversarialTrustNeverLies) {
  int trusted = 0, total = 0;
  for (double s : {1e-8, 1.0, 1e8}) {
    std::vector<TestPolynomial> polys;
    polys.push_back(polynomialFromRoots({s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-9)}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-6)}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-6), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-12), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-7), s * (1 + 2e-7)}, {}));
    polys.push_back(polynomialFromRoots({-s, s, s * (1 + 1e-12)}, {}));
    polys.push_back(polynomialFromRoots({-s, s * 1e-4, s * 1e4}, {}));
    polys.push_back(polynomialFromRoots({2 * s}, {{s, s * 1e-7}}));
    polys.back().nearRealComplexPair = true;
    polys.push_back(polynomialFromRoots({}, {{s, s * 1e-8}}));
    polys.back().nearRealComplexPair = true;
    for (const TestPolynomial &p : polys)
      for (auto [a, b] : {std::pair{0.0, 4 * s}, std::pair{-2 * s, 2 * s}, std::pair{s * 0.5, s * (1 + 5e-7)},
                          std::pair{s * (1 + 5e-10), 4 * s}}) {
        double r[3];
        bool ok = false;
        int n = solveFast(p, a, b, r, &ok);
        ++total;
        if (!ok) continue;
        ++trusted;
        EXPECT_TRUE(rootsAcceptable(p, a, b, r, n)) << p.description << " on [" << a << ", " << b << "]";
      }
  }
  EXPECT_GT(trusted, 0);
  EXPECT_LT(trusted, total);
}

} // namespace
} // namespace imagin
