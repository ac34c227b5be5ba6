// The tracer variant a compiled scene names (ImgCompiledScene::tracer): the
// compiler picks the one with exactly the features the scene needs, by the
// renderer's own rule; a clock-dependent scene names the dispatcher,
// --no-specialize the all-features variant; and a variant that lacks a
// feature the scene needs is refused at render time, never traced with.
#include "compiler/codegen/JitCompiler.h"
#include "ir/IRBuilder.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/RenderImage.h"

#include <gtest/gtest.h>

#include <string>

namespace imagin::test {
namespace {

Object sphereAt(Vec3 c, double r) {
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {c};
  o.scalars = {r};
  return o;
}

// A scene with a camera, one plain sphere and whatever `extra` adds.
struct VariantScene {
  ir::Module m;
  Scene scene;

  VariantScene() {
    ir::FuncId main = ir::addFunction(m, "main", ir::FunctionKind::Script);
    ir::IRBuilder(m, main).ret();
    m.entry = main;
    Camera c;
    c.location = {0, -6, 2};
    c.lookAt = {0, 0, 0.5};
    scene.camera = c;
    scene.objects.push_back(sphereAt({0, 0, 1}, 1));
  }

  CompileInput input(bool clockDependent = false) const {
    CompileInput in;
    in.module = &m;
    in.clockDependent = clockDependent;
    in.staticScene = clockDependent ? nullptr : &scene;
    return in;
  }
};

const ImgTracerVariant *symbolNamed(const std::string &name) {
  for (const TracerSymbol &t : tracerSymbols())
    if (name == t.name) return t.variant;
  return nullptr;
}

std::string compiledTracerName(const CompileInput &in, const CodegenOptions &options = {}) {
  std::string error;
  auto jit = jitCompile(in, options, error);
  if (!jit) return "compile error: " + error;
  for (const TracerSymbol &t : tracerSymbols())
    if (t.variant == jit->descriptor().tracer) return t.name;
  return "unknown";
}

Material transparent() {
  Material m;
  m.transparency = {0.8, 0.8, 0.8};
  m.refractionIndex = 1.5;
  return m;
}

TEST(TracerVariantLink, SymbolNamesAreTheDefinitionsNames) {
  auto symbols = tracerSymbols();
  ASSERT_EQ(symbols.size(), kAllTracerFeatures + 2);
  for (unsigned f = 0; f <= kAllTracerFeatures; ++f) {
    EXPECT_EQ(symbols[f].name, tracerVariantSymbol(f));
    EXPECT_EQ(symbols[f].variant->features, f);
    EXPECT_NE(symbols[f].variant->radiance, nullptr);
    EXPECT_EQ(symbols[f].variant->choices, nullptr);
  }
  EXPECT_EQ(tracerVariantSymbol(0), "img_tracer_none");
  EXPECT_EQ(tracerVariantSymbol(kTraceFog | kTraceTransparency), "img_tracer_fog_transparency");
  EXPECT_EQ(std::string(symbols.back().name), kTracerDispatchSymbol);
  EXPECT_EQ(symbols.back().variant, &img_tracer_dispatch);
}

TEST(TracerVariantLink, DispatcherPicksTheExactVariant) {
  std::string error;
  for (unsigned f = 0; f <= kAllTracerFeatures; ++f) {
    const ImgTracerVariant *v = resolveTracer(img_tracer_dispatch, f, error);
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->features, f);
  }
}

TEST(TracerVariantLink, FixedVariantRunsWhenItHasEveryNeededFeature) {
  std::string error;
  const ImgTracerVariant *all = symbolNamed(tracerVariantSymbol(kAllTracerFeatures));
  EXPECT_EQ(resolveTracer(*all, kTraceFog, error), all);
  const ImgTracerVariant *fog = symbolNamed("img_tracer_fog");
  EXPECT_EQ(resolveTracer(*fog, kTraceFog, error), fog);
  EXPECT_EQ(resolveTracer(*fog, 0, error), fog);
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(resolveTracer(*fog, kTraceFog | kTraceReflection, error), nullptr);
  EXPECT_NE(error.find("reflection"), std::string::npos) << error;
}

TEST(TracerVariantLink, RenderRefusesAVariantMissingAFeature) {
  VariantScene s;
  Fog fog;
  fog.color = {0.5, 0.5, 0.5};
  fog.density = 0.2;
  s.scene.fogs.push_back(fog);
  RenderOptions o;
  o.width = 8;
  o.height = 6;
  o.quiet = true;
  o.threads = 1;
  Image image;
  std::string error;
  EXPECT_FALSE(renderImageWith(*symbolNamed("img_tracer_none"), s.scene, o, image, error));
  EXPECT_NE(error.find("fog"), std::string::npos) << error;
  error.clear();
  EXPECT_TRUE(renderImageWith(*symbolNamed("img_tracer_fog"), s.scene, o, image, error)) << error;
}

TEST(TracerVariantLink, StaticSceneNamesItsOwnFeatures) {
  VariantScene plain;
  EXPECT_EQ(compiledTracerName(plain.input()), "img_tracer_none");

  VariantScene glass;
  glass.scene.objects[0].material = transparent();
  glass.scene.objects[0].hasMaterial = true;
  EXPECT_EQ(tracerFeaturesOfScene(glass.scene), unsigned(kTraceTransparency));
  EXPECT_EQ(compiledTracerName(glass.input()), "img_tracer_transparency");

  VariantScene foggy;
  Fog fog;
  fog.density = 0.1;
  foggy.scene.fogs.push_back(fog);
  foggy.scene.objects[0].material.edit().reflection = {0.5, 0.5, 0.5};
  foggy.scene.objects[0].hasMaterial = true;
  EXPECT_EQ(compiledTracerName(foggy.input()), "img_tracer_fog_reflection");
}

// An extraction's second operand is shaded with the first operand's
// material: a transparent cutter of an opaque solid needs no refraction.
TEST(TracerVariantLink, ExtractionOperandTakesTheFirstOperandsMaterial) {
  VariantScene s;
  Object cutter = sphereAt({0.5, 0, 1}, 0.7);
  cutter.material = transparent();
  cutter.hasMaterial = true;
  Object cut;
  cut.kind = Object::Kind::Extraction;
  cut.children = {s.scene.objects[0], cutter};
  s.scene.objects = {cut};
  SceneGeometry geometry;
  geometry.build(s.scene.objects, {});
  unsigned runtime = tracerFeaturesOf(s.scene, geometry);
  EXPECT_EQ(runtime, 0u);
  EXPECT_EQ(tracerFeaturesOfScene(s.scene), runtime);
  EXPECT_EQ(compiledTracerName(s.input()), "img_tracer_none");
}

TEST(TracerVariantLink, ClockSceneNamesTheDispatcher) {
  VariantScene s;
  EXPECT_EQ(compiledTracerName(s.input(true)), kTracerDispatchSymbol);
}

TEST(TracerVariantLink, NoSpecializeNamesTheAllFeaturesVariant) {
  VariantScene s;
  CodegenOptions options;
  options.specialize = false;
  EXPECT_EQ(compiledTracerName(s.input(), options), tracerVariantSymbol(kAllTracerFeatures));
}

} // namespace
} // namespace imagin::test
