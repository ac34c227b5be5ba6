// Traversal of a WideBvh: the four-child slab tests (SSE on x86-64, whose
// baseline includes SSE2, so the product runs on any x86-64; a scalar loop
// elsewhere; the 8-wide AVX2 form is SphereSetAvx2.cpp's) and the two walks
// over a tree of any width (the double test, the float test at width 4), the
// nearest-hit one (children visited nearest entry first, entries beyond the
// nearest hit found so far dropped) and the any-hit one (stops at the first).
// Included only by .cpp files of runtime/accel and by tests: it brings the
// SIMD intrinsics with it.
#pragma once

#include "runtime/accel/WideBvh.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cmath>

namespace imagin::wide {

// The float test of the four children of a node against [tMin, tMax]; bit k of
// the result says child k may be entered, tEnter[k] its (rounded down) entry.
class FloatBoxTest {
public:
  explicit FloatBoxTest(const WideRay &r) : r_(r) {
#if defined(__SSE2__)
    for (int a = 0; a < 3; ++a) {
      inv_[a] = _mm_set1_ps(r.inv[a]);
      nearO_[a] = _mm_set1_ps(r.nearOrigin[a]);
      farO_[a] = _mm_set1_ps(r.farOrigin[a]);
    }
#endif
  }
  int operator()(const WideBvhNode &n, float tMin, float tMax, double, double, float tEnter[4]) const {
#if defined(__SSE2__)
    const int *nr = r_.nearRow, *fr = r_.farRow;
    __m128 nx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[nr[0]]), nearO_[0]), inv_[0]);
    __m128 ny = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[nr[1]]), nearO_[1]), inv_[1]);
    __m128 nz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[nr[2]]), nearO_[2]), inv_[2]);
    __m128 fx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[fr[0]]), farO_[0]), inv_[0]);
    __m128 fy = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[fr[1]]), farO_[1]), inv_[1]);
    __m128 fz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.box[fr[2]]), farO_[2]), inv_[2]);
    // maxps/minps return their second operand when either is NaN (0 * inf: an
    // origin on the plane of a parallel slab): the running bound is kept, so a
    // NaN never rejects a box.
    __m128 t0 = _mm_max_ps(nz, _mm_max_ps(ny, _mm_max_ps(nx, _mm_set1_ps(tMin))));
    __m128 t1 = _mm_min_ps(fz, _mm_min_ps(fy, _mm_min_ps(fx, _mm_set1_ps(tMax))));
    _mm_storeu_ps(tEnter, t0);
    return _mm_movemask_ps(_mm_cmple_ps(t0, t1));
#else
    int mask = 0;
    for (int k = 0; k < 4; ++k) {
      float t0 = tMin, t1 = tMax;
      for (int a = 0; a < 3; ++a) {
        float tn = (n.box[r_.nearRow[a]][k] - r_.nearOrigin[a]) * r_.inv[a];
        float tf = (n.box[r_.farRow[a]][k] - r_.farOrigin[a]) * r_.inv[a];
        t0 = tn > t0 ? tn : t0;
        t1 = tf < t1 ? tf : t1;
      }
      tEnter[k] = t0;
      mask |= (t0 <= t1) << k;
    }
    return mask;
#endif
  }

private:
  const WideRay &r_;
#if defined(__SSE2__)
  __m128 inv_[3], nearO_[3], farO_[3];
#endif
};

// The double test of each child (rays whose constants do not fit in floats):
// the float boxes read exactly, clipped as every slab test is (clipToSlab).
class DoubleBoxTest {
public:
  explicit DoubleBoxTest(const WideRay &r) : r_(r) {}
  template <int W>
  int operator()(const WideNode<W> &n, float, float, double tMin, double tMax, float tEnter[W]) const {
    int mask = 0;
    for (int k = 0; k < W; ++k) {
      double t0 = tMin, t1 = tMax;
      for (int a = 0; a < 3; ++a)
        clipToSlab((double(n.box[r_.nearRow[a]][k]) - r_.o[a]) * r_.invD[a],
                   (double(n.box[r_.farRow[a]][k]) - r_.o[a]) * r_.invD[a], t0, t1);
      tEnter[k] = floatDown(t0);
      mask |= (t0 <= t1) << k;
    }
    return mask;
  }

private:
  const WideRay &r_;
};

inline int lowestBit(unsigned m) { return __builtin_ctz(m); }

// A node about to be pushed is fetched while the nearer one is visited (at
// 10^6 primitives the tree is far larger than the caches).
template <int W> inline void prefetchNode(const WideNode<W> *n) {
#if defined(__SSE2__)
  for (size_t line = 0; line < sizeof(WideNode<W>); line += 64)
    _mm_prefetch(reinterpret_cast<const char *>(n) + line, _MM_HINT_T0);
#else
  (void)n;
#endif
}

struct StackEntry {
  uint32_t ref;     // node index, or first primitive slot of a leaf
  uint32_t count;   // 0 for a node
  float t;          // entry distance (rounded down)
};

// Pushes the k children a node's test kept onto the stack, farthest first,
// so that the nearest is on top (an insertion sort of at most a node's width).
// Plain code, so the AVX2 walk (SphereSetAvx2.cpp) inlines it too.
[[gnu::always_inline]] inline void pushNearestLast(StackEntry *hit, int k, StackEntry *stack, int &top) {
  for (int i = 1; i < k; ++i) {
    StackEntry e = hit[i];
    int j = i;
    for (; j > 0 && hit[j - 1].t < e.t; --j) hit[j] = hit[j - 1];
    hit[j] = e;
  }
  for (int i = 0; i < k; ++i) stack[top++] = hit[i];
}

// What a walk tells of its work: every product path passes nothing; a
// benchmark passes a counter of the nodes visited (SphereSet::nearestCounted).
struct NoVisitCount {
  void operator()() const {}
};

// Calls leaf(first, count, tMax) for the leaves whose boxes the ray enters
// before tMax, nearest entry first; leaf may lower tMax and returns true to stop.
// visit() is called for every node visited.
template <int W, class Test, class Leaf, class Visit = NoVisitCount>
void nearest(const WideTree<W> &bvh, const Test &test, double tMin, double &tMax, Leaf &&leaf, Visit visit = {}) {
  using Node = WideNode<W>;
  if (bvh.empty()) return;
  const Node *nodes = bvh.nodes().data();
  // Each level pushes at most W - 1 entries beyond the one it continues with.
  StackEntry stack[(W - 1) * CompactBvh::kMaxDepth + 8];
  int top = 0;
  const float tMinF = floatDown(tMin);
  float tMaxF = floatUp(tMax);
  uint32_t node = 0;
  for (;;) {
    const Node &n = nodes[node];
    visit();
    float tEnter[W];
    unsigned mask = unsigned(test(n, tMinF, tMaxF, tMin, tMax, tEnter));
    StackEntry hit[W];
    int k = 0;
    while (mask) {
      int c = lowestBit(mask);
      mask &= mask - 1;
      if (n.isEmpty(c)) continue;
      if (!n.isLeaf(c)) prefetchNode(nodes + n.child[c]);
      hit[k++] = {n.child[c], n.count[c], tEnter[c]};
    }
    if (k == 1 && hit[0].count == 0) {
      node = hit[0].ref;
      continue;
    }
    pushNearestLast(hit, k, stack, top);
    for (;;) {
      if (top == 0) return;
      const StackEntry e = stack[--top];
      if (e.t > tMaxF) continue;
      if (e.count == 0) {
        node = e.ref;
        break;
      }
      if (leaf(e.ref, e.count, tMax)) return;
      tMaxF = floatUp(tMax);
    }
  }
}

// Calls leaf(first, count) for leaves whose boxes the segment meets, in no
// particular order, until it returns true.
template <int W, class Test, class Leaf>
void any(const WideTree<W> &bvh, const Test &test, double tMin, double tMax, Leaf &&leaf) {
  using Node = WideNode<W>;
  if (bvh.empty()) return;
  const Node *nodes = bvh.nodes().data();
  uint32_t stack[(W - 1) * CompactBvh::kMaxDepth + 8];
  int top = 0;
  const float tMinF = floatDown(tMin), tMaxF = floatUp(tMax);
  uint32_t node = 0;
  for (;;) {
    const Node &n = nodes[node];
    float tEnter[W];
    unsigned mask = unsigned(test(n, tMinF, tMaxF, tMin, tMax, tEnter));
    while (mask) {
      int c = lowestBit(mask);
      mask &= mask - 1;
      if (n.isEmpty(c)) continue;
      if (n.isLeaf(c)) {
        if (leaf(n.child[c], uint32_t(n.count[c]))) return;
      } else {
        prefetchNode(nodes + n.child[c]);
        stack[top++] = n.child[c];
      }
    }
    if (top == 0) return;
    node = stack[--top];
  }
}

} // namespace imagin::wide
