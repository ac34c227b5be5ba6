// The generic texture stack and the compiled-shader hooks.
#include "SceneFixtures.h"

#include "runtime/render/RenderImage.h"
#include "runtime/texture/TextureEval.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace imagin;
using namespace imagin::testing;

namespace {

ImgHit hitAt(Vec3 object, double u, double v, uint32_t part = 0) {
  ImgHit h{};
  for (int i = 0; i < 3; ++i) h.object[i] = h.world[i] = object[i];
  h.surface[0] = u;
  h.surface[1] = v;
  h.normal[2] = 1;
  h.part = part;
  return h;
}

TextureLayer checker(TextureLayer::Kind kind, double w) {
  TextureLayer t;
  t.kind = kind;
  t.color1 = {1, 1, 1};
  t.pattern.edit().color2 = {0, 0, 1};
  t.pattern.edit().width = w;
  return t;
}

} // namespace

TEST(Texture, VolumeCheckerAlternatesByCell) {
  std::vector<TextureLayer> layers{checker(TextureLayer::Kind::Checker, 0.5)};
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({0.1, 0.1, 0.1}, 0, 0), nullptr), (Color{1, 1, 1}));
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({0.6, 0.1, 0.1}, 0, 0), nullptr), (Color{0, 0, 1}));
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({-0.1, 0.1, 0.1}, 0, 0), nullptr), (Color{0, 0, 1}));
  // Scaled by the layer's transform: cells twice as long in y.
  layers[0].transform = Transform::scale({1, 2, 1});
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({0.1, 0.9, 0.1}, 0, 0), nullptr), (Color{1, 1, 1}));
}

TEST(Texture, SurfaceCheckerUsesSurfaceCoordinates) {
  // The reference's cylinder: width (2 pi R) / 4 gives four cells around.
  double R = 0.5, w = 2 * 3.14159265358979323846 * R / 4;
  std::vector<TextureLayer> layers{checker(TextureLayer::Kind::SurfaceChecker, w)};
  Color c0 = evaluateGenericTexture(layers, hitAt({9, 9, 9}, 0.1 * w, 0.1), nullptr);
  Color c1 = evaluateGenericTexture(layers, hitAt({9, 9, 9}, 1.1 * w, 0.1), nullptr);
  Color c4 = evaluateGenericTexture(layers, hitAt({9, 9, 9}, 4.1 * w, 0.1), nullptr);
  EXPECT_NE(c0, c1);
  EXPECT_EQ(c0, c4);
}

TEST(Texture, OperatorsAndApplication) {
  TextureLayer red, blue, black;
  red.kind = blue.kind = black.kind = TextureLayer::Kind::Solid;
  red.color1 = {0.5, 0, 0};
  blue.color1 = {0, 0, 0.5};
  black.color1 = {0, 0, 0};
  std::vector<TextureLayer> layers{red, blue};
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({}, 0, 0), nullptr), (Color{0.5, 0, 0.5}));
  layers[1].op = TextureLayer::Op::Sub;
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({}, 0, 0), nullptr), (Color{0.5, 0, -0.5}));
  layers[1].op = TextureLayer::Op::Mul;
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({}, 0, 0), nullptr), (Color{0, 0, 0}));
  // only: replaces unless black.
  layers[1].op = TextureLayer::Op::Only;
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({}, 0, 0), nullptr), (Color{0, 0, 0.5}));
  layers[1] = black;
  layers[1].op = TextureLayer::Op::Only;
  EXPECT_EQ(evaluateGenericTexture(layers, hitAt({}, 0, 0), nullptr), (Color{0.5, 0, 0}));
  // side / caps: a caps-only layer does not color the side; with nothing
  // applying, the object is white.
  std::vector<TextureLayer> capsOnly{red};
  capsOnly[0].side = Side::CapsOnly;
  EXPECT_EQ(evaluateGenericTexture(capsOnly, hitAt({}, 0, 0, 0), nullptr), (Color{1, 1, 1}));
  EXPECT_EQ(evaluateGenericTexture(capsOnly, hitAt({}, 0, 0, 1), nullptr), (Color{0.5, 0, 0}));
  EXPECT_EQ(evaluateGenericTexture(TextureLayers{}, hitAt({}, 0, 0), nullptr), (Color{1, 1, 1}));
}

TEST(Texture, ColorMapLayerWithPredefinedFunction) {
  TextureLayer t;
  t.kind = TextureLayer::Kind::ColorMap;
  t.pattern.edit().map.items = {{0, {0, 0, 0}}, {1, {1, 1, 1}}};
  t.pattern.edit().function.kind = TextureFunction::Kind::DistanceZAxis;
  Color c = evaluateGenericTexture(TextureLayers{t}, hitAt({0.3, 0.4, 7}, 0, 0), nullptr);
  EXPECT_NEAR(c.x, 0.5, 1e-15);
}

namespace {
// A compiled-shader stand-in: colors by part and records what it was given.
ImgHit lastHit;
int calls = 0;
void fakeTexture(const ImgHit *hit, double rgb[3]) {
  lastHit = *hit;
  ++calls;
  rgb[0] = hit->part == 1 ? 1 : 0;
  rgb[1] = hit->part == 0 ? 1 : 0;
  rgb[2] = 0;
}
} // namespace

TEST(Texture, CompiledShaderIsCalledWithAFullHit) {
  Scene s;
  s.camera = camera({0, -5, 0.5}, {0, 0, 0.5});
  s.lights = {ambient(1)};
  Object cyl = cylinder({0, 0, 0}, {0, 0, 1}, 0.5);
  cyl.worldFromObject = Transform::translate({0, 0, -0.25});
  cyl.textureShader = 0;
  cyl.hasMaterial = true;
  cyl.material.edit().specular = {0, 0, 0};
  cyl.material.edit().diffusion = {1, 1, 1};
  s.objects = {cyl};
  ImgTextureFn fns[] = {fakeTexture};
  ShaderTable table{1, fns, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr};
  RenderOptions o;
  o.width = 33;
  o.height = 33;
  o.quiet = true;
  o.threads = 1;
  o.shaders = &table;
  Image img;
  std::string error;
  calls = 0;
  ASSERT_TRUE(renderImage(s, o, img, error)) << error;
  EXPECT_GT(calls, 10);
  // The center looks at the side: green (part 0).
  EXPECT_NEAR(img.at(16, 16).y, 1, 1e-12);
  EXPECT_NEAR(img.at(16, 16).x, 0, 1e-12);
  // The last hit recorded is consistent: object = world minus the translation,
  // on the cylinder, with a unit normal.
  Vec3 w{lastHit.world[0], lastHit.world[1], lastHit.world[2]};
  Vec3 ob{lastHit.object[0], lastHit.object[1], lastHit.object[2]};
  EXPECT_NEAR(ob.z, w.z + 0.25, 1e-9);
  Vec3 n{lastHit.normal[0], lastHit.normal[1], lastHit.normal[2]};
  EXPECT_NEAR(length(n), 1, 1e-12);
  if (lastHit.part == 0) {
    EXPECT_NEAR(std::hypot(ob.x, ob.y), 0.5, 1e-9);
  }
}
