// A frame's geometry built over a static part (SceneGeometry::buildFrame)
// against one build over all its objects: the same leaf ids in render order,
// the same nearest crossings, the same transmittance.
#include "AnimTestSupport.h"

#include "ir/eval/Evaluator.h"
#include "runtime/abi/ScriptContext.h"
#include "runtime/render/SceneGeometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace imagin {
namespace {

Scene evaluate(const std::string &text) {
  ir::Module m = animtest::lower(text);
  EXPECT_FALSE(m.functions.empty());
  ContextPtr ctx = createContext(ContextOptions{});
  EXPECT_TRUE(runScript(m, *ctx));
  return contextBuilder(*ctx).finish();
}

// Objects of every kind of top-level item: compact spheres, transformed and
// composite ones, CSG, an unbounded plane.
const char *kObjects = R"(
plane { [0, 0, -2], Oz }
for (i, 1, 6, 1) { sphere { [i - 3, 4, 0], 0.4 } }
sphere { [0, 1, 0], 0.5, transform { scale [1, 2, 1] } }
composite { items { box { [-2, 0, 0], 0.3, 0.3, 0.3 }, sphere { [-1, 0, 1], 0.3 } } }
difference { sphere { [2, 0, 0], 0.6 }, box { [2, -1, -1], 1, 0.8, 2 } }
cylinder { [-3, 2, -1], [-3, 2, 1], 0.2, close }
torus { [0, 2, 2], Oz, 0.6, 0.1 }
)";

struct Split {
  Scene scene;                       // every object, in render order
  ObjectList fixedObjects;  // copies of the static ones
  std::vector<bool> isFixed;
  FrameObjects frame;
  SceneGeometry fixed, moving, whole;
};

// Every object whose index is in `fixedSet` is static.
void split(Split &s, const std::vector<bool> &isFixed) {
  s.scene = evaluate(kObjects);
  ASSERT_EQ(s.scene.objects.size(), isFixed.size());
  s.isFixed = isFixed;
  for (size_t i = 0; i < isFixed.size(); ++i)
    if (isFixed[i]) s.fixedObjects.push_back(s.scene.objects[i]);
  s.fixed.buildFixed(s.fixedObjects, {});
  s.frame.fixed = &s.fixed;
  uint32_t f = 0;
  for (size_t i = 0; i < isFixed.size(); ++i) {
    FrameObjects::Item item;
    if (isFixed[i]) item.fixedIndex = f++;
    else item.moving = &s.scene.objects[i];
    s.frame.order.push_back(item);
  }
  s.moving.buildFrame(s.frame, {});
  s.whole.buildFixed(s.scene.objects, {});
}

std::vector<uint32_t> idsOf(const SceneGeometry &g, size_t object) {
  std::vector<uint32_t> ids;
  SceneGeometry::LeafRange r = g.objectLeaves(object);
  for (uint32_t k = 0; k < r.count; ++k) ids.push_back(g.ownLeaves()[r.first + k]->id);
  return ids;
}

void expectSameIds(const Split &s) {
  size_t f = 0, m = 0;
  for (size_t i = 0; i < s.isFixed.size(); ++i) {
    std::vector<uint32_t> part = s.isFixed[i] ? idsOf(s.fixed, f++) : idsOf(s.moving, m++);
    EXPECT_EQ(part, idsOf(s.whole, i)) << "object " << i;
  }
}

void expectSameCrossings(const Split &s) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int k = 0; k < 4000; ++k) {
    Ray ray{{u(rng) * 0.5, -8, u(rng) * 0.5 + 0.5}, {u(rng) * 0.5, 1, u(rng) * 0.5}};
    SceneHit a, b;
    bool fa = s.whole.nearest(ray, 1e-9, INFINITY, a);
    bool fb = s.moving.nearest(ray, 1e-9, INFINITY, b);
    ASSERT_EQ(fa, fb) << "ray " << k;
    if (!fa) continue;
    ++hits;
    EXPECT_EQ(a.t, b.t) << "ray " << k;
    EXPECT_EQ(a.leaf->id, b.leaf->id) << "ray " << k;
    Color ta = s.whole.transmittance(ray, 1e-9, a.t * 0.999);
    Color tb = s.moving.transmittance(ray, 1e-9, a.t * 0.999);
    EXPECT_TRUE(ta == tb) << "ray " << k;
  }
  EXPECT_GT(hits, 1000);
}

TEST(SplitGeometry, LeafIdsAreThoseOfOneBuild) {
  Split s;
  split(s, {true, true, false, true, true, false, true, true, true, false, false, true});
  EXPECT_EQ(s.moving.fixedPart(), &s.fixed);
  EXPECT_EQ(s.fixed.ownLeaves().size() + s.moving.ownLeaves().size(), s.whole.leaves().size());
  // leaves(): every leaf a query can meet, the fixed part's included.
  EXPECT_EQ(s.moving.leaves().size(), s.whole.leaves().size());
  EXPECT_EQ(s.moving.leaves()[s.moving.ownLeaves().size()], s.fixed.ownLeaves()[0]);
  size_t n = 0;
  for (const auto &leaf : s.moving.leaves()) n += leaf != nullptr;
  EXPECT_EQ(n, s.whole.leaves().size());
  expectSameIds(s);
  // The composite's two children are two leaves with consecutive ids.
  EXPECT_EQ(idsOf(s.whole, 8).size(), 2u);
  // A plain build (a still) keeps no ranges.
  SceneGeometry still;
  still.build(s.scene.objects, {});
  EXPECT_EQ(still.objectLeaves(0).count, 0u);
  EXPECT_EQ(still.leaves().size(), s.whole.leaves().size());
}

TEST(SplitGeometry, NearestAndTransmittanceAreThoseOfOneBuild) {
  Split s;
  split(s, {true, true, false, true, true, false, true, true, true, false, false, true});
  expectSameCrossings(s);
}

TEST(SplitGeometry, AllMovingOrAllFixed) {
  Split a;
  split(a, std::vector<bool>(12, false));
  expectSameIds(a);
  expectSameCrossings(a);
  Split b;
  split(b, std::vector<bool>(12, true));
  EXPECT_TRUE(b.moving.ownLeaves().empty());
  expectSameIds(b);
  expectSameCrossings(b);
}

TEST(SplitGeometry, IdsFollowEachFramesOrder) {
  // The same static part under two frames with a different number of moving
  // leaves before it: its ids shift with the frame.
  Split s;
  split(s, {true, true, false, true, true, false, true, true, true, false, false, true});
  uint32_t firstStatic = s.fixed.ownLeaves()[s.fixed.objectLeaves(0).first]->id;
  EXPECT_EQ(firstStatic, 0u);
  FrameObjects other = s.frame;
  std::swap(other.order[0], other.order[2]);   // moving sphere, static sphere, plane, …
  SceneGeometry g;
  g.buildFrame(other, {});
  EXPECT_EQ(s.fixed.ownLeaves()[s.fixed.objectLeaves(0).first]->id, 2u);
  EXPECT_EQ(g.ownLeaves()[g.objectLeaves(0).first]->id, 0u);
}

} // namespace
} // namespace imagin
