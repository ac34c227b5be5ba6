// A PNG encoded strip by strip as the rows of a render are finished: the
// same file as writePng's, whatever order the rows come in and whichever
// threads report them; and the tile bands that report them.
#include "runtime/image/Image.h"
#include "runtime/image/PngStrips.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/Renderer.h"
#include "runtime/render/TileScheduler.h"

#include "SceneFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace imagin;
using namespace imagin::testing;

namespace {

RenderOptions small(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.quiet = true;
  return o;
}


std::string bytesOf(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string temp(const std::string &name) { return ::testing::TempDir() + "png_strips_" + name; }

Image noisyPicture(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  Image img(w, h);
  for (Color &c : img.pixels) c = {u(rng), u(rng), u(rng)};
  return img;
}

} // namespace

TEST(PngStrips, RowsInAnyOrderGiveWritePngsFile) {
  for (int bits : {8, 16}) {
    for (auto [w, h] : {std::pair{97, 131}, {64, 32}, {5, 1}, {40, 33}}) {
      Image img = noisyPicture(w, h, uint32_t(w * h + bits));
      std::string error;
      const std::string whole = temp("whole.png"), strips = temp("strips.png");
      ASSERT_TRUE(writePng(img, whole, bits, error, 1)) << error;
      // Bands of 7 rows in a shuffled order, some reported twice.
      std::vector<int> bands;
      for (int y = 0; y < h; y += 7) bands.push_back(y);
      std::shuffle(bands.begin(), bands.end(), std::mt19937(uint32_t(h)));
      PngStrips s(img, w, h, bits);
      for (int y : bands) s.rowsFinal(y, y + 7);
      if (!bands.empty()) s.rowsFinal(bands.front(), bands.front() + 7);
      // Every row was reported: every strip is encoded before write().
      EXPECT_EQ(s.encodedStrips(), (h + 31) / 32);
      ASSERT_TRUE(s.write(strips, error, 2)) << error;
      EXPECT_EQ(bytesOf(strips), bytesOf(whole)) << w << "x" << h << " " << bits << " bits";
      std::remove(whole.c_str());
      std::remove(strips.c_str());
    }
  }
}

TEST(PngStrips, AStripWaitsForTheRowAboveIt) {
  Image img = noisyPicture(8, 64, 3);
  PngStrips s(img, 8, 64, 8);
  s.rowsFinal(32, 64);   // the second strip's rows, but not row 31 above it
  EXPECT_EQ(s.encodedStrips(), 0);
  s.rowsFinal(0, 31);
  EXPECT_EQ(s.encodedStrips(), 0);
  s.rowsFinal(31, 32);   // completes both
  EXPECT_EQ(s.encodedStrips(), 2);
}

TEST(PngStrips, RowsReportedFromManyThreads) {
  Image img = noisyPicture(50, 300, 9);
  std::string error;
  const std::string whole = temp("mt_whole.png"), strips = temp("mt_strips.png");
  ASSERT_TRUE(writePng(img, whole, 8, error, 1)) << error;
  PngStrips s(img, 50, 300, 8);
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < 4; ++t)
    pool.emplace_back([&] {
      for (int y; (y = next.fetch_add(1)) < 300;) s.rowsFinal(y, y + 1);
    });
  for (auto &t : pool) t.join();
  EXPECT_EQ(s.encodedStrips(), 10);
  ASSERT_TRUE(s.write(strips, error, 1)) << error;
  EXPECT_EQ(bytesOf(strips), bytesOf(whole));
  std::remove(whole.c_str());
  std::remove(strips.c_str());
}

TEST(PngStrips, APictureOfAnotherSizeIsRefused) {
  Image img(10, 10);
  PngStrips s(img, 10, 12, 8);
  std::string error;
  EXPECT_FALSE(s.write(temp("wrong.png"), error, 1));
  EXPECT_NE(error.find("size"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(temp("wrong.png")));
}

TEST(TileBands, EachBandIsReportedOnceWhenItsLastTileIsDone) {
  std::mutex mutex;
  std::vector<std::pair<int, int>> reported;
  TileBands bands(50, 37, 16, [&](int y0, int y1) {
    std::lock_guard<std::mutex> lock(mutex);
    reported.push_back({y0, y1});
  });
  // 4 tiles a band (50 / 16 rounded up), 3 bands, the last 5 rows high.
  bands.tileDone({0, 16, 16, 32});
  bands.tileDone({16, 16, 32, 32});
  bands.tileDone({32, 16, 48, 32});
  EXPECT_TRUE(reported.empty());
  bands.tileDone({48, 16, 50, 32});
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0], (std::pair{16, 32}));
  runTiles(50, 37, 16, 3, [&](const TileRect &r, int) {
    if (r.y0 != 16) bands.tileDone(r);
  }, {});
  ASSERT_EQ(reported.size(), 3u);
  std::sort(reported.begin(), reported.end());
  EXPECT_EQ(reported[0], (std::pair{0, 16}));
  EXPECT_EQ(reported[2], (std::pair{32, 37}));
}

// render(): the file written from strips encoded during the render is the
// one writePng makes of the rendered picture, for the uniform and the
// subdivision samplers (which report rows) and the adaptive one (which does
// not), whole or cropped.
TEST(PngStrips, RenderWritesWhatWritePngWouldHave) {
  Scene s = sphereOnFloor();
  for (int mode = 0; mode < 4; ++mode) {
    RenderOptions o = small(70, 45);
    if (mode == 1) o.aaDepth = 2;
    if (mode == 2) o.sppMax = 8;
    if (mode == 3) o.cropX = 10, o.cropY = 7, o.cropWidth = 33, o.cropHeight = 35;
    o.threads = 2;
    std::string error;
    Image img;
    ASSERT_TRUE(renderImage(s, o, img, error)) << error;
    const std::string expected = temp("render_expected.png");
    ASSERT_TRUE(writePng(img, expected, 8, error, 1)) << error;
    o.output = temp("render_out.png");
    ASSERT_TRUE(render(s, o, error)) << error;
    EXPECT_EQ(bytesOf(o.output), bytesOf(expected)) << "mode " << mode;
    std::remove(expected.c_str());
    std::remove(o.output.c_str());
  }
}
