// Loading a scene's bitmaps before rendering: every layer naming a file gets
// the one decoded picture, children included; bad files are reported once,
// at the layer's location, naming the file; the render-time fallback cache.
#include "TestImages.h"
#include "runtime/texture/SceneBitmaps.h"

#include <gtest/gtest.h>

#include <vector>

namespace imagin {
namespace {

using testing::TempDir;

struct Reported {
  uint32_t loc;
  std::string message;
};

ErrorSink collecting(std::vector<Reported> &out) {
  ErrorSink sink;
  sink.error = [&out](uint32_t loc, std::string_view m) { out.push_back({loc, std::string(m)}); };
  sink.warning = [](uint32_t, std::string_view) {};
  return sink;
}

TextureLayer textureBitmap(const std::string &file, uint32_t loc) {
  TextureLayer l{};
  l.kind = TextureLayer::Kind::Bitmap;
  l.pattern.edit().file = file;
  l.loc.locId = loc;
  return l;
}

BumpsLayer bumpsBitmap(const std::string &file, uint32_t loc) {
  BumpsLayer l{};
  l.kind = BumpsLayer::Kind::Bitmap;
  l.file = file;
  l.loc.locId = loc;
  return l;
}

TEST(SceneBitmaps, EveryLayerGetsTheSharedPicture) {
  TempDir dir;
  std::string file = dir.file("map.bmp");
  testing::writeBytes(file, testing::bmpBytes(2, 1, 24, {255, 0, 0, 0, 0, 255}));
  Scene scene;
  Object a{};
  a.kind = Object::Kind::Sphere;
  a.textures = {textureBitmap(file, 3)};
  a.bumps = {bumpsBitmap(file, 4)};
  Object group{};
  group.kind = Object::Kind::Composite;
  group.children = {a};
  group.children[0].textures.push_back(textureBitmap(file, 5));
  scene.objects = {a, group};
  std::vector<Reported> errors;
  EXPECT_TRUE(loadSceneBitmaps(scene, collecting(errors)));
  EXPECT_TRUE(errors.empty());
  const BitmapImage *img = scene.objects[0].textures[0].pattern->bitmap.get();
  ASSERT_NE(img, nullptr);
  EXPECT_EQ(img->width, 2);
  EXPECT_EQ(scene.objects[0].bumps[0].bitmap.get(), img);   // decoded once, shared
  EXPECT_EQ(scene.objects[1].children[0].textures[1].pattern->bitmap.get(), img);
  // Copies of the scene share it too, and layerBitmap prefers it.
  Scene copy = scene;
  EXPECT_EQ(layerBitmap(copy.objects[0].textures[0].pattern->bitmap, "ignored"), img);
}

TEST(SceneBitmaps, BadFilesAreReportedOnceWithTheLayerLocationAndTheFile) {
  TempDir dir;
  std::string garbage = dir.file("garbage.png"), truncated = dir.file("cut.bmp");
  testing::writeBytes(garbage, {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'});
  std::vector<uint8_t> bmp = testing::bmpBytes(4, 4, 24, std::vector<uint8_t>(48, 9));
  bmp.resize(bmp.size() - 10);
  testing::writeBytes(truncated, bmp);
  Scene scene;
  Object o{};
  o.kind = Object::Kind::Sphere;
  o.textures = {textureBitmap(garbage, 11), textureBitmap(garbage, 12), textureBitmap("", 13)};
  o.bumps = {bumpsBitmap(truncated, 14)};
  scene.objects = {o};
  std::vector<Reported> errors;
  EXPECT_FALSE(loadSceneBitmaps(scene, collecting(errors)));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].loc, 11u);
  EXPECT_EQ(errors[0].message, "cannot use the bitmap '" + garbage + "': not a PNG or BMP picture");
  EXPECT_EQ(errors[1].loc, 14u);
  EXPECT_NE(errors[1].message.find(truncated), std::string::npos);
  EXPECT_NE(errors[1].message.find("truncated"), std::string::npos);
  EXPECT_EQ(scene.objects[0].textures[0].pattern->bitmap, nullptr);
}

TEST(SceneBitmaps, RenderTimeFallbackDecodesOncePerProcess) {
  TempDir dir;
  std::string file = dir.file("late.bmp");
  testing::writeBytes(file, testing::bmpBytes(1, 1, 24, {0, 255, 0}));
  const BitmapImage *first = layerBitmap(nullptr, file);
  ASSERT_NE(first, nullptr);
  EXPECT_DOUBLE_EQ(first->channel(0, 0, 1), 1.0);
  EXPECT_EQ(layerBitmap(nullptr, file), first);
  EXPECT_EQ(layerBitmap(nullptr, dir.file("absent.png")), nullptr);
  EXPECT_EQ(layerBitmap(nullptr, ""), nullptr);
}

} // namespace
} // namespace imagin
