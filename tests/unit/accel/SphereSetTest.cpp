// The sphere set through its wide BVH against brute force over the same
// spheres' own SphereShape: the same nearest t (bit for bit) and sphere, and
// shadow queries consistent with it, on rays chosen to stress the float
// traversal and the division-free rejection (grazing, axis-parallel, far
// origins, origins inside spheres, huge and tiny coordinates). Each query
// test runs on both traversals: SSE2 4-wide and (where the CPU has it) AVX2
// 8-wide.
#include "runtime/accel/SphereSet.h"
#include "runtime/accel/SphereSetAvx2.h"
#include "runtime/shapes/SphereShape.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace imagin;

namespace {

struct Cloud {
  std::vector<Vec3> centers;
  std::vector<double> radii;
  SphereSet set;
};

SphereSet::Traversal gTraversal = SphereSet::Traversal::Sse2;

void fill(Cloud &c, int n, uint64_t seed, Vec3 offset, double extent, double rMin, double rMax) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent), r(rMin, rMax);
  c.set.reserve(size_t(n));
  for (int i = 0; i < n; ++i) {
    c.centers.push_back(offset + Vec3{u(rng), u(rng), u(rng)});
    c.radii.push_back(r(rng));
    c.set.add(c.centers.back(), c.radii.back(), uint32_t(i));
  }
  c.set.build(gTraversal);
  ASSERT_EQ(c.set.usesAvx2(), gTraversal == SphereSet::Traversal::Avx2);
}

// Nearest over every sphere's own shape; ties keep the lowest index.
bool brute(const Cloud &c, const Ray &ray, double tMin, double tMax, uint32_t &id, double &t) {
  bool found = false;
  for (size_t i = 0; i < c.centers.size(); ++i) {
    Hit h;
    if (SphereShape(c.centers[i], c.radii[i]).intersect(ray, tMin, tMax, h)) {
      tMax = h.t;
      t = h.t;
      id = uint32_t(i);
      found = true;
    }
  }
  return found;
}

// Rays of every awkward kind against cloud `c`.
Ray awkwardRay(const Cloud &c, std::mt19937_64 &rng, int k, Vec3 offset, double extent) {
  std::uniform_real_distribution<double> u(-1, 1), pick(0, 1);
  std::normal_distribution<double> g;
  const size_t n = c.centers.size();
  Vec3 ce = c.centers[size_t(pick(rng) * n) % n];
  double r = c.radii[size_t(pick(rng) * n) % n];
  Ray ray{offset + Vec3{u(rng), u(rng), u(rng)} * (extent * 1.2), normalize(Vec3{g(rng), g(rng), g(rng)})};
  switch (k % 6) {
  case 0: break;   // random
  case 1: {        // grazing a sphere's silhouette (inside and outside by a hair)
    const size_t i = size_t(pick(rng) * n) % n;
    ce = c.centers[i];
    r = c.radii[i];
    Vec3 d = normalize(ce - ray.origin);
    Vec3 side = normalize(cross(d, Vec3{0.3, 0.5, 0.8}));
    ray.dir = normalize(ce + side * (r * (1 + (pick(rng) - 0.5) * 1e-12)) - ray.origin);
    break;
  }
  case 2: ray.origin = ce; break;   // from inside a sphere
  case 3: ray.origin = ray.origin - ray.dir * (extent * 1e4); break;   // far origin
  case 4: {        // along an axis, through a center's plane
    int a = int(pick(rng) * 3) % 3;
    ray.dir = {0, 0, 0};
    ray.dir[a] = pick(rng) < 0.5 ? 1 : -1;
    ray.origin = ce + Vec3{u(rng), u(rng), u(rng)} * r;
    ray.origin[a] = ce[a] - ray.dir[a] * extent * 3;
    break;
  }
  default: {       // from a sphere's surface outwards and inwards (shadow rays)
    Vec3 nrm = normalize(Vec3{g(rng), g(rng), g(rng)});
    const size_t i = size_t(pick(rng) * n) % n;
    ray.origin = c.centers[i] + nrm * c.radii[i];
    ray.dir = pick(rng) < 0.5 ? nrm : -nrm;
    break;
  }
  }
  (void)r;
  return ray;
}

void checkAgainstBrute(const Cloud &c, uint64_t seed, Vec3 offset, double extent, int rays) {
  std::mt19937_64 rng(seed);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    Ray ray = awkwardRay(c, rng, k, offset, extent);
    uint32_t id = 0, bid = 0;
    double t = 0, bt = 0;
    bool got = c.set.nearest(ray, 0, INFINITY, id, t);
    bool want = brute(c, ray, 0, INFINITY, bid, bt);
    ASSERT_EQ(got, want) << "ray " << k;
    if (!want) {
      EXPECT_FALSE(c.set.any(ray, 0, INFINITY)) << k;
      continue;
    }
    ++hits;
    ASSERT_EQ(t, bt) << "ray " << k;
    // Two spheres crossed at the very same t may be reported either way.
    if (id != bid) {
      Hit h;
      ASSERT_TRUE(SphereShape(c.centers[id], c.radii[id]).intersect(ray, 0, INFINITY, h));
      EXPECT_EQ(h.t, t);
    }
    EXPECT_TRUE(c.set.any(ray, 0, INFINITY)) << k;
    EXPECT_TRUE(c.set.any(ray, 0, std::nextafter(t, INFINITY))) << k;
    EXPECT_FALSE(c.set.any(ray, 0, t)) << k;   // open interval: the hit itself is excluded
  }
  EXPECT_GT(hits, rays / 5);
}

// The query tests, once per traversal.
class SphereSetQueries : public ::testing::TestWithParam<SphereSet::Traversal> {
protected:
  void SetUp() override {
    if (GetParam() == SphereSet::Traversal::Avx2 && !SphereSet::avx2Available()) GTEST_SKIP() << "no AVX2 on this CPU";
    gTraversal = GetParam();
  }
  void TearDown() override { gTraversal = SphereSet::Traversal::Sse2; }
};

} // namespace

INSTANTIATE_TEST_SUITE_P(Traversals, SphereSetQueries,
                         ::testing::Values(SphereSet::Traversal::Sse2, SphereSet::Traversal::Avx2),
                         [](const auto &info) { return info.param == SphereSet::Traversal::Sse2 ? "Sse2" : "Avx2"; });

TEST(SphereSet, AutoPicksAvx2ExactlyWhereTheCpuHasIt) {
  SphereSet s;
  for (int i = 0; i < 100; ++i) s.add({double(i), 0, 0}, 0.25, uint32_t(i));
  s.build();
  EXPECT_EQ(s.usesAvx2(), avx2::available());
  EXPECT_EQ(s.usesAvx2() ? s.bvh().empty() : s.bvh8().empty(), true);
  EXPECT_EQ(s.bounds().lo.x, -0.25);
}

TEST_P(SphereSetQueries, NearestAndAnyEqualBruteForce) {
  Cloud c;
  fill(c, 4000, 11, {0, 0, 0}, 20, 0.05, 1.0);
  checkAgainstBrute(c, 12, {0, 0, 0}, 20, 12000);
}

// A few spheres are tested one by one instead of through the tree
// (SphereSet::kDirectTestMax): the same answers on both sides of the limit,
// with spheres overlapping so that the nearest one is not the first.
TEST_P(SphereSetQueries, FewSpheresAreTestedDirectly) {
  for (int n = 1; n <= int(SphereSet::kDirectTestMax) + 1; ++n) {
    Cloud c;
    fill(c, n, 100 + uint64_t(n), {0, 0, 0}, 1.5, 0.4, 1.2);
    checkAgainstBrute(c, 200 + uint64_t(n), {0, 0, 0}, 1.5, 3000);
  }
}

TEST_P(SphereSetQueries, FarFromTheOriginOfCoordinates) {
  // Coordinates of 1e7 with spheres of 0.01 .. 0.5: float boxes are coarse
  // (ulp 1) relative to the spheres, so the float test leans on its margin.
  Cloud c;
  const Vec3 off{1e7, -3e7, 2e7};
  fill(c, 2000, 13, off, 30, 0.01, 0.5);
  checkAgainstBrute(c, 14, off, 30, 6000);
}

TEST_P(SphereSetQueries, TinySpheresAndCoordinatesBeyondFloats) {
  Cloud tiny;
  fill(tiny, 2000, 15, {0, 0, 0}, 1e-4, 1e-8, 1e-6);
  checkAgainstBrute(tiny, 16, {0, 0, 0}, 1e-4, 6000);
  // Beyond the float range every ray takes the double test.
  Cloud huge;
  const Vec3 off{4e38, 0, -4e38};
  fill(huge, 500, 17, off, 1e37, 1e35, 1e36);
  checkAgainstBrute(huge, 18, off, 1e37, 2000);
}

// The counted query (benchmarks) answers exactly as nearest() and counts its
// work: a ray that hits opened a leaf and visited the root at least; the
// spheres tested are at least the leaves opened and at most all of them; a
// larger cloud of the same density costs more nodes a ray, as a deeper tree
// should.
TEST_P(SphereSetQueries, CountedQueryAnswersAsNearestAndCountsItsWork) {
  auto work = [](int n, double extent, TraversalCounts &total, int &hits) {
    Cloud c;
    fill(c, n, 31, {0, 0, 0}, extent, 0.1, 0.4);
    std::mt19937_64 rng(32);
    hits = 0;
    for (int k = 0; k < 3000; ++k) {
      Ray ray = awkwardRay(c, rng, k, {0, 0, 0}, extent);
      uint32_t id = 0, cid = 0;
      double t = 0, ct = 0;
      TraversalCounts one;
      const bool got = c.set.nearest(ray, 0, INFINITY, id, t);
      ASSERT_EQ(c.set.nearestCounted(ray, 0, INFINITY, cid, ct, one), got) << k;
      if (got) {
        ASSERT_EQ(cid, id) << k;
        ASSERT_EQ(ct, t) << k;
        EXPECT_GE(one.nodes, 1u) << k;
        EXPECT_GE(one.leaves, 1u) << k;
        ++hits;
      }
      EXPECT_GE(one.spheres, one.leaves) << k;
      EXPECT_LE(one.spheres, uint64_t(n)) << k;
      total.nodes += one.nodes;
      total.leaves += one.leaves;
      total.spheres += one.spheres;
    }
  };
  TraversalCounts small, large;
  int smallHits = 0, largeHits = 0;
  work(500, 5, small, smallHits);
  work(8000, 5 * std::cbrt(16.0), large, largeHits);
  EXPECT_GT(smallHits, 300);
  EXPECT_GT(largeHits, 300);
  EXPECT_GT(double(large.nodes) / largeHits, double(small.nodes) / smallHits);

  // Up to kDirectTestMax spheres no tree is walked: every sphere is tested.
  Cloud few;
  fill(few, int(SphereSet::kDirectTestMax), 33, {0, 0, 0}, 1.5, 0.4, 1.2);
  TraversalCounts direct;
  uint32_t id;
  double t;
  few.set.nearestCounted({{0, 0, -10}, {0, 0, 1}}, 0, INFINITY, id, t, direct);
  EXPECT_EQ(direct.nodes, 0u);
  EXPECT_EQ(direct.spheres, SphereSet::kDirectTestMax);
}

TEST(SphereSet, DivisionFreeRejectionKeepsEveryHit) {
  // Rays through the silhouette of one sphere, from near and far: the
  // crossing (with its rejection test) agrees with SphereShape every time.
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1, 1), pick(0, 1);
  int hits = 0, misses = 0;
  for (int k = 0; k < 200000; ++k) {
    Vec3 c{u(rng) * 100, u(rng) * 100, u(rng) * 100};
    double r = std::ldexp(0.5 + pick(rng), -int(pick(rng) * 20));
    Vec3 o = c + normalize(Vec3{u(rng), u(rng), u(rng)}) * (r * std::ldexp(1.0, int(pick(rng) * 40)));
    Vec3 toC = c - o;
    Vec3 side = normalize(cross(toC, Vec3{u(rng), u(rng), u(rng)}));
    Vec3 target = c + side * (r * (1 + (pick(rng) - 0.5) * 1e-9));
    Ray ray{o, (target - o) * (0.5 + pick(rng) * 3)};
    SphereSet::Record rec{c.x, c.y, c.z, r};
    double a = dot(ray.dir, ray.dir), t = 0;
    bool got = SphereSet::crossing(rec, ray, a, 0, INFINITY, t);
    Hit h;
    bool want = SphereShape(c, r).intersect(ray, 0, INFINITY, h);
    ASSERT_EQ(got, want) << k;
    if (want) {
      ASSERT_EQ(t, h.t) << k;
      ++hits;
    } else {
      ++misses;
    }
  }
  EXPECT_GT(hits, 10000);
  EXPECT_GT(misses, 10000);
}

TEST_P(SphereSetQueries, CandidatesCoverEveryCrossedSphere) {
  Cloud c;
  fill(c, 3000, 21, {0, 0, 0}, 10, 0.05, 0.8);
  std::mt19937_64 rng(22);
  std::vector<uint32_t> slots;
  for (int k = 0; k < 2000; ++k) {
    Ray ray = awkwardRay(c, rng, k, {0, 0, 0}, 10);
    c.set.forCandidates(ray, -INFINITY, INFINITY, [&](uint32_t id) { slots.push_back(id); });
    std::sort(slots.begin(), slots.end());
    for (size_t i = 0; i < c.centers.size(); ++i) {
      IntervalList iv;
      SphereShape(c.centers[i], c.radii[i]).intervals(ray, iv);
      if (!iv.empty()) {
        ASSERT_TRUE(std::binary_search(slots.begin(), slots.end(), uint32_t(i))) << k << " " << i;
      }
    }
    slots.clear();
  }
}
