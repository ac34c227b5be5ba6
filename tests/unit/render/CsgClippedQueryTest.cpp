// The clipped CSG queries (GeoNode::spansIn, crossingsIn, the nearest
// crossing built on them) against a reference that computes what the tracer
// computed before they existed: every operand's full interval list from
// Shape::intervals(), combined with combineSpans() bottom up. On random rays
// through random CSG trees the clipped lists must give exactly the same
// boundaries (t, leaf, face, flip: bit for bit) inside the query's range,
// which is what keeps the pictures identical.
#include "SceneFixtures.h"

#include "runtime/render/SceneGeometry.h"
#include "runtime/render/SpanAlgebra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

using namespace imagin;
using namespace imagin::testing;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The old recursion over the object tree, walking the leaves in build order
// (first operand before second, children in order: SceneGeometry's order).
struct Reference {
  const std::vector<Leaf *> &leaves;
  size_t next = 0;

  SpanList spans(const Object &o, const Ray &ray) {
    SpanList out;
    switch (o.kind) {
    case Object::Kind::Composite: {
      SpanList acc, merged;
      for (const Object &c : o.children) {
        SpanList child = spans(c, ray);
        combineSpans(acc, child, SpanOp::Union, merged);
        acc = merged;
      }
      return acc;
    }
    case Object::Kind::Merge:
    case Object::Kind::Intersection:
    case Object::Kind::Difference:
    case Object::Kind::Extraction: {
      // Both operands are always walked here so that the leaf count stays in step.
      SpanList a = spans(o.children[0], ray), b = spans(o.children[1], ray);
      SpanOp op = o.kind == Object::Kind::Merge          ? SpanOp::Union
                  : o.kind == Object::Kind::Intersection ? SpanOp::Intersection
                                                         : SpanOp::Difference;
      combineSpans(a, b, op, out);
      return out;
    }
    default: {
      const Leaf &leaf = *leaves[next++];
      IntervalList iv;
      LeafShape(leaf)->intervals(leaf.toObject(ray), iv);
      for (const Interval &i : iv) out.push_back({{i.enter.t, &leaf, i.enter, false}, {i.leave.t, &leaf, i.leave, false}});
      return out;
    }
    }
  }
};

// A boundary with what decides the picture.
struct Boundary {
  double t;
  const Leaf *leaf;
  uint32_t part, face;
  bool flip, entering;
  bool operator==(const Boundary &o) const {
    // Bit for bit: the same double, not merely a close one.
    return std::memcmp(&t, &o.t, sizeof t) == 0 && leaf == o.leaf && part == o.part && face == o.face &&
           flip == o.flip && entering == o.entering;
  }
};

std::vector<Boundary> boundariesIn(const Span *spans, size_t n, double lo, double hi) {
  std::vector<Boundary> out;
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 2; ++k) {
      const SceneHit &h = k == 0 ? spans[i].enter : spans[i].leave;
      if (h.t >= lo && h.t <= hi) out.push_back({h.t, h.leaf, h.hit.part, h.hit.face, h.flip, k == 0});
    }
  }
  return out;
}

class RandomTrees {
public:
  explicit RandomTrees(uint64_t seed) : rng_(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  Vec3 point(double r) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }

  Object leaf() {
    // Coordinates on a coarse grid now and then, so faces and roots coincide.
    auto snap = [&](double v) { return pick(3) == 0 ? std::round(v * 4) / 4 : v; };
    Vec3 c{snap(uniform(-1, 1)), snap(uniform(-1, 1)), snap(uniform(-1, 1))};
    Object o;
    switch (pick(6)) {
    case 0: o = sphere(c, snap(uniform(0.3, 1.2)) + 0.25); break;
    case 1: o = box(c - Vec3{0.5, 0.5, 0.5}, snap(uniform(0.3, 1.5)) + 0.25, snap(uniform(0.3, 1.5)) + 0.25, uniform(0.3, 1.5)); break;
    case 2: o = cylinder(c, c + point(1) + Vec3{0, 0, 0.5}, uniform(0.2, 0.8)); break;
    case 3: {
      o = cylinder(c, c + point(1) + Vec3{0.5, 0, 0}, uniform(0.2, 0.8));
      o.kind = Object::Kind::Cone;
      o.scalars = {uniform(0, 0.8), pick(4) == 0 ? 0.0 : uniform(0.1, 0.8)};
      break;
    }
    case 4: {   // not convex: the interval-list path
      o.kind = Object::Kind::Torus;
      o.points = {c, point(1) + Vec3{0, 0, 0.3}};
      o.scalars = {uniform(0.5, 1), uniform(0.1, 0.4)};
      break;
    }
    default: o = plane(c, point(1) + Vec3{0, 0.2, 0}); break;   // a half-space
    }
    if (pick(2) == 0)
      o.worldFromObject = Transform::euler({uniform(-90, 90), uniform(-90, 90), uniform(-90, 90)})
                              .then(Transform::scale({uniform(0.5, 2), uniform(0.5, 2), uniform(0.5, 2)}))
                              .then(Transform::translate(point(0.5)));
    return o;
  }

  Object tree(int depth) {
    if (depth == 0 || pick(4) == 0) return leaf();
    if (pick(6) == 0) {
      std::vector<Object> items;
      for (int i = 0, n = 2 + pick(2); i < n; ++i) items.push_back(tree(depth - 1));
      return composite(std::move(items));
    }
    static const Object::Kind kinds[] = {Object::Kind::Merge, Object::Kind::Intersection, Object::Kind::Difference,
                                         Object::Kind::Extraction};
    return csg(kinds[pick(4)], tree(depth - 1), tree(depth - 1));
  }

  Ray ray() {
    Vec3 target = point(1.5);
    Vec3 d = normalize(point(1));
    if (pick(6) == 0) d = Vec3{0, 0, pick(2) ? 1.0 : -1.0};   // along an axis: parallel faces
    double along = uniform(-6, 6);
    return {target - d * along, d * uniform(0.5, 2)};   // directions of any length
  }

  // A query range: often the whole line or a ray from 0, sometimes a segment.
  void range(double &lo, double &hi) {
    switch (pick(4)) {
    case 0: lo = -kInf; hi = kInf; break;
    case 1: lo = 0; hi = kInf; break;
    case 2: lo = 0; hi = uniform(0, 8); break;
    default: lo = uniform(-6, 6); hi = lo + uniform(0, 4); break;
    }
  }

private:
  std::mt19937_64 rng_;
};

struct Checked {
  int trees = 0, rays = 0, hits = 0, clippedAway = 0;
};

void checkTree(const Object &tree, RandomTrees &r, Checked &checked) {
  const std::vector<Object> objects{tree};   // the leaves refer to them: they must outlive g
  SceneGeometry g;
  g.build(objects, {});
  if (g.topLevelCount() != 1) return;   // an intersection of disjoint operands: nothing built
  const GeoNode &node = g.topLevelNode(0);
  ++checked.trees;
  SpanStack stack;
  for (int k = 0; k < 60; ++k) {
    Ray ray = r.ray();
    double lo, hi;
    r.range(lo, hi);
    Reference ref{g.ownLeaves()};
    SpanList full = ref.spans(objects[0], ray);
    ASSERT_EQ(ref.next, g.ownLeaves().size());

    // The whole line: the full list itself.
    SpanList whole;
    node.spans(ray, whole);
    ASSERT_EQ(boundariesIn(whole.data(), whole.size(), -kInf, kInf), boundariesIn(full.data(), full.size(), -kInf, kInf))
        << "tree " << checked.trees << " ray " << k << " leaves " << g.ownLeaves().size() << " kind " << int(tree.kind);

    // Clipped: the same boundaries in [lo, hi], every kept interval touching it,
    // and what was below the stack's top left alone.
    Span marker{};
    marker.enter.t = 12345;
    stack.truncate(0);
    stack.push(marker);
    node.spansIn(ray, lo, hi, stack);
    ASSERT_EQ(stack[0].enter.t, 12345);
    const Span *clipped = stack.data() + 1;
    size_t n = stack.size() - 1;
    for (size_t i = 0; i < n; ++i) ASSERT_TRUE(spanTouches(clipped[i], lo, hi));
    ASSERT_EQ(boundariesIn(clipped, n, lo, hi), boundariesIn(full.data(), full.size(), lo, hi))
        << "tree " << checked.trees << " ray " << k << " range " << lo << " " << hi;
    checked.clippedAway += int(full.size() - n);

    // The nearest crossing in (lo, hi): the first of the full list's there.
    const SceneHit *expected = nullptr;
    for (const Span &s : full) {
      for (const SceneHit *h : {&s.enter, &s.leave})
        if (!expected && h->leaf && h->t > lo && h->t < hi) expected = h;
    }
    SceneHit got;
    bool found = node.intersect(ray, lo, hi, got);
    ASSERT_EQ(found, expected != nullptr);
    if (found) {
      ++checked.hits;
      EXPECT_EQ(std::memcmp(&got.t, &expected->t, sizeof got.t), 0);
      EXPECT_EQ(got.leaf, expected->leaf);
      EXPECT_EQ(got.hit.face, expected->hit.face);
      EXPECT_EQ(got.flip, expected->flip);
    }

    // Crossings in range: those of the full list there, in order.
    CrossingList crossings;
    node.crossingsIn(ray, lo, hi, crossings);
    std::vector<double> inRange, expectedIn;
    for (const SceneHit &h : crossings)
      if (h.t >= lo && h.t <= hi) inRange.push_back(h.t);
    for (const Boundary &b : boundariesIn(full.data(), full.size(), lo, hi))
      if (b.leaf) expectedIn.push_back(b.t);
    ASSERT_EQ(inRange, expectedIn);
    ++checked.rays;
  }
}

} // namespace

TEST(CsgClippedQuery, RandomTreesGiveTheFullListsBoundariesInRange) {
  RandomTrees r(20240607);
  Checked checked;
  for (int i = 0; i < 400; ++i) {
    Object tree = r.tree(3);
    if (tree.kind != Object::Kind::Merge && tree.kind != Object::Kind::Intersection &&
        tree.kind != Object::Kind::Difference && tree.kind != Object::Kind::Extraction)
      continue;   // a bare leaf or composite at the top level is not one node
    checkTree(tree, r, checked);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // The draws must exercise what they claim to: trees built, crossings found,
  // and clipping that actually dropped intervals.
  std::printf("%d trees, %d rays, %d crossings found, %d intervals clipped away\n", checked.trees, checked.rays,
              checked.hits, checked.clippedAway);
  EXPECT_GT(checked.trees, 150);
  EXPECT_GT(checked.hits, 1500);
  EXPECT_GT(checked.clippedAway, 300);
}

TEST(CsgClippedQuery, OperandOutsideTheSegmentIsNotNeeded) {
  // box - sphere, queried on a segment that ends before the sphere: the
  // box's entry is found, and the segment's spans are only the box's.
  Object d = csg(Object::Kind::Difference, box({0, 0, 0}, 4, 1, 1), sphere({3.5, 0.5, 0.5}, 0.4));
  const std::vector<Object> objects{d};
  SceneGeometry g;
  g.build(objects, {});
  ASSERT_EQ(g.topLevelCount(), 1u);
  const GeoNode &node = g.topLevelNode(0);
  Ray ray{{-1, 0.5, 0.5}, {1, 0, 0}};
  SpanStack stack;
  node.spansIn(ray, 0, 2, stack);
  ASSERT_EQ(stack.size(), 1u);
  EXPECT_DOUBLE_EQ(stack[0].enter.t, 1);
  EXPECT_DOUBLE_EQ(stack[0].leave.t, 5);   // the box's own leave: the hole lies beyond the segment
  SceneHit h;
  ASSERT_TRUE(node.intersect(ray, 0, 2, h));
  EXPECT_DOUBLE_EQ(h.t, 1);
  // On the whole line the hole splits the box.
  SpanList whole;
  node.spans(ray, whole);
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_DOUBLE_EQ(whole[0].leave.t, 4.1);
  EXPECT_TRUE(whole[0].leave.flip);
}

TEST(SpanStack, GrowsKeepingItsSpans) {
  SpanStack s;
  for (int i = 0; i < 1000; ++i) {
    Span sp{};
    sp.enter.t = i;
    sp.leave.t = i + 0.5;
    s.push(sp);
  }
  ASSERT_EQ(s.size(), 1000u);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(s[i].enter.t, i);
  s.truncate(10);
  EXPECT_EQ(s.size(), 10u);
  s.truncate(20);   // never grows
  EXPECT_EQ(s.size(), 10u);
  // After reserve(n), n pushes keep earlier addresses valid.
  s.reserve(500);
  const Span *first = s.data();
  for (int i = 0; i < 500; ++i) s.push(s[0]);
  EXPECT_EQ(s.data(), first);
}

// combineOnStack is combineSpans on a stack: the same result on the whole
// line, and the same boundaries in range when clipped.
TEST(SpanStack, CombineOnStackMatchesCombineSpans) {
  std::mt19937_64 rng(7);
  auto randomList = [&](int tag) {
    SpanList l;
    // Integer ends from a small range: many coincident boundaries.
    double t = std::uniform_int_distribution<int>(-6, 0)(rng);
    int n = std::uniform_int_distribution<int>(0, 4)(rng);
    for (int i = 0; i < n; ++i) {
      Span s{};
      s.enter.t = t;
      s.enter.hit.face = uint32_t(tag * 100 + 2 * i);
      t += std::uniform_int_distribution<int>(1, 3)(rng);
      s.leave.t = t;
      s.leave.hit.face = uint32_t(tag * 100 + 2 * i + 1);
      t += std::uniform_int_distribution<int>(0, 2)(rng);   // 0: touching intervals
      l.push_back(s);
    }
    return l;
  };
  int nonEmpty = 0;
  for (int k = 0; k < 3000; ++k) {
    SpanList a = randomList(1), b = randomList(2);
    SpanOp op = SpanOp(k % 3);
    SpanList expected;
    combineSpans(a, b, op, expected);
    double lo = k % 2 ? -kInf : std::uniform_int_distribution<int>(-6, 6)(rng);
    double hi = k % 2 ? kInf : lo + std::uniform_int_distribution<int>(0, 5)(rng);
    SpanStack s;
    Span below{};
    below.enter.t = 99;
    s.push(below);
    for (const Span &x : a)
      if (spanTouches(x, lo, hi)) s.push(x);
    size_t bBegin = s.size();
    for (const Span &x : b)
      if (spanTouches(x, lo, hi)) s.push(x);
    combineOnStack(s, 1, bBegin, op, lo, hi);
    ASSERT_EQ(s[0].enter.t, 99);
    auto got = boundariesIn(s.data() + 1, s.size() - 1, lo, hi);
    ASSERT_EQ(got, boundariesIn(expected.data(), expected.size(), lo, hi)) << k;
    if (std::isinf(lo)) {
      ASSERT_EQ(s.size() - 1, expected.size()) << k;
    }
    nonEmpty += !got.empty();
  }
  EXPECT_GT(nonEmpty, 1000);
}
