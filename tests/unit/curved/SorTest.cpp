// Surface of revolution: against exact solids its spline reproduces (the
// Catmull-Rom Hermite of r^2 is exact for r^2 linear in z and, with evenly
// spaced points, quadratic in z: a sphere), against brute force on the
// reference's profile and on profiles crossing the axis, at every scale, and
// the error checks of the factory.
#include "runtime/shapes/SorShape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace imagin {
namespace {

using Profile = std::vector<std::pair<double, double>>;

// The sphere of radius 2 about base + 1 * axis, cut at +-1 from its centre
// (caps of radius sqrt(3)): positions -1.5 … 1.5 every 0.5, r^2 = 4 - h^2.
Profile sphereProfile() {
  Profile p;
  for (int i = -3; i <= 3; ++i) {
    double h = 0.5 * i;
    p.push_back({h, std::sqrt(4 - h * h)});
  }
  return p;
}

// Analytic roots of the cut sphere along a ray (sides and caps, sorted).
std::vector<double> cutSphereRoots(Vec3 centre, Vec3 axis, const Ray &ray) {
  std::vector<double> out;
  Vec3 a = normalize(axis);
  Vec3 oc = ray.origin - centre;
  double A = dot(ray.dir, ray.dir), B = dot(oc, ray.dir), C = dot(oc, oc) - 4;
  double disc = B * B - A * C;
  if (disc > 0) {
    double q = -(B + std::copysign(std::sqrt(disc), B));
    for (double t : {q / A, C / q}) {
      double z = dot(ray.at(t) - centre, a);
      if (std::fabs(z) <= 1) out.push_back(t);
    }
  }
  double dz = dot(ray.dir, a);
  if (dz != 0)
    for (double zc : {-1.0, 1.0}) {
      double t = (zc - dot(oc, a)) / dz;
      Vec3 p = ray.at(t) - centre;
      Vec3 radial = p - a * dot(p, a);
      if (dot(radial, radial) < 3) out.push_back(t);
    }
  std::sort(out.begin(), out.end());
  return out;
}

Object sorObject(Vec3 base, Vec3 cap, Profile profile, bool closed = true) {
  Object o{};
  o.kind = Object::Kind::Sor;
  o.points = {base, cap};
  o.sweep.edit().profile = std::move(profile);
  o.closure = closed ? Closure::Closed : Closure::Open;
  return o;
}

TEST(Sor, EvenlySpacedSphereProfileIsExactlyASphere) {
  SorShape sor({0, 0, -1}, {0, 0, 1}, sphereProfile(), true, false);
  for (double z : {-0.95, -0.5, 0.0, 0.3, 0.99})
    EXPECT_NEAR(sor.squaredRadiusAt(z + 1), 4 - z * z, 1e-14);
}

TEST(Sor, MatchesTheCutSphereForRandomRaysAndAxes) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int k = 0; k < 40; ++k) {
    Vec3 axis = normalize(Vec3{u(rng), u(rng), u(rng)});
    Vec3 centre{u(rng) * 3, u(rng) * 3, u(rng) * 3};
    SorShape sor(centre - axis, centre + axis, sphereProfile(), true, false);
    for (int i = 0; i < 200; ++i) {
      Ray ray{centre + Vec3{u(rng), u(rng), u(rng)} * 6, {}};
      ray.dir = (centre + Vec3{u(rng), u(rng), u(rng)} * 2.2 - ray.origin) * (0.5 + u(rng) * 0.4);
      std::vector<double> expect = cutSphereRoots(centre, axis, ray);
      for (SolverMode mode : {SolverMode::Fast, SolverMode::Robust, SolverMode::Reference}) {
        HitList got;
        sor.roots(ray, -1e30, 1e30, mode, got);
        // A crossing on the rim circle may be reported by both a side and a
        // cap (or by two segments); compare the distinct values.
        std::vector<double> distinct;
        for (const Hit &h : got)
          if (distinct.empty() || std::fabs(h.t - distinct.back()) > 1e-9) distinct.push_back(h.t);
        if (distinct.size() != expect.size()) {
          // Only a ray through the rim itself may differ.
          bool nearRim = false;
          for (double t : expect) {
            Vec3 p = ray.at(t) - centre;
            nearRim |= std::fabs(std::fabs(dot(p, axis)) - 1) < 1e-9;
          }
          EXPECT_TRUE(nearRim) << "mode " << int(mode) << " got " << distinct.size() << " expected "
                               << expect.size();
          continue;
        }
        for (size_t j = 0; j < expect.size(); ++j)
          EXPECT_NEAR(distinct[j], expect[j], 1e-11 * (1 + std::fabs(expect[j])));
        ++compared;
      }
      IntervalList spans;
      sor.intervals(ray, spans);
      if (expect.size() == 2) {
        ASSERT_EQ(spans.size(), 1u);
        EXPECT_NEAR(spans[0].enter.t, expect[0], 1e-11 * (1 + std::fabs(expect[0])));
        EXPECT_NEAR(spans[0].leave.t, expect[1], 1e-11 * (1 + std::fabs(expect[1])));
      }
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(Sor, NormalsAndInsideOfTheSphere) {
  Vec3 axis = normalize(Vec3{1, 2, 0.5});
  Vec3 centre{1, -2, 3};
  SorShape sor(centre - axis, centre + axis, sphereProfile(), true, false);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Ray ray{centre + normalize(Vec3{u(rng), u(rng), u(rng)}) * 10, {}};
    ray.dir = normalize(centre + Vec3{u(rng), u(rng), u(rng)} * 0.5 - ray.origin);
    Hit h;
    ASSERT_TRUE(sor.intersect(ray, 0, 100, h));
    Vec3 p = ray.at(h.t);
    SurfacePoint sp = sor.surface(p, h);
    Vec3 n = normalize(sp.normal);
    Vec3 expect = h.part == 1 ? axis * (dot(p - centre, axis) > 0 ? 1.0 : -1.0) : normalize(p - centre);
    EXPECT_NEAR(dot(n, expect), 1, 1e-9);
    EXPECT_TRUE(sor.inside(p - n * 1e-6));
    EXPECT_FALSE(sor.inside(p + n * 1e-6));
  }
  EXPECT_TRUE(sor.inside(centre));
  EXPECT_FALSE(sor.inside(centre + axis * 1.01));
}

// Brute force: sign changes of r^2(z) - x^2 - y^2 sampled along the ray in
// long double (sides only; the caps are planes and tested above).
std::vector<double> bruteForceSide(const SorShape &sor, Vec3 base, Vec3 axis, const Ray &ray, double t0,
                                   double t1, bool &nearTangent) {
  Frame f = frameFromAxis(normalize(axis));
  auto F = [&](long double t) -> long double {
    Vec3 p = ray.origin + ray.dir * double(t) - base;
    Vec3 q = f.toLocal(p);
    if (q.z < 0 || q.z > sor.height()) return NAN;   // beyond the open ends: no surface
    return (long double)sor.squaredRadiusAt(q.z) - (long double)q.x * q.x - (long double)q.y * q.y;
  };
  std::vector<double> roots;
  const int n = 40000;
  long double prev = F(t0), before = NAN;
  nearTangent = false;
  for (int i = 1; i <= n; ++i) {
    long double t = t0 + (t1 - t0) * (long double)i / n;
    long double v = F(t);
    // A local extremum of F close to zero: a root pair may hide between
    // samples (a near-tangent ray), brute force cannot judge it.
    if (!std::isnan(v) && !std::isnan(prev) && !std::isnan(before) && (prev - before) * (v - prev) <= 0 &&
        std::fabs(prev) < 1e-3L)
      nearTangent = true;
    before = prev;
    if (!std::isnan(v) && !std::isnan(prev) && (v > 0) != (prev > 0)) {
      long double a = t - (t1 - t0) / n, b = t;
      for (int k = 0; k < 80; ++k) {
        long double m = (a + b) / 2;
        if ((F(m) > 0) == (prev > 0)) a = m; else b = m;
      }
      roots.push_back(double((a + b) / 2));
    }
    prev = v;
  }
  return roots;
}

void compareWithBruteForce(const Profile &profile, bool closedCheck, int rays, uint64_t seed) {
  Vec3 base{0.3, -0.2, 0.1}, cap{0.3, -0.2, 1.1};
  SorShape sor(base, cap, profile, false, false);   // open: sides only
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int i = 0; i < rays; ++i) {
    Ray ray{base + Vec3{u(rng) * 3, u(rng) * 3, 0.5 + u(rng) * 3}, {}};
    ray.dir = normalize(base + Vec3{u(rng) * 0.6, u(rng) * 0.6, 0.5 + u(rng) * 0.6} - ray.origin);
    bool nearTangent = false;
    std::vector<double> expect = bruteForceSide(sor, base, cap - base, ray, 0, 8, nearTangent);
    if (nearTangent) continue;
    // A crossing next to an open end may fall between the last samples
    // inside the height range: brute force cannot judge those rays.
    HitList ref;
    sor.roots(ray, 0, 8, SolverMode::Reference, ref);
    bool nearEnd = false;
    for (const Hit &h : ref) {
      double z = dot(ray.at(h.t) - base, normalize(cap - base));
      nearEnd |= z < 1e-3 || z > sor.height() - 1e-3;
    }
    if (nearEnd) continue;
    for (SolverMode mode : {SolverMode::Fast, SolverMode::Robust, SolverMode::Reference}) {
      HitList got;
      sor.roots(ray, 0, 8, mode, got);
      std::vector<double> distinct;
      for (const Hit &h : got)
        if (distinct.empty() || std::fabs(h.t - distinct.back()) > 1e-9) distinct.push_back(h.t);
      ASSERT_EQ(distinct.size(), expect.size()) << "ray " << i << " mode " << int(mode);
      for (size_t j = 0; j < expect.size(); ++j) EXPECT_NEAR(distinct[j], expect[j], 1e-9);
    }
    ++checked;
  }
  EXPECT_GT(checked, rays / 2);
  (void)closedCheck;
}

TEST(Sor, ReferenceExampleAgainstBruteForce) {
  compareWithBruteForce({{-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194},
                         {1, 0.287}, {1.034, 0.468}},
                        false, 300, 3);
}

TEST(Sor, ProfileNearAndAcrossTheAxisAgainstBruteForce) {
  // Points within 1e-3 of the axis: r^2 dips below zero between them (a neck
  // pinched off); the surface must have no spurious or missing crossings.
  compareWithBruteForce({{0, 0.5}, {0.1, 0.001}, {0.3, 0.4}, {0.5, 0.0005}, {0.7, 0.3}, {0.9, 0}, {1.0, 0.2}},
                        false, 300, 4);
}

TEST(Sor, ScaleInvariance) {
  Profile p{{-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194}, {1, 0.287}, {1.034, 0.468}};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double scale : {1e-4, 1e5}) {
    SorShape unit({0, 0, 0}, {0, 0, 1}, p, true, false);
    Profile ps;
    for (auto [h, r] : p) ps.push_back({h, r * scale});
    SorShape scaled({0, 0, 0}, {0, 0, scale}, ps, true, false);
    for (int i = 0; i < 300; ++i) {
      Ray ray{{u(rng) * 3, u(rng) * 3, u(rng) * 3}, {}};
      ray.dir = Vec3{u(rng) * 0.5, u(rng) * 0.5, 0.5 + u(rng) * 0.5} - ray.origin;
      Ray rs{ray.origin * scale, ray.dir * scale};
      Hit a, b;
      bool ha = unit.intersect(ray, 0, 1e30, a), hb = scaled.intersect(rs, 0, 1e30, b);
      ASSERT_EQ(ha, hb);
      if (ha) {
        EXPECT_NEAR(a.t, b.t, 1e-10 * (1 + a.t));
      }
    }
  }
}

TEST(Sor, RayLeavingTheSurfaceItStartsOnDoesNotHitItself) {
  // A cylinder of radius 1 (r^2 constant): a ray from (1, 0, 0.5) going in
  // crosses again at the far side only.
  Profile p{{-1, 1}, {0, 1}, {1, 1}, {2, 1}};
  SorShape sor({0, 0, 0}, {0, 0, 1}, p, true, false);
  Ray ray{{1, 0, 0.5}, normalize(Vec3{-1, 0.3, 0.05})};
  for (SolverMode mode : {SolverMode::Fast, SolverMode::Robust}) {
    HitList got;
    sor.roots(ray, 0, 10, mode, got);
    ASSERT_GE(got.size(), 2u);
    EXPECT_EQ(got[0].t, 0.0);   // the start, exactly, not a tiny positive distance
  }
  Hit h;
  ASSERT_TRUE(sor.intersect(ray, 0, 10, h));
  // The chord of the unit circle from (1, 0) at that direction.
  Vec3 d = ray.dir;
  double expect = -2 * (ray.origin.x * d.x + ray.origin.y * d.y) / (d.x * d.x + d.y * d.y);
  EXPECT_NEAR(h.t, expect, 1e-14);
}

TEST(Sor, OpenSurfaceHasNoCapsAndIsNotSolid) {
  SorShape open({0, 0, -1}, {0, 0, 1}, sphereProfile(), false, false);
  EXPECT_FALSE(open.isSolid());
  Ray down{{0, 0, 5}, {0, 0, -1}};
  Hit h;
  // Straight down the axis: through the open ends without touching the sides.
  EXPECT_FALSE(open.intersect(down, 0, 100, h));
  SorShape closed({0, 0, -1}, {0, 0, 1}, sphereProfile(), true, false);
  ASSERT_TRUE(closed.intersect(down, 0, 100, h));
  EXPECT_EQ(h.part, 1u);
  EXPECT_NEAR(h.t, 4, 1e-14);
}

TEST(Sor, FactoryChecks) {
  std::string why;
  Profile good = sphereProfile();
  EXPECT_NE(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, good), why), nullptr) << why;
  Profile decreasing = good;
  decreasing[3].first = decreasing[2].first;
  EXPECT_EQ(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, decreasing), why), nullptr);
  EXPECT_NE(why.find("increase"), std::string::npos) << why;
  EXPECT_EQ(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, {{0, 1}, {1, 1}, {2, 1}}), why), nullptr);
  EXPECT_NE(why.find("four"), std::string::npos) << why;
  Profile negative = good;
  negative[2].second = -0.1;
  EXPECT_EQ(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, negative), why), nullptr);
  EXPECT_NE(why.find("negative"), std::string::npos) << why;
  EXPECT_EQ(makeSorShape(sorObject({1, 1, 1}, {1, 1, 1}, good), why), nullptr);
  EXPECT_NE(why.find("same point"), std::string::npos) << why;
  EXPECT_EQ(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}), why), nullptr);
  EXPECT_NE(why.find("axis"), std::string::npos) << why;
  Profile nan = good;
  nan[1].second = std::nan("");
  EXPECT_EQ(makeSorShape(sorObject({0, 0, 0}, {0, 0, 1}, nan), why), nullptr);
}

} // namespace
} // namespace imagin
