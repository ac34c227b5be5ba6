// The 8-wide AVX2 traversal of the sphere set. Every function that uses AVX
// carries the target attribute itself (no compile flag for the file), so the
// product stays baseline x86-64 and this code runs only after available()
// checked the CPU. Everything here has internal linkage or is one of the entry
// points of SphereSetAvx2.h: no inline function of another header is compiled
// for AVX2 here and then shared with baseline callers (those are only inlined
// into the AVX2 functions, which a less featured callee allows).
//
// The walks are those of WideBvhTraversal.h at width 8: nearest entries first,
// entries beyond the nearest hit dropped; the any-hit walk stops at the first.
// The float slab test is the SSE one on eight lanes, with the same per-ray
// constants (WideRay), so it is as conservative; rays whose constants do not
// fit in floats take the double test. The target is AVX2 without FMA, and the
// project compiles with -ffp-contract=off: the sphere test inlined here does
// the very roundings of the baseline one, so t is the same bit for bit. (A
// four-lane double version of the sphere test's rejection was tried: slower,
// leaves hold about three spheres and most pass the box test for a reason.)
#include "runtime/accel/SphereSetAvx2.h"

#include "runtime/accel/WideBvhTraversal.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define IMAGIN_HAS_AVX2_PATH 1
#define IMAGIN_AVX2 __attribute__((target("avx2")))
#endif

namespace imagin::avx2 {

#if IMAGIN_HAS_AVX2_PATH

namespace {

using Node = WideBvhNode8;

// The ray's constants in eight lanes.
struct Lanes {
  __m256 inv[3], nearO[3], farO[3];
  int nearRow[3], farRow[3];
};

IMAGIN_AVX2 inline void setLanes(const WideRay &r, Lanes &l) {
  for (int a = 0; a < 3; ++a) {
    l.inv[a] = _mm256_set1_ps(r.inv[a]);
    l.nearO[a] = _mm256_set1_ps(r.nearOrigin[a]);
    l.farO[a] = _mm256_set1_ps(r.farOrigin[a]);
    l.nearRow[a] = r.nearRow[a];
    l.farRow[a] = r.farRow[a];
  }
}

// Operation for operation the SSE test (WideBvhTraversal.h): no fused
// multiply-add, whose single rounding the margin analysis does not assume.
IMAGIN_AVX2 inline unsigned testNode(const Node &n, const Lanes &l, __m256 tMin, __m256 tMax, __m256 &tEnter) {
  const int *nr = l.nearRow, *fr = l.farRow;
  __m256 nx = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[nr[0]]), l.nearO[0]), l.inv[0]);
  __m256 ny = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[nr[1]]), l.nearO[1]), l.inv[1]);
  __m256 nz = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[nr[2]]), l.nearO[2]), l.inv[2]);
  __m256 fx = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[fr[0]]), l.farO[0]), l.inv[0]);
  __m256 fy = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[fr[1]]), l.farO[1]), l.inv[1]);
  __m256 fz = _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(n.box[fr[2]]), l.farO[2]), l.inv[2]);
  // vmaxps/vminps return the second operand when either is NaN: the running
  // bound is kept, so a NaN (0 * inf) never rejects a box.
  __m256 t0 = _mm256_max_ps(nz, _mm256_max_ps(ny, _mm256_max_ps(nx, tMin)));
  __m256 t1 = _mm256_min_ps(fz, _mm256_min_ps(fy, _mm256_min_ps(fx, tMax)));
  tEnter = t0;
  return unsigned(_mm256_movemask_ps(_mm256_cmp_ps(t0, t1, _CMP_LE_OQ)));
}

// A node spans four or five cache lines (240 bytes, 16-byte aligned).
IMAGIN_AVX2 inline void prefetch(const Node *n) {
  const char *p = reinterpret_cast<const char *>(n);
  _mm_prefetch(p, _MM_HINT_T0);
  _mm_prefetch(p + 64, _MM_HINT_T0);
  _mm_prefetch(p + 128, _MM_HINT_T0);
  _mm_prefetch(p + 192, _MM_HINT_T0);
  _mm_prefetch(p + sizeof(Node) - 1, _MM_HINT_T0);
}

// Calls leaf(first, count, tMax) for the leaves the ray enters before tMax,
// nearest entry first; leaf may lower tMax.
template <class Leaf, class Visit>
IMAGIN_AVX2 void nearestWalk(const WideBvh8 &bvh, const WideRay &r, double tMin, double &tMax, Leaf &&leaf,
                             Visit visit) {
  const Node *nodes = bvh.nodes().data();
  Lanes l;
  setLanes(r, l);
  wide::StackEntry stack[7 * CompactBvh::kMaxDepth + 8];
  int top = 0;
  const __m256 vMin = _mm256_set1_ps(floatDown(tMin));
  float tMaxF = floatUp(tMax);
  __m256 vMax = _mm256_set1_ps(tMaxF);
  uint32_t node = 0;
  for (;;) {
    const Node &n = nodes[node];
    visit();
    __m256 t0;
    unsigned mask = testNode(n, l, vMin, vMax, t0);
    alignas(32) float tEnter[8];
    _mm256_store_ps(tEnter, t0);
    wide::StackEntry hit[8];
    int k = 0;
    while (mask) {
      int c = __builtin_ctz(mask);
      mask &= mask - 1;
      if (n.isEmpty(c)) continue;
      if (!n.isLeaf(c)) prefetch(nodes + n.child[c]);
      hit[k++] = {n.child[c], n.count[c], tEnter[c]};
    }
    if (k == 1 && hit[0].count == 0) {
      node = hit[0].ref;
      continue;
    }
    wide::pushNearestLast(hit, k, stack, top);
    for (;;) {
      if (top == 0) return;
      const wide::StackEntry e = stack[--top];
      if (e.t > tMaxF) continue;
      if (e.count == 0) {
        node = e.ref;
        break;
      }
      leaf(e.ref, e.count, tMax);
      tMaxF = floatUp(tMax);
      vMax = _mm256_set1_ps(tMaxF);
    }
  }
}

// Calls leaf(first, count) for the leaves the segment meets until it returns true.
template <class Leaf>
IMAGIN_AVX2 void anyWalk(const WideBvh8 &bvh, const WideRay &r, double tMin, double tMax, Leaf &&leaf) {
  const Node *nodes = bvh.nodes().data();
  Lanes l;
  setLanes(r, l);
  uint32_t stack[7 * CompactBvh::kMaxDepth + 8];
  int top = 0;
  const __m256 vMin = _mm256_set1_ps(floatDown(tMin)), vMax = _mm256_set1_ps(floatUp(tMax));
  uint32_t node = 0;
  for (;;) {
    const Node &n = nodes[node];
    __m256 t0;
    unsigned mask = testNode(n, l, vMin, vMax, t0);
    while (mask) {
      int c = __builtin_ctz(mask);
      mask &= mask - 1;
      if (n.isEmpty(c)) continue;
      if (n.isLeaf(c)) {
        if (leaf(n.child[c], uint32_t(n.count[c]))) return;
      } else {
        prefetch(nodes + n.child[c]);
        stack[top++] = n.child[c];
      }
    }
    if (top == 0) return;
    node = stack[--top];
  }
}

} // namespace

bool available() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

// sphereNearest's body; visit() is told of every node, counted() of every
// leaf's sphere count.
template <class Visit, class Counted>
IMAGIN_AVX2 inline bool nearestIn(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a,
                                  double tMin, double tMax, uint32_t &slot, double &t, Visit visit, Counted counted) {
  if (bvh.empty()) return false;
  bool found = false;
  auto leaf = [&](uint32_t first, uint32_t count, double &tFar) {
    counted(count);
    for (uint32_t i = first; i < first + count; ++i) {
      double th;
      if (SphereSet::crossing(records[i], ray, a, tMin, tFar, th)) {
        tFar = th;
        slot = i;
        found = true;
      }
    }
  };
  const WideRay r(ray, bvh);
  if (r.floatSafe) {
    nearestWalk(bvh, r, tMin, tMax, leaf, visit);
  } else {
    wide::nearest(bvh, wide::DoubleBoxTest(r), tMin, tMax, [&](uint32_t first, uint32_t count, double &tFar) {
      leaf(first, count, tFar);
      return false;
    }, visit);
  }
  if (found) t = tMax;
  return found;
}

IMAGIN_AVX2 bool sphereNearest(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a,
                               double tMin, double tMax, uint32_t &slot, double &t) {
  return nearestIn(bvh, records, ray, a, tMin, tMax, slot, t, wide::NoVisitCount{}, [](uint32_t) {});
}

IMAGIN_AVX2 bool sphereNearestCounted(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray,
                                      double a, double tMin, double tMax, uint32_t &slot, double &t,
                                      TraversalCounts &counts) {
  return nearestIn(bvh, records, ray, a, tMin, tMax, slot, t, [&] { ++counts.nodes; }, [&](uint32_t n) {
    ++counts.leaves;
    counts.spheres += n;
  });
}

IMAGIN_AVX2 bool sphereAny(const WideBvh8 &bvh, const SphereSet::Record *records, const Ray &ray, double a,
                           double tMin, double tMax) {
  if (bvh.empty()) return false;
  bool found = false;
  auto leaf = [&](uint32_t first, uint32_t count) {
    for (uint32_t i = first; i < first + count; ++i) {
      double th;
      if (SphereSet::crossing(records[i], ray, a, tMin, tMax, th)) return found = true;
    }
    return false;
  };
  const WideRay r(ray, bvh);
  if (r.floatSafe) anyWalk(bvh, r, tMin, tMax, leaf);
  else wide::any(bvh, wide::DoubleBoxTest(r), tMin, tMax, leaf);
  return found;
}

IMAGIN_AVX2 int boxMask(const WideBvhNode8 &node, const WideRay &r, float tMin, float tMax, float tEnter[8]) {
  Lanes l;
  setLanes(r, l);
  __m256 t0;
  unsigned mask = testNode(node, l, _mm256_set1_ps(tMin), _mm256_set1_ps(tMax), t0);
  _mm256_storeu_ps(tEnter, t0);
  return int(mask);
}

#else   // no AVX2 path on this architecture: available() is false, nothing else is called

bool available() { return false; }
bool sphereNearest(const WideBvh8 &, const SphereSet::Record *, const Ray &, double, double, double, uint32_t &,
                   double &) {
  return false;
}
bool sphereAny(const WideBvh8 &, const SphereSet::Record *, const Ray &, double, double, double) { return false; }
bool sphereNearestCounted(const WideBvh8 &, const SphereSet::Record *, const Ray &, double, double, double,
                          uint32_t &, double &, TraversalCounts &) {
  return false;
}
int boxMask(const WideBvhNode8 &, const WideRay &, float, float, float[8]) { return 0; }

#endif

} // namespace imagin::avx2
