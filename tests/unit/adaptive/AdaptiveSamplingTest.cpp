// The adaptive sampler: its error estimate, its pooled decision, where it
// spends samples, and that it converges to what uniform sampling converges to.
#include "TestRender.h"
#include "TestScenes.h"

#include "runtime/render/AdaptiveSampler.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/SceneGeometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace imagin;

TEST(AdaptiveError, HalfTheDifferenceOfTheHalvesOverTheFloor) {
  EXPECT_EQ(adaptivePixelError({0.3, 0.4, 0.5}, {0.3, 0.4, 0.5}), 0.0);
  // |A - B| / 2 relative to max(floor, mean): halves 0.4 and 0.6 -> 0.1 / max(floor, 0.5).
  EXPECT_NEAR(adaptivePixelError({0.4, 0.4, 0.4}, {0.6, 0.6, 0.6}), 0.1 / std::max(kErrorFloor, 0.5), 1e-12);
  EXPECT_NEAR(adaptivePixelError({0, 0, 0}, {0.02, 0.02, 0.02}), 0.01 / kErrorFloor, 1e-12);
  // Channels are averaged.
  EXPECT_NEAR(adaptivePixelError({0, 0, 0}, {0.06, 0, 0}), 0.01 / kErrorFloor, 1e-12);
  // The same difference on a brighter pixel is never a larger error.
  EXPECT_LE(adaptivePixelError({0.8, 0.8, 0.8}, {1.0, 1.0, 1.0}), adaptivePixelError({0.1, 0.1, 0.1}, {0.3, 0.3, 0.3}));
  // What the picture cannot show (above 1) is no error.
  EXPECT_EQ(adaptivePixelError({1.5, 2, 3}, {1.2, 9, 1}), 0.0);
}

TEST(AdaptiveBlock, AlignedBlocksOfAQuarterOfTheCountAtMost) {
  uint32_t n = kAdaptiveQuarterFrom;
  std::vector<uint32_t> counts{n};
  while (n < 256) counts.push_back(n += adaptiveBlock(n));
  EXPECT_EQ(counts, (std::vector<uint32_t>{8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64, 80, 96, 112, 128,
                                           160, 192, 224, 256}));
  for (uint32_t c = 1; c < 5000; ++c) {
    uint32_t b = adaptiveBlock(c);
    EXPECT_EQ(c % b, 0u) << c;           // aligned: a net of its own
    // From the default first round on, at most a quarter of the count;
    // below it (a smaller --spp-min) a pixel may double.
    EXPECT_LE(b, c >= uint32_t(kAdaptiveQuarterFrom) ? c / 4 : c) << c;
    EXPECT_EQ(b & (b - 1), 0u) << c;     // a power of two
  }
}

TEST(AdaptiveDecide, PoolsOverThreeByThreeWindows) {
  const int w = 7, h = 5;
  std::vector<float> e(w * h, 0.0f);
  auto at = [&](int x, int y) -> float & { return e[y * w + x]; };
  // An isolated noisy pixel keeps itself going (max with its own estimate)...
  at(1, 1) = 1.0f;
  // ... and a pixel whose halves agree by chance inside a noisy block goes on too.
  for (int y = 2; y <= 4; ++y)
    for (int x = 4; x <= 6; ++x) at(x, y) = 0.5f;
  at(5, 3) = 0.0f;
  std::vector<uint8_t> more = adaptiveDecide(e, w, h, 0.2);
  EXPECT_TRUE(more[1 * w + 1]);
  EXPECT_TRUE(more[0 * w + 0]);   // window mean 1/4 > 0.2
  EXPECT_TRUE(more[3 * w + 5]);   // own 0, window mean 4/9
  EXPECT_FALSE(more[4 * w + 1]);  // far from everything
  EXPECT_FALSE(more[0 * w + 6]);
}

namespace {

using adaptive_test::renderScene;

double rmse(const Image &a, const Image &b) {
  return std::sqrt(adaptive_test::squaredDisplayedError(a, b) / (3.0 * a.pixels.size()));
}

} // namespace

TEST(AdaptiveRender, ConstantPicturesStopAfterTheFirstRound) {
  Scene s = adaptive_test::flatScene();
  s.camera->aperture = 2;   // a lens that samples nothing but the sky
  RenderOptions o;
  o.width = 24;
  o.height = 16;
  o.sppMax = 256;
  o.adaptiveError = 0.001;
  RenderStats stats;
  Image img = renderScene(s, o, stats);
  EXPECT_EQ(stats.samplesPerPixel, double(kAdaptiveDefaultFirstRound));
  for (const Color &p : img.pixels) EXPECT_EQ(p, (Color{0.2, 0.4, 0.6}));
}

TEST(AdaptiveRender, SpendsWhereTheErrorIsAndMatchesUniformSampling) {
  Scene scene = adaptive_test::sampledEffectsScene();
  RenderOptions o;
  o.width = 48;
  o.height = 36;
  // The reference: uniform, many samples, another seed.
  o.spp = 512;
  o.seed = 99;
  RenderStats refStats;
  Image reference = renderScene(scene, o, refStats);

  o.spp = 1;
  o.seed = 0;
  o.sppMax = 128;
  RenderStats loose, tight;
  o.adaptiveError = 0.05;
  Image coarse = renderScene(scene, o, loose);
  o.adaptiveError = 0.003;
  Image fine = renderScene(scene, o, tight);
  // A lower target takes more samples and lands nearer the reference.
  EXPECT_GT(tight.samplesPerPixel, loose.samplesPerPixel);
  EXPECT_GE(loose.samplesPerPixel, double(kAdaptiveDefaultFirstRound));
  EXPECT_LE(tight.samplesPerPixel, 128.0);
  EXPECT_LT(rmse(fine, reference), rmse(coarse, reference));
  // And the adaptive picture is as good as uniform sampling at the same mean cost.
  o.sppMax = 0;
  o.spp = int(std::ceil(tight.samplesPerPixel));
  RenderStats uniformStats;
  Image uniform = renderScene(scene, o, uniformStats);
  EXPECT_LE(rmse(fine, reference), rmse(uniform, reference) * 1.05);
}

TEST(AdaptiveRender, RejectsBadSettings) {
  Scene scene = adaptive_test::sampledEffectsScene();
  RenderOptions o;
  o.width = 8;
  o.height = 8;
  o.quiet = true;
  Image img;
  std::string error;
  o.sppMax = 16;
  o.adaptiveError = 0;
  EXPECT_FALSE(renderImage(scene, o, img, error));
  o.adaptiveError = NAN;
  EXPECT_FALSE(renderImage(scene, o, img, error));
  o.adaptiveError = 0.01;
  o.sppMax = (1 << 20) + 1;
  EXPECT_FALSE(renderImage(scene, o, img, error));
}
