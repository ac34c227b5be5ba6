// Motion blur (runtime/render/Exposure.h): the instants' clocks, and renders
// over several instants. A flat-lit sphere makes the expected pixels exact:
// a pixel inside the sphere at one instant and on the background at the
// other is their mean, because 2^m samples of a pixel have their time
// samples one in each 2^-m of [0, 1) and so split evenly between instants.
#include "SceneFixtures.h"

#include "runtime/render/Exposure.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/RenderImage.h"

#include <gtest/gtest.h>

using namespace imagin;
using namespace imagin::testing;

namespace {

RenderOptions small(int spp) {
  RenderOptions o;
  o.width = 48;
  o.height = 32;
  o.spp = spp;
  o.quiet = true;
  o.threads = 2;
  return o;
}

// A sphere lit by ambient light only (the same colour wherever it is hit) at
// x, seen from the front over a black background.
Scene flatSphereAt(double x) {
  Scene s;
  s.camera = camera({0, -8, 0}, {0, 0, 0});
  s.background.color = {0, 0, 0};
  s.lights = {ambient(1)};
  s.objects = {withColor(sphere({x, 0, 0}, 1), {1, 0.5, 0.25})};
  return s;
}

Image renderInstants(const std::vector<const Scene *> &scenes, const RenderOptions &o) {
  std::vector<SceneInstant> instants;
  for (const Scene *s : scenes) instants.push_back({s, nullptr});
  Image img;
  std::string error;
  EXPECT_TRUE(renderImageWith(img_tracer_dispatch, instants, o, img, error)) << error;
  return img;
}

Image renderStill(const Scene &s, const RenderOptions &o) {
  Image img;
  std::string error;
  EXPECT_TRUE(renderImage(s, o, img, error)) << error;
  return img;
}

void expectSamePixels(const Image &a, const Image &b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a.pixels[i][c], b.pixels[i][c]) << "pixel " << i;
}

} // namespace

TEST(MotionBlur, InstantsAreTheMidpointsOfEqualPartsOfTheExposure) {
  std::vector<double> clocks = exposureClocks(4.5, 3, 4);
  ASSERT_EQ(clocks.size(), 4u);
  EXPECT_DOUBLE_EQ(clocks[0], 3.375);
  EXPECT_DOUBLE_EQ(clocks[1], 4.125);
  EXPECT_DOUBLE_EQ(clocks[2], 4.875);
  EXPECT_DOUBLE_EQ(clocks[3], 5.625);
  // No exposure, or one instant: the clock itself.
  EXPECT_EQ(exposureClocks(2, 0, 16), std::vector<double>{2});
  EXPECT_EQ(exposureClocks(2, 1, 1), std::vector<double>{2});
}

TEST(MotionBlur, TimeSamplesSplitAPixelsSamplesEvenlyBetweenInstants) {
  Scene a = flatSphereAt(0);
  CameraModel camera;
  std::string error;
  ASSERT_TRUE(camera.setup(*a.camera, 8, 8, error)) << error;
  // instantOf reads only the count of instants: the same integrator each time.
  SceneGeometry geometry;
  geometry.build(a.objects, {});
  RenderOptions o = small(1);
  const ImgTracerVariant *variant = resolveTracer(img_tracer_dispatch, kAllTracerFeatures, error);
  ASSERT_NE(variant, nullptr) << error;
  Integrator integrator(a, geometry, o, *variant);
  for (uint32_t instants : {2u, 4u, 8u}) {
    Exposure exposure;
    for (uint32_t k = 0; k < instants; ++k) exposure.add(camera, integrator);
    for (uint32_t px = 0; px < 5; ++px) {
      PixelSampler sampler;
      sampler.seed = 3;
      sampler.px = px;
      sampler.py = 2 * px;
      std::vector<int> seen(instants, 0);
      for (uint32_t s = 0; s < 64; ++s) ++seen[exposure.instantOf(sampler, s)];
      for (uint32_t k = 0; k < instants; ++k) EXPECT_EQ(seen[k], int(64 / instants)) << "instant " << k;
    }
  }
  Exposure one;
  one.add(camera, integrator);
  PixelSampler sampler;
  EXPECT_EQ(one.instantOf(sampler, 5), 0u);
}

TEST(MotionBlur, IdenticalInstantsGiveTheStillsPixels) {
  // The time sample is a dimension of its own: it picks the instant and
  // changes no other sample.
  Scene s = sphereOnFloor();
  RenderOptions o = small(16);
  expectSamePixels(renderInstants({&s, &s, &s, &s}, o), renderStill(s, o));
}

TEST(MotionBlur, APixelSeenAtHalfTheInstantsIsTheMeanOfBoth) {
  Scene here = flatSphereAt(0), gone = flatSphereAt(30);   // out of the picture
  RenderOptions o = small(64);
  Image blurred = renderInstants({&here, &gone}, o);
  Image sharp = renderStill(here, o), empty = renderStill(gone, o);
  // The sphere's centre, and a pixel of the background at both instants.
  const int cx = 24, cy = 16;
  ASSERT_GT(sharp.at(cx, cy).x, 0.5);
  ASSERT_EQ(empty.at(cx, cy).x, 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(blurred.at(cx, cy)[c], 0.5 * sharp.at(cx, cy)[c], 1e-12) << c;
  EXPECT_EQ(blurred.at(1, 1).x, 0.0);
  // Four instants, the sphere at the first three: three quarters.
  Image quarters = renderInstants({&here, &here, &here, &gone}, o);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(quarters.at(cx, cy)[c], 0.75 * sharp.at(cx, cy)[c], 1e-12) << c;
}

TEST(MotionBlur, EveryInstantHasItsOwnCamera) {
  // The sphere stays; the camera moves sideways at the second instant, so
  // the pixel that sees the sphere's centre first sees the background then.
  Scene first = flatSphereAt(0), second = flatSphereAt(0);
  second.camera = camera({30, -8, 0}, {30, 0, 0});
  RenderOptions o = small(64);
  Image blurred = renderInstants({&first, &second}, o);
  Image sharp = renderStill(first, o);
  EXPECT_NEAR(blurred.at(24, 16).x, 0.5 * sharp.at(24, 16).x, 1e-12);
}

TEST(MotionBlur, ThePictureDoesNotDependOnTheThreadCount) {
  Scene a = flatSphereAt(-1), b = flatSphereAt(0.5), c = flatSphereAt(2);
  RenderOptions one = small(8), two = small(8);
  one.threads = 1;
  two.threads = 2;
  expectSamePixels(renderInstants({&a, &b, &c}, one), renderInstants({&a, &b, &c}, two));
}

TEST(MotionBlur, AdaptiveAndSubdivisionSamplingSeeTheInstantsToo) {
  Scene here = flatSphereAt(0), gone = flatSphereAt(30);
  const double full = renderStill(here, small(4)).at(24, 16).x;
  RenderOptions adaptive = small(1);
  adaptive.sppMax = 64;
  adaptive.adaptiveError = 0.001;
  RenderOptions subdivided = small(1);
  subdivided.aaDepth = 2;
  for (const RenderOptions &o : {adaptive, subdivided}) {
    std::vector<std::string> warnings;
    Image img;
    std::string error;
    ASSERT_TRUE(renderImageWith(img_tracer_dispatch, {{&here, nullptr}, {&gone, nullptr}}, o, img, error, nullptr,
                                [&](uint32_t, const std::string &w) { warnings.push_back(w); }))
        << error;
    // Subdivision says that it does not average over time.
    EXPECT_EQ(warnings.size(), o.aaDepth > 0 ? 1u : 0u);
    if (!warnings.empty()) {
      EXPECT_NE(warnings[0].find("--spp"), std::string::npos) << warnings[0];
    }
    // Neither instant alone: some samples saw the sphere, some did not.
    EXPECT_GT(img.at(24, 16).x, 0.1 * full);
    EXPECT_LT(img.at(24, 16).x, 0.9 * full);
  }
}

TEST(MotionBlur, AnInstantWithoutACameraIsAnError) {
  Scene a = flatSphereAt(0), b = flatSphereAt(0);
  b.camera.reset();
  std::vector<SceneInstant> instants{{&a, nullptr}, {&b, nullptr}};
  Image img;
  std::string error;
  EXPECT_FALSE(renderImageWith(img_tracer_dispatch, instants, small(1), img, error));
  EXPECT_NE(error.find("no camera"), std::string::npos) << error;
}
