// Scene text through the front end, the lowering and the evaluator: the
// script's semantics as a user sees them, and the scenes the builder makes.
#include "TestSupport.h"
#include "compiler/frontend/Frontend.h"
#include "compiler/lower/Lower.h"
#include "ir/eval/Evaluator.h"
#include "runtime/scene/SceneDump.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using namespace imagin;
using imagin::test::Captured;

struct Result {
  bool compiled = false, ran = false;
  std::string diagnostics;
  std::string out;
  std::vector<std::string> errors;     // "LINE: message"
  std::vector<std::string> warnings;
  Scene scene;
  std::string dump;
};

Result run(const std::string &text, ContextOptions options = {}) {
  Result r;
  SourceManager sources;
  std::ostringstream diagText;
  Diagnostics diags(sources, diagText);
  ast::Program program;
  ir::Module module;
  bool parsed = parseText("test.img", text, ParseOptions{}, sources, diags, program);
  r.compiled = parsed && lowerProgram(program, sources, diags, LowerOptions{}, module);
  r.diagnostics = diagText.str();
  if (!r.compiled) return r;
  Captured cap;
  options.sink.error = [&](uint32_t loc, std::string_view m) {
    uint32_t line = loc < module.locations.size() ? module.locations[loc].line : 0;
    r.errors.push_back(std::to_string(line) + ": " + std::string(m));
  };
  options.sink.warning = [&](uint32_t loc, std::string_view m) {
    uint32_t line = loc < module.locations.size() ? module.locations[loc].line : 0;
    r.warnings.push_back(std::to_string(line) + ": " + std::string(m));
  };
  std::ostringstream out;
  options.out = &out;
  ContextPtr ctx = createContext(options);
  r.ran = runScript(module, *ctx);
  r.out = out.str();
  r.scene = contextBuilder(*ctx).finish();
  std::ostringstream dump;
  dumpScene(r.scene, dump);
  r.dump = dump.str();
  return r;
}

TEST(EndToEnd, ForLoopsOfTheReference) {
  Result up = run("n = 0\nfor (x, -10, 10, 1) { n = n + 1 }\nprint n\nprint x\n");
  ASSERT_TRUE(up.compiled) << up.diagnostics;
  EXPECT_EQ(up.out, "21\n10\n");
  Result down = run("n = 0\nfor (x, 10, -10, -1.5) { n = n + 1 }\nprint n\nprint x\n");
  EXPECT_EQ(down.out, "14\n-9.5\n");
  Result once = run("for (x, 1, 0, 1) { print x }\n");
  EXPECT_EQ(once.out, "1\n");
  Result assign = run("n = 0\nfor (x, 1, 3, 1) { x = 100\nn = n + 1 }\nprint n\n");
  EXPECT_EQ(assign.out, "3\n");
}

TEST(EndToEnd, ScriptErrorsNameTheirLine) {
  Result div = run("print 1\nz = 0\nprint 1/z\nprint 2\n");
  ASSERT_TRUE(div.compiled) << div.diagnostics;
  EXPECT_FALSE(div.ran);
  EXPECT_EQ(div.out, "1\n");
  ASSERT_EQ(div.errors.size(), 1u);
  EXPECT_EQ(div.errors[0], "3: division by zero");

  Result idx = run("declare v[3]\ni = 5\nv[i] = 1\n");
  ASSERT_EQ(idx.errors.size(), 1u);
  EXPECT_EQ(idx.errors[0], "3: index 5 is outside array 'v' of 3 elements");

  ContextOptions small;
  small.loopLimit = 100;
  Result loop = run("x = 0\ndo {\n  x = x + 1\n} while (x > 0)\n", small);
  ASSERT_EQ(loop.errors.size(), 1u);
  EXPECT_EQ(loop.errors[0], "2: loop ran past 100 passes");
}

TEST(EndToEnd, ASceneWithInheritanceAndInstances) {
  Result r = run(R"(
camera { [0, -4, 1.6], [0, 0, 1], focal 0.015 }
punctual_light { (1, 1, 1), 1, [0, 0, 10] }
declare Ball sphere { [0, 0, 0], 0.5 }
composite {
  items {
    for (i, 0, 2, 1) {
      object Ball { transform { translate [i, 0, 0] } }
    },
    sphere { [0, 0, 3], 1, material { 0.1, 0.2, 0.3, 0.4 } }
  },
  material { 0.5, 0.5, 0, 0 },
  transform { scale [2, 2, 2] }
}
)");
  ASSERT_TRUE(r.compiled) << r.diagnostics;
  ASSERT_TRUE(r.ran) << (r.errors.empty() ? "" : r.errors[0]);
  ASSERT_EQ(r.scene.objects.size(), 1u);
  const Object &c = r.scene.objects[0];
  ASSERT_EQ(c.children.size(), 4u);
  EXPECT_EQ(c.children[2].worldFromObject->point({0, 0, 0}), Vec3(4, 0, 0));
  EXPECT_EQ(c.children[0].material->diffusion.x, 0.5);
  EXPECT_EQ(c.children[3].material->diffusion.x, 0.1);
  EXPECT_NE(r.dump.find("  object sphere center [0, 0, 0] radius 0.5 transform [2, 0, 0, 4; 0, 2, 0, 0; "
                        "0, 0, 2, 0] material custom texture white\n"),
            std::string::npos)
      << r.dump;
}

TEST(EndToEnd, TemplatesAndUserFunctions) {
  Result r = run(R"(
template Wood(a) texture_colormap {
  colormap { items { [0, (1, 0, 0)], [1, (0, 0, 1)] } },
  function "x * a + y"
}
sphere { [0, 0, 0], 1, texture Wood(3) }
)");
  ASSERT_TRUE(r.compiled) << r.diagnostics;
  ASSERT_TRUE(r.ran) << (r.errors.empty() ? "" : r.errors[0]);
  const TextureLayer &L = r.scene.objects[0].textures.at(0);
  EXPECT_EQ(L.pattern->function.kind, TextureFunction::Kind::User);
  EXPECT_EQ(L.pattern->function.captures, std::vector<double>{3});
}

TEST(EndToEnd, BuilderChecksReportTheSceneLine) {
  Result r = run("sphere { [0, 0, 0], 1 }\nr = 0\nsphere { [0, 0, 0], r }\nt = 0.5\n"
                 "torus { O, Oz, t, 1 }\n");
  ASSERT_TRUE(r.compiled) << r.diagnostics;
  EXPECT_FALSE(r.ran);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "3: sphere left out: its radius is not positive (0)");
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0], "5: the torus's internal radius (1) must be smaller than its radius (0.5)");
}

TEST(EndToEnd, EveryBadConstructIsReportedUpToTheCap) {
  Result two = run("sor { O, Oz, close, items { [0, 1], [1, 1], [2, 1] } }\nprint 1\n"
                   "sor { O, Oz, close, items { [0, 1], [1, 1], [0.5, 1], [2, 1] } }\nprint 2\n");
  ASSERT_TRUE(two.compiled) << two.diagnostics;
  EXPECT_FALSE(two.ran);
  EXPECT_EQ(two.out, "1\n2\n");
  ASSERT_EQ(two.errors.size(), 2u);
  EXPECT_EQ(two.errors[0], "1: a surface of revolution needs at least four points, not 3");
  EXPECT_EQ(two.errors[1].rfind("3: the positions of a surface of revolution's points must increase", 0), 0u);

  Result many = run("for (i, 1, 1000, 1) {\n  r = 0\n  torus { O, Oz, 1, 2 + r }\n}\nprint 1\n");
  ASSERT_TRUE(many.compiled) << many.diagnostics;
  EXPECT_FALSE(many.ran);
  EXPECT_EQ(many.errors.size(), 20u);
  EXPECT_EQ(many.out, "");
}

} // namespace
