// Many untransformed spheres in one flat structure: 32 bytes of geometry
// (center, radius) and a 4-byte payload per sphere, stored in the
// order of their BVH's leaves, instead of a heap object, a tree node and a
// pointer per sphere. The tree is the binary SAH tree of CompactBvh collapsed
// into a wide one (float SIMD slab tests, conservative: see WideBvh.h): 8-wide
// traversed with AVX2 where the CPU has it (SphereSetAvx2.cpp),
// 4-wide with SSE2 (the x86-64 baseline) otherwise; the choice is made once, at
// build(). The binary tree is dropped once collapsed. The intersection is the
// arithmetic of SphereShape operation for operation, so a sphere found here
// has exactly the t the sphere's own Shape reports.
#pragma once

#include "runtime/accel/WideBvh.h"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace imagin {

// The work of nearest-hit queries (SphereSet::nearestCounted): nodes of the
// tree visited, leaves opened, spheres tested.
struct TraversalCounts {
  uint64_t nodes = 0, leaves = 0, spheres = 0;
};

class SphereSet {
public:
  struct Record {
    double cx, cy, cz, r;   // the radius, not its square: the build's boxes need it,
                            // and r * r is the very r2 SphereShape computes
  };

  void reserve(size_t n) {
    records_.reserve(n);
    payload_.reserve(n);
  }
  void add(Vec3 center, double radius, uint32_t payload) {
    records_.push_back({center.x, center.y, center.z, radius});
    payload_.push_back(payload);
  }
  // Which traversal build() prepares: Auto picks AVX2 where the CPU allows
  // (and the environment variable IMAGIN_NO_AVX2 is not set: the baseline
  // path end to end, for tests and comparisons). Asking for AVX2 on a CPU
  // without it gives SSE2 (the results are the same).
  enum class Traversal { Auto, Sse2, Avx2 };
  static bool avx2Available();
  // Builds the tree and reorders the records; add nothing after.
  void build(Traversal traversal = Traversal::Auto);
  // Whether the queries run the 8-wide AVX2 traversal.
  bool usesAvx2() const { return !bvh8_.empty(); }

  size_t size() const { return records_.size(); }
  bool empty() const { return records_.empty(); }
  Bounds3 bounds() const { return usesAvx2() ? bvh8_.bounds() : bvh_.bounds(); }
  // The 4-wide tree (empty when usesAvx2()) and the 8-wide one (empty otherwise).
  const WideBvh &bvh() const { return bvh_; }
  const WideBvh8 &bvh8() const { return bvh8_; }
  size_t memoryBytes() const {
    return records_.capacity() * sizeof(Record) + payload_.capacity() * sizeof(uint32_t) + bvh_.memoryBytes() +
           bvh8_.memoryBytes();
  }

  // Up to this many spheres are tested one by one: the tree's setup per ray
  // (the float slab constants of WideRay) and its walk cost more than four
  // division-free rejections (13% of bench/scenes/textures.img's profile,
  // three spheres).
  static constexpr size_t kDirectTestMax = 4;

  // Nearest sphere crossed with tMin < t < tMax: its payload and t.
  bool nearest(const Ray &ray, double tMin, double tMax, uint32_t &payload, double &t) const;
  // The same query, adding its work to `counts` (benchmarks: whether the work
  // a ray costs grows as log n, apart from what memory adds to its time).
  bool nearestCounted(const Ray &ray, double tMin, double tMax, uint32_t &payload, double &t,
                      TraversalCounts &counts) const;
  // Whether any sphere is crossed with tMin < t < tMax.
  bool any(const Ray &ray, double tMin, double tMax) const;
  // Calls f(payload) for every sphere whose box the segment [tMin, tMax] meets.
  template <class F> void forCandidates(const Ray &ray, double tMin, double tMax, F &&f) const {
    std::vector<uint32_t> slots;
    candidateSlots(ray, tMin, tMax, slots);
    for (uint32_t i : slots) f(payload_[i]);
  }
  // The slots of the spheres whose boxes the segment meets.
  void candidateSlots(const Ray &ray, double tMin, double tMax, std::vector<uint32_t> &out) const;

  // The crossing of the ray with sphere record `i` after tMin (as SphereShape::intersect).
  // A division-free test rejects clear misses first: h = b^2 - a (|oc|^2 - r^2)
  // is the discriminant the exact test computes (a |l|^2 form), differing only
  // by rounding, bounded by ~20 units of 2^-53 of a (|oc|^2 + r^2); h below
  // -2^-40 of that is a miss for the exact test too. What passes is tested
  // with SphereShape's arithmetic, so t is exactly the shape's.
  static bool crossing(const Record &s, const Ray &ray, double a, double tMin, double tMax, double &t) {
    Vec3 oc = ray.origin - Vec3{s.cx, s.cy, s.cz};
    double b = dot(oc, ray.dir);
    double oc2 = dot(oc, oc);
    const double r2 = s.r * s.r;
    double h = b * b - a * (oc2 - r2);
    if (h < -0x1p-40 * (a * (oc2 + r2))) return false;
    Vec3 l = oc - ray.dir * (b / a);
    double disc = a * (r2 - dot(l, l));
    if (!(disc > 0)) return false;
    double q = -(b + std::copysign(std::sqrt(disc), b));
    double c = oc2 - r2;
    if (q == 0) return false;
    double t0 = q / a, t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    double th = t0 > tMin ? t0 : t1;
    if (!(th > tMin && th < tMax)) return false;
    t = th;
    return true;
  }

private:
  // The walk of nearest() (kCount false, counts unused) and
  // nearestCounted(): the slot found.
  template <bool kCount>
  bool nearestWith(const Ray &ray, double tMin, double tMax, uint32_t &slot, double &t,
                   TraversalCounts *counts) const;

  std::vector<Record> records_;
  std::vector<uint32_t> payload_;
  WideBvh bvh_;
  WideBvh8 bvh8_;
};

} // namespace imagin
