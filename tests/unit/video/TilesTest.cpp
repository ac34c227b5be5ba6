// Tile geometry: the split covers the picture exactly once.
#include "runtime/video/Tiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace imagin;

TEST(TileSpec, Parses) {
  std::string error;
  auto t = parseTileSpec("2/4", error);
  ASSERT_TRUE(t) << error;
  EXPECT_EQ(t->index, 2);
  EXPECT_EQ(t->count, 4);
  for (const char *bad : {"4/4", "0/0", "1", "/4", "1/", "-1/4", "1/4x", "a/b", "1 /4",
                          "0/65537", "99999999999/3"}) {
    error.clear();
    EXPECT_FALSE(parseTileSpec(bad, error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
}

TEST(TileGrid, NearSquareTiles) {
  std::string error;
  auto g = chooseTileGrid(4, 640, 480, error);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 2);
  EXPECT_EQ(g->rows, 2);
  g = chooseTileGrid(2, 1000, 200, error);   // wide picture: side by side
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 2);
  EXPECT_EQ(g->rows, 1);
  g = chooseTileGrid(2, 200, 1000, error);   // tall picture: one above the other
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 1);
  EXPECT_EQ(g->rows, 2);
  g = chooseTileGrid(7, 640, 480, error);    // prime: strips (91x480 beats 640x68)
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 7);
  EXPECT_EQ(g->rows, 1);
  g = chooseTileGrid(7, 480, 640, error);    // and bands when the picture is tall
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 1);
  EXPECT_EQ(g->rows, 7);
  g = chooseTileGrid(16, 1920, 1080, error);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->columns, 4);
  EXPECT_EQ(g->rows, 4);
  // No grid gives every tile a pixel.
  EXPECT_FALSE(chooseTileGrid(7, 3, 3, error));
  EXPECT_FALSE(chooseTileGrid(10, 3, 3, error));
  EXPECT_TRUE(chooseTileGrid(9, 3, 3, error));
}

// Every pixel belongs to exactly one tile, tiles are non-empty, and the
// tiles of one row (column) of the grid share their vertical (horizontal)
// bounds.
TEST(TileBounds, CoversEveryPixelOnce) {
  const int sizes[][2] = {{1, 1},   {2, 3},   {3, 3},   {17, 5},   {64, 48}, {640, 480},
                          {101, 7}, {7, 101}, {1, 400}, {1000, 1}, {333, 222}};
  for (auto [w, h] : sizes) {
    for (int n = 1; n <= 40; ++n) {
      std::string error;
      auto grid = chooseTileGrid(n, w, h, error);
      if (!grid) {
        // Only refused when no divisor pair fits.
        bool fits = false;
        for (int c = 1; c <= n; ++c)
          if (n % c == 0 && c <= w && n / c <= h) fits = true;
        EXPECT_FALSE(fits) << w << "x" << h << " n=" << n;
        continue;
      }
      std::vector<int> owner(size_t(w) * h, -1);
      long long area = 0;
      for (int i = 0; i < n; ++i) {
        auto r = tileRect(TileSpec{i, n}, w, h, error);
        ASSERT_TRUE(r) << error;
        ASSERT_GE(r->width, 1);
        ASSERT_GE(r->height, 1);
        ASSERT_GE(r->x0, 0);
        ASSERT_GE(r->y0, 0);
        ASSERT_LE(r->x0 + r->width, w);
        ASSERT_LE(r->y0 + r->height, h);
        area += (long long)r->width * r->height;
        for (int y = r->y0; y < r->y0 + r->height; ++y)
          for (int x = r->x0; x < r->x0 + r->width; ++x) {
            int &o = owner[size_t(y) * w + x];
            ASSERT_EQ(o, -1) << "pixel " << x << "," << y << " in tiles " << o << " and " << i
                             << " (" << w << "x" << h << ", n=" << n << ")";
            o = i;
          }
        // Balanced: within one pixel of the even share in each direction.
        EXPECT_LE(std::abs(r->width * grid->columns - w), grid->columns);
        EXPECT_LE(std::abs(r->height * grid->rows - h), grid->rows);
      }
      EXPECT_EQ(area, (long long)w * h);
      for (int o : owner) ASSERT_GE(o, 0);
    }
  }
}

TEST(TileBounds, RowMajorNumbering) {
  std::string error;
  auto r0 = tileRect({0, 4}, 640, 480, error), r1 = tileRect({1, 4}, 640, 480, error),
       r2 = tileRect({2, 4}, 640, 480, error), r3 = tileRect({3, 4}, 640, 480, error);
  ASSERT_TRUE(r0 && r1 && r2 && r3);
  EXPECT_EQ(*r0, (TileBounds{0, 0, 320, 240}));
  EXPECT_EQ(*r1, (TileBounds{320, 0, 320, 240}));
  EXPECT_EQ(*r2, (TileBounds{0, 240, 320, 240}));
  EXPECT_EQ(*r3, (TileBounds{320, 240, 320, 240}));
  EXPECT_FALSE(tileRect({4, 4}, 640, 480, error));
}

TEST(TilePlacement, RoundTripsAndRefusesGarbage) {
  TilePlacement p{{3, 4}, 640, 480, 320, 240};
  EXPECT_EQ(formatTilePlacement(p), "3/4 640x480 320 240");
  std::string error;
  auto q = parseTilePlacement(formatTilePlacement(p), error);
  ASSERT_TRUE(q) << error;
  EXPECT_EQ(q->spec.index, 3);
  EXPECT_EQ(q->spec.count, 4);
  EXPECT_EQ(q->fullWidth, 640);
  EXPECT_EQ(q->fullHeight, 480);
  EXPECT_EQ(q->x0, 320);
  EXPECT_EQ(q->y0, 240);
  for (const char *bad : {"", "3/4", "3/4 640x480 320", "4/4 640x480 0 0", "3/4 640x480 320 240 ",
                          "3/4 0x480 0 0", "3/4 640x480 -1 0", "3/4 99999999999x4 0 0"})
    EXPECT_FALSE(parseTilePlacement(bad, error)) << bad;
}
