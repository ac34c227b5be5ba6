// Out-of-line scene values (runtime/scene/SharedValue.h): the default is a
// null pointer, equal values repeated object after object are stored once, a
// change in place never reaches another record, and "default" is bit for bit.
#include "TestSupport.h"
#include "runtime/scene/SceneBuilder.h"
#include "runtime/scene/SceneSerialize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace {

using namespace imagin;
using imagin::test::Captured;

TEST(SharedValue, DefaultIsNullAndEqualsTheDefaultValue) {
  SharedValue<Transform> t;
  EXPECT_TRUE(t.holdsDefault());
  EXPECT_EQ(t.shared(), nullptr);
  EXPECT_TRUE(t->isIdentity());
  t = Transform::identity();   // assigning the default stores nothing
  EXPECT_EQ(t.shared(), nullptr);
  t = Transform::translate({1, 2, 3});
  ASSERT_NE(t.shared(), nullptr);
  EXPECT_EQ(t->point({0, 0, 0}), Vec3(1, 2, 3));
}

TEST(SharedValue, DefaultIsBitForBit) {
  Transform negativeZero;
  negativeZero.forward.m[0][1] = -0.0;   // isIdentity() says yes; the bits differ
  SharedValue<Transform> t = negativeZero;
  ASSERT_NE(t.shared(), nullptr);
  EXPECT_TRUE(std::signbit(t->forward.m[0][1]));
  EXPECT_FALSE(t.holdsDefault());
}

TEST(SharedValue, EditCopiesASharedValueFirst) {
  Material glass;
  glass.refractionIndex = 1.5;
  SharedValue<Material> a = glass;
  SharedValue<Material> b = a;   // shares
  EXPECT_EQ(a.shared(), b.shared());
  b.edit().refractionIndex = 2;
  EXPECT_NE(a.shared(), b.shared());
  EXPECT_EQ(a->refractionIndex, 1.5);
  EXPECT_EQ(b->refractionIndex, 2);
  SharedValue<Material> c;
  c.edit().brightness = 7;   // from the default
  EXPECT_EQ(c->brightness, 7);
  EXPECT_EQ(SharedValue<Material>::defaultValue().brightness, Material{}.brightness);
}

TEST(SharedValue, InternerStoresRepeatsOnceAndKeepsDistinctValuesApart) {
  SharedValueInterner<Material> intern;
  Material m;
  m.diffusion = {0.5, 0.5, 0.5};
  Material n = m;
  n.brightness = 40;
  SharedValue<Material> a = intern(m), b = intern(n), c = intern(m);
  EXPECT_EQ(a.shared(), c.shared());
  EXPECT_NE(a.shared(), b.shared());
  EXPECT_EQ(b->brightness, 40);
  EXPECT_EQ(intern(Material{}).shared(), nullptr);
  // -0 and +0 are different values.
  Material z = m, negZ = m;
  negZ.reflection.x = -0.0;
  EXPECT_NE(intern(z).shared(), intern(negZ).shared());
}

// What a loop that gives every sphere the same material and no transform
// builds: one stored material, no stored transform, through the converter and
// again through the serialised scene (an executable's embedded scene).
TEST(SharedValue, ALoopOfSpheresSharesOneMaterial) {
  Captured cap;
  SceneBuilder b{cap.sink()};
  for (int i = 0; i < 100; ++i) {
    b.begin(NodeKind::Sphere, Field::None, 1);
    b.vec(Field::Center, i, 0, 0, 1);
    b.num(Field::Radius, 0.5, 1);
    imagin::test::loopMaterial(b);
    b.end();
  }
  Scene s = b.finish();
  ASSERT_TRUE(cap.errors.empty()) << cap.firstError();
  ASSERT_EQ(s.objects.size(), 100u);
  for (const Object &o : s.objects) {
    EXPECT_EQ(o.worldFromObject.shared(), nullptr);
    ASSERT_NE(o.material.shared(), nullptr);
    EXPECT_EQ(o.material.shared(), s.objects[0].material.shared());
  }
  EXPECT_EQ(s.objects[0].material->diffusion, Color(0.75, 0.75, 0.75));

  Scene back;
  std::string error;
  ASSERT_TRUE(deserializeScene(serializeScene(s), back, error)) << error;
  ASSERT_EQ(back.objects.size(), 100u);
  for (const Object &o : back.objects) {
    EXPECT_EQ(o.worldFromObject.shared(), nullptr);
    EXPECT_EQ(o.material.shared(), back.objects[0].material.shared());
    EXPECT_EQ(std::memcmp(&o.material.get(), &s.objects[0].material.get(), sizeof(Material)), 0);
  }
}

} // namespace
