// Antialiasing by recursive subdivision (--aa-depth, --aa-threshold): the
// contrast that splits a square, one shared sample a pixel where the picture
// is flat, refinement along edges only, pictures that depend neither on the
// thread count nor on the crop, and what it buys against uniform sampling on
// a picture of hard edges.
#include "TestRender.h"
#include "TestScenes.h"

#include "runtime/render/RenderImage.h"
#include "runtime/render/SubdivisionSampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace imagin;

namespace {

using adaptive_test::renderScene;
using adaptive_test::squaredDisplayedError;

} // namespace

TEST(SubdivisionContrast, LargestDisplayedDifferenceOfAChannel) {
  const Color grey{0.5, 0.5, 0.5};
  EXPECT_EQ(subdivisionContrast(grey, grey, grey, grey), 0.0);
  EXPECT_NEAR(subdivisionContrast(grey, grey, grey, Color{0.5, 0.8, 0.45}), 0.3, 1e-12);
  EXPECT_NEAR(subdivisionContrast(Color{0.1, 0, 0}, grey, Color{0.5, 0.5, 0.9}, grey), 0.9, 1e-12);
  // Only what is displayed: beyond 1 (or below 0) nothing differs; not a number counts as 0.
  EXPECT_EQ(subdivisionContrast(Color{2, 2, 2}, Color{7, 1, 1}, Color{1, 3, 1}, Color{1, 1, 9}), 0.0);
  EXPECT_NEAR(subdivisionContrast(Color{NAN, 0.2, 0.2}, Color{0.2, 0.2, 0.2}, Color{0.2, 0.2, 0.2},
                                  Color{0.2, 0.2, 0.2}),
              0.2, 1e-12);
}

// The contrast (two channels at a time in SSE2) is its definition, bit for
// bit, on values in and around [0, 1], infinities and NaNs in every position.
TEST(SubdivisionContrast, EqualsItsDefinition) {
  auto definition = [](const Color (&q)[4]) {
    double widest = 0;
    for (int k = 0; k < 3; ++k) {
      double hi = 0, lo = 1;
      for (const Color &c : q) {
        hi = std::max(hi, displayedValue(c[k]));
        lo = std::min(lo, displayedValue(c[k]));
      }
      widest = std::max(widest, hi - lo);
    }
    return widest;
  };
  const double specials[] = {NAN, INFINITY, -INFINITY, -0.0, 0.0, 1.0, 1.5, -0.25, 0x1p-1074};
  uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 11;
  };
  for (int trial = 0; trial < 200000; ++trial) {
    Color q[4];
    for (Color &c : q)
      for (int k = 0; k < 3; ++k) {
        uint64_t r = next();
        c[k] = r % 16 == 0 ? specials[(r >> 8) % 9] : double(r % 1000003) / 1000003.0 * 1.4 - 0.2;
      }
    ASSERT_EQ(subdivisionContrast(q[0], q[1], q[2], q[3]), definition(q)) << "trial " << trial;
  }
}

TEST(SubdivisionRender, AFlatPictureTakesOneSharedSampleAPixel) {
  Scene s = adaptive_test::flatScene();
  RenderOptions o;
  o.width = 20;
  o.height = 14;
  o.aaDepth = 4;
  o.aaThreshold = 0.01;
  RenderStats stats;
  Image img = renderScene(s, o, stats);
  // The corners only: (20 + 1)(14 + 1) samples for 280 pixels; no square split.
  EXPECT_DOUBLE_EQ(stats.samplesPerPixel, 21.0 * 15.0 / 280.0);
  EXPECT_EQ(stats.rays, uint64_t(21 * 15));
  ASSERT_EQ(stats.adaptiveSamples.size(), img.pixels.size());
  for (uint32_t n : stats.adaptiveSamples) EXPECT_EQ(n, 1u);
  for (const Color &c : img.pixels) EXPECT_EQ(c, (Color{0.2, 0.4, 0.6}));
}

TEST(SubdivisionRender, SplitsAlongEdgesOnlyAndConvergesWithDepth) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.spp = 256;
  o.seed = 99;
  RenderStats refStats;
  Image reference = renderScene(scene, o, refStats);

  o.spp = 1;
  o.aaThreshold = 0.05;
  double previous = 1e300, previousSamples = 0;
  // The error of one picture rests on a few edge pixels and their jitter:
  // from one depth to the next it can rise by chance (seed 0 at depths 2 and
  // 3: 0.117 then 0.143, with one jitter hash). Its mean over seeds falls.
  constexpr int kSeeds = 8;
  for (int depth = 1; depth <= 4; ++depth) {
    o.aaDepth = depth;
    double se = 0;
    for (int seed = 1; seed < kSeeds; ++seed) {
      o.seed = uint64_t(seed);
      RenderStats stats;
      se += squaredDisplayedError(renderScene(scene, o, stats), reference) / kSeeds;
    }
    o.seed = 0;
    RenderStats stats;
    Image img = renderScene(scene, o, stats);
    se += squaredDisplayedError(img, reference) / kSeeds;
    // Deeper: more samples, closer to the reference.
    EXPECT_GT(stats.samplesPerPixel, previousSamples) << depth;
    EXPECT_LT(se, previous) << depth;
    previous = se;
    previousSamples = stats.samplesPerPixel;
    // Most pixels are flat and keep their corners; a split pixel takes at
    // most the (2^depth + 1)^2 - 4 points of its finest grid, plus its corner.
    int flat = 0;
    for (uint32_t n : stats.adaptiveSamples) {
      flat += n == 1;
      EXPECT_LE(n, uint32_t((1 << depth) + 1) * uint32_t((1 << depth) + 1) - 3) << depth;
    }
    EXPECT_GT(flat, int(img.pixels.size()) / 2) << depth;
  }

  // Against uniform sampling at the same mean cost, rounded up: closer to the
  // reference. (Measured: depth 3, 5.1 samples a pixel, squared error 0.14
  // against uniform 6 spp's 0.64.)
  o.aaDepth = 3;
  RenderStats subdivided;
  Image img = renderScene(scene, o, subdivided);
  o.aaDepth = 0;
  o.spp = int(std::ceil(subdivided.samplesPerPixel));
  RenderStats uniformStats;
  Image uniform = renderScene(scene, o, uniformStats);
  EXPECT_LT(squaredDisplayedError(img, reference), 0.5 * squaredDisplayedError(uniform, reference));
}

TEST(SubdivisionRender, SameForEveryThreadCount) {
  Scene scene = adaptive_test::sampledEffectsScene();
  RenderOptions o;
  o.width = 40;
  o.height = 30;
  o.aaDepth = 3;
  o.aaThreshold = 0.05;
  o.seed = 3;
  RenderStats s1, s3;
  Image one = renderScene(scene, o, s1, 1);
  Image three = renderScene(scene, o, s3, 3);
  EXPECT_EQ(s1.rays, s3.rays);
  EXPECT_EQ(s1.adaptiveSamples, s3.adaptiveSamples);
  for (size_t p = 0; p < one.pixels.size(); ++p) ASSERT_EQ(one.pixels[p], three.pixels[p]) << p;
  // Another seed, another picture (the points' lens and light samples follow it).
  o.seed = 4;
  RenderStats s4;
  Image other = renderScene(scene, o, s4, 2);
  EXPECT_GT(squaredDisplayedError(one, other), 0.0);
}

TEST(SubdivisionRender, ACropIsThatRegionOfTheWholePicture) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 48;
  o.height = 36;
  o.aaDepth = 3;
  o.aaThreshold = 0.05;
  RenderStats whole;
  Image full = renderScene(scene, o, whole);
  o.cropX = 13;
  o.cropY = 7;
  o.cropWidth = 21;
  o.cropHeight = 17;
  RenderStats part;
  Image crop = renderScene(scene, o, part);
  ASSERT_EQ(crop.width, 21);
  ASSERT_EQ(crop.height, 17);
  for (int y = 0; y < crop.height; ++y)
    for (int x = 0; x < crop.width; ++x) ASSERT_EQ(crop.at(x, y), full.at(13 + x, 7 + y)) << x << "," << y;
}

TEST(SubdivisionRender, RejectsBadOptions) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 8;
  o.height = 8;
  o.quiet = true;
  Image img;
  std::string error;
  for (int depth : {kSubdivisionMaxDepth + 1, 100}) {
    o.aaDepth = depth;
    error.clear();
    EXPECT_FALSE(renderImage(scene, o, img, error)) << depth;
    EXPECT_NE(error.find("--aa-depth"), std::string::npos) << error;
  }
  o.aaDepth = 2;
  for (double t : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    o.aaThreshold = t;
    error.clear();
    EXPECT_FALSE(renderImage(scene, o, img, error)) << t;
    EXPECT_NE(error.find("--aa-threshold"), std::string::npos) << error;
  }
  o.aaThreshold = 0.1;
  o.sppMax = 16;
  EXPECT_FALSE(renderImage(scene, o, img, error));
  EXPECT_NE(error.find("--spp-max"), std::string::npos) << error;
  o.sppMax = 0;
  EXPECT_TRUE(renderImage(scene, o, img, error)) << error;
}
