// CSG through the scene geometry: inside/outside, which child owns each
// surface, flipped normals, extraction's surface owner, cut as a surface,
// nested operations and composites as operands, transformed children.
#include "BruteForce.h"
#include "SceneFixtures.h"

#include "runtime/render/SceneGeometry.h"
#include "runtime/render/SpanAlgebra.h"

#include <gtest/gtest.h>

#include <random>

using namespace imagin;
using namespace imagin::testing;

namespace {

Vec3 normalAt(const Ray &ray, const SceneHit &h) {
  Vec3 p = ray.at(h.t);
  Vec3 po = h.leaf->identity ? p : h.leaf->worldFromObject().backward.point(p);
  Vec3 n = normalize(h.leaf->worldFromObject().normal(LeafShape(*h.leaf)->surface(po, h.hit).normal));
  return h.flip ? -n : n;
}

// Analytic membership of the CSG tree, independent of the tracer.
using Membership = std::function<bool(Vec3)>;

void checkCsg(const std::vector<Object> &objects, const Membership &inside, const Bounds3 &bounds, uint64_t seed) {
  SceneGeometry g;
  g.build(objects, {});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> gauss;
  int hits = 0, slivers = 0;
  for (int k = 0; k < 1500; ++k) {
    Vec3 e = bounds.extent();
    Vec3 target = bounds.lo + Vec3{u(rng) * e.x, u(rng) * e.y, u(rng) * e.z};
    Vec3 d = normalize(Vec3{gauss(rng), gauss(rng), gauss(rng)});
    Ray ray{target - d * (2 * length(e)), d};
    auto ref = marchCrossings(inside, bounds, ray, 0, 40000);
    SceneHit h;
    bool got = g.nearest(ray, 0, 1e300, h);
    if (!ref.crossings.empty()) {
      ASSERT_TRUE(got) << k;
      EXPECT_NEAR(h.t, ref.crossings[0], 1e-6) << k;
      // The first crossing enters the solid: the outward normal faces the ray.
      EXPECT_LT(dot(normalAt(ray, h), ray.dir), 1e-9) << k;
      ++hits;
    } else if (got) {
      ++slivers;   // only a sliver thinner than the march step may be missed by the reference
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_LE(slivers, 8);
}

} // namespace

TEST(Csg, MergeIntersectionDifferenceMatchMembership) {
  Object a = box({0, 0, 0}, 1, 1, 1), b = sphere({0.5, 0.5, 0.5}, 0.65);
  Bounds3 bounds{{-0.2, -0.2, -0.2}, {1.2, 1.2, 1.2}};
  auto inA = [](Vec3 p) { return p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1; };
  auto inB = [](Vec3 p) { return length(p - Vec3{0.5, 0.5, 0.5}) < 0.65; };
  checkCsg({csg(Object::Kind::Merge, a, b)}, [&](Vec3 p) { return inA(p) || inB(p); }, bounds, 1);
  checkCsg({csg(Object::Kind::Intersection, a, b)}, [&](Vec3 p) { return inA(p) && inB(p); }, bounds, 2);
  checkCsg({csg(Object::Kind::Difference, a, b)}, [&](Vec3 p) { return inA(p) && !inB(p); }, bounds, 3);
  checkCsg({csg(Object::Kind::Extraction, a, b)}, [&](Vec3 p) { return inA(p) && !inB(p); }, bounds, 4);
}

TEST(Csg, NestedOperationsCompositesAndTransforms) {
  // (box - (cylinder ∪ composite{two spheres})) ∩ scaled sphere.
  Object cyl = cylinder({0.5, 0.5, -1}, {0.5, 0.5, 2}, 0.2);
  Object pair = composite({sphere({0, 0, 1}, 0.4), sphere({1, 1, 0}, 0.4)});
  Object hole = csg(Object::Kind::Merge, cyl, pair);
  Object body = csg(Object::Kind::Difference, box({0, 0, 0}, 1, 1, 1), hole);
  Object ellipsoid = sphere({0, 0, 0}, 1);
  ellipsoid.worldFromObject = Transform::scale({0.8, 0.8, 0.4}).then(Transform::translate({0.5, 0.5, 0.5}));
  Object all = csg(Object::Kind::Intersection, body, ellipsoid);
  auto inBox = [](Vec3 p) { return p.x > 0 && p.x < 1 && p.y > 0 && p.y < 1 && p.z > 0 && p.z < 1; };
  auto inCyl = [](Vec3 p) { return std::hypot(p.x - 0.5, p.y - 0.5) < 0.2 && p.z > -1 && p.z < 2; };
  auto inPair = [](Vec3 p) { return length(p - Vec3{0, 0, 1}) < 0.4 || length(p - Vec3{1, 1, 0}) < 0.4; };
  auto inEll = [](Vec3 p) {
    Vec3 q = p - Vec3{0.5, 0.5, 0.5};
    return q.x * q.x / 0.64 + q.y * q.y / 0.64 + q.z * q.z / 0.16 < 1;
  };
  checkCsg({all}, [&](Vec3 p) { return inBox(p) && !(inCyl(p) || inPair(p)) && inEll(p); },
           {{-0.1, -0.1, -0.1}, {1.1, 1.1, 1.1}}, 5);
}

TEST(Csg, DifferenceSurfaceBelongsToTheSubtractedChildWithFlippedNormal) {
  // A ray along x through the box with a spherical bite: the first hit is on
  // the sphere's surface, whose normal must point out of the result (towards -x
  // here: into the bite, away from the remaining material).
  std::vector<Object> objects{csg(Object::Kind::Difference, box({0, -1, -1}, 2, 2, 2), sphere({0, 0, 0}, 0.5))};
  SceneGeometry g;
  g.build(objects, {});
  Ray ray{{-3, 0, 0}, {1, 0, 0}};
  SceneHit h;
  ASSERT_TRUE(g.nearest(ray, 0, 1e300, h));
  EXPECT_NEAR(h.t, 3.5, 1e-12);
  EXPECT_EQ(h.leaf->object->kind, Object::Kind::Sphere);
  EXPECT_TRUE(h.flip);
  EXPECT_NEAR(normalAt(ray, h).x, -1, 1e-12);
}

TEST(Csg, ExtractionKeepsTheFirstChildSurface) {
  Object a = withColor(box({0, -1, -1}, 2, 2, 2), {1, 0, 0});
  Object b = withColor(sphere({0, 0, 0}, 0.5), {0, 0, 1});
  SceneGeometry diff, extr;
  std::vector<Object> d{csg(Object::Kind::Difference, a, b)}, e{csg(Object::Kind::Extraction, a, b)};
  diff.build(d, {});
  extr.build(e, {});
  Ray ray{{-3, 0, 0}, {1, 0, 0}};
  SceneHit hd, he;
  ASSERT_TRUE(diff.nearest(ray, 0, 1e300, hd));
  ASSERT_TRUE(extr.nearest(ray, 0, 1e300, he));
  EXPECT_EQ(hd.leaf->shading->object->textures[0].color1, (Color{0, 0, 1}));
  EXPECT_EQ(he.leaf->shading->object->textures[0].color1, (Color{1, 0, 0}));
  EXPECT_EQ(he.leaf->object->kind, Object::Kind::Sphere);   // geometry still the sphere's
}

TEST(Csg, CutIsTheFirstSurfaceOutsideTheSecond) {
  std::vector<Object> objects{csg(Object::Kind::Cut, box({-1, -1, -1}, 2, 2, 2), sphere({-1, 0, 0}, 0.5))};
  SceneGeometry g;
  g.build(objects, {});
  SceneHit h;
  // Through the cut-away part of the face x = -1: the ray passes through the
  // hole and meets the inside of the far face x = 1 (an open surface).
  ASSERT_TRUE(g.nearest({{-3, 0, 0}, {1, 0, 0}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 4, 1e-12);
  // Away from the hole the face is there.
  ASSERT_TRUE(g.nearest({{-3, 0.8, 0.8}, {1, 0, 0}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 2, 1e-12);
}

TEST(Csg, CoincidentFacesLeaveNoInnerSurface) {
  // Two boxes sharing the face x = 1: merged, a ray along x meets only the outer faces.
  std::vector<Object> objects{csg(Object::Kind::Merge, box({0, 0, 0}, 1, 1, 1), box({1, 0, 0}, 1, 1, 1))};
  SceneGeometry g;
  g.build(objects, {});
  Ray ray{{-1, 0.5, 0.5}, {1, 0, 0}};
  SceneHit h;
  ASSERT_TRUE(g.nearest(ray, 0, 1e300, h));
  EXPECT_NEAR(h.t, 1, 1e-12);
  ASSERT_TRUE(g.nearest(ray, h.t, 1e300, h));
  EXPECT_NEAR(h.t, 3, 1e-12);   // not 2
  // Subtracting a box flush with a face leaves no sliver at that face.
  std::vector<Object> flush{csg(Object::Kind::Difference, box({0, 0, 0}, 2, 1, 1), box({1, 0, 0}, 1, 1, 1))};
  SceneGeometry f;
  f.build(flush, {});
  ASSERT_TRUE(f.nearest({{3, 0.5, 0.5}, {-1, 0, 0}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 2, 1e-12);
}

TEST(Csg, InsideTestsFollowTheOperations) {
  SceneGeometry g;
  std::vector<Object> objects{
      csg(Object::Kind::Difference, sphere({0, 0, 0}, 1), csg(Object::Kind::Merge, sphere({1, 0, 0}, 0.5), sphere({-1, 0, 0}, 0.5)))};
  g.build(objects, {});
  // Through the transmittance of an absorbing version we cannot see membership;
  // use the span algebra directly on a ray along x.
  SpanList a, b, r;
  // Spans: [-1, 1] minus ([-1.5, -0.5] ∪ [0.5, 1.5]) = [-0.5, 0.5].
  Span s;
  s.enter.t = -1; s.leave.t = 1; a.push_back(s);
  s.enter.t = -1.5; s.leave.t = -0.5; b.push_back(s);
  s.enter.t = 0.5; s.leave.t = 1.5; b.push_back(s);
  combineSpans(a, b, SpanOp::Difference, r);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].enter.t, -0.5);
  EXPECT_EQ(r[0].leave.t, 0.5);
  EXPECT_TRUE(r[0].enter.flip);
  EXPECT_TRUE(insideSpans(r, 0));
  EXPECT_FALSE(insideSpans(r, 0.7));
  SceneHit h;
  ASSERT_TRUE(g.nearest({{-3, 0, 0}, {1, 0, 0}}, 0, 1e300, h));
  EXPECT_NEAR(h.t, 2.5, 1e-12);
}

TEST(Csg, ShadowsOffObjectsDoNotOcclude) {
  Object blocker = sphere({0, 0, 1}, 0.5);
  blocker.shadows = false;
  std::vector<Object> objects{blocker};
  SceneGeometry g;
  g.build(objects, {});
  Color t = g.transmittance({{0, 0, 0}, {0, 0, 1}}, 0, 5);
  EXPECT_EQ(t, (Color{1, 1, 1}));
  objects[0].shadows = true;
  SceneGeometry g2;
  g2.build(objects, {});
  EXPECT_EQ(g2.transmittance({{0, 0, 0}, {0, 0, 1}}, 0, 5), (Color{0, 0, 0}));
}

TEST(Csg, TransparentShadowsAreAttenuated) {
  Object glass = sphere({0, 0, 1}, 0.5);
  glass.hasMaterial = true;
  glass.material.edit().transparency = {0.5, 0.5, 0.5};
  glass.material.edit().absorptivity = 1;
  std::vector<Object> objects{glass};
  SceneGeometry g;
  g.build(objects, {});
  Color t = g.transmittance({{0, 0, 0}, {0, 0, 1}}, 0, 5);
  // Two crossings at 0.5 each and one unit of absorbing path.
  EXPECT_NEAR(t.x, 0.25 * std::exp(-1.0), 1e-12);
}
