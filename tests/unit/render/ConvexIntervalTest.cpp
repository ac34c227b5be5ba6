// Shape::convexInterval, the list-free interval of the convex solids (sphere,
// box and the faceted solids, closed cone and cylinder, the plane's
// half-space), checked on random rays: it is what intervals() lists, its ends
// are the first and last crossing of the surface, the line is inside between
// them and outside beyond; and the shapes' nearest-crossing queries agree
// with it.
#include "runtime/shapes/ConeShape.h"
#include "runtime/shapes/ConvexPolyhedronShape.h"
#include "runtime/shapes/PlaneShape.h"
#include "runtime/shapes/SphereShape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

using namespace imagin;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Draws {
  std::mt19937_64 rng{99};
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  Vec3 point(double r) { return {u(-r, r), u(-r, r), u(-r, r)}; }
  Ray ray() {
    Vec3 d = normalize(point(1));
    int axis = int(u(0, 8));
    if (axis < 3) {   // along a coordinate axis: faces and disks parallel to it
      d = {};
      d[axis] = u(0, 1) < 0.5 ? -1 : 1;
    }
    Vec3 through = point(1.3);
    return {through - d * u(-4, 4), d * u(0.3, 3)};
  }
};

std::vector<std::unique_ptr<Shape>> convexSolids() {
  std::vector<std::unique_ptr<Shape>> s;
  s.push_back(std::make_unique<SphereShape>(Vec3{0.1, -0.2, 0.3}, 0.9));
  s.push_back(std::make_unique<ConvexPolyhedronShape>(ConvexPolyhedronShape::box({-0.5, -0.5, -0.5}, 1, 1.2, 0.8)));
  s.push_back(std::make_unique<ConvexPolyhedronShape>(
      ConvexPolyhedronShape::pyramid3({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1})));
  s.push_back(std::make_unique<ConeShape>(Vec3{0, 0, -0.5}, Vec3{0, 0, 0.5}, 0.6, 0.6, true));     // cylinder
  s.push_back(std::make_unique<ConeShape>(Vec3{-0.3, 0.1, -0.5}, Vec3{0.4, 0.2, 0.6}, 0.8, 0.2, true));
  s.push_back(std::make_unique<ConeShape>(Vec3{0, 0, -0.5}, Vec3{0, 0, 0.7}, 0.7, 0, true));       // apex
  return s;
}

} // namespace

TEST(ConvexInterval, IsWhatIntervalsListsAndBoundsTheSolid) {
  Draws d;
  auto solids = convexSolids();
  int inside = 0;
  for (size_t k = 0; k < solids.size(); ++k) {
    const Shape &s = *solids[k];
    for (int i = 0; i < 4000; ++i) {
      Ray ray = d.ray();
      Interval one;
      int n = s.convexInterval(ray, one);
      ASSERT_GE(n, 0) << k;
      IntervalList list;
      s.intervals(ray, list);
      ASSERT_EQ(list.size(), size_t(n)) << k;
      if (n == 0) continue;
      EXPECT_TRUE(sameBits(list[0].enter.t, one.enter.t) && sameBits(list[0].leave.t, one.leave.t));
      EXPECT_EQ(list[0].enter.face, one.enter.face);
      EXPECT_EQ(list[0].leave.face, one.leave.face);
      ASSERT_LT(one.enter.t, one.leave.t);
      // Every crossing of the surface lies within the interval, its ends among them.
      HitList crossings;
      s.crossings(ray, crossings);
      ASSERT_GE(crossings.size(), 2u);
      double lo = crossings[0].t, hi = crossings[0].t;
      for (const Hit &h : crossings) {
        lo = std::fmin(lo, h.t);
        hi = std::fmax(hi, h.t);
      }
      EXPECT_EQ(lo, one.enter.t);
      EXPECT_EQ(hi, one.leave.t);
      // Inside between the ends, outside beyond them (away from grazing chords).
      double len = (one.leave.t - one.enter.t) * length(ray.dir);
      if (len > 1e-3) {
        ++inside;
        EXPECT_TRUE(s.inside(ray.at(0.5 * (one.enter.t + one.leave.t)))) << k;
        double step = 1e-3 / length(ray.dir);
        EXPECT_FALSE(s.inside(ray.at(one.enter.t - step))) << k;
        EXPECT_FALSE(s.inside(ray.at(one.leave.t + step))) << k;
      }
      // The nearest crossing after a point of the line: an end of the interval.
      double tMin = d.u(one.enter.t - 1, one.leave.t);
      Hit h;
      ASSERT_TRUE(s.intersect(ray, tMin, 1e30, h)) << k;
      double expected = one.enter.t > tMin ? one.enter.t : one.leave.t;
      EXPECT_NEAR(h.t, expected, 1e-9 * (1 + std::fabs(expected))) << k;
    }
  }
  EXPECT_GT(inside, 4000);   // about a quarter of the rays cross a solid
}

TEST(ConvexInterval, OpenConeHasNone) {
  ConeShape open({0, 0, 0}, {0, 0, 1}, 0.5, 0.5, false);
  Interval one;
  EXPECT_EQ(open.convexInterval({{-2, 0, 0.5}, {1, 0, 0}}, one), 0);
  HitList crossings;
  open.crossings({{-2, 0, 0.5}, {1, 0, 0}}, crossings);
  EXPECT_EQ(crossings.size(), 2u);   // a surface: crossed, but never inside
}

TEST(ConvexInterval, PlaneIsItsHalfSpace) {
  PlaneShape p({0, 0, 1}, {0, 0, 2});   // z < 1 is inside
  Interval one;
  ASSERT_EQ(p.convexInterval({{0, 0, 3}, {0, 0, -1}}, one), 1);
  EXPECT_EQ(one.enter.t, 2);
  EXPECT_TRUE(std::isinf(one.leave.t) && one.leave.t > 0);
  ASSERT_EQ(p.convexInterval({{0, 0, 3}, {0, 0, 2}}, one), 1);
  EXPECT_TRUE(std::isinf(one.enter.t) && one.enter.t < 0);
  EXPECT_EQ(one.leave.t, -1);
  // Parallel to the plane: the whole line, or nothing.
  ASSERT_EQ(p.convexInterval({{0, 0, 0}, {1, 0, 0}}, one), 1);
  EXPECT_TRUE(std::isinf(one.enter.t) && std::isinf(one.leave.t));
  EXPECT_EQ(p.convexInterval({{0, 0, 2}, {1, 0, 0}}, one), 0);
}

// The plane's nearest crossing skips the division where the sign says the
// plane is behind: the answers are those of t = num / denom tested in range.
TEST(ConvexInterval, PlaneNearestMatchesTheDirectFormula) {
  Draws d;
  PlaneShape p({0.2, -0.1, 0.3}, {0.3, -0.2, 1});
  Vec3 n = normalize(Vec3{0.3, -0.2, 1});
  int found = 0;
  for (int i = 0; i < 20000; ++i) {
    Ray ray = d.ray();
    double tMin = i % 3 == 0 ? 0 : d.u(-2, 2), tMax = d.u(0, 8);
    double denom = dot(n, ray.dir);
    bool expected = false;
    double t = 0;
    if (denom != 0) {
      t = dot(n, Vec3{0.2, -0.1, 0.3} - ray.origin) / denom;
      expected = t > tMin && t < tMax;
    }
    Hit h;
    ASSERT_EQ(p.intersect(ray, tMin, tMax, h), expected) << i;
    if (expected) {
      EXPECT_EQ(h.t, t);
      ++found;
    }
  }
  EXPECT_GT(found, 3000);
}
