// Binned SAH build of the compact BVH over 28-byte float records partitioned
// in place: every pass over a node's primitives reads memory sequentially.
// Large builds split the top of the tree on the calling thread, then build the
// subtrees below it on two threads, each into a node array of its own, and
// splice those in a fixed order: the tree is the same whatever the threads.
#include "runtime/accel/CompactBvh.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

namespace imagin {

namespace {

constexpr int kBins = 16;
// The relative cost of a primitive test, for the SAH (a node's is a parameter).
constexpr float kIntersectCost = 1.0f;

struct Ref {
  float lo[3], hi[3];
  uint32_t index;
  float center(int a) const { return 0.5f * (lo[a] + hi[a]); }
};

// Four floats in one register (GCC/Clang vector extension: SSE on x86-64,
// NEON elsewhere), for the bounds of boxes: one min and one max per box
// instead of three of each. The fourth lane is ignored.
typedef float Float4 __attribute__((vector_size(16)));
inline Float4 load4(const float *p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// Exactly std::min / std::max lane by lane.
inline Float4 min4(Float4 a, Float4 b) { return b < a ? b : a; }
inline Float4 max4(Float4 a, Float4 b) { return a < b ? b : a; }

struct Box {
  Float4 lo = {INFINITY, INFINITY, INFINITY, INFINITY};
  Float4 hi = {-INFINITY, -INFINITY, -INFINITY, -INFINITY};
  // Ref's lo and hi are followed by three floats' worth of the struct itself
  // (hi, then index): the loads stay inside it.
  void extend(const Ref &r) {
    lo = min4(lo, load4(r.lo));
    hi = max4(hi, load4(r.hi));
  }
  void extend(const Box &b) {
    lo = min4(lo, b.lo);
    hi = max4(hi, b.hi);
  }
  void extendCenter(const Ref &r) {
    Float4 c = 0.5f * (load4(r.lo) + load4(r.hi));
    lo = min4(lo, c);
    hi = max4(hi, c);
  }
  float area() const {
    float e0 = hi[0] - lo[0], e1 = hi[1] - lo[1], e2 = hi[2] - lo[2];
    if (!(e0 >= 0 && e1 >= 0 && e2 >= 0)) return 0;
    return 2 * (e0 * e1 + e1 * e2 + e2 * e0);
  }
};

struct Task {
  uint32_t node, begin, end, depth;
};

struct Bin {
  Box box;
  uint32_t count = 0;
};

struct Params {
  int maxLeafSize;
  float traversalCost;
  int maxDepth;
};

// Fills node task.node from refs [begin, end) and, when it splits, appends its
// two children to `nodes` and their tasks to `out` (right first: the left one
// is popped first). Returns whether it split.
bool splitNode(std::vector<CompactBvhNode> &nodes, Ref *refs, const Task &task, const Params &params,
               std::vector<Task> &out) {
  const float kTraversalCost = params.traversalCost;
  const int maxLeafSize = params.maxLeafSize;
  Ref *first = refs + task.begin, *last = refs + task.end;
  const uint32_t count = task.end - task.begin;
  Box box, cbox;
  for (Ref *q = first; q != last; ++q) {
    box.extend(*q);
    cbox.extendCenter(*q);
  }
  CompactBvhNode &self = nodes[task.node];
  for (int a = 0; a < 3; ++a) {
    self.box[a] = box.lo[a];
    self.box[a + 3] = box.hi[a];
  }
  auto makeLeaf = [&] {
    CompactBvhNode &leaf = nodes[task.node];
    leaf.offset = task.begin;
    leaf.count = uint16_t(count);
    return false;
  };
  // Deep trees come from degenerate input: split at the median there, which
  // bounds the depth (kMaxDepth) whatever the SAH would choose.
  const bool median = task.depth >= uint32_t(params.maxDepth - 32);
  if (count <= 1 || (median && count <= uint32_t(maxLeafSize))) return makeLeaf();

  int bestAxis = -1, bestSplit = 0;
  float lo[3], scale[3];
  bool usable[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cbox.lo[a];
    float ext = cbox.hi[a] - lo[a];
    usable[a] = ext > 0;
    scale[a] = usable[a] ? kBins / ext : 0;
  }
  // Large nodes are binned along the widest axis of their centers only (a
  // third of the work where most of the build's time goes; the SAH still
  // chooses the split position). Small nodes try all three axes.
  if (count > 1024) {
    float e0 = cbox.hi[0] - cbox.lo[0], e1 = cbox.hi[1] - cbox.lo[1], e2 = cbox.hi[2] - cbox.lo[2];
    int wide = e0 >= e1 && e0 >= e2 ? 0 : (e1 >= e2 ? 1 : 2);
    for (int a = 0; a < 3; ++a) usable[a] = usable[a] && a == wide;
  }
  auto binOf = [&](const Ref &r, int a) {
    int b = int((r.center(a) - lo[a]) * scale[a]);
    return b < 0 ? 0 : (b >= kBins ? kBins - 1 : b);
  };
  const float parentArea = box.area();
  if (!median && parentArea > 0) {
    Bin bins[3][kBins];
    for (Ref *q = first; q != last; ++q) {
      for (int a = 0; a < 3; ++a) {
        if (!usable[a]) continue;
        Bin &b = bins[a][binOf(*q, a)];
        b.count++;
        b.box.extend(*q);
      }
    }
    float bestCost = kIntersectCost * float(count);
    for (int a = 0; a < 3; ++a) {
      if (!usable[a]) continue;
      float rightArea[kBins];
      uint32_t rightCount[kBins];
      Box acc;
      uint32_t cnt = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.extend(bins[a][b].box);
        cnt += bins[a][b].count;
        rightArea[b] = acc.area();
        rightCount[b] = cnt;
      }
      acc = Box();
      cnt = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        acc.extend(bins[a][b].box);
        cnt += bins[a][b].count;
        if (cnt == 0 || rightCount[b + 1] == 0) continue;
        float cost = kTraversalCost +
                     kIntersectCost * (acc.area() * float(cnt) + rightArea[b + 1] * float(rightCount[b + 1])) / parentArea;
        if (cost < bestCost) {
          bestCost = cost;
          bestAxis = a;
          bestSplit = b;
        }
      }
    }
  }

  Ref *mid;
  if (bestAxis >= 0) {
    const int a = bestAxis;
    mid = std::partition(first, last, [&](const Ref &r) { return binOf(r, a) <= bestSplit; });
  } else if (count > uint32_t(maxLeafSize) || median) {
    // No split pays (or the tree is too deep) but the leaf would be too big:
    // the median along the widest axis of the centers.
    float e0 = cbox.hi[0] - cbox.lo[0], e1 = cbox.hi[1] - cbox.lo[1], e2 = cbox.hi[2] - cbox.lo[2];
    int a = e0 >= e1 && e0 >= e2 ? 0 : (e1 >= e2 ? 1 : 2);
    mid = first + count / 2;
    std::nth_element(first, mid, last, [&](const Ref &x, const Ref &y) { return x.center(a) < y.center(a); });
    bestAxis = a;
  } else {
    return makeLeaf();
  }
  if (mid == first || mid == last) mid = first + count / 2;

  uint32_t left = uint32_t(nodes.size());
  nodes.emplace_back();
  nodes.emplace_back();
  CompactBvhNode &parent = nodes[task.node];
  parent.count = 0;
  parent.axis = uint16_t(bestAxis);
  parent.offset = left;
  uint32_t split = uint32_t(mid - refs);
  out.push_back({left + 1, split, task.end, task.depth + 1});
  out.push_back({left, task.begin, split, task.depth + 1});
  return true;
}

// The whole subtree below `root` (whose node exists in `nodes`).
void buildSubtree(std::vector<CompactBvhNode> &nodes, Ref *refs, Task root, const Params &p) {
  std::vector<Task> tasks{root};
  while (!tasks.empty()) {
    Task task = tasks.back();
    tasks.pop_back();
    splitNode(nodes, refs, task, p, tasks);
  }
}

// The primitives in their final order (order[slot] is the primitive at
// slot), taken from the references, which are then given back.
void takeOrder(std::vector<Ref> &refs, std::vector<uint32_t> &order) {
  order.resize(refs.size());
  for (size_t i = 0; i < refs.size(); ++i) order[i] = refs[i].index;
  std::vector<Ref>().swap(refs);
}

// Subtrees of at least this many primitives are worth a thread's start.
constexpr uint32_t kParallelGrain = 1u << 15;

} // namespace

void storeBoxOutward(const Bounds3 &b, float out[6]) {
  for (int a = 0; a < 3; ++a) {
    float lo = float(b.lo[a]), hi = float(b.hi[a]);
    if (double(lo) > b.lo[a]) lo = std::nextafter(lo, -INFINITY);
    if (double(hi) < b.hi[a]) hi = std::nextafter(hi, INFINITY);
    out[a] = lo;
    out[a + 3] = hi;
  }
}

Bounds3 CompactBvh::bounds() const {
  if (nodes_.empty()) return {};
  const float *b = nodes_[0].box;
  return {{b[0], b[1], b[2]}, {b[3], b[4], b[5]}};
}

void CompactBvh::build(uint32_t n, const std::function<Bounds3(uint32_t)> &boxOf, int maxLeafSize,
                       float traversalCost, bool parallel) {
  nodes_.clear();
  order_.clear();
  if (n == 0) return;
  const Params p{std::clamp(maxLeafSize, 1, 64), traversalCost, kMaxDepth};
  std::vector<Ref> refs(n);
  for (uint32_t i = 0; i < n; ++i) {
    float b[6];
    storeBoxOutward(boxOf(i), b);
    Ref &r = refs[i];
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = b[a];
      r.hi[a] = b[a + 3];
    }
    r.index = i;
  }
  const unsigned cores = std::thread::hardware_concurrency();
  if (!parallel || n < 2 * kParallelGrain || cores < 2) {
    // A binary tree with leaves of one primitive or more has fewer than 2n nodes.
    nodes_.reserve(2 * size_t(n));
    nodes_.emplace_back();
    buildSubtree(nodes_, refs.data(), {0, 0, n, 0}, p);
    nodes_.shrink_to_fit();
  } else {
    // The top, split on this thread until its open subtrees are below a
    // sixteenth of the primitives (or the grain): at most a few hundred nodes.
    std::vector<CompactBvhNode> top(1);
    std::vector<Task> open{{0, 0, n, 0}}, subtrees, children;
    const uint32_t limit = std::max(kParallelGrain, n / 16);
    while (!open.empty()) {
      Task t = open.back();
      open.pop_back();
      if (t.end - t.begin <= limit) {
        subtrees.push_back(t);
        continue;
      }
      children.clear();
      splitNode(top, refs.data(), t, p, children);
      open.insert(open.end(), children.begin(), children.end());
    }
    // Each subtree into an array of its own (its root at 0), largest first,
    // taken by two threads from a counter.
    std::vector<size_t> byCount(subtrees.size());
    for (size_t i = 0; i < byCount.size(); ++i) byCount[i] = i;
    std::sort(byCount.begin(), byCount.end(), [&](size_t x, size_t y) {
      uint32_t cx = subtrees[x].end - subtrees[x].begin, cy = subtrees[y].end - subtrees[y].begin;
      return cx != cy ? cx > cy : x < y;
    });
    std::vector<std::vector<CompactBvhNode>> parts(subtrees.size());
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t k; (k = next.fetch_add(1)) < byCount.size();) {
        const Task &t = subtrees[byCount[k]];
        std::vector<CompactBvhNode> &part = parts[byCount[k]];
        part.reserve(2 * size_t(t.end - t.begin));
        part.emplace_back();
        buildSubtree(part, refs.data(), {0, t.begin, t.end, t.depth}, p);
      }
    };
    std::thread helper(work);
    work();
    helper.join();
    // The primitives' order is final: the references go before the splice
    // below copies the nodes (its target can take their memory, 28 bytes a
    // primitive: at 10^6 spheres the copy no longer raises the peak).
    takeOrder(refs, order_);
    // Splice: the top's nodes keep their indices; subtree i's root replaces
    // its placeholder in the top, its other nodes follow the top in order.
    size_t total = top.size();
    for (const auto &part : parts) total += part.size() - 1;
    nodes_ = std::move(top);
    nodes_.reserve(total);
    for (size_t i = 0; i < parts.size(); ++i) {
      const uint32_t base = uint32_t(nodes_.size()) - 1;   // local index j >= 1 goes to base + j
      auto relocate = [&](CompactBvhNode nd) {
        if (nd.count == 0) nd.offset += base;
        return nd;
      };
      nodes_[subtrees[i].node] = relocate(parts[i][0]);
      for (size_t j = 1; j < parts[i].size(); ++j) nodes_.push_back(relocate(parts[i][j]));
      std::vector<CompactBvhNode>().swap(parts[i]);
    }
  }
  if (!refs.empty()) takeOrder(refs, order_);
}

} // namespace imagin
