// The scene builder fed with events directly: modifier inheritance,
// transform composition, instances of declarations, map sorting, texture
// flattening, and the value checks with their messages.
#include "TestSupport.h"
#include "runtime/scene/SceneBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

namespace {

using namespace imagin;
using imagin::test::Captured;
using Mods = std::function<void()>;

struct Events {
  Captured cap;
  SceneBuilder b{cap.sink()};

  void vec(Field f, Vec3 v) { b.vec(f, v.x, v.y, v.z, 1); }
  void construct(NodeKind k, Field f, const Mods &body, uint32_t loc = 1) {
    b.begin(k, f, loc);
    if (body) body();
    b.end();
  }
  void sphere(Field f, Vec3 c, double r, const Mods &mods = {}, uint32_t loc = 1) {
    construct(NodeKind::Sphere, f, [&] {
      vec(Field::Center, c);
      b.num(Field::Radius, r, loc);
      if (mods) mods();
    }, loc);
  }
  void transform(std::initializer_list<std::pair<NodeKind, Vec3>> ops, Field f = Field::TransformField) {
    construct(NodeKind::Transform, f, [&] {
      for (auto &[k, v] : ops)
        construct(k, Field::Ops, [&] {
          if (k == NodeKind::Translate || k == NodeKind::Scale || k == NodeKind::EulerRotate) vec(Field::Vector, v);
          else b.num(Field::Angle, v.x, 1);
        });
    });
  }
  void material(double diffusion, Field f = Field::MaterialField) {
    construct(NodeKind::Material, f, [&] {
      b.color(Field::Diffusion, diffusion, diffusion, diffusion, 1);
      b.color(Field::Specular, 0, 0, 0, 1);
      b.color(Field::Reflection, 0, 0, 0, 1);
      b.color(Field::Transparency, 0, 0, 0, 1);
    });
  }
  void solid(Field f, Color c, const Mods &prefix = {}) {
    construct(NodeKind::TextureSolid, f, [&] {
      if (prefix) prefix();
      b.color(Field::Color, c.x, c.y, c.z, 1);
    });
  }
  Scene finish() { return b.finish(); }
};

bool near(Vec3 a, Vec3 b) { return length(a - b) < 1e-12; }

TEST(SceneBuilder, TransformsComposeInOrderThenEnclosing) {
  Events e;
  e.construct(NodeKind::Composite, Field::None, [&] {
    e.sphere(Field::Items, {0, 0, 0}, 1, [&] {
      e.transform({{NodeKind::Translate, {1, 0, 0}}, {NodeKind::ZRotate, {90, 0, 0}}});
    });
    e.transform({{NodeKind::Scale, {2, 2, 2}}});
    e.transform({{NodeKind::Translate, {0, 0, 5}}});
  });
  Scene s = e.finish();
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  ASSERT_EQ(s.objects.size(), 1u);
  const Object &comp = s.objects[0];
  EXPECT_TRUE(near(comp.worldFromObject->point({1, 0, 0}), {2, 0, 5}));
  ASSERT_EQ(comp.children.size(), 1u);
  // (0,0,0) → translate (1,0,0) → z_rotate 90 (0,1,0) → scale (0,2,0) → translate (0,2,5)
  const Transform &t = comp.children[0].worldFromObject;
  EXPECT_TRUE(near(t.point({0, 0, 0}), {0, 2, 5}));
  EXPECT_TRUE(near(t.backward.point({0, 2, 5}), {0, 0, 0}));
}

TEST(SceneBuilder, ChildrenInheritUnlessTheySetTheirOwn) {
  Events e;
  e.construct(NodeKind::Merge, Field::None, [&] {
    e.sphere(Field::First, {0, 0, 0}, 1, [&] {
      e.material(0.1);
      e.b.enumValue(Field::Sturm, 1, 1);
    });
    e.sphere(Field::Second, {1, 0, 0}, 1);
    e.material(0.7);
    e.b.enumValue(Field::Shadows, 0, 1);
    e.b.enumValue(Field::LocalBase, 1, 1);
    e.solid(Field::TextureField, {1, 0, 0});
  });
  Scene s = e.finish();
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  const Object &m = s.objects[0];
  ASSERT_EQ(m.children.size(), 2u);
  const Object &a = m.children[0], &b = m.children[1];
  EXPECT_EQ(a.material->diffusion.x, 0.1);
  EXPECT_EQ(b.material->diffusion.x, 0.7);
  EXPECT_TRUE(b.hasMaterial);
  EXPECT_FALSE(a.shadows);
  EXPECT_FALSE(b.shadows);
  EXPECT_TRUE(a.sturm);
  EXPECT_FALSE(b.sturm);
  EXPECT_EQ(b.localBase, LocalBase::Caps);
  ASSERT_EQ(a.textures.size(), 1u);
  EXPECT_EQ(a.textures[0].color1, Color(1, 0, 0));
  EXPECT_TRUE(s.features.csg);
  EXPECT_TRUE(s.features.textures);
}

TEST(SceneBuilder, InheritedLayersStayFixedToTheParent) {
  Events e;
  e.construct(NodeKind::Composite, Field::None, [&] {
    e.sphere(Field::Items, {0, 0, 0}, 1, [&] { e.transform({{NodeKind::Translate, {1, 0, 0}}}); });
    e.construct(NodeKind::TextureChecker, Field::TextureField, [&] {
      e.b.color(Field::Color1, 1, 1, 1, 1);
      e.b.color(Field::Color2, 0, 0, 0, 1);
      e.b.num(Field::Width, 0.5, 1);
    });
  });
  Scene s = e.finish();
  const Object &child = s.objects[0].children[0];
  ASSERT_EQ(child.textures.size(), 1u);
  // The pattern's origin is the composite's origin: (-1, 0, 0) in the child's space.
  EXPECT_TRUE(near(child.textures[0].transform->forward.point({0, 0, 0}), {-1, 0, 0}));
  EXPECT_TRUE(s.objects[0].textures[0].transform->isIdentity());
}

TEST(SceneBuilder, InstancesOverrideAndAppend) {
  Events e;
  e.b.declBegin("Ball", NodeKind::Sphere, 1);
  e.sphere(Field::None, {0, 0, 0}, 1, [&] {
    e.material(0.1);
    e.transform({{NodeKind::Translate, {1, 0, 0}}});
  });
  e.b.declEnd();
  e.construct(NodeKind::ObjectRef, Field::None, [&] {
    e.b.use("Ball", 2);
    e.material(0.9);
    e.transform({{NodeKind::Scale, {2, 2, 2}}});
  }, 2);
  e.construct(NodeKind::ObjectRef, Field::None, [&] { e.b.use("Ball", 3); }, 3);
  Scene s = e.finish();
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  ASSERT_EQ(s.objects.size(), 2u);   // the declaration itself is not in the scene
  EXPECT_EQ(s.objects[0].material->diffusion.x, 0.9);
  EXPECT_TRUE(near(s.objects[0].worldFromObject->point({0, 0, 0}), {2, 0, 0}));
  EXPECT_EQ(s.objects[0].loc.locId, 2u);
  EXPECT_EQ(s.objects[1].material->diffusion.x, 0.1);
  EXPECT_TRUE(near(s.objects[1].worldFromObject->point({0, 0, 0}), {1, 0, 0}));
}

TEST(SceneBuilder, DeclarationValuesWithoutAnOpenConstruct) {
  // A declaration whose values come with no begin: an implicit construct of its kind.
  Events e;
  e.b.declBegin("Glass", NodeKind::Material, 1);
  e.b.color(Field::Diffusion, 0.01, 0.01, 0.01, 1);
  e.b.num(Field::RefractionIndex, 1.33, 1);
  e.b.declEnd();
  e.sphere(Field::None, {0, 0, 0}, 1, [&] {
    e.construct(NodeKind::MaterialRef, Field::MaterialField, [&] { e.b.use("Glass", 1); });
  });
  Scene s = e.finish();
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  EXPECT_EQ(s.objects[0].material->refractionIndex, 1.33);
  EXPECT_EQ(s.objects[0].material->diffusion.x, 0.01);
}

TEST(SceneBuilder, UnknownDeclarationAndWrongCategory) {
  Events e;
  e.construct(NodeKind::ObjectRef, Field::None, [&] { e.b.use("Nothing", 4); });
  ASSERT_FALSE(e.cap.errors.empty());
  EXPECT_EQ(e.cap.errors[0].message, "unknown object 'Nothing'");
  EXPECT_EQ(e.cap.errors[0].loc, 4u);
  EXPECT_TRUE(e.b.failed());

  Events f;
  f.b.declBegin("Wood", NodeKind::TextureSolid, 1);
  f.solid(Field::None, {1, 1, 0});
  f.b.declEnd();
  f.sphere(Field::None, {0, 0, 0}, 1, [&] {
    f.construct(NodeKind::MaterialRef, Field::MaterialField, [&] { f.b.use("Wood", 5); });
  });
  EXPECT_EQ(f.cap.firstError(), "'Wood' is a texture, not a material");
}

TEST(SceneBuilder, MapItemsAreSortedStably) {
  Events e;
  e.construct(NodeKind::Background, Field::None, [&] {
    e.construct(NodeKind::ColorMap, Field::Color, [&] {
      auto item = [&](double p, Color c) {
        e.construct(NodeKind::ColorMapItem, Field::Items, [&] {
          e.b.num(Field::MapPosition, p, 1);
          e.b.color(Field::Color, c.x, c.y, c.z, 1);
        });
      };
      item(0.5, {1, 0, 0});
      item(0, {0, 0, 0});
      item(0.5, {0, 0, 1});
      item(0.25, {0, 1, 0});
      e.b.enumValue(Field::Interpolation, 2, 1);
    });
  });
  Scene s = e.finish();
  ASSERT_TRUE(s.background.isMap);
  const auto &items = s.background.map.items;
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].position, 0);
  EXPECT_EQ(items[1].position, 0.25);
  EXPECT_EQ(items[2].color, Color(1, 0, 0));   // equal positions keep their order: a step
  EXPECT_EQ(items[3].color, Color(0, 0, 1));
  EXPECT_EQ(s.background.map.interpolation, Interpolation::Cubic);
}

TEST(SceneBuilder, TextureCompositesFlattenWithTheirPrefixes) {
  Events e;
  e.b.declBegin("Two", NodeKind::TextureComposite, 1);
  e.construct(NodeKind::TextureComposite, Field::None, [&] {
    e.solid(Field::Layers, {1, 0, 0}, [&] { e.b.enumValue(Field::Operator, 0, 1); });
    e.solid(Field::Layers, {0, 1, 0}, [&] {
      e.b.enumValue(Field::Operator, 2, 1);
      e.b.enumValue(Field::Apply, 1, 1);
    });
  });
  e.b.declEnd();
  e.construct(NodeKind::Cylinder, Field::None, [&] {
    e.vec(Field::Base, {0, 0, 0});
    e.vec(Field::Cap, {0, 0, 1});
    e.b.num(Field::Radius, 0.5, 1);
    e.b.enumValue(Field::Closure, 0, 1);
    e.construct(NodeKind::TextureRef, Field::TextureField, [&] {
      e.b.enumValue(Field::Apply, 0, 1);   // `side texture Two`
      e.b.use("Two", 1);
    });
    e.solid(Field::TextureField, {0, 0, 1}, [&] { e.b.enumValue(Field::Operator, 3, 1); });
  });
  Scene s = e.finish();
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  const auto &t = s.objects[0].textures;
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].color1, Color(1, 0, 0));
  EXPECT_EQ(t[0].op, TextureLayer::Op::Add);
  EXPECT_EQ(t[0].side, Side::SideOnly);
  EXPECT_EQ(t[1].op, TextureLayer::Op::Mul);
  EXPECT_EQ(t[1].side, Side::SideOnly);   // the outer prefix applies to every layer it yields
  EXPECT_EQ(t[2].op, TextureLayer::Op::Only);
  EXPECT_EQ(t[2].side, Side::Both);
}

// A construct that must be rejected with `message` (and nothing added).
void expectError(const std::function<void(Events &)> &build, const std::string &message) {
  Events e;
  build(e);
  Scene s = e.finish();
  EXPECT_EQ(e.cap.firstError(), message);
  EXPECT_TRUE(e.b.failed());
}

TEST(SceneBuilder, ValueChecks) {
  expectError([](Events &e) {
    e.construct(NodeKind::Sphere, Field::None, [&] {
      e.vec(Field::Center, {0, 0, 0});
      e.b.num(Field::Radius, 1, 1);
      e.construct(NodeKind::TextureColorMap, Field::TextureField, [&] {
        e.construct(NodeKind::ColorMap, Field::ColorMapField, [&] {
          e.construct(NodeKind::ColorMapItem, Field::Items, [&] {
            e.b.num(Field::MapPosition, 0, 1);
            e.b.color(Field::Color, 1, 1, 1, 1);
          });
        });
        e.construct(NodeKind::Noise, Field::NoiseField, [&] {
          e.b.num(Field::Amplitude, 1, 1);
          e.b.num(Field::Periodicity, 1, 1);
          e.b.num(Field::Octaves, 2.5, 1);
        });
      });
    });
  }, "the number of noise octaves must be a whole number from 1 to 20, not 2.5");

  expectError([](Events &e) {
    e.construct(NodeKind::SpotLight, Field::None, [&] {
      e.b.color(Field::Color, 1, 1, 1, 1);
      e.b.num(Field::Intensity, 1, 1);
      e.vec(Field::Location, {0, 0, 10});
      e.vec(Field::LookAt, {0, 0, 0});
      e.b.num(Field::Opening, 50, 1);
      e.b.num(Field::Falloff, 40, 1);
    });
  }, "the spot light's opening angle (50) is larger than its falloff angle (40)");

  expectError([](Events &e) {
    e.construct(NodeKind::Torus, Field::None, [&] {
      e.vec(Field::Position, {0, 0, 0});
      e.vec(Field::Normal, {0, 0, 1});
      e.b.num(Field::Radius, 1, 1);
      e.b.num(Field::InternalRadius, 1, 1);
    });
  }, "the torus's internal radius (1) must be smaller than its radius (1)");

  expectError([](Events &e) {
    e.sphere(Field::None, {0, 0, 0}, 1, [&] { e.transform({{NodeKind::Scale, {1, 0, 1}}}); });
  }, "scale factor 0 in scale [1, 0, 1]");

  expectError([](Events &e) {
    e.construct(NodeKind::Difference, Field::None, [&] {
      e.construct(NodeKind::Cut, Field::First, [&] {
        e.sphere(Field::First, {0, 0, 0}, 1);
        e.sphere(Field::Second, {1, 0, 0}, 1);
      });
      e.sphere(Field::Second, {0, 0, 1}, 1);
    });
  }, "the result of 'cut' is a surface, not a solid: it cannot be an operand of 'difference'");

  expectError([](Events &e) {
    e.construct(NodeKind::Intersection, Field::None, [&] {
      e.sphere(Field::First, {0, 0, 0}, 1);
      e.construct(NodeKind::Plane, Field::Second, [&] {
        e.vec(Field::Position, {0, 0, 0});
        e.vec(Field::Normal, {0, 0, 1});
      });
    });
  }, "a plane is a surface, not a solid: it cannot be an operand of 'intersection'");

  expectError([](Events &e) {
    for (int i = 0; i < 2; ++i)
      e.construct(NodeKind::Camera, Field::None, [&] {
        e.vec(Field::Location, {0, -4, 1});
        e.vec(Field::LookAt, {0, 0, 0});
      });
  }, "the scene has a second camera");

  expectError([](Events &e) {
    e.sphere(Field::None, {0, 0, 0}, HUGE_VAL);
  }, "the value of 'radius' is not a finite number (inf)");

  expectError([](Events &e) {
    e.construct(NodeKind::Sor, Field::None, [&] {
      e.vec(Field::Base, {0, 0, 0});
      e.vec(Field::Cap, {0, 0, 1});
      for (double p : {0.0, 0.5, 0.4, 1.0})
        e.construct(NodeKind::SorPoint, Field::Items, [&] {
          e.b.num(Field::Position, p, 1);
          e.b.num(Field::Distance, 1, 1);
        });
    });
  }, "the positions of a surface of revolution's points must increase: point 3 is at 0.4, after 0.5");
}

// A large scene's objects are not moved as the script adds them, and leave at
// most one segment unused (runtime/scene/SegmentedVector.h): 8193 objects sit
// in room for fewer than 8193 + a segment, where a std::vector that doubled
// had 16384 and one grown by half 9216.
TEST(SceneBuilder, ALargeScenesObjectsLeaveLittleUnused) {
  Events e;
  const int n = 8193;
  for (int i = 0; i < n; ++i) e.sphere(Field::None, {double(i), 0, 0}, 0.25);
  Scene s = e.finish();
  EXPECT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  ASSERT_EQ(s.objects.size(), size_t(n));
  EXPECT_LT(s.objects.capacity(), size_t(n) + ObjectList::segmentLimit());
  for (int i : {0, 4095, 4096, 6144, n - 1}) EXPECT_EQ(s.objects[size_t(i)].points[0].x, double(i)) << i;
}

TEST(SceneBuilder, DegenerateObjectsAreLeftOutWithAWarning) {
  Events e;
  e.sphere(Field::None, {0, 0, 0}, 0, {}, 7);
  e.construct(NodeKind::Triangle, Field::None, [&] {
    e.vec(Field::Point1, {0, 0, 0});
    e.vec(Field::Point2, {1, 1, 1});
    e.vec(Field::Point3, {2, 2, 2});
  });
  e.construct(NodeKind::Merge, Field::None, [&] {
    e.sphere(Field::First, {0, 0, 0}, 1);
    e.sphere(Field::Second, {0, 0, 0}, -1);
  });
  e.sphere(Field::None, {0, 0, 0}, 1);
  Scene s = e.finish();
  EXPECT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  EXPECT_FALSE(e.b.failed());
  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(e.cap.warnings.size(), 4u);
  EXPECT_EQ(e.cap.warnings[0].message, "sphere left out: its radius is not positive (0)");
  EXPECT_EQ(e.cap.warnings[0].loc, 7u);
  EXPECT_EQ(e.cap.warnings[1].message, "triangle left out: its points are coincident or collinear");
  EXPECT_EQ(e.cap.warnings[3].message, "merge left out: one of its operands was left out");
}

TEST(SceneBuilder, FilesAreResolvedThroughTheSearchPath) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "imagin-eval-fonts";
  fs::create_directories(dir);
  { std::ofstream(dir / "test.ttf") << "not really a font"; }
  Events e;
  e.b.setSearchPath({"/nonexistent-dir", dir.string()});
  auto text = [&](const char *font) {
    e.construct(NodeKind::Text, Field::None, [&] {
      e.b.str(Field::String, "\\065B\\999", 1);
      e.b.str(Field::Font, font, 3);
      e.vec(Field::First, {0, 0, 0});
      e.vec(Field::Second, {1, 0, 0});
      e.b.num(Field::Dimension, 1, 1);
    });
  };
  text("test.ttf");
  ASSERT_TRUE(e.cap.errors.empty()) << e.cap.firstError();
  text("missing.ttf");
  Scene s = e.finish();
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].sweep->text, "AB\\999");
  EXPECT_EQ(fs::path(s.objects[0].sweep->font), dir / "test.ttf");
  ASSERT_EQ(e.cap.errors.size(), 1u);
  EXPECT_EQ(e.cap.errors[0].loc, 3u);
  EXPECT_EQ(e.cap.errors[0].message.rfind("font file 'missing.ttf' was not found", 0), 0u)
      << e.cap.errors[0].message;
  fs::remove_all(dir);
}

TEST(SceneBuilder, AMissingBitmapIsAnErrorNamingTheFile) {
  Events e;
  e.sphere(Field::None, {0, 0, 0}, 1, [&] {
    e.construct(NodeKind::TextureBitmap, Field::TextureField, [&] { e.b.str(Field::File, "nowhere.png", 6); });
  });
  EXPECT_TRUE(e.b.failed());
  ASSERT_EQ(e.cap.errors.size(), 1u);
  EXPECT_EQ(e.cap.errors[0].loc, 6u);
  EXPECT_EQ(e.cap.errors[0].message.rfind("bitmap file 'nowhere.png' was not found", 0), 0u) << e.cap.errors[0].message;
}

TEST(SceneBuilder, ARedeclarationServesWhatFollows) {
  // A declaration in a loop: each use sees the declaration made before it.
  Events e;
  for (double r : {1.0, 2.0}) {
    e.b.declBegin("B", NodeKind::Sphere, 1);
    e.sphere(Field::None, {0, 0, 0}, r);
    e.b.declEnd();
    e.construct(NodeKind::ObjectRef, Field::None, [&] { e.b.use("B", 1); });
  }
  Scene s = e.finish();
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].scalars[0], 1);
  EXPECT_EQ(s.objects[1].scalars[0], 2);
}

TEST(SceneBuilder, DoublingDeclarationsAreBounded) {
  // declare S composite { items { object S {}, object S {} } }, 40 times over:
  // 2^40 objects if nothing stopped it.
  Events e;
  e.b.setObjectLimit(1000);
  e.b.declBegin("S", NodeKind::Sphere, 1);
  e.sphere(Field::None, {0, 0, 0}, 1);
  e.b.declEnd();
  for (int i = 0; i < 40; ++i) {
    e.b.declBegin("S", NodeKind::Composite, 1);
    e.construct(NodeKind::Composite, Field::None, [&] {
      for (int j = 0; j < 2; ++j)
        e.construct(NodeKind::ObjectRef, Field::Items, [&] { e.b.use("S", 1); });
    });
    e.b.declEnd();
  }
  e.construct(NodeKind::ObjectRef, Field::None, [&] { e.b.use("S", 9); });
  EXPECT_TRUE(e.b.failed());
  EXPECT_EQ(e.cap.firstError(), "the scene has more than 1000 objects");
}

TEST(SceneBuilder, UnbalancedEventsAreInternalErrorsNotCrashes) {
  Events e;
  e.b.end();
  e.b.num(Field::Radius, 1, 1);
  e.b.declEnd();
  e.b.use("x", 1);
  e.b.begin(static_cast<NodeKind>(9999), Field::None, 1);
  EXPECT_TRUE(e.b.failed());
  for (const auto &r : e.cap.errors) EXPECT_EQ(r.message.rfind("internal error", 0), 0u) << r.message;
  Scene s = e.finish();
  EXPECT_TRUE(s.objects.empty());
}

} // namespace
