// Prisms: walls, caps, conic factors, vertices on the scanline, every curve
// type against a brute-force walk of inside(), overlapping contours.
#include "runtime/shapes/PrismShape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace imagin {
namespace {

Curve2D segment(double x0, double y0, double x1, double y1) {
  Curve2D c{};
  c.kind = Curve2D::Kind::Segment;
  c.x[0] = x0, c.y[0] = y0, c.x[1] = x1, c.y[1] = y1;
  return c;
}
Curve2D curve(Curve2D::Kind kind, std::initializer_list<std::pair<double, double>> pts) {
  Curve2D c{};
  c.kind = kind;
  int i = 0;
  for (auto [x, y] : pts) c.x[i] = x, c.y[i] = y, ++i;
  return c;
}
std::vector<Curve2D> square(double x0, double y0, double x1, double y1) {
  return {segment(x0, y0, x1, y0), segment(x1, y0, x1, y1), segment(x1, y1, x0, y1), segment(x0, y1, x0, y0)};
}

TEST(Prism, StraightSquareWallsAndCaps) {
  PrismShape prism({0, 0, 0}, {0, 0, 1}, square(0, 0, 1, 1), 1, true, false);
  Hit hit;
  ASSERT_TRUE(prism.intersect(Ray{{0.5, 0.5, 5}, {0, 0, -1}}, 0, 100, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4);
  EXPECT_EQ(hit.part, 1u);
  EXPECT_NEAR(normalize(prism.surface({0.5, 0.5, 1}, hit).normal).z, 1, 1e-15);
  ASSERT_TRUE(prism.intersect(Ray{{-5, 0.5, 0.5}, {1, 0, 0}}, 0, 100, hit));
  EXPECT_DOUBLE_EQ(hit.t, 5);
  EXPECT_EQ(hit.part, 0u);
  EXPECT_NEAR(normalize(prism.surface({0, 0.5, 0.5}, hit).normal).x, -1, 1e-15);
  IntervalList spans;
  prism.intervals(Ray{{-5, 0.5, 0.5}, {1, 0, 0}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].enter.t, 5);
  EXPECT_DOUBLE_EQ(spans[0].leave.t, 6);
  EXPECT_TRUE(prism.inside({0.5, 0.5, 0.5}));
  EXPECT_FALSE(prism.inside({1.5, 0.5, 0.5}));
  EXPECT_FALSE(prism.intersect(Ray{{-5, 0.5, 1.5}, {1, 0, 0}}, 0, 100, hit));   // above
}

TEST(Prism, OpenPrismHasNoCaps) {
  PrismShape prism({0, 0, 0}, {0, 0, 1}, square(0, 0, 1, 1), 1, false, false);
  Hit hit;
  // Down the open tube: nothing to hit. From the side: the wall.
  EXPECT_FALSE(prism.intersect(Ray{{0.5, 0.5, 5}, {0, 0, -1}}, 0, 100, hit));
  EXPECT_TRUE(prism.intersect(Ray{{-5, 0.5, 0.5}, {1, 0, 0}}, 0, 100, hit));
  EXPECT_FALSE(prism.isSolid());
}

TEST(Prism, ConicFactorScalesTowardsTheCap) {
  for (double k : {0.0, 0.5, 1.0}) {
    PrismShape prism({0, 0, 0}, {0, 0, 2}, square(-1, -1, 1, 1), k, true, false);
    Hit hit;
    // At height 1 the section is scaled by 1 - (1 - k) / 2.
    double s = 1 - (1 - k) * 0.5;
    ASSERT_TRUE(prism.intersect(Ray{{-5, 0, 1}, {1, 0, 0}}, 0, 100, hit)) << "k " << k;
    EXPECT_NEAR(hit.t, 5 - s, 1e-14) << "k " << k;
    Vec3 n = normalize(prism.surface({-s, 0, 1}, hit).normal);
    EXPECT_LT(n.x, 0);
    if (k < 1) {
      EXPECT_GT(n.z, 0);
    } else {
      EXPECT_NEAR(n.z, 0, 1e-15);
    }
    // Down near the axis: the top cap, except on the sharp prism (no cap;
    // its walls reach x = 0.1 at height 1.8).
    ASSERT_TRUE(prism.intersect(Ray{{0.1, 0, 5}, {0, 0, -1}}, 0, 100, hit));
    if (k > 0) {
      EXPECT_NEAR(hit.t, 3, 1e-14);
      EXPECT_EQ(hit.face, uint32_t(PrismShape::kTopCap));
    } else {
      EXPECT_NEAR(hit.t, 3.2, 1e-14);
      EXPECT_EQ(hit.part, 0u);
    }
  }
}

TEST(Prism, ScanlinesThroughVerticesLeaveNoStreaks) {
  std::vector<Curve2D> diamond = {segment(1, 0, 0, 1), segment(0, 1, -1, 0), segment(-1, 0, 0, -1),
                                  segment(0, -1, 1, 0)};
  PrismShape prism({0, 0, 0}, {0, 0, 1}, diamond, 1, true, false);
  EXPECT_NE(prism.winding(0, 0), 0);
  EXPECT_EQ(prism.winding(-2, 0), 0);
  EXPECT_EQ(prism.winding(0.5, 0.5 + 1e-12), 0);
  EXPECT_NE(prism.winding(0.5, 0.5 - 1e-12), 0);
  Hit hit;
  // Along y = 0 through the two side vertices, and along x = 0 through the others.
  ASSERT_TRUE(prism.intersect(Ray{{-5, 0, 0.5}, {1, 0, 0}}, 0, 100, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4);
  ASSERT_TRUE(prism.intersect(Ray{{0, -5, 0.5}, {0, 1, 0}}, 0, 100, hit));
  EXPECT_DOUBLE_EQ(hit.t, 4);
  IntervalList spans;
  prism.intervals(Ray{{-5, 0, 0.5}, {1, 0, 0}}, spans);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_DOUBLE_EQ(spans[0].leave.t, 6);
  // Caps: a vertical ray exactly over the vertex line y = 0 lands inside.
  for (double x = -0.95; x < 1; x += 0.1) {
    ASSERT_TRUE(prism.intersect(Ray{{x, 0, 3}, {0, 0, -1}}, 0, 100, hit)) << x;
    EXPECT_DOUBLE_EQ(hit.t, 2);
  }
}

TEST(Prism, OverlappingContoursHaveNoInnerWalls) {
  std::vector<Curve2D> c = square(0, 0, 2, 1);
  for (const Curve2D &s : square(1, 0.25, 3, 0.75)) c.push_back(s);
  PrismShape prism({0, 0, 0}, {0, 0, 1}, c, 1, true, false);
  HitList all;
  prism.crossings(Ray{{-5, 0.5, 0.5}, {1, 0, 0}}, all);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_DOUBLE_EQ(all[0].t, 5);
  EXPECT_DOUBLE_EQ(all[1].t, 8);
  EXPECT_EQ(prism.winding(1.5, 0.5), 2);
  EXPECT_TRUE(prism.inside({1.5, 0.5, 0.5}));
}

// Every curve type and conic factor: the crossings must be where inside()
// changes along the ray (found by brute-force sampling and bisection).
TEST(Prism, EveryCurveTypeAgreesWithBruteForce) {
  using K = Curve2D::Kind;
  std::vector<std::vector<Curve2D>> shapes = {
      // A rounded shape of quadratic curves.
      {curve(K::Quadratic, {{1, 0}, {1, 1}, {0, 1}}), curve(K::Quadratic, {{0, 1}, {-1, 1}, {-1, 0}}),
       curve(K::Quadratic, {{-1, 0}, {-1, -1}, {0, -1}}), curve(K::Quadratic, {{0, -1}, {1, -1}, {1, 0}})},
      // Bezier and segment (the reference's example).
      {segment(-1, 0, 1, 0), curve(K::Bezier, {{1, 0}, {1, -5}, {-1, -5}, {-1, 0}})},
      // Catmull-Rom splines around a blob.
      {curve(K::Spline, {{0, -1}, {1, 0}, {0, 1}, {-1, 0}}), curve(K::Spline, {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}),
       curve(K::Spline, {{0, 1}, {-1, 0}, {0, -1}, {1, 0}}), curve(K::Spline, {{-1, 0}, {0, -1}, {1, 0}, {0, 1}})},
  };
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  for (size_t si = 0; si < shapes.size(); ++si) {
    for (double k : {0.0, 0.5, 1.0}) {
      PrismShape prism({0.2, -0.1, 0.3}, {0.5, 0.4, 1.8}, shapes[si], k, true, si % 2 == 1);
      int agree = 0, total = 0;
      for (int trial = 0; trial < 300; ++trial) {
        Ray ray{{u(rng) * 6, u(rng) * 6, u(rng) * 6}, {}};
        ray.dir = normalize(Vec3{u(rng) * 1.5, u(rng) * 2.5 - 1, u(rng) + 1} - ray.origin);
        // Brute force.
        std::vector<double> expected;
        const int n = 8000;
        const double tEnd = 14;
        bool prev = prism.inside(ray.origin);
        for (int i = 1; i <= n; ++i) {
          double t = tEnd * i / n;
          bool now = prism.inside(ray.at(t));
          if (now != prev) {
            double a = t - tEnd / n, b = t;
            for (int j = 0; j < 60; ++j) {
              double m = 0.5 * (a + b);
              (prism.inside(ray.at(m)) == prev ? a : b) = m;
            }
            expected.push_back(0.5 * (a + b));
          }
          prev = now;
        }
        HitList all;
        prism.crossings(ray, all);
        std::vector<double> found;
        for (const Hit &h : all)
          if (h.t > 0 && h.t < tEnd && (found.empty() || h.t - found.back() > 1e-9)) found.push_back(h.t);
        ++total;
        bool same = found.size() == expected.size();
        for (size_t i = 0; same && i < found.size(); ++i) same = std::fabs(found[i] - expected[i]) < 1e-7;
        if (same) ++agree;
        Hit hit;
        bool any = prism.intersect(ray, 0, tEnd, hit);
        if (same) {
          EXPECT_EQ(any, !expected.empty());
          if (any && !expected.empty()) {
            EXPECT_NEAR(hit.t, expected[0], 1e-7);
          }
        }
      }
      // Sampling misses only pairs closer than its step (grazing rays).
      EXPECT_GE(agree, total * 98 / 100) << "shape " << si << " k " << k;
    }
  }
}

TEST(Prism, PathErrorsAreReported) {
  size_t bad = 99;
  std::vector<Curve2D> open = {segment(0, 0, 1, 0), segment(1, 0, 1, 1)};
  EXPECT_FALSE(checkPrismPaths(open, bad).empty());
  EXPECT_EQ(bad, 1u);
  std::vector<Curve2D> broken = {segment(0, 0, 1, 0), segment(1, 0.5, 0, 0)};
  EXPECT_NE(checkPrismPaths(broken, bad).find("does not start"), std::string::npos);
  EXPECT_EQ(bad, 1u);
  EXPECT_TRUE(checkPrismPaths(square(0, 0, 1, 1), bad).empty());
  Object o{};
  o.kind = Object::Kind::Prism;
  o.points = {{0, 0, 0}, {0, 0, 1}};
  o.sweep.edit().curves = square(0, 0, 1, 1);
  o.sweep.edit().conicFactor = 1.5;
  std::string why;
  EXPECT_EQ(makePrismShape(o, why), nullptr);
  o.sweep.edit().conicFactor = 0.5;
  EXPECT_NE(makePrismShape(o, why), nullptr);
}

} // namespace
} // namespace imagin
