// The compact sphere set and its 32-byte-node BVH: exactly the hits of brute
// force over the spheres' own shapes (grazing rays, rays from inside, far
// origins), any-hit consistent with nearest, a bounded depth on degenerate
// input, and the memory per sphere of the renderer's structures.
#include "runtime/accel/CompactBvh.h"
#include "runtime/accel/SphereSet.h"
#include "runtime/render/CompactSphereNode.h"
#include "runtime/render/SceneGeometry.h"

#include <gtest/gtest.h>

#include <malloc.h>

#include <random>

using namespace imagin;

namespace {

Object sphere(Vec3 c, double r) {
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {c};
  o.scalars = {r};
  return o;
}

std::vector<Object> cloud(int n, uint64_t seed, double extent) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent), r(0.01, 0.5);
  std::vector<Object> out;
  for (int i = 0; i < n; ++i) out.push_back(sphere({u(rng), u(rng), u(rng)}, r(rng)));
  return out;
}

struct Brute {
  bool hit = false;
  double t = 1e300;
  const Leaf *leaf = nullptr;
};

Brute bruteForce(const SceneGeometry &g, const Ray &ray, double tMin, double tMax) {
  Brute b;
  b.t = tMax;
  for (const auto &leaf : g.leaves()) {
    Hit h;
    if (LeafShape(*leaf)->intersect(leaf->toObject(ray), tMin, b.t, h)) {
      b.t = h.t;
      b.leaf = leaf;
      b.hit = true;
    }
  }
  return b;
}

} // namespace

TEST(CompactSpheres, NearestAndShadowEqualBruteForce) {
  std::vector<Object> objects = cloud(3000, 5, 10);
  // Transformed and transparent spheres stay ordinary leaves, in the same tree.
  Object moved = sphere({0, 0, 0}, 1);
  moved.worldFromObject = Transform::translate({3, 0, 0});
  objects.push_back(moved);
  SceneGeometry g;
  g.build(objects, {});
  ASSERT_EQ(g.leaves().size(), objects.size());
  EXPECT_EQ(g.topLevelCount(), 2u);   // the compact set and the moved sphere
  std::mt19937_64 rng(6);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(-12, 12), pick(0, 1);
  int hits = 0;
  for (int k = 0; k < 4000; ++k) {
    Ray ray{{u(rng), u(rng), u(rng)}, normalize(Vec3{gauss(rng), gauss(rng), gauss(rng)})};
    if (k % 4 == 1) {
      // Grazing: aimed at the silhouette of a sphere.
      const Object &o = objects[size_t(pick(rng) * 3000)];
      Vec3 d = normalize(o.points[0] - ray.origin);
      Vec3 side = normalize(cross(d, Vec3{0.3, 0.5, 0.8}));
      Vec3 target = o.points[0] + side * (o.scalars[0] * (1 - 1e-9 * pick(rng)));
      ray.dir = normalize(target - ray.origin);
    } else if (k % 4 == 2) {
      // From inside a sphere.
      const Object &o = objects[size_t(pick(rng) * 3000)];
      ray.origin = o.points[0];
    } else if (k % 4 == 3) {
      // A far origin along a random direction.
      ray.origin = ray.origin - ray.dir * 1e4;
    }
    SceneHit h;
    bool got = g.nearest(ray, 0, 1e300, h);
    Brute b = bruteForce(g, ray, 0, 1e300);
    ASSERT_EQ(got, b.hit) << k;
    if (got) {
      EXPECT_EQ(h.t, b.t) << k;
      EXPECT_EQ(h.leaf, b.leaf) << k;
      ++hits;
      // A shadow segment shorter than the hit is clear; one past it is blocked.
      EXPECT_EQ(maxComponent(g.transmittance(ray, 0, h.t * (1 - 1e-9))), 1.0) << k;
      EXPECT_EQ(maxComponent(g.transmittance(ray, 0, h.t * (1 + 1e-9) + 1e-12)), 0.0) << k;
    } else {
      EXPECT_EQ(maxComponent(g.transmittance(ray, 0, 1e300)), 1.0) << k;
    }
  }
  EXPECT_GT(hits, 1500);
}

TEST(CompactBvh, DepthStaysBoundedOnDegenerateInput) {
  // Identical boxes and a geometric progression (the SAH peels one at a time).
  const uint32_t n = 20000;
  CompactBvh same, peel;
  same.build(n, [](uint32_t) { return Bounds3{{0, 0, 0}, {1, 1, 1}}; });
  peel.build(n, [](uint32_t i) {
    double x = std::ldexp(1.0, -int(i % 900));
    return Bounds3{{x, 0, 0}, {x * 1.0000001, 1, 1}};
  });
  for (const CompactBvh *b : {&same, &peel}) {
    // Depth by walking the tree.
    std::vector<std::pair<uint32_t, int>> stack{{0, 0}};
    int depth = 0;
    uint64_t prims = 0;
    while (!stack.empty()) {
      auto [node, d] = stack.back();
      stack.pop_back();
      depth = std::max(depth, d);
      const CompactBvhNode &nd = b->nodes()[node];
      if (nd.count) {
        prims += nd.count;
        continue;
      }
      stack.push_back({nd.offset, d + 1});
      stack.push_back({nd.offset + 1, d + 1});
    }
    EXPECT_LE(depth, CompactBvh::kMaxDepth);
    EXPECT_EQ(prims, n);
  }
}

// The budget is 200 bytes; the layout takes about 116 (32 of leaf, 8
// of leaf pointer, 36 of record and payload, the tree), so the bound is set
// where a regression shows long before the budget is reached.
TEST(CompactSpheres, WellUnderTwoHundredBytesPerSphere) {
  const int n = 200000;
  std::vector<Object> objects = cloud(n, 8, 200);
  struct mallinfo2 before = mallinfo2();
  {
    SceneGeometry g;
    g.build(objects, {});
    struct mallinfo2 after = mallinfo2();
    double bytes = double((after.uordblks + after.hblkhd) - (before.uordblks + before.hblkhd));
    std::printf("[compact] %d spheres: %.1f bytes per sphere (leaves, shapes, records, trees)\n", n, bytes / n);
    EXPECT_LE(bytes / n, 130.0);
  }
}

// Spheres inside top-level composites join the set as well (the set's leaves
// are allocated once, for the count made before adding): every leaf is at its
// id, belongs to the object flattened into that place, and is what a ray
// aimed at that object's centre finds.
TEST(CompactSpheres, SpheresOfCompositesJoinTheSetAtTheirIds) {
  std::vector<Object> objects;
  std::vector<const Object *> flat;   // the leaf objects in render order
  for (int g = 0; g < 40; ++g) {
    Object group;
    group.kind = Object::Kind::Composite;
    for (int k = 0; k < 5; ++k) group.children.push_back(sphere({double(g) * 3, double(k) * 3, 0}, 0.5));
    if (g % 2 == 0) {   // a composite nested in the composite
      Object inner;
      inner.kind = Object::Kind::Composite;
      inner.children.push_back(sphere({double(g) * 3, 15, 0}, 0.5));
      group.children.push_back(inner);
    }
    objects.push_back(group);
    objects.push_back(sphere({double(g) * 3, 18, 0}, 0.5));
  }
  for (const Object &o : objects) {
    if (o.kind != Object::Kind::Composite) {
      flat.push_back(&o);
      continue;
    }
    for (const Object &c : o.children) {
      if (c.kind == Object::Kind::Composite) flat.push_back(&c.children[0]);
      else flat.push_back(&c);
    }
  }
  SceneGeometry g;
  g.build(objects, {});
  ASSERT_EQ(g.leaves().size(), flat.size());
  EXPECT_EQ(g.topLevelCount(), 1u);   // all of them in the compact set
  for (size_t id = 0; id < flat.size(); ++id) {
    const Leaf *leaf = g.leaves()[id];
    ASSERT_NE(leaf, nullptr) << id;
    EXPECT_EQ(leaf->id, id);
    EXPECT_EQ(leaf->object, flat[id]) << id;
    const Vec3 c = flat[id]->points[0];
    SceneHit h;
    ASSERT_TRUE(g.nearest({c + Vec3{0, 0, 10}, {0, 0, -1}}, 0, INFINITY, h)) << id;
    EXPECT_EQ(h.leaf, leaf) << id;
    EXPECT_EQ(h.t, 9.5) << id;
  }
}

// What the set cannot take, once the room it was given is full, it refuses,
// so that the object can be given a leaf of its own.
TEST(CompactSpheres, AFullSetRefusesMore) {
  std::vector<Leaf *> leaves(3, nullptr);
  CompactSphereNode node(leaves);
  node.reserve(2);
  Object a = sphere({0, 0, 0}, 1), b = sphere({3, 0, 0}, 1), c = sphere({6, 0, 0}, 1);
  EXPECT_TRUE(node.add(a, 0));
  EXPECT_TRUE(node.add(b, 1));
  EXPECT_FALSE(node.add(c, 2));
  EXPECT_EQ(leaves[2], nullptr);
  ASSERT_TRUE(node.finish());
  SceneHit h;
  ASSERT_TRUE(node.intersect({{3, 0, 10}, {0, 0, -1}}, 0, INFINITY, h));
  EXPECT_EQ(h.leaf, leaves[1]);
  EXPECT_EQ(h.leaf->object, &b);
  EXPECT_FALSE(node.intersect({{6, 0, 10}, {0, 0, -1}}, 0, INFINITY, h));
}
