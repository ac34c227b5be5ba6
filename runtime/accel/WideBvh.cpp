// The collapse of a binary tree into W-wide nodes, and the per-ray constants
// of the conservative float slab test.
#include "runtime/accel/WideBvh.h"

#include <algorithm>
#include <cmath>

namespace imagin {

namespace {

float binaryArea(const CompactBvhNode &n) {
  float e0 = n.box[3] - n.box[0], e1 = n.box[4] - n.box[1], e2 = n.box[5] - n.box[2];
  return e0 * e1 + e1 * e2 + e2 * e0;
}

} // namespace

template <int W> void WideTree<W>::collapse(const CompactBvh &binary) {
  nodes_.clear();
  depth_ = 0;
  bounds_ = binary.bounds();
  for (int a = 0; a < 3; ++a) magnitude_[a] = std::fmax(std::fabs(bounds_.lo[a]), std::fabs(bounds_.hi[a]));
  if (binary.empty()) return;
  const std::vector<CompactBvhNode> &bin = binary.nodes();
  // A wide node replaces W - 1 binary interior nodes when full.
  nodes_.reserve(bin.size() / (2 * (W - 1)) + 2);

  struct Task {
    uint32_t wide, binary;
    int depth;
  };
  std::vector<Task> tasks;
  nodes_.emplace_back();
  tasks.push_back({0, 0, 1});
  while (!tasks.empty()) {
    Task task = tasks.back();
    tasks.pop_back();
    depth_ = std::max(depth_, task.depth);
    // The children: start from the binary node's two (or the root leaf itself)
    // and open the interior child of largest area until there are W.
    uint32_t kids[W];
    int n = 0;
    const CompactBvhNode &self = bin[task.binary];
    if (self.count > 0) {
      kids[n++] = task.binary;
    } else {
      kids[n++] = self.offset;
      kids[n++] = self.offset + 1;
    }
    while (n < W) {
      int open = -1;
      float best = -1;
      for (int k = 0; k < n; ++k) {
        const CompactBvhNode &c = bin[kids[k]];
        if (c.count == 0 && binaryArea(c) > best) {
          best = binaryArea(c);
          open = k;
        }
      }
      if (open < 0) break;
      uint32_t first = bin[kids[open]].offset;
      kids[open] = first;
      kids[n++] = first + 1;
    }
    Node node;
    for (int k = 0; k < W; ++k) {
      if (k >= n) {
        for (int a = 0; a < 3; ++a) {
          node.box[a][k] = INFINITY;
          node.box[a + 3][k] = -INFINITY;
        }
        node.child[k] = Node::kEmpty;
        node.count[k] = 0;
        continue;
      }
      const CompactBvhNode &c = bin[kids[k]];
      for (int r = 0; r < 6; ++r) node.box[r][k] = c.box[r];
      if (c.count > 0) {
        node.child[k] = c.offset;
        node.count[k] = c.count;
      } else {
        node.child[k] = uint32_t(nodes_.size());
        node.count[k] = 0;
        nodes_.emplace_back();
        tasks.push_back({node.child[k], kids[k], task.depth + 1});
      }
    }
    nodes_[task.wide] = node;
  }
  nodes_.shrink_to_fit();
}

template class WideTree<4>;
template class WideTree<8>;

WideRay::WideRay(const Ray &ray, const double magnitude[3]) {
  // The float test's rounding (the subtraction, the product, the float inverse:
  // three roundings of 2^-24 relative) moves a slab plane by less than
  // 3.0001 * 2^-24 * (|plane| + |origin|); the margin m is eight of those
  // units, which also covers the double test's own few-ulp widening.
  //
  // The shifted origins are o +- 1.25 m rounded to the nearest float: that
  // rounding moves them back by at most 2^-24 |o +- 1.25 m|, below the extra
  // 0.25 m = 2 * 2^-24 (|o| + extent) (+ 2.5e-31 for denormals), so they are
  // still at least m away from o on the safe side. No directed rounding, so
  // no data-dependent branches in a constructor every ray pays for.
  constexpr double kUnit = 0x1p-24, kMargin = 8 * kUnit;
  bool safe = true;
  for (int a = 0; a < 3; ++a) {
    double d = ray.dir[a];
    o[a] = ray.origin[a];
    invD[a] = 1 / d;
    bool negative = invD[a] < 0;
    nearRow[a] = negative ? a + 3 : a;
    farRow[a] = negative ? a : a + 3;
    double margin = 1.25 * (kMargin * (magnitude[a] + std::fabs(o[a])) + 1e-30);
    // Positive direction: near plane lo - margin, far plane hi + margin, i.e.
    // the origin moved forwards (near) and backwards (far); mirrored otherwise.
    double shift = negative ? -margin : margin;
    nearOrigin[a] = float(o[a] + shift);
    farOrigin[a] = float(o[a] - shift);
    inv[a] = float(invD[a]);
    // An infinite inverse is exact only for a zero direction; the origins must
    // be finite numbers (which a NaN or infinite margin is not).
    safe &= std::isfinite(nearOrigin[a]) & std::isfinite(farOrigin[a]) & (std::isfinite(inv[a]) | (d == 0)) &
            std::isfinite(d);
  }
  floatSafe = safe;
}

} // namespace imagin
