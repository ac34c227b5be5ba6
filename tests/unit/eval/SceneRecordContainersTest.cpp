// The containers that keep scene records small: InlineVector (elements in the
// record up to N, then on the heap) and OutOfLine (a rarely used part shared
// by copies, copied on the first change).
#include "TestSupport.h"
#include "runtime/math/Vec3.h"
#include "runtime/scene/HeapVector.h"
#include "runtime/scene/InlineVector.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/SceneBuilder.h"
#include "runtime/scene/SceneSerialize.h"
#include "runtime/scene/SharedValue.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace imagin;
using imagin::test::Captured;

TEST(InlineVector, HoldsUpToNInsideAndMoreOnTheHeap) {
  InlineVector<double, 2> v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.capacity(), 2u);
  v.push_back(1);
  v.push_back(2);
  const double *inside = v.data();
  EXPECT_EQ(v.capacity(), 2u);
  v.push_back(3);   // the third goes to the heap, the first two with it
  EXPECT_GT(v.capacity(), 2u);
  EXPECT_NE(v.data(), inside);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[1], 2);
  EXPECT_EQ(v[2], 3);
  for (int i = 4; i <= 100; ++i) v.push_back(i);
  ASSERT_EQ(v.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(v[i], i + 1);
  EXPECT_EQ(v.back(), 100);
  EXPECT_THROW(v.at(100), std::out_of_range);
}

TEST(InlineVector, CopiesMovesAndComparesByValue) {
  InlineVector<Vec3, 1> one{{1, 2, 3}};
  InlineVector<Vec3, 1> three{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  InlineVector<Vec3, 1> copy = three;
  EXPECT_EQ(copy, three);
  EXPECT_NE(copy.data(), three.data());   // its own heap block
  copy[0] = {9, 9, 9};
  EXPECT_EQ(three[0], Vec3(1, 0, 0));
  EXPECT_NE(copy, three);

  InlineVector<Vec3, 1> moved = std::move(three);
  ASSERT_EQ(moved.size(), 3u);
  EXPECT_EQ(moved[2], Vec3(0, 0, 1));
  EXPECT_TRUE(three.empty());   // NOLINT(bugprone-use-after-move): a move leaves it empty
  three = one;                  // and usable
  EXPECT_EQ(three, one);

  InlineVector<Vec3, 1> movedInline = std::move(one);
  ASSERT_EQ(movedInline.size(), 1u);
  EXPECT_EQ(movedInline[0], Vec3(1, 2, 3));

  moved = {{5, 5, 5}};   // back to one element: it fits its heap block
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0], Vec3(5, 5, 5));
  moved = moved;   // self-assignment keeps it
  EXPECT_EQ(moved[0], Vec3(5, 5, 5));
}

TEST(InlineVector, PushBackOfItsOwnElementWhileGrowing) {
  InlineVector<double, 1> v{7};
  v.push_back(v[0]);   // the element is read before the inline storage becomes a heap pointer
  v.push_back(v[1]);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[1], 7);
  EXPECT_EQ(v[2], 7);
  v.resize(5, -1);
  EXPECT_EQ(v[4], -1);
  v.assign(v.begin() + 1, v.begin() + 3);   // from its own elements
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[1], 7);
}

TEST(InlineVector, ASphereCarriesItsCentreAndRadiusInItsRecord) {
  // The reason the container exists: no heap block for a sphere's geometry,
  // and 8 bytes of bookkeeping besides the inline elements.
  EXPECT_EQ(sizeof(InlineVector<Vec3, 1>), sizeof(Vec3) + 8);
  EXPECT_EQ(sizeof(InlineVector<double, 2>), 2 * sizeof(double) + 8);
  Object o;
  o.points = {{1, 2, 3}};
  o.scalars = {0.5};
  EXPECT_EQ(static_cast<const void *>(o.points.data()), static_cast<const void *>(&o.points));
  EXPECT_EQ(static_cast<const void *>(o.scalars.data()), static_cast<const void *>(&o.scalars));
}

// Elements with lifetimes of their own (a texture layer holds counted
// pointers): every one made is destroyed once, inline or on the heap.
struct Tracked {
  static int live;
  std::string name;
  explicit Tracked(std::string n = "") : name(std::move(n)) { ++live; }
  Tracked(const Tracked &o) : name(o.name) { ++live; }
  Tracked(Tracked &&o) noexcept : name(std::move(o.name)) { ++live; }
  Tracked &operator=(const Tracked &) = default;
  Tracked &operator=(Tracked &&) noexcept = default;
  ~Tracked() { --live; }
  bool operator==(const Tracked &o) const { return name == o.name; }
};
int Tracked::live = 0;

TEST(InlineVector, ElementsWithLifetimesAreMadeAndDestroyedOnce) {
  {
    InlineVector<Tracked, 1> v;
    v.emplace_back("a");
    EXPECT_EQ(Tracked::live, 1);
    for (int i = 0; i < 20; ++i) v.emplace_back(std::string(40, char('b' + i)));   // long: on the heap
    EXPECT_EQ(Tracked::live, 21);
    v.push_back(v[3]);   // a copy of its own element while it may grow
    EXPECT_EQ(v.back().name, std::string(40, 'd'));
    InlineVector<Tracked, 1> copy = v;
    EXPECT_EQ(copy, v);
    EXPECT_EQ(Tracked::live, 44);
    InlineVector<Tracked, 1> moved = std::move(copy);   // the heap block changes hands
    EXPECT_EQ(Tracked::live, 44);
    moved.resize(2);
    EXPECT_EQ(Tracked::live, 24);
    EXPECT_EQ(moved[0].name, "a");
    InlineVector<Tracked, 1> one;
    one.emplace_back("x");
    InlineVector<Tracked, 1> other = std::move(one);   // inline: moved element by element
    EXPECT_TRUE(one.empty());   // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(other[0].name, "x");
    EXPECT_EQ(Tracked::live, 25);
    other = v;   // inline to heap
    EXPECT_EQ(other.size(), v.size());
    v = {Tracked("only")};   // heap to one
    EXPECT_EQ(v.size(), 1u);
    EXPECT_EQ(v[0].name, "only");
    v.clear();
    EXPECT_TRUE(v.empty());
  }
  EXPECT_EQ(Tracked::live, 0);
}

TEST(CountedPtr, CountsItsHoldersAndFreesWithTheLast) {
  EXPECT_EQ(sizeof(CountedPtr<Transform>), sizeof(void *));
  CountedPtr<std::string> a = CountedPtr<std::string>::make("abc");
  EXPECT_EQ(a.use_count(), 1u);
  {
    CountedPtr<std::string> b = a;
    EXPECT_EQ(a.use_count(), 2u);
    EXPECT_EQ(b, a);
    EXPECT_EQ(*b, "abc");
    CountedPtr<std::string> c = std::move(b);
    EXPECT_EQ(b, nullptr);   // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(a.use_count(), 2u);
  }
  EXPECT_EQ(a.use_count(), 1u);
  a.reset();
  EXPECT_EQ(a, nullptr);
  EXPECT_EQ(a.use_count(), 0u);
}

TEST(OutOfLine, DefaultIsNullAndCopiesShareUntilOneEdits) {
  Object a;
  EXPECT_TRUE(a.sweep.empty());
  EXPECT_EQ(a.sweep->conicFactor, 1);   // reading the default stores nothing
  EXPECT_TRUE(a.sweep.empty());
  a.sweep.edit().text = "abc";
  EXPECT_FALSE(a.sweep.empty());

  Object b = a;   // shares a's sweep
  EXPECT_EQ(&b.sweep.get(), &a.sweep.get());
  b.sweep.edit().text = "xyz";   // copied first
  EXPECT_NE(&b.sweep.get(), &a.sweep.get());
  EXPECT_EQ(a.sweep->text, "abc");
  EXPECT_EQ(b.sweep->text, "xyz");

  const Sweep *own = &b.sweep.get();
  b.sweep.edit().spacing = 2;   // held alone now: changed in place
  EXPECT_EQ(&b.sweep.get(), own);
  EXPECT_EQ(b.sweep->text, "xyz");
}

// HeapVector: 8 bytes and no block while empty; copies are deep; clearing or
// emptying gives the block back; an empty one reads as a shared empty vector.
TEST(HeapVector, EmptyCostsAPointerAndCopiesAreDeep) {
  static_assert(sizeof(HeapVector<Object>) == 8, "one pointer");
  HeapVector<int> v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.begin(), nullptr);
  EXPECT_EQ(v.begin(), v.end());
  EXPECT_TRUE(v.get().empty());
  EXPECT_EQ(&v.get(), &HeapVector<int>().get());   // the shared empty vector
  v.push_back(1);
  v.emplace_back(2);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], 2);
  HeapVector<int> copy = v;
  copy[0] = 7;
  EXPECT_EQ(v[0], 1);   // deep
  EXPECT_FALSE(copy == v);
  copy[0] = 1;
  EXPECT_TRUE(copy == v);
  const std::vector<int> &asVector = v;   // readers taking a vector
  EXPECT_EQ(asVector, (std::vector<int>{1, 2}));
  v = {};
  EXPECT_EQ(v.begin(), nullptr);
  v = std::vector<int>{};
  EXPECT_EQ(v.begin(), nullptr);
  copy.clear();
  EXPECT_EQ(copy.begin(), nullptr);
  HeapVector<int> emptied = {3};
  emptied.reserve(0);
  EXPECT_EQ(emptied.size(), 1u);
  HeapVector<int> moved = std::move(emptied);
  EXPECT_EQ(moved.back(), 3);
  HeapVector<int> none;
  none.reserve(0);
  none.shrink_to_fit();
  EXPECT_EQ(none.begin(), nullptr);
}

// What a loop's sphere costs in the scene, built as a script builds it (a
// texture_solid of its own colour and a material that repeats): its record,
// with its centre, radius and solid layer inside, and nothing on the heap.
// 176 bytes today (208 while children and bumps were std::vectors; 648 before
// the records were packed). The bound leaves room for the allocator, not for
// a heap block of 32 bytes or more.
TEST(SceneRecords, ALoopsSphereCostsItsRecordAndOneSolidLayer) {
  const int n = 20000;
  size_t before = mallinfo2().uordblks + mallinfo2().hblkhd;
  Scene s;
  {
    Captured cap;
    SceneBuilder b{cap.sink()};
    for (int i = 0; i < n; ++i) {
      b.begin(NodeKind::Sphere, Field::None, 1);
      b.vec(Field::Center, i * 0.4, std::sin(i), 0, 1);
      b.num(Field::Radius, 0.1, 1);
      b.begin(NodeKind::TextureSolid, Field::TextureField, 1);
      b.color(Field::Color, 0.5 + 0.5 * std::sin(i * 0.05), 0.5, 0.6, 1);
      b.end();
      imagin::test::loopMaterial(b);
      b.end();
    }
    s = b.finish();
    ASSERT_TRUE(cap.errors.empty()) << cap.firstError();
  }
  size_t after = mallinfo2().uordblks + mallinfo2().hblkhd;
  ASSERT_EQ(s.objects.size(), size_t(n));
  for (const Object &o : s.objects) {
    ASSERT_EQ(o.textures.size(), 1u);
    EXPECT_EQ(static_cast<const void *>(o.textures.data()), static_cast<const void *>(&o.textures));
    EXPECT_TRUE(o.textures[0].pattern.empty());
    EXPECT_TRUE(o.sweep.empty());
    EXPECT_EQ(o.points.data(), static_cast<const void *>(&o.points));
    // No children and no bumps: no block for either (HeapVector).
    EXPECT_EQ(o.children.begin(), nullptr);
    EXPECT_EQ(o.bumps.begin(), nullptr);
  }
  // The objects' list's unused tail (under one segment) is not a sphere's.
  double slack = double(s.objects.capacity() - s.objects.size()) * sizeof(Object);
  double perSphere = (double(after - before) - slack) / n;
  std::printf("[records] %d spheres: %.1f bytes a sphere (record %zu, layer %zu)\n", n, perSphere, sizeof(Object),
              sizeof(TextureLayer));
  EXPECT_LE(perSphere, 200.0);
}

// A solid layer read back from the binary form has no pattern; a checker's
// comes back whole.
TEST(SceneRecords, SerializedLayersKeepTheirPatternsOnlyWhereTheyHaveOne) {
  Scene s;
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {{0, 0, 0}};
  o.scalars = {1};
  TextureLayer solid{};
  solid.kind = TextureLayer::Kind::Solid;
  solid.color1 = {1, 0, 0};
  TextureLayer checker{};
  checker.kind = TextureLayer::Kind::Checker;
  checker.color1 = {1, 1, 1};
  checker.pattern.edit().color2 = {0, 0, 1};
  checker.pattern.edit().width = 0.25;
  o.textures = {solid, checker};
  s.objects.push_back(o);
  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(serializeScene(s), back, error)) << error;
  const Object &r = back.objects.at(0);
  ASSERT_EQ(r.textures.size(), 2u);
  EXPECT_TRUE(r.textures[0].pattern.empty());
  EXPECT_EQ(r.textures[0].color1, Color(1, 0, 0));
  ASSERT_FALSE(r.textures[1].pattern.empty());
  EXPECT_EQ(r.textures[1].pattern->color2, Color(0, 0, 1));
  EXPECT_EQ(r.textures[1].pattern->width, 0.25);
  EXPECT_TRUE(r.sweep.empty());
  EXPECT_EQ(serializeScene(back), serializeScene(s));
}

} // namespace
