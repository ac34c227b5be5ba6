// The generic texture stack: each operator on known colors, the first layer,
// side / caps selection, partial coverage, and bitmap layers (placement,
// resolution, transform, mosaic) through evaluateGenericTexture.
#include "runtime/texture/TextureEval.h"
#include "runtime/texture/BitmapImage.h"

#include <gtest/gtest.h>

#include <memory>

namespace imagin {
namespace {

TextureLayer solid(Color c, TextureLayer::Op op = TextureLayer::Op::Add, Side side = Side::Both) {
  TextureLayer l{};
  l.kind = TextureLayer::Kind::Solid;
  l.color1 = c;
  l.op = op;
  l.side = side;
  return l;
}

ImgHit hitAt(double u, double v, uint32_t part = 0) {
  ImgHit h{};
  h.surface[0] = u;
  h.surface[1] = v;
  h.object[0] = u;
  h.object[1] = v;
  h.normal[2] = 1;
  h.part = part;
  return h;
}

void expectColor(Color got, Color want) {
  EXPECT_NEAR(got.x, want.x, 1e-12);
  EXPECT_NEAR(got.y, want.y, 1e-12);
  EXPECT_NEAR(got.z, want.z, 1e-12);
}

const Color A{0.5, 0.25, 0.75}, B{0.25, 0.5, 0.125};

TEST(TextureStack, EachOperatorOnKnownColors) {
  ImgHit h = hitAt(0, 0);
  using Op = TextureLayer::Op;
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid(B, Op::Add)}, h, nullptr), {0.75, 0.75, 0.875});
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid(B, Op::Sub)}, h, nullptr), {0.25, -0.25, 0.625});
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid(B, Op::Mul)}, h, nullptr), {0.125, 0.125, 0.09375});
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid(B, Op::Only)}, h, nullptr), B);
  // only: a black layer leaves the previous color.
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid({0, 0, 0}, Op::Only)}, h, nullptr), A);
  // Three layers, left to right: (A + B) * B - A.
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), solid(B, Op::Add), solid(B, Op::Mul), solid(A, Op::Sub)}, h, nullptr),
              Color{0.75, 0.75, 0.875} * B - A);
}

TEST(TextureStack, FirstLayerStartsFromNothing) {
  ImgHit h = hitAt(0, 0);
  using Op = TextureLayer::Op;
  expectColor(evaluateGenericTexture(TextureLayers{solid(A, Op::Add)}, h, nullptr), A);
  expectColor(evaluateGenericTexture(TextureLayers{solid(A, Op::Mul)}, h, nullptr), A);   // nothing to multiply
  expectColor(evaluateGenericTexture(TextureLayers{solid(A, Op::Sub)}, h, nullptr), A * -1.0);
  expectColor(evaluateGenericTexture(TextureLayers{solid(A, Op::Only)}, h, nullptr), A);
  expectColor(evaluateGenericTexture(TextureLayers{}, h, nullptr), {1, 1, 1});   // untextured: white
}

TEST(TextureStack, SideAndCapsSelectTheirPart) {
  using Op = TextureLayer::Op;
  std::vector<TextureLayer> cylinder = {solid(A, Op::Add, Side::CapsOnly), solid(B, Op::Add, Side::SideOnly)};
  expectColor(evaluateGenericTexture(cylinder, hitAt(0, 0, 0), nullptr), B);
  expectColor(evaluateGenericTexture(cylinder, hitAt(0, 0, 1), nullptr), A);
  // A layer for both parts combines with either.
  cylinder.push_back(solid(B, Op::Mul));
  expectColor(evaluateGenericTexture(cylinder, hitAt(0, 0, 0), nullptr), B * B);
  expectColor(evaluateGenericTexture(cylinder, hitAt(0, 0, 1), nullptr), A * B);
  // Only cap layers on a side hit: nothing applies, white.
  expectColor(evaluateGenericTexture(TextureLayers{solid(A, Op::Add, Side::CapsOnly)}, hitAt(0, 0, 0), nullptr), {1, 1, 1});
  EXPECT_EQ(textureLayerColor(solid(A, Op::Add, Side::CapsOnly), hitAt(0, 0, 0), nullptr).coverage, 0.0);
}

TEST(TextureStack, PartialCoverageMixesWithWhatWasThere) {
  using Op = TextureLayer::Op;
  std::vector<TextureLayer> layers = {solid(A), solid(B, Op::Mul)};
  // Mul covering a quarter: A + (A*B - A) / 4.
  expectColor(combineTextureLayers(layers, {{A, 1}, {B, 0.25}}), A + (A * B - A) * 0.25);
  // A first layer covering half: half white.
  expectColor(combineTextureLayers(TextureLayers{solid(A)}, {{A, 0.5}}), (A + Color{1, 1, 1}) * 0.5);
  // Not covered at all: as if absent.
  expectColor(combineTextureLayers(layers, {{A, 1}, {B, 0}}), A);
  expectColor(combineTextureLayers(layers, {{A, 0}, {B, 0}}), {1, 1, 1});
}

// A 4 x 2 picture: bottom row black, white, red, green; top row blue, all 50% gray.
std::shared_ptr<BitmapImage> picture() {
  auto img = std::make_shared<BitmapImage>();
  img->width = 4;
  img->height = 2;
  const uint16_t F = 65535, H = 32768;
  img->rgba = {0, 0, 0, F, F, F, F, F, F, 0, 0, F, 0, F, 0, F,   // bottom row
               0, 0, F, F, H, H, H, F, H, H, H, F, H, H, H, F};
  return img;
}

TextureLayer bitmapLayer(std::shared_ptr<BitmapImage> img, double resolution, bool mosaic) {
  TextureLayer l{};
  l.kind = TextureLayer::Kind::Bitmap;
  l.pattern.edit().file = "in-memory";
  l.pattern->bitmap = std::move(img);
  l.pattern.edit().resolution = resolution;
  l.pattern.edit().mosaic = mosaic;
  return l;
}

TEST(TextureStack, BitmapLayerPlacesThePictureOnTheSurface) {
  std::vector<TextureLayer> layers = {bitmapLayer(picture(), 10, false)};   // 0.4 x 0.2 units
  expectColor(evaluateGenericTexture(layers, hitAt(0.05, 0.05), nullptr), {0, 0, 0});
  expectColor(evaluateGenericTexture(layers, hitAt(0.25, 0.05), nullptr), {1, 0, 0});
  expectColor(evaluateGenericTexture(layers, hitAt(0.05, 0.15), nullptr), {0, 0, 1});
  // Between the centers of black and white: mid gray.
  expectColor(evaluateGenericTexture(layers, hitAt(0.1, 0.05), nullptr), {0.5, 0.5, 0.5});
  // Outside, without mosaic, the layer is absent: white alone, or what is under it.
  expectColor(evaluateGenericTexture(layers, hitAt(0.45, 0.05), nullptr), {1, 1, 1});
  layers.insert(layers.begin(), solid(A));
  layers[1].op = TextureLayer::Op::Only;
  expectColor(evaluateGenericTexture(layers, hitAt(0.45, 0.05), nullptr), A);
  expectColor(evaluateGenericTexture(layers, hitAt(-0.01, 0.05), nullptr), A);
  expectColor(evaluateGenericTexture(layers, hitAt(0.35, 0.05), nullptr), {0, 1, 0});
  // With mosaic the picture repeats every 0.4 x 0.2.
  std::vector<TextureLayer> tiled = {bitmapLayer(picture(), 10, true)};
  expectColor(evaluateGenericTexture(tiled, hitAt(0.45 + 0.4 * 3, 0.05 - 0.2 * 2), nullptr), {0, 0, 0});
  expectColor(evaluateGenericTexture(tiled, hitAt(-0.15, 0.05), nullptr), {1, 0, 0});
}

TEST(TextureStack, BitmapLayerTransformActsOnSurfaceCoordinates) {
  TextureLayer l = bitmapLayer(picture(), 10, false);
  // Scaled by 2 and moved by (1, 1): pixel (2, 0) (red) is centered at 1 + 2 * 0.25.
  l.transform = Transform::scale({2, 2, 2}).then(Transform::translate({1, 1, 0}));
  expectColor(evaluateGenericTexture(TextureLayers{l}, hitAt(1.5, 1.1), nullptr), {1, 0, 0});
  expectColor(evaluateGenericTexture(TextureLayers{l}, hitAt(0.9, 1.1), nullptr), {1, 1, 1});   // outside: absent
}

TEST(TextureStack, BitmapLayerWithoutUsableFileIsAbsent) {
  TextureLayer l{};
  l.kind = TextureLayer::Kind::Bitmap;   // no picture attached, no file
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), l}, hitAt(0, 0), nullptr), A);
  l.pattern.edit().file = "/nonexistent/texture_tests/missing.png";
  expectColor(evaluateGenericTexture(TextureLayers{solid(A), l}, hitAt(0, 0), nullptr), A);
}

TEST(TextureStack, SurfaceCheckerOnQuarterPerimeter) {
  // The reference's 16.3 cylinder: width (2 pi R) / 4 gives four columns
  // around, alternating, and rows of the same height.
  const double R = 0.5, w = 2 * 3.141592653589793 * R / 4;
  TextureLayer l{};
  l.kind = TextureLayer::Kind::SurfaceChecker;
  l.color1 = {1, 1, 1};
  l.pattern.edit().color2 = {0, 0, 1};
  l.pattern.edit().width = w;
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 2; ++row) {
      Color c = evaluateGenericTexture(TextureLayers{l}, hitAt((col + 0.5) * w, (row + 0.5) * w), nullptr);
      expectColor(c, (col + row) % 2 == 0 ? l.color1 : l.pattern->color2);
    }
}

} // namespace
} // namespace imagin
