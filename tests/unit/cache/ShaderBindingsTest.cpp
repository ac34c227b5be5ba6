// What the --jit scene cache keeps of a compiled static scene instead of the
// scene: the shader references the back end wrote. Applied to the scene as
// evaluated, they must give back the compiled scene exactly, and refuse a
// scene of another shape without touching it. The scene's fingerprint,
// part of the cache key, must see every field the serialised form holds.
#include "compiler/cache/ShaderBindings.h"
#include "runtime/scene/SceneSerialize.h"

#include <gtest/gtest.h>

using namespace imagin;

namespace {

TextureLayer userLayer(uint32_t function) {
  TextureLayer l{};
  l.kind = TextureLayer::Kind::ColorMap;
  l.pattern.edit().function.kind = TextureFunction::Kind::User;
  l.pattern.edit().function.userFunction = function;
  l.pattern.edit().function.captures = {1.5, 2.5};
  return l;
}

// Three leaves, a composite of two, many spheres sharing one shader.
Scene evaluatedScene() {
  Scene s;
  for (int i = 0; i < 50; ++i) {
    Object o{};
    o.points = {{double(i), 0, 0}};
    o.textures = {userLayer(3)};
    s.objects.push_back(o);
  }
  Object composite{};
  Object a{}, b{};
  a.textures = {userLayer(4), userLayer(3)};
  b.bumps.push_back(BumpsLayer{});
  b.bumps[0].function.kind = TextureFunction::Kind::User;
  b.bumps[0].function.userFunction = 4;
  composite.children = {a, b};
  s.objects.push_back(composite);
  return s;
}

// What ShaderEmitter does: shader indices on the leaves, user functions
// moved to variants.
Scene compiledFrom(Scene s) {
  for (size_t i = 0; i < 50; ++i) {
    s.objects[i].textureShader = 0;
    s.objects[i].textures[0].pattern.edit().function.userFunction = 7;
  }
  Object &c = s.objects[50];
  c.children[0].textureShader = 1;
  c.children[0].textures[0].pattern.edit().function.userFunction = 8;
  c.children[0].textures[1].pattern.edit().function.userFunction = 7;
  c.children[1].bumpsShader = 0;
  c.children[1].bumps[0].function.userFunction = 9;
  return s;
}

} // namespace

TEST(ShaderBindings, AppliedToTheEvaluatedSceneTheyGiveTheCompiledScene) {
  const Scene evaluated = evaluatedScene(), compiled = compiledFrom(evaluated);
  const std::string bindings = encodeShaderBindings(compiled);
  // Runs: the 50 spheres' equal fields take a few pairs, not 50 × 3 values.
  EXPECT_LT(bindings.size(), 16u * 20u);
  Scene scene = evaluated;
  ASSERT_TRUE(applyShaderBindings(bindings, scene));
  EXPECT_EQ(serializeScene(scene), serializeScene(compiled));
  EXPECT_NE(serializeScene(evaluated), serializeScene(compiled));
}

// A texture layer's pattern is shared by the copies of its layer: a binding
// that stores the function id it already has must not copy it.
TEST(ShaderBindings, AnUnchangedFunctionIdLeavesTheSharedPatternShared) {
  const Scene evaluated = evaluatedScene();
  Scene scene = evaluated;   // every layer's pattern shared with `evaluated`
  ASSERT_TRUE(applyShaderBindings(encodeShaderBindings(evaluated), scene));
  for (size_t i = 0; i < 50; ++i)
    EXPECT_EQ(&scene.objects[i].textures[0].pattern.get(), &evaluated.objects[i].textures[0].pattern.get());
  // One that changes it copies it, and only the bound scene sees the change.
  ASSERT_TRUE(applyShaderBindings(encodeShaderBindings(compiledFrom(evaluated)), scene));
  EXPECT_NE(&scene.objects[0].textures[0].pattern.get(), &evaluated.objects[0].textures[0].pattern.get());
  EXPECT_EQ(scene.objects[0].textures[0].pattern->function.userFunction, 7u);
  EXPECT_EQ(evaluated.objects[0].textures[0].pattern->function.userFunction, 3u);
}

TEST(ShaderBindings, ASceneOfAnotherShapeIsRefusedAndLeftAlone) {
  const Scene compiled = compiledFrom(evaluatedScene());
  const std::string bindings = encodeShaderBindings(compiled);
  Scene other = evaluatedScene();
  other.objects.pop_back();   // fewer fields
  const std::string before = serializeScene(other);
  EXPECT_FALSE(applyShaderBindings(bindings, other));
  EXPECT_EQ(serializeScene(other), before);
  Scene more = evaluatedScene();
  more.objects[0].textures.push_back(userLayer(2));   // one field more
  EXPECT_FALSE(applyShaderBindings(bindings, more));
  EXPECT_FALSE(applyShaderBindings(bindings.substr(0, bindings.size() - 3), more));   // not whole runs
}

TEST(SceneFingerprint, FollowsTheSerialisedForm) {
  const Scene s = evaluatedScene();
  Scene copy = s;
  EXPECT_EQ(fingerprintScene(s), fingerprintScene(copy));
  copy.objects[7].points[0].y = 1e-300;   // any number
  EXPECT_NE(fingerprintScene(s), fingerprintScene(copy));
  Scene shader = s;
  shader.objects[50].children[1].bumpsShader = 2;   // a nested field
  EXPECT_NE(fingerprintScene(s), fingerprintScene(shader));
  Scene captures = s;
  captures.objects[3].textures[0].pattern.edit().function.captures[1] = 2.5000000000000004;
  EXPECT_NE(fingerprintScene(s), fingerprintScene(captures));
}
