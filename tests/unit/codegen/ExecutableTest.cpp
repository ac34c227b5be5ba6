// Render executables end to end: scene text -> front end -> IR -> object file
// -> linked executable, run as a separate process. It must need no LLVM at
// run time, hold a static scene as data (its prints happened at compile
// time), run the script per frame when clock is read, and give the pixels
// the JIT gives.
#include "Shell.h"

#include "compiler/codegen/Codegen.h"
#include "compiler/frontend/Frontend.h"
#include "compiler/lower/Lower.h"
#include "ir/ClockDependence.h"
#include "ir/eval/Evaluator.h"
#include "runtime/abi/ScriptContext.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace imagin::test {
namespace {

struct Compiled {
  SourceManager sources;
  ir::Module module;
  Scene scene;
  bool clockDependent = false;
  std::string compilePrints;
};

bool compileText(const std::string &text, Compiled &c) {
  std::ostringstream diagText;
  Diagnostics diags(c.sources, diagText);
  ast::Program program;
  if (!parseText("scene.img", text, ParseOptions{}, c.sources, diags, program) ||
      !lowerProgram(program, c.sources, diags, LowerOptions{}, c.module)) {
    ADD_FAILURE() << diagText.str();
    return false;
  }
  c.clockDependent = ir::moduleDependsOnClock(c.module);
  if (!c.clockDependent) {
    std::ostringstream out;
    ContextOptions o;
    o.out = &out;
    ContextPtr ctx = createContext(o);
    if (!runScript(c.module, *ctx)) return false;
    c.scene = contextBuilder(*ctx).finish();
    c.compilePrints = out.str();
  }
  return true;
}

CompileInput inputOf(const Compiled &c) {
  CompileInput in;
  in.module = &c.module;
  in.clockDependent = c.clockDependent;
  in.staticScene = c.clockDependent ? nullptr : &c.scene;
  in.sceneName = "scene.img";
  return in;
}

std::string readFile(const fs::path &p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Executables : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("imagin-exe-test-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const char *kStaticScene = R"(
camera { [0, -5, 2], [0, 0, 0.5] }
punctual_light { (1, 1, 1), 1, [-3, -4, 6] }
plane { [0, 0, 0], [0, 0, 1], texture_solid { (0.2, 0.6, 0.3) } }
sphere { [0, 0, 0.8], 0.8, texture_solid { (0.9, 0.3, 0.1) } }
print "built once"
)";

const char *kClockScene = R"(
camera { [0, -5, 2], [0, 0, 0.5] }
punctual_light { (1, 1, 1), 1, [-3, -4, 6] }
plane { [0, 0, 0], [0, 0, 1] }
sphere { [clock - 1, 0, 0.8], 0.6 }
print clock
)";

TEST_F(Executables, StaticSceneIsDataAndMatchesTheJit) {
  Compiled c;
  ASSERT_TRUE(compileText(kStaticScene, c));
  ASSERT_FALSE(c.clockDependent);
  EXPECT_EQ(c.compilePrints, "built once\n");
  std::string error;
  fs::path exe = dir_ / "scene";
  ASSERT_TRUE(compileExecutable(inputOf(c), CodegenOptions{}, exe.string(), error)) << error;

  std::string out;
  ASSERT_EQ(shell(exe.string() + " -o " + (dir_ / "exe.png").string() + " --size 40x30 --quiet", out), 0);
  EXPECT_EQ(out, "");   // the print ran when the scene was compiled, not now
  ASSERT_TRUE(fs::exists(dir_ / "exe.png"));

  // Needs no LLVM (nor imaginc) at run time.
  ASSERT_EQ(shell("ldd " + exe.string(), out), 0);
  EXPECT_EQ(out.find("LLVM"), std::string::npos) << out;

  JitRunOptions run;
  run.render.width = 40;
  run.render.height = 30;
  run.render.quiet = true;
  run.render.output = (dir_ / "jit.png").string();
  ASSERT_EQ(jitRender(inputOf(c), CodegenOptions{}, run, error), 0) << error;
  EXPECT_EQ(readFile(dir_ / "exe.png"), readFile(dir_ / "jit.png"));
}

TEST_F(Executables, ClockSceneRunsItsScriptPerFrame) {
  Compiled c;
  ASSERT_TRUE(compileText(kClockScene, c));
  ASSERT_TRUE(c.clockDependent);
  std::string error;
  fs::path exe = dir_ / "anim";
  CodegenOptions options;
  options.optLevel = 1;
  ASSERT_TRUE(compileExecutable(inputOf(c), options, exe.string(), error)) << error;
  std::string out;
  ASSERT_EQ(shell(exe.string() + " --clock 1.5 -o " + (dir_ / "a.png").string() + " --size 40x30 --quiet", out), 0);
  EXPECT_EQ(out, "1.5\n");
  ASSERT_EQ(shell(exe.string() + " --clock 0.25 -o " + (dir_ / "b.png").string() + " --size 40x30 --quiet", out), 0);
  EXPECT_EQ(out, "0.25\n");
  EXPECT_NE(readFile(dir_ / "a.png"), readFile(dir_ / "b.png"));   // the sphere moved

  JitRunOptions run;
  run.clock = 1.5;
  run.render.width = 40;
  run.render.height = 30;
  run.render.quiet = true;
  run.render.output = (dir_ / "jit.png").string();
  testing::internal::CaptureStdout();
  int status = jitRender(inputOf(c), options, run, error);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "1.5\n");
  ASSERT_EQ(status, 0) << error;
  EXPECT_EQ(readFile(dir_ / "a.png"), readFile(dir_ / "jit.png"));
}

TEST_F(Executables, BadOptionsAndScriptErrorsExitWithOne) {
  Compiled c;
  ASSERT_TRUE(compileText("camera { [0, -5, 2], [0, 0, 0] }\nprint 1 / (clock - 2)\n", c));
  std::string error;
  fs::path exe = dir_ / "bad";
  ASSERT_TRUE(compileExecutable(inputOf(c), CodegenOptions{}, exe.string(), error)) << error;
  std::string out;
  EXPECT_EQ(shell(exe.string() + " --size 0x3 2>&1", out), 1);
  EXPECT_NE(out.find("--size"), std::string::npos) << out;
  EXPECT_EQ(shell(exe.string() + " --clock 2 -o " + (dir_ / "x.png").string() + " 2>&1", out), 1);
  EXPECT_NE(out.find("scene.img:2:"), std::string::npos) << out;
  EXPECT_NE(out.find("division by zero"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

} // namespace
} // namespace imagin::test
