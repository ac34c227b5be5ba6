// Every intersection routine against brute-force references on random rays,
// plus grazing and tangent rays, normals, intervals and surface coordinates.
#include "BruteForce.h"

#include "runtime/shapes/ConeShape.h"
#include "runtime/shapes/ConvexPolyhedronShape.h"
#include "runtime/shapes/PlanarPatchShape.h"
#include "runtime/shapes/PlaneShape.h"
#include "runtime/shapes/ShapeFactory.h"
#include "runtime/shapes/SphereShape.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

using namespace imagin;
using imagin::testing::marchCrossings;

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 randomIn(std::mt19937_64 &rng, const Bounds3 &b) {
  std::uniform_real_distribution<double> u(0, 1);
  Vec3 e = b.extent();
  return b.lo + Vec3{u(rng) * e.x, u(rng) * e.y, u(rng) * e.z};
}

Vec3 randomDir(std::mt19937_64 &rng) {
  std::normal_distribution<double> g;
  for (;;) {
    Vec3 v{g(rng), g(rng), g(rng)};
    if (length(v) > 1e-3) return normalize(v);
  }
}

// Random rays from outside the bounds towards a point in them, with random
// direction lengths (object-space rays are not unit).
Ray randomRay(std::mt19937_64 &rng, const Bounds3 &b) {
  double size = length(b.extent());
  Vec3 target = randomIn(rng, b);
  Vec3 d = randomDir(rng);
  std::uniform_real_distribution<double> scale(0.1, 10);
  Vec3 dir = d * scale(rng);
  double back = (0.6 + 2 * std::uniform_real_distribution<double>(0, 1)(rng)) * size;
  return {target - d * back, dir};
}

// The analytic nearest hit agrees with the first membership change of the march.
void checkAgainstBruteForce(const Shape &shape, uint64_t seed, int rays = 3000) {
  std::mt19937_64 rng(seed);
  Bounds3 b = shape.bounds();
  double size = length(b.extent());
  int compared = 0, hits = 0;
  for (int k = 0; k < rays; ++k) {
    Ray ray = randomRay(rng, b);
    auto ref = marchCrossings([&](Vec3 p) { return shape.inside(p); }, b, ray, 0);
    Hit hit;
    bool got = shape.intersect(ray, 0, 1e300, hit);
    double dl = length(ray.dir);
    if (!ref.crossings.empty()) {
      ++hits;
      ASSERT_TRUE(got) << "ray " << k << " missed a crossing at t=" << ref.crossings[0];
      EXPECT_NEAR(hit.t * dl, ref.crossings[0] * dl, 1e-7 * size) << "ray " << k;
      ++compared;
    } else if (got) {
      // The march may step over a sliver shorter than its step, nothing else.
      IntervalList iv;
      shape.intervals(ray, iv);
      ASSERT_FALSE(iv.empty()) << "ray " << k << " reported a hit with no interval";
      double len = iv[0].leave.t - iv[0].enter.t;
      EXPECT_LT(len, 2 * ref.step) << "ray " << k;
    }
    // intervals() agree with intersect(): the nearest crossing is the first endpoint.
    IntervalList iv;
    shape.intervals(ray, iv);
    if (got) {
      ASSERT_FALSE(iv.empty());
      double first = iv[0].enter.t > 0 ? iv[0].enter.t : iv[0].leave.t;
      EXPECT_DOUBLE_EQ(first, hit.t);
    }
    // Outward normals: the line enters against the normal and leaves along it.
    for (const Interval &s : iv) {
      SurfacePoint in = shape.surface(ray.at(s.enter.t), s.enter);
      SurfacePoint out = shape.surface(ray.at(s.leave.t), s.leave);
      double cin = dot(normalize(in.normal), normalize(ray.dir));
      double cout = dot(normalize(out.normal), normalize(ray.dir));
      EXPECT_LE(cin, 1e-9);
      EXPECT_GE(cout, -1e-9);
    }
  }
  EXPECT_GT(hits, rays / 10) << "too few rays hit to be a meaningful test";
  EXPECT_EQ(compared, hits);
}

std::unique_ptr<Shape> shapeOf(Object::Kind kind, std::vector<Vec3> points, std::vector<double> scalars,
                               Closure closure = Closure::Closed) {
  Object o;
  o.kind = kind;
  o.points.assign(points.data(), points.data() + points.size());
  o.scalars.assign(scalars.data(), scalars.data() + scalars.size());
  o.closure = closure;
  std::string why;
  auto s = makeShape(o, why);
  EXPECT_TRUE(s) << why;
  return s;
}

} // namespace

TEST(Shapes, SphereMatchesBruteForce) {
  SphereShape s({0.3, -0.2, 0.1}, 0.8);
  checkAgainstBruteForce(s, 1);
}

TEST(Shapes, CylinderMatchesBruteForce) {
  ConeShape c({0.1, 0.2, -0.5}, {0.7, -0.4, 1.2}, 0.4, 0.4, true);
  checkAgainstBruteForce(c, 2);
}

TEST(Shapes, ConeMatchesBruteForce) {
  ConeShape c({0, 0, 0}, {0.3, 0.4, 1.5}, 0.7, 0.2, true);
  checkAgainstBruteForce(c, 3);
  ConeShape pointed({0, 0, 0}, {0, 0, 1}, 0.5, 0, true);
  checkAgainstBruteForce(pointed, 4);
  ConeShape widening({0, 0, 0}, {0, -1, 0}, 0.1, 0.6, true);   // cap radius larger than base
  checkAgainstBruteForce(widening, 5);
}

TEST(Shapes, PolyhedraMatchBruteForce) {
  checkAgainstBruteForce(*shapeOf(Object::Kind::Box, {{-0.5, -0.2, 0.1}}, {1, 0.6, 1.4}), 6);
  checkAgainstBruteForce(*shapeOf(Object::Kind::Box, {{0, 0, 0}}, {-1, 2, -0.5}), 7);
  checkAgainstBruteForce(
      *shapeOf(Object::Kind::Parallelepiped, {{0, 0, 0}, {1, 0, 0}, {0.3, 1, 0}, {0.2, 0.3, 1}}, {}), 8);
  checkAgainstBruteForce(
      *shapeOf(Object::Kind::Pyramid3,
               {{1, 0, 0}, {std::cos(2 * kPi / 3), std::sin(2 * kPi / 3), 0},
                {std::cos(4 * kPi / 3), std::sin(4 * kPi / 3), 0}, {0, 0, 1.2}},
               {}),
      9);
  checkAgainstBruteForce(*shapeOf(Object::Kind::Pyramid4, {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {0, 0, 1}}, {}), 10);
  checkAgainstBruteForce(
      *shapeOf(Object::Kind::TriangularPrism, {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {0, 0, 1}}, {}), 11);
}

TEST(Shapes, Pyramid4BaseIsTheParallelogramOfP0P1P2) {
  auto s = shapeOf(Object::Kind::Pyramid4, {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {0, 0, 1}}, {});
  // The base corner opposite p0 is p1 + p2 - p0 = (1, 1, 0); the apex is above the center.
  EXPECT_TRUE(s->inside({0.9, 0.9, 0.01}));
  EXPECT_FALSE(s->inside({-2.9, 0.9, 0.01}));
  EXPECT_TRUE(s->inside({0, 0, 0.99}));
}

TEST(Shapes, PlaneHitsWhereTheAlgebraSays) {
  PlaneShape p({0, 0, 1}, {0, 0, 2});
  std::mt19937_64 rng(12);
  for (int k = 0; k < 1000; ++k) {
    Vec3 o{std::uniform_real_distribution<double>(-5, 5)(rng), 0, std::uniform_real_distribution<double>(-5, 5)(rng)};
    Vec3 d = randomDir(rng) * 3.0;
    Hit h;
    bool got = p.intersect({o, d}, 0, 1e300, h);
    double tRef = (1 - o.z) / d.z;
    EXPECT_EQ(got, tRef > 0);
    if (got) EXPECT_NEAR(h.t, tRef, 1e-12 * std::fabs(tRef));
    // inside: the half-space behind the normal.
    EXPECT_EQ(p.inside(o), o.z < 1);
  }
  Hit h;
  EXPECT_FALSE(p.intersect({{0, 0, 2}, {1, 0, 0}}, 0, 1e300, h));   // parallel
}

TEST(Shapes, PatchesMatchBarycentricReference) {
  Vec3 a{0, 0, 0}, b{1, 0, 0.2}, c{0.3, 1, 0};
  PlanarPatchShape tri(a, b, c, false), par(a, b, c, true);
  Vec3 n = cross(b - a, c - a);
  std::mt19937_64 rng(13);
  int triHits = 0, parHits = 0;
  for (int k = 0; k < 5000; ++k) {
    Vec3 target{std::uniform_real_distribution<double>(-0.5, 1.8)(rng),
                std::uniform_real_distribution<double>(-0.5, 1.5)(rng), 0.1};
    Vec3 d = randomDir(rng);
    if (std::fabs(dot(d, n)) < 1e-3 * length(n)) continue;
    Ray ray{target - d * 3.0, d * 0.5};
    // Reference: plane parameter, then coordinates by solving with a different
    // method (least squares through normal equations).
    double t = dot(n, a - ray.origin) / dot(n, ray.dir);
    Vec3 w = ray.at(t) - a, e1 = b - a, e2 = c - a;
    double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), r1 = dot(w, e1), r2 = dot(w, e2);
    double det = g11 * g22 - g12 * g12;
    double u = (r1 * g22 - r2 * g12) / det, v = (g11 * r2 - g12 * r1) / det;
    const double m = 1e-9;   // skip rays within rounding of an edge
    bool nearEdge = std::fabs(u) < m || std::fabs(v) < m || std::fabs(u + v - 1) < m || std::fabs(u - 1) < m ||
                    std::fabs(v - 1) < m;
    if (nearEdge) continue;
    bool inTri = t > 0 && u > 0 && v > 0 && u + v < 1;
    bool inPar = t > 0 && u > 0 && v > 0 && u < 1 && v < 1;
    Hit h;
    EXPECT_EQ(tri.intersect(ray, 0, 1e300, h), inTri) << k;
    if (inTri) { EXPECT_NEAR(h.t, t, 1e-12 * t); ++triHits; }
    EXPECT_EQ(par.intersect(ray, 0, 1e300, h), inPar) << k;
    if (inPar) ++parHits;
  }
  EXPECT_GT(triHits, 300);
  EXPECT_GT(parHits, triHits);
}

TEST(Shapes, TangentRaysTouchOrMissAtTheTangentPoint) {
  SphereShape s({0, 0, 0}, 1);
  ConeShape cyl({0, 0, -1}, {0, 0, 1}, 1, 1, true);
  std::mt19937_64 rng(14);
  for (int k = 0; k < 2000; ++k) {
    double phi = std::uniform_real_distribution<double>(0, 2 * kPi)(rng);
    double z = std::uniform_real_distribution<double>(-0.9, 0.9)(rng);
    // Sphere: a ray tangent at a point of the equator-like circle of height z.
    Vec3 p{std::cos(phi) * std::sqrt(1 - z * z), std::sin(phi) * std::sqrt(1 - z * z), z};
    Vec3 tangent = normalize(cross(p, randomDir(rng)));
    Ray ray{p - tangent * 2.0, tangent};
    Hit h;
    if (s.intersect(ray, 0, 1e300, h)) EXPECT_NEAR(h.t, 2.0, 1e-6) << k;
    // Cylinder: horizontal tangent to the side at height z.
    Vec3 q{std::cos(phi), std::sin(phi), z};
    Vec3 t2{-std::sin(phi), std::cos(phi), 0};
    Ray r2{q - t2 * 3.0, t2};
    if (cyl.intersect(r2, 0, 1e300, h)) EXPECT_NEAR(h.t, 3.0, 1e-6) << k;
  }
}

TEST(Shapes, GrazingRaysStayConsistent) {
  // Rays leaving a surface point at tiny angles into and out of the solid: a
  // reported hit must be a real crossing (membership differs on both sides).
  SphereShape s({0, 0, 0}, 1);
  ConeShape cone({0, 0, 0}, {0, 0, 1}, 1, 0.3, true);
  auto box = shapeOf(Object::Kind::Box, {{-1, -1, -1}}, {2, 2, 2});
  const Shape *shapes[] = {&s, &cone, box.get()};
  std::mt19937_64 rng(15);
  for (const Shape *shape : shapes) {
    int checked = 0;
    for (int k = 0; k < 3000; ++k) {
      Ray probe = randomRay(rng, shape->bounds());
      Hit h;
      if (!shape->intersect(probe, 0, 1e300, h)) continue;
      Vec3 p = probe.at(h.t);
      Vec3 n = normalize(shape->surface(p, h).normal);
      Vec3 t = normalize(cross(n, randomDir(rng)));
      for (double delta : {1e-3, 1e-6, 1e-9}) {
        for (double sign : {-1.0, 1.0}) {
          Vec3 d = normalize(t + n * (sign * delta));
          Ray g{p - d * 0.5, d};
          Hit gh;
          if (!shape->intersect(g, 0, 1e300, gh)) continue;
          EXPECT_TRUE(std::isfinite(gh.t));
          double eps = 1e-6;
          Vec3 before = g.at(gh.t - eps), after = g.at(gh.t + eps);
          // Either a genuine change of membership, or a touch within rounding of the point.
          bool change = shape->inside(before) != shape->inside(after);
          bool touch = length(g.at(gh.t) - p) < 1e-4 || std::fabs(gh.t - 0.5) < 1e-4;
          EXPECT_TRUE(change || touch) << "t=" << gh.t;
          ++checked;
        }
      }
    }
    EXPECT_GT(checked, 100);
  }
}

TEST(Shapes, VertexAndEdgeHitsOfPolyhedra) {
  auto box = shapeOf(Object::Kind::Box, {{0, 0, 0}}, {1, 1, 1});
  Hit h;
  // Through the vertex (1, 1, 1) along the diagonal.
  ASSERT_TRUE(box->intersect({{2, 2, 2}, {-1, -1, -1}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 1, 1e-15);
  // Along a face (coplanar): rays in the plane z = 0 of the bottom face are
  // either outside (no hit) or on the boundary; they never produce NaN.
  bool got = box->intersect({{-1, 0.5, 0}, {1, 0, 0}}, 0, 1e300, h);
  if (got) EXPECT_TRUE(std::isfinite(h.t));
}

TEST(Shapes, SurfaceCoordinatesAreInDistanceUnits) {
  // Cylinder side: u runs along the circumference, v along the axis.
  double r = 0.5;
  ConeShape cyl({0, 0, 0}, {0, 0, 1}, r, r, true);
  Hit side{0, 0, ConeShape::kSide};
  SurfacePoint q = cyl.surface({0, r, 0.25}, side);
  EXPECT_NEAR(q.u, r * kPi / 2, 1e-12);   // a quarter of the circumference
  EXPECT_NEAR(q.v, 0.25, 1e-12);
  EXPECT_EQ(q.part, 0u);
  SurfacePoint cap = cyl.surface({0.1, 0.2, 1}, Hit{0, 1, ConeShape::kTopCap});
  EXPECT_EQ(cap.part, 1u);
  EXPECT_NEAR(cap.u, 0.1, 1e-12);
  EXPECT_NEAR(cap.v, 0.2, 1e-12);
  // Sphere: u along the parallel, v from the south pole along the meridian.
  SphereShape s({0, 0, 0}, 2);
  SurfacePoint e = s.surface({0, 2, 0}, Hit{});
  EXPECT_NEAR(e.u, 2 * kPi / 2, 1e-12);
  EXPECT_NEAR(e.v, 2 * kPi / 2, 1e-12);
  // Cone: v along the slant.
  ConeShape cone({0, 0, 0}, {0, 0, 1}, 1, 0, true);
  SurfacePoint c = cone.surface({0.5, 0, 0.5}, side);
  EXPECT_NEAR(c.v, 0.5 * std::sqrt(2.0), 1e-12);
  // Plane with normal +z: (u, v) = (x, y) relative to its point.
  PlaneShape plane({1, 2, 0}, {0, 0, 1});
  SurfacePoint pq = plane.surface({3, 5, 0}, Hit{});
  EXPECT_NEAR(pq.u, 2, 1e-12);
  EXPECT_NEAR(pq.v, 3, 1e-12);
}

TEST(Shapes, OpenCylinderIsASurfaceSeenFromInside) {
  ConeShape open({0, 0, 0}, {0, 0, 1}, 0.5, 0.5, false);
  EXPECT_FALSE(open.isSolid());
  Hit h;
  // Looking down the tube: no caps, so the ray along the axis passes.
  EXPECT_FALSE(open.intersect({{0, 0, 2}, {0, 0, -1}}, 0, 1e300, h));
  // From inside, the far wall.
  ASSERT_TRUE(open.intersect({{0, 0, 0.5}, {1, 0, 0}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 0.5, 1e-12);
}

TEST(Shapes, DegenerateObjectsAreRejected) {
  std::string why;
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {{0, 0, 0}};
  o.scalars = {0};
  EXPECT_FALSE(makeShape(o, why));
  EXPECT_FALSE(why.empty());
  o.kind = Object::Kind::Triangle;
  o.points = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  EXPECT_FALSE(makeShape(o, why));
  o.kind = Object::Kind::Cylinder;
  o.points = {{0, 0, 0}, {0, 0, 0}};
  o.scalars = {1};
  EXPECT_FALSE(makeShape(o, why));
  o.kind = Object::Kind::Pyramid3;
  o.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(makeShape(o, why));
}
