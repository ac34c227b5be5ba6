// The 4-wide BVH: the collapse keeps every primitive exactly once under boxes
// that contain it, and the float slab test never rejects a box that the
// double-precision test accepts (rays on faces, along axes, grazing edges and
// corners, far origins, coordinates near and beyond the float range).
#include "runtime/accel/SphereSetAvx2.h"
#include "runtime/accel/WideBvhTraversal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace imagin;

namespace {

std::vector<Bounds3> randomBoxes(int n, uint64_t seed, double extent, double size) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-extent, extent), s(size * 0.1, size);
  std::vector<Bounds3> out;
  for (int i = 0; i < n; ++i) {
    Vec3 c{u(rng), u(rng), u(rng)}, h{s(rng), s(rng), s(rng)};
    out.push_back({c - h, c + h});
  }
  return out;
}

template <int W = 4> WideTree<W> collapsed(const std::vector<Bounds3> &boxes, CompactBvh &binary) {
  binary.build(uint32_t(boxes.size()), [&](uint32_t i) { return boxes[i]; });
  WideTree<W> w;
  w.collapse(binary);
  return w;
}

template <int W> bool containsBox(const WideNode<W> &n, int k, const float b[6]) {
  for (int a = 0; a < 3; ++a)
    if (!(n.box[a][k] <= b[a] && n.box[a + 3][k] >= b[a + 3])) return false;
  return true;
}

// The exact slab test of a float box in double (what the float test must never
// be stricter than), without any widening.
bool exactHit(const float b[6], const Ray &ray, double tMin, double tMax) {
  double t0 = tMin, t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    double o = ray.origin[a], d = ray.dir[a];
    if (d == 0) {
      if (o < b[a] || o > b[a + 3]) return false;
      continue;
    }
    double tn = (double(b[a]) - o) / d, tf = (double(b[a + 3]) - o) / d;
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, tn);
    t1 = std::min(t1, tf);
  }
  return t0 <= t1;
}

// A node whose child `lane` is `b` (the others empty), for testing the box test alone.
template <int W = 4> WideNode<W> singleBoxNode(const float b[6], int lane = 0) {
  WideNode<W> n{};
  for (int k = 0; k < W; ++k) {
    for (int a = 0; a < 3; ++a) {
      n.box[a][k] = k == lane ? b[a] : INFINITY;
      n.box[a + 3][k] = k == lane ? b[a + 3] : -INFINITY;
    }
    n.child[k] = k == lane ? 0 : WideNode<W>::kEmpty;
  }
  return n;
}

} // namespace

template <int W> void checkCollapse() {
  std::vector<Bounds3> boxes = randomBoxes(5000, 1, 100, 2);
  CompactBvh binary;
  WideTree<W> w = collapsed<W>(boxes, binary);
  ASSERT_FALSE(w.empty());
  std::vector<int> seen(boxes.size(), 0);
  const std::vector<uint32_t> &order = binary.order();
  std::vector<uint32_t> stack{0};
  size_t children = 0;
  while (!stack.empty()) {
    const WideNode<W> &n = w.nodes()[stack.back()];
    stack.pop_back();
    for (int k = 0; k < W; ++k) {
      if (n.isEmpty(k)) continue;
      ++children;
      if (n.isLeaf(k)) {
        for (uint32_t s = n.child[k]; s < n.child[k] + n.count[k]; ++s) {
          ASSERT_LT(s, order.size());
          ++seen[order[s]];
          float b[6];
          storeBoxOutward(boxes[order[s]], b);
          EXPECT_TRUE(containsBox(n, k, b));
        }
      } else {
        ASSERT_LT(n.child[k], w.nodes().size());
        // The child node's own children lie inside this slot's box.
        const WideNode<W> &c = w.nodes()[n.child[k]];
        for (int j = 0; j < W; ++j) {
          if (c.isEmpty(j)) continue;
          float b[6] = {c.box[0][j], c.box[1][j], c.box[2][j], c.box[3][j], c.box[4][j], c.box[5][j]};
          EXPECT_TRUE(containsBox(n, k, b));
        }
        stack.push_back(n.child[k]);
      }
    }
  }
  for (size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << i;
  // Most slots are used: a W-wide tree of n leaves has about n/(W-1) nodes
  // (fewer full ones at width 8, where more nodes sit just above small leaves).
  EXPECT_GT(double(children) / (double(W) * w.nodes().size()), W == 4 ? 0.7 : 0.6);
  EXPECT_LE(w.depth(), CompactBvh::kMaxDepth);
  EXPECT_LT(w.depth(), W == 4 ? 16 : 10);   // 5000 boxes: balanced, about log_W(5000 / 2) + a few
}

TEST(WideBvh, CollapseKeepsEveryPrimitiveOnceUnderContainingBoxes) { checkCollapse<4>(); }
TEST(WideBvh, EightWideCollapseKeepsEveryPrimitiveOnceUnderContainingBoxes) { checkCollapse<8>(); }



TEST(WideBvh, SinglePrimitiveIsARootLeaf) {
  CompactBvh binary;
  WideBvh w = collapsed({Bounds3{{1, 2, 3}, {4, 5, 6}}}, binary);
  ASSERT_EQ(w.nodes().size(), 1u);
  const WideBvhNode &n = w.nodes()[0];
  EXPECT_TRUE(n.isLeaf(0));
  EXPECT_EQ(n.count[0], 1);
  for (int k = 1; k < 4; ++k) EXPECT_TRUE(n.isEmpty(k));
  EXPECT_EQ(w.extentMagnitude(2), 6);
}

TEST(WideBvh, DirectedRoundingNeverCrossesTheValue) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> ex(-160, 140);
  for (int i = 0; i < 200000; ++i) {
    double x = std::ldexp(mant(rng), ex(rng));
    float lo = floatDown(x), hi = floatUp(x);
    ASSERT_LE(double(lo), x) << x;
    ASSERT_GE(double(hi), x) << x;
    // Tight: the next float beyond is on the other side of x.
    ASSERT_GT(double(std::nextafter(lo, INFINITY)), x == double(lo) ? x - 1 : x - 0.0) << x;
    ASSERT_TRUE(double(lo) == x || double(std::nextafter(lo, INFINITY)) > x) << x;
    ASSERT_TRUE(double(hi) == x || double(std::nextafter(hi, -INFINITY)) < x) << x;
  }
  EXPECT_EQ(floatUp(1e39), INFINITY);
  EXPECT_EQ(floatDown(1e39), std::numeric_limits<float>::max());
  EXPECT_EQ(floatDown(-1e39), -INFINITY);
  EXPECT_LT(floatDown(-1e-300), 0.0f);
  EXPECT_GT(floatUp(1e-300), 0.0f);
  EXPECT_EQ(floatDown(0.0), 0.0f);
}

// The heart of the float traversal: for boxes and rays chosen to sit on the
// edge (origins on faces and edges, directions along axes or through corners),
// every box the exact test accepts is accepted by the float test.
TEST(WideBvh, FloatSlabTestIsConservative) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), pick(0, 1);
  const double scales[] = {1e-3, 1, 1e3, 1e6, 1e30};
  uint64_t accepted = 0, checked = 0, avx2Checked = 0;
  for (double scale : scales) {
    // The tree's magnitude is what the margin grows with: a box of the tree at
    // the scale, tested through a tree whose bounds are those of the box.
    for (int i = 0; i < 40000; ++i) {
      Vec3 c{u(rng) * scale, u(rng) * scale, u(rng) * scale};
      Vec3 h{(0.01 + pick(rng)) * scale * 0.1, (0.01 + pick(rng)) * scale * 0.1, (0.01 + pick(rng)) * scale * 0.1};
      Bounds3 box{c - h, c + h};
      CompactBvh binary;
      WideBvh w = collapsed({box}, binary);
      float b[6];
      for (int r = 0; r < 6; ++r) b[r] = w.nodes()[0].box[r][0];
      Vec3 corner{b[0], b[1], b[2]}, far{b[3], b[4], b[5]};
      Ray ray;
      switch (i % 5) {
      case 0: {   // from a face of the box, any direction
        ray.origin = {c.x + u(rng) * h.x, c.y + u(rng) * h.y, b[2]};
        ray.dir = {u(rng), u(rng), u(rng)};
        break;
      }
      case 1: {   // along an axis, origin on the box's plane extended
        ray.origin = {b[3], c.y + u(rng) * h.y * 1.5, c.z + u(rng) * h.z * 1.5};
        ray.origin.x -= scale * 3;
        ray.dir = {1, 0, 0};
        if (i % 2) ray.origin.y = b[4];   // exactly on the far face's plane
        break;
      }
      case 2: {   // through a corner from far away
        ray.origin = corner + Vec3{u(rng), u(rng), u(rng)} * (scale * 50);
        Vec3 target = pick(rng) < 0.5 ? corner : far;
        ray.dir = target - ray.origin;
        break;
      }
      case 3: {   // grazing an edge: a line through two points of two faces' boundary
        Vec3 p{b[0], b[1], c.z + u(rng) * h.z}, q{b[0], b[4], c.z + u(rng) * h.z};
        ray.origin = p - (q - p) * (1 + pick(rng) * 10);
        ray.dir = q - p;
        break;
      }
      default: {  // a random ray near the box
        ray.origin = c + Vec3{u(rng), u(rng), u(rng)} * (scale * 2);
        ray.dir = (c + Vec3{u(rng) * h.x, u(rng) * h.y, u(rng) * h.z} * 1.2) - ray.origin;
        if (pick(rng) < 0.3) ray.dir.y = 0;
        break;
      }
      }
      for (double tMin : {0.0, double(-INFINITY)}) {
        bool exact = exactHit(b, ray, tMin, INFINITY);
        WideRay wr(ray, w);
        WideBvhNode node = singleBoxNode(b);
        float tEnter[4];
        int fmask = wr.floatSafe ? wide::FloatBoxTest(wr)(node, floatDown(tMin), INFINITY, tMin, INFINITY, tEnter)
                                 : wide::DoubleBoxTest(wr)(node, 0, 0, tMin, INFINITY, tEnter);
        ++checked;
        if (exact) {
          ++accepted;
          ASSERT_TRUE(fmask & 1) << "scale " << scale << " case " << i % 5;
        }
        // Empty children are never entered (the traversal also skips them).
        EXPECT_EQ(fmask & 0xe, 0);
        // The AVX2 test of an 8-wide node, the box in any lane.
        if (wr.floatSafe && avx2::available()) {
          const int lane = i % 8;
          WideBvhNode8 node8 = singleBoxNode<8>(b, lane);
          float tEnter8[8];
          int mask8 = avx2::boxMask(node8, wr, floatDown(tMin), INFINITY, tEnter8);
          if (exact) {
            ASSERT_TRUE(mask8 & (1 << lane)) << "avx2: scale " << scale << " case " << i % 5;
            ++avx2Checked;
          }
          EXPECT_EQ(mask8 & ~(1 << lane), 0);
          // Both tests see the same entry (the same float arithmetic).
          if (fmask & 1) {
            EXPECT_EQ(mask8 & (1 << lane), 1 << lane);
            EXPECT_EQ(tEnter8[lane], tEnter[0]);
          }
        }
      }
    }
  }
  EXPECT_GT(accepted, checked / 4);   // the cases do reach the boxes
  if (avx2::available()) {
    EXPECT_GT(avx2Checked, accepted / 2);
  }
}

TEST(WideBvh, RaysBeyondTheFloatRangeTakeTheDoubleTest) {
  CompactBvh binary;
  WideBvh w = collapsed({Bounds3{{0, 0, 0}, {1, 1, 1}}}, binary);
  EXPECT_TRUE(WideRay(Ray{{0.5, 0.5, -5}, {0, 0, 1}}, w).floatSafe);
  EXPECT_FALSE(WideRay(Ray{{0.5, 0.5, -1e39}, {0, 0, 1}}, w).floatSafe);
  EXPECT_FALSE(WideRay(Ray{{0.5, 0.5, -5}, {1e-40, 0, 1}}, w).floatSafe);   // 1/d beyond floats
  EXPECT_FALSE(WideRay(Ray{{0.5, 0.5, -5}, {0, NAN, 1}}, w).floatSafe);
}

// Large builds split the top on one thread and build the subtrees below it on
// two: the same tree as the sequential build (the same leaf order, and the
// same wide tree, whose numbering follows the tree's shape alone).
TEST(WideBvh, TwoThreadBuildMakesTheSequentialTree) {
  std::vector<Bounds3> boxes = randomBoxes(150000, 23, 300, 1.5);
  auto boxOf = [&](uint32_t i) { return boxes[i]; };
  CompactBvh seq, par;
  seq.build(uint32_t(boxes.size()), boxOf, 8, 3.0f, false);
  par.build(uint32_t(boxes.size()), boxOf, 8, 3.0f, true);
  ASSERT_EQ(seq.nodes().size(), par.nodes().size());
  ASSERT_EQ(seq.order(), par.order());
  WideBvh8 ws, wp;
  ws.collapse(seq);
  wp.collapse(par);
  ASSERT_EQ(ws.nodes().size(), wp.nodes().size());
  EXPECT_EQ(ws.depth(), wp.depth());
  for (size_t i = 0; i < ws.nodes().size(); ++i) {
    const WideBvhNode8 &a = ws.nodes()[i], &b = wp.nodes()[i];
    for (int k = 0; k < 8; ++k) {
      ASSERT_EQ(a.child[k], b.child[k]) << i;
      ASSERT_EQ(a.count[k], b.count[k]) << i;
      for (int r = 0; r < 6; ++r) ASSERT_EQ(a.box[r][k], b.box[r][k]) << i;
    }
  }
}
