// The fast path: closed forms must be accurate where they say they are
// trustworthy, and must say so on almost every well-separated random case
// (or the robust path would run all the time).
#include "runtime/solvers/ClosedForm.h"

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

int solveByDegree(const TestPolynomial &p, double *roots, bool *trusted) {
  return solveClosedForm(p.coeffs.data(), int(p.coeffs.size()) - 1, roots, trusted);
}

// An interval wide enough for every root of p.
std::pair<double, double> wideInterval(const TestPolynomial &p, double scale) {
  double m = scale;
  for (double r : p.realRoots) m = std::fmax(m, std::fabs(r));
  return {-4 * m, 4 * m};
}

TEST(ClosedForm, QuadraticWithoutCancellation) {
  // Roots 1e-8 and 1e8: the textbook formula loses the small root entirely.
  double r[2];
  bool trusted = false;
  ASSERT_EQ(solveQuadratic(1, -(1e8 + 1e-8), 1, r, &trusted), 2);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(r[0], 1e-8, 4e-8 * 0x1p-52);
  EXPECT_NEAR(r[1], 1e8, 4e8 * 0x1p-52);
  double naiveSmall = ((1e8 + 1e-8) - std::sqrt((1e8 + 1e-8) * (1e8 + 1e-8) - 4)) / 2;
  EXPECT_GT(std::fabs(naiveSmall - 1e-8), 1e-10);   // the bug this form avoids
}

TEST(ClosedForm, QuadraticKahanDiscriminant) {
  // Kahan's example: b^2 and 4ac agree to 16 digits; roots 1 and 1.000000028975958.
  const double a = 94906265.625, b = -189812534, c = 94906268.375;
  double r[2];
  bool trusted = false;
  ASSERT_EQ(solveQuadratic(a, b, c, r, &trusted), 2);
  EXPECT_NEAR(r[0], 1.0, 1e-15);
  EXPECT_NEAR(r[1], 1.000000028975958, 1e-15);
  TestPolynomial p;
  p.coeffs = {c, b, a};
  p.realRoots = {1.0, 1.000000028975958};
  p.description = "Kahan";
  EXPECT_TRUE(rootsAcceptable(p, 0, 2, r, 2));
}

TEST(ClosedForm, DropsToLowerDegreeOnZeroLeadingCoefficient) {
  double r[4];
  bool trusted = false;
  ASSERT_EQ(solveQuartic(0, 0, 0, 2, -4, r, &trusted), 1);
  EXPECT_EQ(r[0], 2.0);
  EXPECT_TRUE(trusted);
  ASSERT_EQ(solveCubic(0, 1, -3, 2, r, &trusted), 2);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
}

TEST(ClosedForm, RejectsNonFiniteInput) {
  double r[4];
  bool trusted = true;
  EXPECT_EQ(solveQuartic(1, NAN, 0, 0, -1, r, &trusted), 0);
  EXPECT_FALSE(trusted);
  trusted = true;
  EXPECT_EQ(solveCubic(1e-320, 1e300, 1, 1, r, &trusted), 0);   // b / a overflows
  EXPECT_FALSE(trusted);
}

TEST(ClosedForm, QuarticBiquadraticAndSymmetricRoots) {
  TestPolynomial p = polynomialFromRoots({-2, -1, 1, 2}, {});
  double r[4];
  bool trusted = false;
  int n = solveByDegree(p, r, &trusted);
  EXPECT_TRUE(trusted);
  EXPECT_TRUE(rootsAcceptable(p, -10, 10, r, n));
}

// Random polynomials with well-separated roots at every scale: trusted answers
// must be right, and nearly all answers must be trusted.
struct RandomCase {
  int degree;
  int complexPairs;
};

class ClosedFormRandom : public ::testing::TestWithParam<RandomCase> {};

TEST_P(ClosedFormRandom, TrustedResultsAreCorrectAndCommon) {
  const RandomCase rc = GetParam();
  std::mt19937_64 rng(1234 + rc.degree * 10 + rc.complexPairs);
  int trustedCount = 0, total = 0;
  for (double scale : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    for (int trial = 0; trial < 400; ++trial) {
      TestPolynomial p = randomSeparatedPolynomial(rng, rc.degree, rc.complexPairs, scale);
      double r[4];
      bool trusted = false;
      int n = solveByDegree(p, r, &trusted);
      ++total;
      if (!trusted) continue;
      ++trustedCount;
      auto [t0, t1] = wideInterval(p, scale);
      ASSERT_TRUE(rootsAcceptable(p, t0, t1, r, n)) << "scale " << scale << " trial " << trial;
    }
  }
  EXPECT_GE(trustedCount, total * 95 / 100) << trustedCount << " of " << total << " trusted";
}

INSTANTIATE_TEST_SUITE_P(Degrees, ClosedFormRandom,
                         ::testing::Values(RandomCase{2, 0}, RandomCase{2, 1}, RandomCase{3, 0},
                                           RandomCase{3, 1}, RandomCase{4, 0}, RandomCase{4, 1},
                                           RandomCase{4, 2}),
                         [](const auto &info) {
                           return "degree" + std::to_string(info.param.degree) + "_pairs" +
                                  std::to_string(info.param.complexPairs);
                         });

// Adversarial cases: the fast path may decline (trusted = false), but when it
// claims trust it must be right, counting included.
TEST(ClosedForm, AdversarialTrustNeverLies) {
  std::vector<std::pair<TestPolynomial, double>> cases;
  for (double s : {1e-8, 1.0, 1e8}) {
    std::vector<TestPolynomial> atScale;
    atScale.push_back(polynomialFromRoots({s, s}, {}));                       // double
    atScale.push_back(polynomialFromRoots({s, s * (1 + 1e-9)}, {}));          // near double
    atScale.push_back(polynomialFromRoots({s, s * (1 + 1e-6), s * 3}, {}));   // cluster
    atScale.push_back(polynomialFromRoots({s, s, s}, {}));                    // triple
    atScale.push_back(polynomialFromRoots({-s, s, s * (1 + 1e-12)}, {}));
    atScale.push_back(polynomialFromRoots({s, s, 2 * s, 2 * s}, {}));         // two doubles
    atScale.push_back(polynomialFromRoots({s, s * (1 + 1e-8), 2 * s, 2 * s * (1 + 1e-8)}, {}));
    atScale.push_back(polynomialFromRoots({s, s, s, s}, {}));                 // quadruple
    atScale.push_back(polynomialFromRoots({s, s * (1 + 1e-7), s * (1 + 2e-7), s * (1 + 3e-7)}, {}));
    atScale.push_back(polynomialFromRoots({-s, s * 1e-3, s, s * 1e3}, {}));   // wide spread
    atScale.push_back(polynomialFromRoots({s, s * 1.5}, {{s * 3, s * 1e-3}})); // near-real pair
    atScale.back().nearRealComplexPair = true;
    atScale.push_back(polynomialFromRoots({}, {{s, s * 1e-6}, {2 * s, s * 1e-6}}));
    atScale.back().nearRealComplexPair = true;
    for (auto &p : atScale) cases.push_back({p, s});
  }
  int trusted = 0;
  for (const auto &[p, s] : cases) {
    double r[4];
    bool ok = false;
    int n = solveByDegree(p, r, &ok);
    if (!ok) continue;
    ++trusted;
    auto [t0, t1] = wideInterval(p, 4 * s);
    EXPECT_TRUE(rootsAcceptable(p, t0, t1, r, n));
  }
  // Not a property by itself, but the decline must not be universal either.
  EXPECT_GT(trusted, 0);
}

} // namespace
} // namespace imagin
