// The scene's object list (runtime/scene/SegmentedVector.h): elements that
// never move as it grows, at most one segment unused, and the std::vector
// operations the scene's code uses.
#include "runtime/scene/Scene.h"
#include "runtime/scene/SegmentedVector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

using namespace imagin;

namespace {

// Counts its copies and moves, and whether it was destroyed twice.
struct Counted {
  static int copies, moves, alive;
  int value = 0;
  Counted(int v = 0) : value(v) { ++alive; }
  Counted(const Counted &o) : value(o.value) { ++copies, ++alive; }
  Counted(Counted &&o) noexcept : value(o.value) { ++moves, ++alive; }
  Counted &operator=(const Counted &) = default;
  ~Counted() { --alive; }
};
int Counted::copies = 0, Counted::moves = 0, Counted::alive = 0;

} // namespace

TEST(SegmentedVector, ElementsStayWhereTheyWereMadeAsItGrows) {
  Counted::copies = Counted::moves = 0;
  {
    SegmentedVector<Counted> v;
    std::vector<const Counted *> where;
    const int n = 100000;   // through the doubling segments and many full ones
    for (int i = 0; i < n; ++i) {
      v.emplace_back(i);
      where.push_back(&v.back());
    }
    EXPECT_EQ(Counted::moves, 0);
    EXPECT_EQ(Counted::copies, 0);
    ASSERT_EQ(v.size(), size_t(n));
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(&v[size_t(i)], where[size_t(i)]) << i;
      ASSERT_EQ(v[size_t(i)].value, i) << i;
    }
    // At most one segment unused.
    EXPECT_GE(v.capacity(), v.size());
    EXPECT_LT(v.capacity() - v.size(), SegmentedVector<Counted>::segmentLimit());
    EXPECT_EQ(Counted::alive, n);
  }
  EXPECT_EQ(Counted::alive, 0);
}

TEST(SegmentedVector, IteratesInOrderAndIndexesEveryBoundary) {
  SegmentedVector<size_t> v;
  const size_t limit = SegmentedVector<size_t>::segmentLimit();
  const size_t n = 4 * limit + 3;
  for (size_t i = 0; i < n; ++i) v.push_back(i * 3);
  size_t k = 0;
  for (size_t x : v) EXPECT_EQ(x, 3 * k++);
  EXPECT_EQ(k, n);
  EXPECT_EQ(size_t(v.end() - v.begin()), n);
  EXPECT_EQ(std::accumulate(v.begin(), v.end(), size_t(0)), 3 * n * (n - 1) / 2);
  // Random access agrees with indexing, either side of each segment's start.
  for (size_t i : {size_t(0), size_t(15), size_t(16), size_t(47), size_t(48), limit - 1, limit, 2 * limit + 1, n - 1})
    EXPECT_EQ(*(v.begin() + std::ptrdiff_t(i)), 3 * i) << i;
  const SegmentedVector<size_t> &c = v;
  EXPECT_TRUE(std::is_sorted(c.begin(), c.end()));
  EXPECT_EQ(c.front(), 0u);
  EXPECT_EQ(c.back(), 3 * (n - 1));
  EXPECT_THROW(c.at(n), std::out_of_range);
  EXPECT_EQ(c.at(n - 1), 3 * (n - 1));
}

TEST(SegmentedVector, ResizesCopiesAndMovesLikeAVector) {
  SegmentedVector<std::string> v{"a", "b", "c"};
  v.resize(5);
  EXPECT_EQ(v.size(), 5u);
  EXPECT_EQ(v[4], "");
  v.resize(2);
  v.pop_back();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], "a");
  SegmentedVector<std::string> copy = v;
  copy.push_back("z");
  EXPECT_EQ(v.size(), 1u);
  EXPECT_EQ(copy.size(), 2u);
  const std::string *first = &copy[0];
  SegmentedVector<std::string> moved = std::move(copy);
  EXPECT_EQ(&moved[0], first);   // a move takes the segments, not the elements
  EXPECT_EQ(moved[1], "z");
  moved = std::vector<std::string>{"x", "y", "w"};
  EXPECT_EQ(moved.size(), 3u);
  EXPECT_EQ(moved[2], "w");
  moved.clear();
  EXPECT_TRUE(moved.empty());
  moved.reserve(1000);
  EXPECT_GE(moved.capacity(), 1000u);
}

// A script's many objects: nothing is moved as they come, and the list's
// unused tail is below one segment (a std::vector that grew by half kept up
// to a third of its block unused, and moved every object at each growth).
TEST(SegmentedVector, TheScenesObjectsAreOne) {
  Scene s;
  const int n = 20000;
  Object o;
  o.kind = Object::Kind::Sphere;
  o.scalars = {1};
  s.objects.reserve(10);
  const Object *first = nullptr;
  for (int i = 0; i < n; ++i) {
    o.points = {{double(i), 0, 0}};
    s.objects.push_back(o);
    if (i == 0) first = &s.objects[0];
  }
  EXPECT_EQ(&s.objects[0], first);
  EXPECT_LT(s.objects.capacity() - s.objects.size(), ObjectList::segmentLimit());
  EXPECT_LE(ObjectList::segmentLimit() * sizeof(Object), size_t(1) << 20);
  for (int i : {0, 15, 16, 8191, 8192, n - 1}) EXPECT_EQ(s.objects[size_t(i)].points[0].x, double(i)) << i;
}
