// Adaptive sampling's first round (--spp-min): which sizes it takes, the
// blocks that follow it, the edge estimate that stands in for the samples a
// small first round lacks, and what that buys on a picture of hard edges.
#include "TestRender.h"
#include "TestScenes.h"

#include "runtime/render/AdaptiveSampler.h"
#include "runtime/render/RenderImage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace imagin;

TEST(FirstRound, PowersOfTwoFromTwo) {
  for (int n : {2, 4, 8, 64, 1024, 1 << 20}) EXPECT_TRUE(adaptiveFirstRoundValid(n)) << n;
  for (int n : {-2, 0, 1, 3, 6, 12, 1000, (1 << 20) + 1, 1 << 21}) EXPECT_FALSE(adaptiveFirstRoundValid(n)) << n;
}

TEST(FirstRound, IsTheSmallerOfSppMinAndSppMax) {
  RenderOptions o;
  o.sppMax = 64;
  EXPECT_EQ(adaptiveFirstRound(o), uint32_t(kAdaptiveDefaultFirstRound));
  EXPECT_EQ(kAdaptiveDefaultFirstRound, 2);
  o.sppMin = 8;
  EXPECT_EQ(adaptiveFirstRound(o), 8u);
  o.sppMax = 5;
  o.sppMin = 8;
  EXPECT_EQ(adaptiveFirstRound(o), 5u);
}

TEST(FirstRound, EveryLaterBlockIsAnAlignedNetAndSmallRoundsDouble) {
  auto counts = [](uint32_t first) {
    std::vector<uint32_t> c{first};
    while (c.back() < 64) c.push_back(c.back() + adaptiveBlock(c.back()));
    return c;
  };
  EXPECT_EQ(counts(2), (std::vector<uint32_t>{2, 4, 8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64}));
  EXPECT_EQ(counts(4), (std::vector<uint32_t>{4, 8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64}));
  EXPECT_EQ(counts(8), (std::vector<uint32_t>{8, 10, 12, 14, 16, 20, 24, 28, 32, 40, 48, 56, 64}));
  EXPECT_EQ(counts(32), (std::vector<uint32_t>{32, 40, 48, 56, 64}));
  // From any power-of-two first round, every block [c, c + b) has b a power
  // of two dividing c: a complete (0, log2 b, 2)-net of the Sobol' streams.
  for (uint32_t first = 2; first <= 4096; first *= 2) {
    uint32_t c = first;
    while (c < 20000) {
      uint32_t b = adaptiveBlock(c);
      ASSERT_EQ(b & (b - 1), 0u) << first << " " << c;
      ASSERT_EQ(c % b, 0u) << first << " " << c;
      ASSERT_GE(b, 1u);
      c += b;
    }
  }
}

TEST(EdgeError, ContrastWithASideNeighbourOverTwiceTheRootOfTheSamples) {
  // A 6x4 picture, black on the left three columns, grey 0.6 on the right.
  const int w = 6, h = 4;
  std::vector<Color> mean(w * h, Color{0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 3; x < w; ++x) mean[y * w + x] = Color{0.6, 0.6, 0.6};
  for (uint32_t n : {2u, 8u}) {
    std::vector<float> e = adaptiveEdgeError(mean, w, h, n);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double expected = (x == 2 || x == 3) ? 0.6 / (2 * std::sqrt(double(n))) : 0.0;
        EXPECT_NEAR(e[y * w + x], expected, 1e-6) << x << "," << y << " n " << n;
      }
  }
  // Only what is displayed counts: beyond 1 nothing differs; channels are averaged.
  std::vector<Color> bright{Color{2, 2, 2}, Color{5, 1, 1}, Color{0.7, 1, 1}};
  std::vector<float> e = adaptiveEdgeError(bright, 3, 1, 2);
  EXPECT_NEAR(e[0], 0.0, 1e-7);
  EXPECT_NEAR(e[2], 0.1 / (2 * std::sqrt(2.0)), 1e-7);
  EXPECT_NEAR(e[1], 0.1 / (2 * std::sqrt(2.0)), 1e-7);
}

TEST(EdgeError, DecidesForItsOwnPixelOnly) {
  const int w = 7, h = 5;
  std::vector<float> own(w * h, 0.0f), edge(w * h, 0.0f);
  edge[2 * w + 3] = 0.5f;   // well above the threshold, but not pooled
  std::vector<uint8_t> more = adaptiveDecide(own, edge, w, h, 0.1);
  for (int p = 0; p < w * h; ++p) EXPECT_EQ(more[p], p == 2 * w + 3) << p;
  // Without it, the same estimates decide as before.
  EXPECT_EQ(adaptiveDecide(own, w, h, 0.1), adaptiveDecide(own, {}, w, h, 0.1));
}

namespace {

using adaptive_test::renderScene;
using adaptive_test::squaredDisplayedError;

double channelError(const Color &a, const Color &b, int c) { return displayedValue(a[c]) - displayedValue(b[c]); }

} // namespace

TEST(FirstRoundRender, AConstantPictureTakesExactlyTheFirstRound) {
  Scene s = adaptive_test::flatScene();
  RenderOptions o;
  o.width = 20;
  o.height = 14;
  o.sppMax = 256;
  o.adaptiveError = 0.001;
  for (int first : {2, 4, 16}) {
    o.sppMin = first;
    RenderStats stats;
    Image img = renderScene(s, o, stats);
    EXPECT_EQ(stats.samplesPerPixel, double(first));
    ASSERT_EQ(stats.adaptiveSamples.size(), img.pixels.size());
    for (uint32_t n : stats.adaptiveSamples) EXPECT_EQ(n, uint32_t(first));
  }
}

TEST(FirstRoundRender, TwoSamplesFirstStillFindTheEdges) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.spp = 256;
  o.seed = 99;
  RenderStats refStats;
  Image reference = renderScene(scene, o, refStats);

  o.spp = 1;
  o.seed = 0;
  o.sppMax = 64;
  o.adaptiveError = 0.01;
  RenderStats two, eight;
  o.sppMin = 2;
  Image fromTwo = renderScene(scene, o, two);
  o.sppMin = 8;
  renderScene(scene, o, eight);   // only its sample count is compared
  EXPECT_LT(two.samplesPerPixel, eight.samplesPerPixel);

  // No pixel left after its 2 first samples is far off: an edge that both
  // missed was seen as a contrast with a neighbour.
  int stoppedFarOff = 0, stopped = 0, moved = 0;
  for (size_t p = 0; p < reference.pixels.size(); ++p) {
    double worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::fabs(channelError(fromTwo.pixels[p], reference.pixels[p], c)));
    if (two.adaptiveSamples[p] == 2) {
      ++stopped;
      stoppedFarOff += worst > 0.1;
    } else {
      ++moved;
    }
  }
  EXPECT_GT(stopped, int(reference.pixels.size()) / 2);   // the flat parts stop at once
  EXPECT_GT(moved, 0);
  EXPECT_EQ(stoppedFarOff, 0);
  // Closer to the reference than uniform sampling at the same mean cost,
  // rounded up: what a small first round is for. (Measured: from 2, 4.13
  // samples a pixel, RMSE 0.0061; uniform 5 spp, 0.0101; from 8, 9.1 and 0.0045.)
  o.sppMax = 0;
  o.spp = int(std::ceil(two.samplesPerPixel));
  RenderStats uniformStats;
  Image uniform = renderScene(scene, o, uniformStats);
  EXPECT_LT(squaredDisplayedError(fromTwo, reference), squaredDisplayedError(uniform, reference));
}

TEST(FirstRoundRender, SameForEveryThreadCount) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 40;
  o.height = 30;
  o.sppMax = 48;
  o.sppMin = 2;
  o.adaptiveError = 0.005;
  o.seed = 3;
  RenderStats s1, s3;
  Image one = renderScene(scene, o, s1, 1);
  Image three = renderScene(scene, o, s3, 3);
  EXPECT_EQ(s1.rays, s3.rays);
  EXPECT_EQ(s1.adaptiveSamples, s3.adaptiveSamples);
  for (size_t p = 0; p < one.pixels.size(); ++p) ASSERT_EQ(one.pixels[p], three.pixels[p]) << p;
}

TEST(FirstRoundRender, RejectsAFirstRoundThatIsNotAPowerOfTwo) {
  Scene scene = adaptive_test::sharpEdgesScene();
  RenderOptions o;
  o.width = 8;
  o.height = 8;
  o.quiet = true;
  o.sppMax = 16;
  Image img;
  std::string error;
  for (int bad : {0, 1, 3, 12, 1 << 21}) {
    o.sppMin = bad;
    error.clear();
    EXPECT_FALSE(renderImage(scene, o, img, error)) << bad;
    EXPECT_NE(error.find("--spp-min"), std::string::npos) << error;
  }
  o.sppMin = 4;
  EXPECT_TRUE(renderImage(scene, o, img, error)) << error;
  // Uniform sampling ignores it, as it ignores --error.
  o.sppMax = 0;
  o.sppMin = 3;
  EXPECT_TRUE(renderImage(scene, o, img, error)) << error;
}
