// A BVH of 32-byte nodes for large sets of simple primitives (the compact
// spheres of SceneGeometry): boxes stored as floats rounded outwards (so a box
// never shrinks), the two children of an interior node adjacent, primitives
// of a leaf contiguous (the caller stores its records in the tree's order, see
// order()). Built top-down with the binned surface-area heuristic over lean
// float records; traversed without recursion, testing both children of a node
// at once and descending into the one the ray enters first, the other pushed
// with its entry distance so it is skipped once a nearer hit is known.
//
// The slab test runs in double precision on the float boxes (exact apart from
// the outward rounding), with the inverse direction and the near/far planes of
// each axis chosen once per ray.
#pragma once

#include "runtime/math/Bounds.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace imagin {

struct CompactBvhNode {
  float box[6];          // lo.x lo.y lo.z hi.x hi.y hi.z
  uint32_t offset = 0;   // leaf: first primitive slot; interior: first child
  uint16_t count = 0;    // primitives in a leaf; 0 for an interior node
  uint16_t axis = 0;     // interior: split axis
};
static_assert(sizeof(CompactBvhNode) == 32, "a node is half a cache line");

class CompactBvh {
public:
  // Builds over `n` primitives whose boxes `boxOf` returns (bounded, non-empty).
  // `traversalCost` is the SAH cost of visiting a node relative to testing one
  // primitive (2: a binary node is two box tests). Large builds use two threads
  // unless `parallel` is false; the tree is the same either way (the same
  // splits; only the numbering of the binary nodes differs).
  void build(uint32_t n, const std::function<Bounds3(uint32_t)> &boxOf, int maxLeafSize = 4,
             float traversalCost = 2.0f, bool parallel = true);

  // order()[slot] is the primitive stored at `slot`: leaves refer to slots.
  const std::vector<uint32_t> &order() const { return order_; }
  void releaseOrder() { std::vector<uint32_t>().swap(order_); }
  const std::vector<CompactBvhNode> &nodes() const { return nodes_; }
  bool empty() const { return nodes_.empty(); }
  size_t memoryBytes() const { return nodes_.capacity() * sizeof(CompactBvhNode); }
  Bounds3 bounds() const;

  // The ray's slab-test constants.
  struct RayBoxes {
    double o[3], inv[3];
    int nearIndex[3], farIndex[3];   // into CompactBvhNode::box
    explicit RayBoxes(const Ray &ray) {
      for (int a = 0; a < 3; ++a) {
        o[a] = ray.origin[a];
        inv[a] = 1 / ray.dir[a];
        bool negative = inv[a] < 0;
        nearIndex[a] = negative ? a + 3 : a;
        farIndex[a] = negative ? a : a + 3;
      }
    }
    // Whether the ray meets the box within [tMin, tMax]; its entry distance in tEnter.
    bool hits(const CompactBvhNode &n, double tMin, double tMax, double &tEnter) const {
      const float *b = n.box;
      double t0 = tMin, t1 = tMax;
      for (int a = 0; a < 3; ++a)
        clipToSlab((double(b[nearIndex[a]]) - o[a]) * inv[a], (double(b[farIndex[a]]) - o[a]) * inv[a], t0, t1);
      tEnter = t0;
      return t0 <= t1;
    }
  };

  // Calls visit(firstSlot, count, tMax) for every leaf whose box the ray enters
  // before tMax, nearest box first; visit may lower tMax and returns true to stop.
  template <class Visit>
  void traverse(const Ray &ray, double tMin, double &tMax, Visit &&visit) const {
    if (nodes_.empty()) return;
    const RayBoxes r(ray);
    const CompactBvhNode *nodes = nodes_.data();
    double tRoot;
    if (!r.hits(nodes[0], tMin, tMax, tRoot)) return;
    struct Entry { uint32_t node; double t; };
    Entry stack[kMaxDepth + 4];
    int top = 0;
    uint32_t node = 0;
    for (;;) {
      const CompactBvhNode &n = nodes[node];
      if (n.count > 0) {
        if (visit(n.offset, uint32_t(n.count), tMax)) return;
      } else {
        double t0, t1;
        bool h0 = r.hits(nodes[n.offset], tMin, tMax, t0);
        bool h1 = r.hits(nodes[n.offset + 1], tMin, tMax, t1);
        if (h0 && h1) {
          bool firstNear = t0 <= t1;
          stack[top++] = firstNear ? Entry{n.offset + 1, t1} : Entry{n.offset, t0};
          node = firstNear ? n.offset : n.offset + 1;
          continue;
        }
        if (h0 || h1) {
          node = h0 ? n.offset : n.offset + 1;
          continue;
        }
      }
      // Next pushed node that still starts before the nearest hit.
      for (;;) {
        if (top == 0) return;
        const Entry &e = stack[--top];
        if (e.t <= tMax) {
          node = e.node;
          break;
        }
      }
    }
  }

  // The build never makes a tree deeper than this (it splits at the median
  // below kMaxDepth - 32), so the traversal stack cannot overflow.
  static constexpr int kMaxDepth = 96;

private:
  std::vector<CompactBvhNode> nodes_;
  std::vector<uint32_t> order_;
};

// A box rounded outwards to floats.
void storeBoxOutward(const Bounds3 &b, float out[6]);

} // namespace imagin
