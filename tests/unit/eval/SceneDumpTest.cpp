// --emit=scene text (SceneDump.cpp documents the format) and the binary
// scene form's exact round trip (SceneSerialize.h).
#include "TestSupport.h"
#include "runtime/scene/SceneBuilder.h"
#include "runtime/scene/SceneDump.h"
#include "runtime/scene/SceneSerialize.h"
#include "tests/unit/platform/ResidentKb.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

namespace {

using namespace imagin;

// A scene with a bit of everything, built directly.
Scene sampleScene() {
  Scene s;
  Camera c;
  c.location = {0, -4, 1.6};
  c.lookAt = {0, 0, 1};
  c.focal = 0.015;
  s.camera = c;
  Light amb;
  amb.kind = Light::Kind::Ambient;
  amb.intensity = 0.1;
  s.lights.push_back(amb);
  Light p;
  p.kind = Light::Kind::Punctual;
  p.location = {0, 0, 10};
  p.dimension = 0.1;
  p.fadeDistance = 2;
  p.fadePower = 1;
  s.lights.push_back(p);
  s.background.color = {0.5, 0.5, 1};
  Fog fog;
  fog.ground = true;
  fog.color = {0.5, 0.5, 0.5};
  fog.density = 1;
  fog.threshold = 1.5;
  fog.decrease = 0.5;
  s.fogs.push_back(fog);

  Object sphere;
  sphere.kind = Object::Kind::Sphere;
  sphere.points = {{0, 0, 0}};
  sphere.scalars = {1};
  s.objects.push_back(sphere);

  Object box;
  box.kind = Object::Kind::Box;
  box.points = {{-0.5, -0.5, -0.5}};
  box.scalars = {1, 1, 1};
  box.worldFromObject = Transform::translate({1, 0, 0});
  box.hasMaterial = true;
  box.material.edit().transparency = {0.9, 0.9, 0.9};
  box.material.edit().refractionIndex = 1.33;
  TextureLayer layer{};
  layer.kind = TextureLayer::Kind::ColorMap;
  layer.pattern.edit().map.items = {{0, {1, 0, 0}}, {0.5, {0, 0, 1}}};
  layer.pattern.edit().map.interpolation = Interpolation::Cosine;
  layer.pattern.edit().function.kind = TextureFunction::Kind::User;
  layer.pattern.edit().function.userFunction = 3;
  layer.pattern.edit().function.captures = {2};
  Noise n;
  n.amplitude = 4;
  n.periodicity = 1;
  n.octaves = 7;
  layer.pattern.edit().noise = n;
  box.textures.push_back(layer);
  box.shadows = false;

  Object comp;
  comp.kind = Object::Kind::Composite;
  comp.children.push_back(box);
  s.objects.push_back(comp);
  computeFeatures(s);
  return s;
}

TEST(SceneDump, FormatOfASmallScene) {
  std::ostringstream out;
  dumpScene(sampleScene(), out);
  EXPECT_EQ(out.str(),
            "camera location [0, -4, 1.6] look_at [0, 0, 1] focal 0.015 diameter 0.036 aperture 0 "
            "focus 4.044749683231337 roll 0 projection perspective\n"
            "light ambient color (1, 1, 1) intensity 0.1\n"
            "light punctual color (1, 1, 1) intensity 1 location [0, 0, 10] dimension 0.1 fade_dist 2 fade_pow 1\n"
            "background color (0.5, 0.5, 1)\n"
            "ground_fog color (0.5, 0.5, 0.5) density 1 threshold 1.5 decrease 0.5\n"
            "object sphere center [0, 0, 0] radius 1 material default texture white\n"
            "object composite material default texture white\n"
            "  object box origin [-0.5, -0.5, -0.5] length 1 width 1 height 1 "
            "transform [1, 0, 0, 1; 0, 1, 0, 0; 0, 0, 1, 0] material custom texture layers 1 shadows off\n"
            "    material diffusion (0.8, 0.8, 0.8) specular (0.2, 0.2, 0.2) reflection (0, 0, 0) "
            "transparency (0.9, 0.9, 0.9) angular_reflectivity 0 brightness 5 refraction_index 1.33 "
            "absorptivity 0 metallicity 0 metallicity_angular 0\n"
            "    texture add both colormap interpolation cosine function user 3 captures (2) "
            "noise amplitude 4 periodicity 1 octaves 7 range center interpolation linear blur off\n"
            "      item 0 (1, 0, 0)\n"
            "      item 0.5 (0, 0, 1)\n"
            "features ground_fog transparency textures soft_shadows curved\n");
}

TEST(SceneDump, NegativeZeroAndStrings) {
  Scene s;
  Object t;
  t.kind = Object::Kind::Text;
  t.sweep.edit().text = "a\"b\\\x01";
  t.sweep.edit().font = "/f.ttf";
  t.points = {{-0.0, 0, 0}, {1, 0, 0}};
  t.scalars = {1};
  s.objects.push_back(t);
  std::ostringstream out;
  dumpScene(s, out);
  EXPECT_NE(out.str().find("string \"a\\034b\\092\\001\" font \"/f.ttf\" first [0, 0, 0]"), std::string::npos)
      << out.str();
}

// Bit-exact comparison through a second serialization.
TEST(SceneSerialize, RoundTripIsExact) {
  Scene s = sampleScene();
  s.objects[0].scalars[0] = 0.1 + 0.2;                  // not a short decimal
  s.objects[0].points[0].x = -0.0;                      // the sign of zero survives
  s.objects[1].children[0].textureShader = 4;
  std::string bytes = serializeScene(s);
  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(bytes, back, error)) << error;
  EXPECT_EQ(serializeScene(back), bytes);
  EXPECT_EQ(back.objects[0].scalars[0], 0.1 + 0.2);
  EXPECT_TRUE(std::signbit(back.objects[0].points[0].x));
  EXPECT_EQ(back.objects[1].children[0].textureShader, 4);
  EXPECT_EQ(back.objects[1].children[0].textures[0].pattern->function.captures, std::vector<double>{2});
  EXPECT_FALSE(back.camera->focus.has_value());
  std::ostringstream a, b;
  dumpScene(s, a);
  dumpScene(back, b);
  EXPECT_EQ(a.str(), b.str());
}

TEST(SceneSerialize, DamagedDataIsRejected) {
  std::string bytes = serializeScene(sampleScene());
  Scene out;
  std::string error;
  // Every truncation fails cleanly.
  for (size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_FALSE(deserializeScene(std::string_view(bytes).substr(0, n), out, error)) << n;
    EXPECT_FALSE(error.empty());
  }
  EXPECT_FALSE(deserializeScene(bytes + "x", out, error));
  std::string wrongVersion = bytes;
  wrongVersion[4] = 9;
  EXPECT_FALSE(deserializeScene(wrongVersion, out, error));
  EXPECT_NE(error.find("version 9"), std::string::npos);
  // Flipped bytes never crash; most are caught.
  for (size_t i = 8; i < bytes.size(); i += 3) {
    std::string damaged = bytes;
    damaged[i] = static_cast<char>(damaged[i] ^ 0xff);
    Scene tmp;
    deserializeScene(damaged, tmp, error);
  }
  // A list length far beyond the data is refused before allocating.
  std::string huge = bytes.substr(0, 8);
  huge += std::string("\0", 1);          // no camera
  huge += std::string("\xff\xff\xff\x7f", 4);   // 2^31 lights
  EXPECT_FALSE(deserializeScene(huge, out, error));
}

TEST(SceneSerialize, BuilderSceneSurvives) {
  imagin::test::Captured cap;
  SceneBuilder b(cap.sink());
  b.begin(NodeKind::Torus, Field::None, 1);
  b.vec(Field::Position, 0, 0, 0, 1);
  b.vec(Field::Normal, 1, 1, 1, 1);
  b.num(Field::Radius, 1, 1);
  b.num(Field::InternalRadius, 0.3, 1);
  b.begin(NodeKind::Transform, Field::TransformField, 1);
  b.begin(NodeKind::EulerRotate, Field::Ops, 1);
  b.vec(Field::Vector, 90, 0, 30, 1);
  b.end();
  b.end();
  b.end();
  Scene s = b.finish();
  ASSERT_EQ(s.objects.size(), 1u);
  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(serializeScene(s), back, error)) << error;
  EXPECT_EQ(std::memcmp(&back.objects[0].worldFromObject->forward.m, &s.objects[0].worldFromObject->forward.m,
                        sizeof(double) * 12),
            0);
}

} // namespace

namespace {

// A sphere of radius 0.5 at (x, 0, 0), with the defaults otherwise.
Object sphereAt(double x) {
  Object o{};
  o.kind = Object::Kind::Sphere;
  o.points = {{x, 0, 0}};
  o.scalars = {0.5};
  return o;
}

// Identity transforms and default materials are stored as one flag; anything
// else, even a transform that only differs from the identity by the sign of a
// zero, or a non-default material of an object with hasMaterial false, comes
// back bit for bit.
TEST(SceneSerialize, DefaultsAreCompactAndEverythingElseExact) {
  auto sizeWith = [](int n, bool transformed) {
    Scene s;
    for (int i = 0; i < n; ++i) {
      Object o = sphereAt(i);
      if (transformed) o.worldFromObject = Transform::translate({1, 2, 3});
      s.objects.push_back(o);
    }
    return serializeScene(s).size();
  };
  // 100 more spheres: 24 more doubles each (two matrices) when transformed.
  EXPECT_GE(sizeWith(200, true) - sizeWith(100, true), (sizeWith(200, false) - sizeWith(100, false)) + 100 * 24 * 8);

  Scene s;
  Object a{};
  a.kind = Object::Kind::Sphere;
  a.points = {{0, 0, 0}};
  a.scalars = {1};
  a.worldFromObject.edit().forward.m[0][1] = -0.0;   // isIdentity() says yes; the bits differ
  a.material.edit().brightness = 7;                  // not the default, though hasMaterial is false
  a.hasMaterial = false;
  s.objects.push_back(a);
  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(serializeScene(s), back, error)) << error;
  ASSERT_EQ(back.objects.size(), 1u);
  EXPECT_TRUE(std::signbit(back.objects[0].worldFromObject->forward.m[0][1]));
  EXPECT_EQ(back.objects[0].material->brightness, 7);
  EXPECT_FALSE(back.objects[0].hasMaterial);
  EXPECT_EQ(serializeScene(back), serializeScene(s));
}

// Format 3: a material equal to the last one written is one flag, and every
// object reads back its own material exactly, however the materials alternate.
TEST(SceneSerialize, ARepeatedMaterialIsStoredOnce) {
  auto sceneOf = [](int n, int distinct) {
    Scene s;
    for (int i = 0; i < n; ++i) {
      Object o = sphereAt(i);
      Material m;
      m.brightness = 10 + i % distinct;
      o.material = m;
      o.hasMaterial = true;
      s.objects.push_back(o);
    }
    return s;
  };
  // 100 more spheres of one material: no more than 100 flags more each
  // than 100 more without any (the material's 18 doubles are written once).
  const size_t one = serializeScene(sceneOf(200, 1)).size() - serializeScene(sceneOf(100, 1)).size();
  const size_t every = serializeScene(sceneOf(200, 200)).size() - serializeScene(sceneOf(100, 200)).size();
  EXPECT_GE(every, one + 100 * sizeof(Material));

  for (int distinct : {1, 2, 3}) {
    Scene s = sceneOf(30, distinct);
    Scene back;
    std::string error;
    ASSERT_TRUE(deserializeScene(serializeScene(s), back, error)) << error;
    ASSERT_EQ(back.objects.size(), 30u);
    for (int i = 0; i < 30; ++i) {
      EXPECT_EQ(back.objects[size_t(i)].material->brightness, 10 + i % distinct) << "object " << i;
      if (distinct == 1) {
        EXPECT_EQ(back.objects[size_t(i)].material.shared(), back.objects[0].material.shared());
      }
    }
    EXPECT_EQ(serializeScene(back), serializeScene(s));
  }
}

// Damaged data: an object that says it repeats the last material, with none
// written before it, is refused with a message.
TEST(SceneSerialize, ARepeatBeforeAnyMaterialIsRejected) {
  Scene s;
  Object o = sphereAt(0);
  Material m;
  m.diffusion = {0.123456789, 0.5, 0.5};   // its bytes mark where the material starts
  o.material = m;
  o.hasMaterial = true;
  s.objects.push_back(o);
  std::string bytes = serializeScene(s);
  char mark[8];
  std::memcpy(mark, &m.diffusion.x, 8);
  const size_t at = bytes.find(std::string(mark, 8));
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes[at - 1], 0);   // the repeat flag, off
  std::string damaged = bytes.substr(0, at - 1) + std::string(1, '\1') + bytes.substr(at + 18 * 8);
  Scene back;
  std::string error;
  EXPECT_FALSE(deserializeScene(damaged, back, error));
  EXPECT_NE(error.find("repeats a material before any was written"), std::string::npos) << error;
}

} // namespace

namespace {

// `bytes` in a fresh read-only private mapping of a temporary file.
struct ReadOnlyCopy {
  explicit ReadOnlyCopy(const std::string &bytes) : size(bytes.size()) {
    char name[] = "/tmp/imagin_scene_XXXXXX";
    int fd = mkstemp(name);
    EXPECT_GE(fd, 0);
    unlink(name);
    EXPECT_EQ(write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    data = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    EXPECT_NE(data, MAP_FAILED);
    close(fd);
  }
  ~ReadOnlyCopy() { munmap(data, size); }
  std::string_view view() const { return {static_cast<const char *>(data), size}; }
  size_t size;
  void *data;
};

// Big enough that the reader gives pages back several times (every 4 MiB).
Scene manySpheres(int n) {
  Scene s;
  for (int i = 0; i < n; ++i) {
    Object o = sphereAt(i);
    o.worldFromObject = Transform::translate({0, double(i % 7), 0});
    s.objects.push_back(o);
  }
  return s;
}

} // namespace

// Reading the executable's embedded scene gives its pages back as it goes;
// what comes back is the scene written, bit for bit.
TEST(SceneSerialize, DroppingReadPagesOfAFileMappingKeepsTheSceneExact) {
  const std::string bytes = serializeScene(manySpheres(60000));
  ASSERT_GT(bytes.size(), size_t(12) << 20);
  ReadOnlyCopy file(bytes);
  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(file.view(), back, error, ReadBytes::DropPages)) << error;
  // At most the last 4 MiB read (and a page either side) stayed resident.
  const long kb = test::residentKb(file.data);
  EXPECT_GE(kb, 0);
  EXPECT_LE(kb, 4 * 1024 + 8);
  EXPECT_EQ(serializeScene(back), bytes);
  EXPECT_EQ(file.view(), bytes);   // the dropped pages read back from the file
}

// Bytes on the heap are not a file mapping: asking to drop them is ignored,
// and they are read again intact.
TEST(SceneSerialize, DroppingIsIgnoredForBytesOutsideAFileMapping) {
  const std::string bytes = serializeScene(manySpheres(60000));
  for (int pass = 0; pass < 2; ++pass) {
    Scene back;
    std::string error;
    ASSERT_TRUE(deserializeScene(bytes, back, error, ReadBytes::DropPages)) << error;
    EXPECT_EQ(serializeScene(back), bytes) << pass;
  }
}

// The render executable's data object is written from the scene a piece at a
// time: the pieces, joined, are serializeScene's bytes, and none is much
// above a megabyte (the writer hands its buffer on at the end of an object
// once it holds 1 MiB; a sphere is about 200 bytes).
TEST(SceneSerialize, PiecesJoinToTheWholeAndStaySmall) {
  const Scene s = manySpheres(60000);
  const std::string whole = serializeScene(s);
  ASSERT_GT(whole.size(), size_t(12) << 20);
  std::string joined;
  size_t pieces = 0, largest = 0;
  uint64_t written = 0;
  ASSERT_TRUE(serializeScene(
      s,
      [&](std::string_view piece) {
        joined.append(piece);
        ++pieces;
        largest = std::max(largest, piece.size());
        return true;
      },
      written));
  EXPECT_EQ(joined, whole);
  EXPECT_EQ(written, whole.size());
  EXPECT_GE(pieces, whole.size() >> 20);
  EXPECT_GE(largest, size_t(1) << 20);
  EXPECT_LE(largest, (size_t(1) << 20) + 4096);
}

// A sink that refuses (a full disk) is not offered the rest, and the call
// says it failed; the count is still of every byte.
TEST(SceneSerialize, ARefusingSinkStopsThePieces) {
  const Scene s = manySpheres(20000);
  int offered = 0;
  uint64_t written = 0;
  EXPECT_FALSE(serializeScene(
      s,
      [&](std::string_view) {
        ++offered;
        return false;
      },
      written));
  EXPECT_EQ(offered, 1);
  EXPECT_EQ(written, serializeScene(s).size());
}
