// The BVH finds exactly the nearest hit that brute force finds, and builds
// fast enough for 10^5 objects.
#include "SceneFixtures.h"

#include "runtime/render/SceneGeometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <random>

using namespace imagin;
using namespace imagin::testing;

namespace {

std::vector<Object> randomSpheres(int n, uint64_t seed, double extent) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent), r(0.01, 0.3);
  std::vector<Object> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(sphere({u(rng), u(rng), u(rng)}, r(rng)));
  return out;
}

// The nearest leaf crossed with 0 < t < tMax, by brute force over every leaf
// (the first of equal crossings, as the geometry's rule for ties); its t in best.
const Leaf *bruteForceNearest(const SceneGeometry &g, const Ray &ray, double tMax, double &best) {
  best = tMax;
  const Leaf *bestLeaf = nullptr;
  for (const auto &leaf : g.leaves()) {
    Hit lh;
    if (LeafShape(*leaf)->intersect(leaf->toObject(ray), 0, best, lh)) {
      best = lh.t;
      bestLeaf = leaf;
    }
  }
  return bestLeaf;
}

// Checks the geometry's nearest hit against brute force; returns the leaf hit
// (null for none).
const Leaf *checkNearest(const SceneGeometry &g, const Ray &ray, double tMax, int k) {
  SceneHit h;
  bool got = g.nearest(ray, 0, tMax, h);
  double best;
  const Leaf *bestLeaf = bruteForceNearest(g, ray, tMax, best);
  EXPECT_EQ(got, bestLeaf != nullptr) << k;
  if (got && bestLeaf) {
    EXPECT_EQ(h.t, best) << k;
    EXPECT_EQ(h.leaf, bestLeaf) << k;
  }
  return bestLeaf;
}

// Nearest hits and shadow tests against brute force over every leaf, for a
// geometry with `boxes` bounded nodes beside the sphere set: a few are tested
// one by one (SceneGeometry::kDirectItems), more through the tree.
void checkAgainstBruteForce(int boxes) {
  std::vector<Object> objects = randomSpheres(2000, 1, 10);
  std::mt19937_64 rng(2 + boxes);
  std::uniform_real_distribution<double> u(-12, 12), size(0.2, 2);
  for (int i = 0; i < boxes; ++i) objects.push_back(box({u(rng), u(rng), u(rng)}, size(rng), size(rng), size(rng)));
  objects.push_back(plane({0, 0, -20}, {0, 0.1, 1}));   // unbounded: outside the tree
  SceneGeometry g;
  g.build(objects, {});
  std::normal_distribution<double> gauss;
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    Ray ray{{u(rng), u(rng), u(rng)}, normalize(Vec3{gauss(rng), gauss(rng), gauss(rng)})};
    double tMax = k % 2 ? 1e300 : 8.0;
    const Leaf *bestLeaf = checkNearest(g, ray, tMax, k);
    hits += bestLeaf != nullptr;
    // Everything is opaque: the segment is blocked exactly when a leaf crosses it.
    EXPECT_EQ(maxComponent(g.transmittance(ray, 0, tMax)) <= 0, bestLeaf != nullptr) << k;
  }
  EXPECT_GT(hits, 1000);
}

} // namespace

TEST(Bvh, NearestHitEqualsBruteForce) {
  checkAgainstBruteForce(1);    // two bounded nodes: the box and the sphere set
  checkAgainstBruteForce(40);   // forty-one: the tree
}

TEST(Bvh, HundredThousandSpheresBuildQuickly) {
  std::vector<Object> objects = randomSpheres(100000, 3, 100);
  SceneGeometry g;
  // The build is single-threaded: its CPU time is what it costs, whatever else
  // the (shared) machine is doing; the wall time is printed too.
  auto threadSeconds = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
  };
  auto start = std::chrono::steady_clock::now();
  double cpu0 = threadSeconds();
  g.build(objects, {});
  double cpu = threadSeconds() - cpu0;
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[bvh] 100000 spheres: geometry and BVH built in %.3f s CPU (%.3f s wall), %zu nodes\n", cpu, wall,
              g.bvh().nodes().size());
  EXPECT_LT(cpu, 0.5);
  EXPECT_LE(g.bvh().nodes().size(), 2 * objects.size());
}

// Coincident surfaces in separate objects cross a ray at exactly the same t:
// the object first in the scene's order wins, whatever order the tree's walk
// (nearest box first) meets them in, and whatever side the ray comes from.
TEST(Bvh, CoincidentSurfacesGoToTheEarliestObject) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-10, 10), size(0.05, 0.4);
  std::vector<Object> objects;
  const std::vector<size_t> copies = {37, 120, 260, 499};
  for (size_t i = 0; i < 500; ++i) {
    bool copy = std::find(copies.begin(), copies.end(), i) != copies.end();
    objects.push_back(copy ? box({-1, -1, -1}, 2, 2, 2) : box({u(rng), u(rng), u(rng)}, size(rng), size(rng), size(rng)));
  }
  SceneGeometry g;
  g.build(objects, {});
  std::normal_distribution<double> gauss;
  int onCopies = 0;
  for (int k = 0; k < 2000; ++k) {
    Vec3 dir = normalize(Vec3{gauss(rng), gauss(rng), gauss(rng)});
    Vec3 target{0.9 * u(rng) / 10, 0.9 * u(rng) / 10, 0.9 * u(rng) / 10};
    Ray ray{target - dir * 15, dir};
    SceneHit h;
    ASSERT_TRUE(g.nearest(ray, 0, 1e300, h)) << k;
    if (h.leaf->object >= &objects[0] + 500 || h.leaf->object < &objects[0]) FAIL() << k;
    size_t index = size_t(h.leaf->object - &objects[0]);
    if (std::find(copies.begin(), copies.end(), index) == copies.end()) continue;   // a small box in front
    ++onCopies;
    EXPECT_EQ(index, copies[0]) << k;
  }
  EXPECT_GT(onCopies, 1000);
}

// Planes in world space are tested inline (planeCrossing), not through their
// shape: the nearest hit and the shadow test must agree with the shape's own
// intersection to the last bit, from both sides of the planes and along them.
TEST(Bvh, WorldPlanesAgreeWithTheirShapes) {
  std::vector<Object> objects = {plane({0, 0, -1}, {0, 0, 1}), plane({3, 1, 0}, {1, 0.5, -0.2}),
                                 sphere({0, 0, 0}, 0.5), sphere({4, 4, 4}, 0.5)};
  SceneGeometry g;
  g.build(objects, {});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(-8, 8);
  int planeHits = 0, blocked = 0;
  for (int k = 0; k < 4000; ++k) {
    Vec3 dir{gauss(rng), gauss(rng), gauss(rng)};
    if (k % 10 == 0) dir.z = 0;   // parallel to the floor
    Ray ray{{u(rng), u(rng), u(rng)}, dir};
    double tMax = k % 3 == 0 ? 1e300 : 5.0;
    const Leaf *bestLeaf = checkNearest(g, ray, tMax, k);
    if (bestLeaf) planeHits += bestLeaf->object == &objects[0] || bestLeaf->object == &objects[1];
    // Opaque surfaces: the segment is blocked exactly when some leaf crosses it.
    bool shadowed = maxComponent(g.transmittance(ray, 0, tMax)) <= 0;
    EXPECT_EQ(shadowed, bestLeaf != nullptr) << k;
    blocked += shadowed;
  }
  EXPECT_GT(planeHits, 1000);
  EXPECT_GT(blocked, 1000);
}
