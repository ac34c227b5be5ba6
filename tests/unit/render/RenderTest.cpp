// Small renders with analytic checks: background pixels, shadows where they
// must be, the fullfisheye's black corners, thread-count independence,
// scale invariance, depth of field, missing camera.
#include "SceneFixtures.h"

#include "runtime/render/RenderImage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace imagin;
using namespace imagin::testing;

namespace {

RenderOptions small(int w = 64, int h = 48) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.quiet = true;
  o.threads = 2;
  return o;
}

Image renderOk(const Scene &scene, const RenderOptions &options) {
  Image img;
  std::string error;
  EXPECT_TRUE(renderImage(scene, options, img, error)) << error;
  return img;
}

} // namespace

TEST(Render, BackgroundPixelHasTheBackgroundColor) {
  Scene s = sphereOnFloor();
  Image img = renderOk(s, small());
  // The top row looks above the horizon, at the sky.
  for (int x = 0; x < 64; x += 7) {
    EXPECT_NEAR(img.at(x, 0).x, 0.1, 1e-12);
    EXPECT_NEAR(img.at(x, 0).z, 0.3, 1e-12);
  }
}

TEST(Render, ShadowWhereOneMustBe) {
  // Light straight above a sphere over a floor: the floor point under the
  // sphere gets only ambient light, a floor point far from it gets direct light.
  Scene s;
  s.camera = camera({0, -8, 8}, {0, 0, 0});
  s.lights = {punctual({0, 0, 10}, 1), ambient(0.1)};
  s.lights[0].fadePower = 0;
  s.objects = {sphere({0, 0, 2}, 1), plane({0, 0, 0}, {0, 0, 1})};
  Image img = renderOk(s, small(65, 65));
  // The look-at point (0,0,0) is the picture's center; the sphere hides it?
  // Camera at 45°: the ray to the center passes the sphere at height 2 at y=-2,
  // ~2 units from its center, so the floor point (0,0,0) is visible.
  Color center = img.at(32, 32);
  double ambientOnly = 0.8 * 0.1;
  EXPECT_NEAR(center.x, ambientOnly, 1e-9);
  Color corner = img.at(2, 62);   // a floor point near the camera, lit
  EXPECT_GT(corner.x, 0.3);
}

TEST(Render, FullFisheyeCornersAreBlack) {
  Scene s = sphereOnFloor();
  s.background.color = {1, 1, 1};
  s.camera->projection = Projection::FullFisheye;
  Image img = renderOk(s, small(64, 48));
  for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 47}, {63, 47}}) EXPECT_EQ(img.at(x, y), (Color{0, 0, 0}));
  // Inside the circle, the top is sky (white).
  EXPECT_EQ(img.at(32, 2), (Color{1, 1, 1}));
  // Fisheye: 180° on the diagonal, so the corners look sideways, not black.
  s.camera->projection = Projection::Fisheye;
  Image fe = renderOk(s, small(64, 48));
  EXPECT_EQ(fe.at(0, 0), (Color{1, 1, 1}));
}

TEST(Render, PictureDoesNotDependOnThreadCount) {
  Scene s = sphereOnFloor();
  s.lights[0].dimension = 0.5;   // soft shadows: sampled
  s.camera->aperture = 2;        // depth of field: sampled
  s.objects[0].hasMaterial = true;
  s.objects[0].material.edit().reflection = {0.3, 0.3, 0.3};
  RenderOptions o = small(40, 30);
  o.spp = 4;
  o.seed = 11;
  o.threads = 1;
  Image one = renderOk(s, o);
  o.threads = 3;
  Image three = renderOk(s, o);
  ASSERT_EQ(one.pixels.size(), three.pixels.size());
  for (size_t i = 0; i < one.pixels.size(); ++i) ASSERT_EQ(one.pixels[i], three.pixels[i]) << i;
  // A different seed changes the sampled picture.
  o.seed = 12;
  Image other = renderOk(s, o);
  size_t differ = 0;
  for (size_t i = 0; i < one.pixels.size(); ++i) differ += !(one.pixels[i] == other.pixels[i]);
  EXPECT_GT(differ, 0u);
}

TEST(Render, ScaledAndTranslatedScenesGiveTheSamePicture) {
  Scene base = sphereOnFloor();
  base.objects[0].hasMaterial = true;
  base.objects[0].material.edit().reflection = {0.4, 0.4, 0.4};
  Image ref = renderOk(base, small());
  for (double scale : {1e-4, 1e5}) {
    for (Vec3 shift : {Vec3{0, 0, 0}, Vec3{1e3, -2e3, 5e2}}) {
      Scene s = base;
      auto map = [&](Vec3 p) { return p * scale + shift * scale; };
      s.camera->location = map(s.camera->location);
      s.camera->lookAt = map(s.camera->lookAt);
      s.lights[0].location = map(s.lights[0].location);
      s.objects[0].points[0] = map(s.objects[0].points[0]);
      s.objects[0].scalars[0] *= scale;
      s.objects[1].points[0] = map(s.objects[1].points[0]);
      Image img = renderOk(s, small());
      int bad = 0;
      for (size_t i = 0; i < img.pixels.size(); ++i)
        for (int k = 0; k < 3; ++k) bad += std::fabs(img.pixels[i][k] - ref.pixels[i][k]) > 2.0 / 255;
      EXPECT_LE(bad, 2) << "scale " << scale << " shift " << shift.x;
    }
  }
}

TEST(Render, FresnelReflectanceOfAGlassSlabAtNormalIncidence) {
  // Looking straight down at a transparent box over a black void with a white
  // sky behind the camera: the box reflects ((n-1)/(n+1))^2 of the sky at the
  // top face (plus what comes back from the bottom face, removed by making the
  // box very absorbing).
  Scene s;
  s.camera = camera({0, 0, 5}, {0, 0, 0});
  s.camera->diameter = 0.001;   // a narrow view: normal incidence
  s.background.isMap = true;
  s.background.map.items = {{0, {0, 0, 0}}, {0.5, {0, 0, 0}}, {0.5, {1, 1, 1}}, {1, {1, 1, 1}}};
  Object slab = box({-10, -10, -1}, 20, 20, 1);
  slab.hasMaterial = true;
  slab.material = Material{};
  slab.material.edit().diffusion = {0, 0, 0};
  slab.material.edit().specular = {0, 0, 0};
  slab.material.edit().transparency = {1, 1, 1};
  slab.material.edit().refractionIndex = 1.5;
  slab.material.edit().absorptivity = 200;
  s.objects = {slab};
  Image img = renderOk(s, small(8, 8));
  EXPECT_NEAR(img.at(4, 4).x, 0.04, 1e-6);
}

// The render's figures: its CPU time is that of the render alone (the build
// has its own wall time), positive, and within what its threads could use in
// its wall time.
TEST(Render, StatsGiveTheRendersCpuTime) {
  Scene s = sphereOnFloor();
  RenderOptions o = small(96, 96);
  o.spp = 16;
  o.threads = 2;
  Image img;
  std::string error;
  RenderStats stats;
  ASSERT_TRUE(renderImage(s, o, img, error, &stats)) << error;
  EXPECT_GT(stats.rays, uint64_t(96 * 96 * 16));
  EXPECT_GT(stats.renderSeconds, 0);
  EXPECT_GT(stats.renderCpuSeconds, 0);
  // Two threads can use at most twice the wall time (a margin for clock granularity).
  EXPECT_LE(stats.renderCpuSeconds, 2 * stats.renderSeconds + 0.01);
}

TEST(Render, MissingCameraIsAnError) {
  Scene s = sphereOnFloor();
  s.camera.reset();
  Image img;
  std::string error;
  EXPECT_FALSE(renderImage(s, small(), img, error));
  EXPECT_NE(error.find("camera"), std::string::npos);
}

TEST(Render, DegenerateObjectsWarnAndAreSkipped) {
  Scene s = sphereOnFloor();
  Object bad = sphere({0, 0, 0}, 0);
  bad.loc.locId = 42;
  s.objects.push_back(bad);
  std::vector<uint32_t> warned;
  Image img;
  std::string error;
  ASSERT_TRUE(renderImage(s, small(), img, error, nullptr,
                          [&](uint32_t loc, const std::string &) { warned.push_back(loc); }));
  ASSERT_EQ(warned.size(), 1u);
  EXPECT_EQ(warned[0], 42u);
}

TEST(Render, NoNaNEvenWithHostileMaterials) {
  Scene s = sphereOnFloor();
  s.objects[0].hasMaterial = true;
  s.objects[0].material.edit().transparency = {1, 1, 1};
  s.objects[0].material.edit().reflection = {1, 1, 1};
  s.objects[0].material.edit().refractionIndex = 10;
  s.objects[0].material.edit().brightness = 0;
  s.objects[0].material.edit().angularReflectivity = 50;
  s.lights[0].fadeDistance = 0;
  RenderOptions o = small(32, 24);
  o.maxDepth = 30;
  Image img = renderOk(s, o);
  for (const Color &c : img.pixels)
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(c[k]));
}

TEST(Render, WritesThePictureAtomically) {
  Scene s = sphereOnFloor();
  RenderOptions o = small(16, 12);
  Image inMemory = renderOk(s, o);
  for (const char *name : {"render_test_out.png", "render_test_out.bmp"}) {
    o.output = ::testing::TempDir() + name;
    std::string error;
    ASSERT_TRUE(render(s, o, error)) << error;
    Image back;
    ASSERT_TRUE(readImage(o.output, back, error)) << error;
    ASSERT_EQ(back.width, 16);
    ASSERT_EQ(back.height, 12);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x)
        for (int k = 0; k < 3; ++k) ASSERT_EQ(back.at(x, y)[k], quantize(inMemory.at(x, y)[k], 8) / 255.0);
    // No temporary file is left beside the picture.
    for (const auto &entry : std::filesystem::directory_iterator(::testing::TempDir()))
      EXPECT_EQ(entry.path().string().find(std::string(name) + ".tmp"), std::string::npos);
    std::remove(o.output.c_str());
  }
}
