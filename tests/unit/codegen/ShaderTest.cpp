// Shader callbacks of a static scene: solid textures become constant-color
// functions, user functions with fixed captures become variants with the
// values folded in, and the listing shows what a scene does not use is absent.
#include "compiler/codegen/JitCompiler.h"
#include "ir/IRBuilder.h"
#include "ir/eval/Evaluator.h"

#include <gtest/gtest.h>

#include <sstream>

namespace imagin::test {
namespace {

using ir::FunctionKind;
using ir::Opcode;
using ir::Reg;

struct ShaderScene {
  ir::Module m;
  ir::FuncId wave = 0;
  Scene scene;

  ShaderScene() {
    ir::FuncId main = ir::addFunction(m, "main", FunctionKind::Script);
    ir::IRBuilder(m, main).ret();
    m.entry = main;
    // wave(x, y, z; a, b) = sin(a * x) + b * z
    wave = ir::addFunction(m, "wave", FunctionKind::UserFunction, {"x", "y", "z", "a", "b"});
    ir::IRBuilder b(m, wave);
    Reg s = b.math(ir::MathFn::Sin, {b.binary(Opcode::Mul, b.loadLocal(3), b.loadLocal(0))});
    b.ret(b.binary(Opcode::Add, s, b.binary(Opcode::Mul, b.loadLocal(4), b.loadLocal(2))));

    Object solid;
    solid.kind = Object::Kind::Sphere;
    TextureLayer layer;
    layer.kind = TextureLayer::Kind::Solid;
    layer.color1 = Color(0.25, 0.5, 0.75);
    solid.textures.push_back(layer);
    scene.objects.push_back(solid);

    Object mapped;
    mapped.kind = Object::Kind::Sphere;
    TextureLayer map;
    map.kind = TextureLayer::Kind::ColorMap;
    map.pattern.edit().function.kind = TextureFunction::Kind::User;
    map.pattern.edit().function.userFunction = wave;
    map.pattern.edit().function.captures = {3, -0.5};
    mapped.textures.push_back(map);
    scene.objects.push_back(mapped);
  }

  CompileInput input() const {
    CompileInput in;
    in.module = &m;
    in.clockDependent = false;
    in.staticScene = &scene;
    return in;
  }
};

TEST(Shaders, SolidTextureIsAConstantColorFunction) {
  ShaderScene s;
  std::string error;
  auto compiled = jitCompile(s.input(), CodegenOptions{}, error);
  ASSERT_TRUE(compiled) << error;
  ASSERT_TRUE(compiled->staticScene());
  EXPECT_FALSE(compiled->descriptor().script);   // a static scene runs no script
  const Object &o = compiled->staticScene()->objects[0];
  ASSERT_EQ(o.textureShader, 0);
  const ShaderTable &t = *compiled->descriptor().shaders;
  ASSERT_EQ(t.texture_count, 2u);
  ImgHit hit{};
  double rgb[3] = {-1, -1, -1};
  t.textures[0](&hit, rgb);
  EXPECT_EQ(rgb[0], 0.25);
  EXPECT_EQ(rgb[1], 0.5);
  EXPECT_EQ(rgb[2], 0.75);
  // Not solid: a generated stack of its own (issue 6); its map has no items, so black.
  ASSERT_EQ(compiled->staticScene()->objects[1].textureShader, 1);
  t.textures[1](&hit, rgb);
  EXPECT_EQ(rgb[0], 0.0);
  EXPECT_EQ(rgb[1], 0.0);
  EXPECT_EQ(rgb[2], 0.0);
}

TEST(Shaders, FixedCapturesAreFoldedIntoAVariant) {
  ShaderScene s;
  std::string error;
  auto compiled = jitCompile(s.input(), CodegenOptions{}, error);
  ASSERT_TRUE(compiled) << error;
  const TextureFunction &fn = compiled->staticScene()->objects[1].textures[0].pattern->function;
  ASSERT_GE(fn.userFunction, s.m.functions.size());   // a variant, past the module's functions
  const ShaderTable &t = *compiled->descriptor().shaders;
  ASSERT_LT(fn.userFunction, t.user_count);
  ImgUserFn variant = t.user_functions[fn.userFunction];
  ImgUserFn generic = t.user_functions[s.wave];
  for (double x : {0.0, 0.3, -2.0, 10.0}) {
    double args[5] = {x, 1, 2, 3, -0.5};
    double want = evalUserFunction(s.m, s.wave, args);
    EXPECT_EQ(variant(x, 1, 2, nullptr), want);        // needs no captures at all
    EXPECT_EQ(generic(x, 1, 2, args + 3), want);
  }
  EXPECT_EQ(compiled->summary().captureVariants, 1u);
}

TEST(Shaders, NoSpecializeKeepsTheGenericPath) {
  ShaderScene s;
  CodegenOptions options;
  options.specialize = false;
  std::string error;
  auto compiled = jitCompile(s.input(), options, error);
  ASSERT_TRUE(compiled) << error;
  EXPECT_EQ(compiled->staticScene()->objects[0].textureShader, -1);
  EXPECT_EQ(compiled->staticScene()->objects[1].textures[0].pattern->function.userFunction, s.wave);
  EXPECT_EQ(compiled->descriptor().shaders->texture_count, 0u);
}

std::string listing(const CompileInput &input, int opt = 2) {
  CodegenOptions options;
  options.optLevel = opt;
  options.triple = "x86_64-pc-linux-gnu";
  options.cpu = "x86-64";
  std::ostringstream out;
  std::string error;
  EXPECT_TRUE(emitLLVM(input, options, out, error)) << error;
  return out.str();
}

TEST(Listing, StaticSceneHasNoScriptAndAConstantColor) {
  ShaderScene s;
  std::string text = listing(s.input());
  EXPECT_EQ(text.find("@script."), std::string::npos);
  EXPECT_EQ(text.find("img_scene_begin"), std::string::npos);
  EXPECT_NE(text.find("define internal void @texture.solid.0"), std::string::npos);
  EXPECT_NE(text.find("store double 7.500000e-01"), std::string::npos);
  // The variant calls sin on 3 * x and adds -0.5 * z: the captures are constants.
  EXPECT_NE(text.find("fmul double %0, 3.000000e+00"), std::string::npos) << text;
}

TEST(Listing, ClockDependentSceneKeepsItsScript) {
  ShaderScene s;
  CompileInput in = s.input();
  in.clockDependent = true;
  in.staticScene = nullptr;
  std::string text = listing(in);
  EXPECT_NE(text.find("i32 @script.0.main(ptr"), std::string::npos) << text;
  EXPECT_EQ(text.find("@texture.solid"), std::string::npos);
}

TEST(Listing, MathStaysCallsIntoTheSameLibrary) {
  // sin must stay a call to libm (never folded by LLVM's own tables), and
  // nothing may use fast-math flags.
  ShaderScene s;
  std::string text = listing(s.input(), 3);
  EXPECT_NE(text.find("call double @sin("), std::string::npos);
  EXPECT_EQ(text.find(" fast "), std::string::npos);
  EXPECT_EQ(text.find("contract"), std::string::npos);
}

} // namespace
} // namespace imagin::test
