// The nearest-root fast path (FirstRoot.h, RootSolver.h's
// solveFirstInInterval): a trusted answer is the smallest root in the
// interval (or "none" when there is none), never a later root or a phantom,
// and the verdict is "trusted" for nearly every well-separated case.
#include "runtime/solvers/FirstRoot.h"

#include "runtime/solvers/IntervalRoots.h"
#include "runtime/solvers/RootSolver.h"

#include "PolynomialTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace imagin {
namespace {

using test::inPseudoZeroSet;
using test::randomSeparatedPolynomial;
using test::polynomialFromRoots;
using test::pseudoZeroRadius;
using test::TestPolynomial;

int solveFirst(const TestPolynomial &p, double t0, double t1, double *root, bool *trusted) {
  return solveFirstFastInInterval(p.coeffs.data(), int(p.coeffs.size()) - 1, t0, t1, root, trusted);
}

// Judges a trusted answer against the constructed roots: a found root must be
// a pseudo-zero matching a true root within its radius, with no true root
// clearly before it inside the interval; "none" means no true root clearly
// inside. (Near-real complex pairs make "clearly" meaningless near their
// real part: only the found root's residual is checked for those.)
::testing::AssertionResult firstRootRight(const TestPolynomial &p, double t0, double t1, int found, double x) {
  if (found == 1) {
    if (!(x >= t0 && x <= t1)) return ::testing::AssertionFailure() << "root " << x << " outside the interval";
    if (!inPseudoZeroSet(p.coeffs, x)) return ::testing::AssertionFailure() << "root " << x << " is no pseudo-zero";
  }
  if (p.nearRealComplexPair) return ::testing::AssertionSuccess();
  bool matched = found == 0;
  for (size_t i = 0; i < p.realRoots.size(); ++i) {
    const double r = p.realRoots[i];
    const double delta = pseudoZeroRadius(p.coeffs, r);
    // A root within the radius of another (a double root, a cluster) may
    // legitimately vanish into a complex pair on rounded coefficients.
    bool isolated = true;
    for (size_t k = 0; k < p.realRoots.size(); ++k)
      if (k != i && std::fabs(p.realRoots[k] - r) <= delta + pseudoZeroRadius(p.coeffs, p.realRoots[k]))
        isolated = false;
    if (found == 1 && std::fabs(r - x) <= delta) matched = true;
    if (!isolated) continue;
    const bool clearlyInside = r > t0 + delta && r < t1 - delta;
    if (found == 0 && clearlyInside)
      return ::testing::AssertionFailure() << "missed the root " << r << " in [" << t0 << ", " << t1 << "]";
    if (found == 1 && clearlyInside && r < x - delta)
      return ::testing::AssertionFailure() << "root " << x << " found, but " << r << " comes first";
  }
  if (!matched) return ::testing::AssertionFailure() << "root " << x << " matches no true root";
  return ::testing::AssertionSuccess();
}

TEST(FirstRoot, PicksTheSmallestRootInside) {
  // Roots 0.5, 1.5, 2.5, 3.5: from [1, 4] the first is 1.5, from [2.6, 3] none.
  TestPolynomial p = polynomialFromRoots({0.5, 1.5, 2.5, 3.5}, {}, 2);
  double x = 0;
  bool trusted = false;
  ASSERT_EQ(solveFirst(p, 1, 4, &x, &trusted), 1);
  EXPECT_TRUE(trusted);
  // To the root's pseudo-zero radius (the fast path's acceptance test: p(x)
  // within its rounding bound), not to a fixed 1e-14: from the narrow-well
  // start (wellStart) the step that lands here stops ~60 ulps short.
  EXPECT_LE(std::fabs(x - 1.5), pseudoZeroRadius(p.coeffs, 1.5));
  EXPECT_NEAR(x, 1.5, 1e-13);
  ASSERT_EQ(solveFirst(p, 2.6, 3, &x, &trusted), 0);
  EXPECT_TRUE(trusted);
  // The cubic and the quadratic the same way.
  TestPolynomial q = polynomialFromRoots({-1, 0.25, 0.75}, {}, -3);
  ASSERT_EQ(solveFirst(q, 0, 1, &x, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(x, 0.25, 1e-14);
  TestPolynomial r = polynomialFromRoots({0.3, 0.9}, {});
  ASSERT_EQ(solveFirst(r, 0.5, 1, &x, &trusted), 1);
  EXPECT_TRUE(trusted);
  EXPECT_NEAR(x, 0.9, 1e-14);
}

TEST(FirstRoot, DeclinesTangentsAndRootsAtTheStart) {
  double x;
  bool trusted = true;
  // (t - 1)^2 (t - 2)(t - 3): a grazing ray touching at 1 before the real crossings.
  TestPolynomial p = polynomialFromRoots({1, 1, 2, 3}, {});
  solveFirst(p, 0, 4, &x, &trusted);
  EXPECT_FALSE(trusted);
  // A root exactly at t0.
  TestPolynomial q = polynomialFromRoots({0, 2, 5}, {});
  trusted = true;
  solveFirst(q, 0, 3, &x, &trusted);
  EXPECT_FALSE(trusted);
  // Through solveFirstInInterval the tangent comes back from the robust path, listed first.
  ASSERT_EQ(solveFirstInInterval(p.coeffs.data(), 4, 0, 4, &x, SolverMode::Fast), 1);
  EXPECT_NEAR(x, 1, 1e-7);
  // Unusable input.
  const double zero[5] = {0, 0, 0, 0, 0}, bad[5] = {1, NAN, 1, 0, 1};
  trusted = true;
  EXPECT_EQ(solveFirstFastInInterval(zero, 0, 0, 1, &x, &trusted), 0);
  EXPECT_FALSE(trusted);
  trusted = true;
  EXPECT_EQ(solveFirstFastInInterval(bad, 4, 0, 1, &x, &trusted), 0);
  EXPECT_FALSE(trusted);
}

struct Case {
  int degree;
  int complexPairs;
};
class FirstRootRandom : public ::testing::TestWithParam<Case> {};

// Random roots at every scale, random sub-intervals: every trusted answer is
// the first root (checked against the constructed roots and against the
// robust path's list), and nearly all are trusted.
TEST_P(FirstRootRandom, TrustedAnswersAreTheFirstRoot) {
  const Case c = GetParam();
  std::mt19937_64 rng(501 + c.degree * 10 + c.complexPairs);
  std::uniform_real_distribution<double> unit(-1, 1);
  int trusted = 0, total = 0;
  for (double scale : {1e-8, 1e-4, 1.0, 1e4, 1e8}) {
    for (int trial = 0; trial < 400; ++trial) {
      TestPolynomial p = randomSeparatedPolynomial(rng, c.degree, c.complexPairs, scale);
      double a = unit(rng) * 1.2 * scale, b = unit(rng) * 1.2 * scale;
      if (a > b) std::swap(a, b);
      double x = NAN, robust[4];
      bool ok = false;
      int n = solveFirst(p, a, b, &x, &ok);
      ++total;
      if (!ok) continue;
      ++trusted;
      ASSERT_TRUE(firstRootRight(p, a, b, n, x)) << "scale " << scale << " trial " << trial;
      int m = findRootsInInterval(p.coeffs.data(), c.degree, a, b, robust);
      ASSERT_EQ(n, m > 0 ? 1 : 0) << "scale " << scale << " trial " << trial;
      // The same root as the robust list's first, to within its pseudo-zero radius.
      if (n == 1) {
        EXPECT_LE(std::fabs(x - robust[0]), 2 * pseudoZeroRadius(p.coeffs, robust[0]) + 4e-16 * std::fabs(x))
            << "scale " << scale << " trial " << trial;
      }
    }
  }
  EXPECT_GE(trusted, total * 95 / 100) << trusted << " of " << total << " trusted";
}

INSTANTIATE_TEST_SUITE_P(Degrees, FirstRootRandom,
                         ::testing::Values(Case{1, 0}, Case{2, 0}, Case{2, 1}, Case{3, 0}, Case{3, 1}, Case{4, 0},
                                           Case{4, 1}, Case{4, 2}),
                         [](const auto &info) {
                           return "degree" + std::to_string(info.param.degree) + "_pairs" +
                                  std::to_string(info.param.complexPairs);
                         });

// Double, near-double, triple and quadruple roots, clusters and near-real
// complex pairs, on intervals around them and cutting through them: the
// fast path may decline, never lie.
TEST(FirstRoot, AdversarialTrustNeverLies) {
  int trusted = 0, total = 0;
  for (double s : {1e-8, 1.0, 1e8}) {
    std::vector<TestPolynomial> polys;
    polys.push_back(polynomialFromRoots({s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-9)}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-6), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-12), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s, s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-7), s * (1 + 2e-7)}, {}));
    polys.push_back(polynomialFromRoots({-s, s, s * (1 + 1e-12)}, {}));
    polys.push_back(polynomialFromRoots({s, s, s * 2, s * 2}, {}));
    polys.push_back(polynomialFromRoots({s, s, s, s}, {}));
    polys.push_back(polynomialFromRoots({s, s * (1 + 1e-6), s * (1 + 2e-6), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s * 0.5, s * (1 + 1e-10), s * (1 + 2e-10), s * 3}, {}));
    polys.push_back(polynomialFromRoots({s * 0.9, s}, {{s * 1.1, s * 1e-7}}));
    polys.back().nearRealComplexPair = true;
    polys.push_back(polynomialFromRoots({}, {{s, s * 1e-8}, {2 * s, s}}));
    polys.back().nearRealComplexPair = true;
    polys.push_back(polynomialFromRoots({2 * s}, {{s, s * 1e-7}}));
    polys.back().nearRealComplexPair = true;
    for (const TestPolynomial &p : polys)
      for (auto [a, b] : {std::pair{0.0, 4 * s}, std::pair{-2 * s, 2 * s}, std::pair{s * 0.5, s * (1 + 5e-7)},
                          std::pair{s * (1 + 5e-10), 4 * s}, std::pair{s * (1 + 1.5e-6), 4 * s}}) {
        double x = NAN;
        bool ok = false;
        int n = solveFirst(p, a, b, &x, &ok);
        ++total;
        if (!ok) continue;
        ++trusted;
        EXPECT_TRUE(firstRootRight(p, a, b, n, x)) << p.description << " on [" << a << ", " << b << "]";
      }
  }
  EXPECT_GT(trusted, 0);
  EXPECT_LT(trusted, total);
}

// Narrow wells, as a thin torus's tube crossings give: two close roots (or a
// close complex pair) with the other pair far off, so that the walk reaches
// the first minimum and FirstRoot.cpp's wellStart (the quadratic Taylor model
// at the critical point, corrected by one Newton step) places the iteration.
// Widths from 1e-1 down to 1e-12 of the scale (near-double roots: the fast
// path may decline there), both signs of the leading coefficient, scales
// 1e-8 .. 1e8, intervals from 0 and from inside the first well: every trusted
// answer must be the first root by the double-double reference.
TEST(FirstRoot, NarrowWellsAgreeWithTheReference) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0, 1);
  int trusted = 0, total = 0, clearWells = 0, clearTrusted = 0;
  for (double s : {1e-8, 1e-3, 1.0, 1e3, 1e8}) {
    for (double width : {1e-1, 1e-2, 1e-3, 1e-5, 1e-8, 1e-12}) {
      for (int k = 0; k < 40; ++k) {
        const double a = s * (0.2 + 0.6 * u(rng));
        const double w = width * s * (0.5 + u(rng));
        const double far = s * (1.5 + 2 * u(rng));
        const double leading = (k % 2 ? -1 : 1) * std::ldexp(1.0, int(40 * u(rng)) - 20);
        TestPolynomial p;
        switch (k % 4) {
        case 0: p = polynomialFromRoots({a, a + w, far, far + w}, {}, leading); break;
        case 1: p = polynomialFromRoots({a, a + w}, {{far, s * 0.3}}, leading); break;
        case 2: p = polynomialFromRoots({a, a + w, -far, far}, {}, leading); break;
        default:   // the close pair complex: a well that stops short of zero
          p = polynomialFromRoots({far, far + w}, {{a, w}}, leading);
          p.nearRealComplexPair = true;
          break;
        }
        for (auto [t0, t1] : {std::pair{0.0, 4 * s}, std::pair{a - 0.1 * s, far + 0.5 * s},
                              std::pair{a + 0.25 * w, 4 * s}}) {
          double x = NAN;
          bool ok = false;
          const int n = solveFirst(p, t0, t1, &x, &ok);
          ++total;
          const bool clear = width >= 1e-3 && k % 4 != 3 && t0 < a;
          clearWells += clear;
          if (!ok) continue;
          ++trusted;
          clearTrusted += clear;
          EXPECT_TRUE(firstRootRight(p, t0, t1, n, x))
              << p.description << " on [" << t0 << ", " << t1 << "], width " << width;
          if (clear) {   // a well-separated first root: found, and it is a
            EXPECT_EQ(n, 1) << p.description;
            if (n == 1) {
              EXPECT_LE(std::fabs(x - a), pseudoZeroRadius(p.coeffs, a)) << p.description;
            }
          }
        }
      }
    }
  }
  // The fast path must answer the well-separated wells (else the test would
  // pass by declining everything) and may decline near-double roots.
  EXPECT_GT(clearTrusted, clearWells * 9 / 10);
  EXPECT_LT(trusted, total);
}

// The quartics of rays meeting thin tori (R = 1, r/R = 0.01 and 0.001, at
// scales 1e-8 .. 1e8 of the whole torus), from the entry of the torus's box:
// the shape's own workload, where wellStart is used. Each trusted answer is
// checked against the double-double reference.
TEST(FirstRoot, ThinTorusQuarticsAgreeWithTheReference) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int trusted = 0, total = 0;
  for (double scale : {1e-8, 1.0, 1e8})
    for (double ratio : {0.01, 0.001}) {
      const double R = scale, r = ratio * scale;
      for (int k = 0; k < 400; ++k) {
        // A ray from a point near the tube towards a point on the core
        // circle's neighbourhood, so most rays cross the tube.
        const double phi = 3.14159 * u(rng);
        const double tx = R * std::cos(phi) + r * u(rng), ty = r * u(rng), tz = R * std::sin(phi) + r * u(rng);
        const double ox = tx + 3 * r * u(rng), oy = ty + 3 * r * u(rng) + 2 * r, oz = tz + 3 * r * u(rng);
        double dx = tx - ox, dy = ty - oy, dz = tz - oz;
        const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
        dx /= len, dy /= len, dz /= len;
        // F(o + t d) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), expanded.
        const double g = ox * ox + oy * oy + oz * oz + R * R - r * r;
        const double h = ox * dx + oy * dy + oz * dz;
        const double dxz = dx * dx + dz * dz, oxz = ox * dx + oz * dz;
        TestPolynomial p;
        p.coeffs = {g * g - 4 * R * R * (ox * ox + oz * oz), 4 * h * g - 8 * R * R * oxz,
                    4 * h * h + 2 * g - 4 * R * R * dxz, 4 * h, 1};
        p.nearRealComplexPair = true;   // the roots are not known in advance: residual and order only
        p.description = "torus ray";
        double x = NAN;
        bool ok = false;
        const int n = solveFirst(p, 0, 8 * r, &x, &ok);
        ++total;
        if (!ok) continue;
        ++trusted;
        EXPECT_TRUE(firstRootRight(p, 0, 8 * r, n, x)) << "scale " << scale << " ratio " << ratio;
        if (n == 1) {   // nothing before x: p keeps the sign of p(0) on [0, x) (sampled in double-double)
          const double p0 = test::evaluateAccurately(p.coeffs, 0);
          for (int j = 1; j < 64; ++j) {
            const double y = x * j / 64;
            if (std::fabs(x - y) <= pseudoZeroRadius(p.coeffs, x)) break;
            EXPECT_GT(test::evaluateAccurately(p.coeffs, y) * p0, 0) << "a sign change before " << x;
          }
        }
      }
    }
  EXPECT_GT(trusted, total * 9 / 10);
}

} // namespace
} // namespace imagin
