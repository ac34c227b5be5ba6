// compile_bench: where the time of `imaginc --jit` goes, how much faster a
// compiled user function is than the IR evaluator, and how fast a static
// render executable starts. Prints plain lines; `--quick` runs smaller sizes.
#include "compiler/codegen/JitCompiler.h"
#include "compiler/frontend/Frontend.h"
#include "compiler/lower/Lower.h"
#include "ir/ClockDependence.h"
#include "ir/IRBuilder.h"
#include "ir/eval/Evaluator.h"
#include "runtime/abi/ScriptContext.h"
#include "runtime/exe/SceneRunner.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace imagin;
using Clock = std::chrono::steady_clock;

namespace {

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::string readFile(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Frontend {
  SourceManager sources;
  ir::Module module;
  Scene scene;
  bool clockDependent = false;
  double parseMs = 0, lowerMs = 0, evalMs = 0;
};

bool load(const std::string &name, const std::string &text, Frontend &f) {
  std::ostringstream diagText;
  Diagnostics diags(f.sources, diagText);
  ParseOptions parse;
  parse.productIncludeDir = IMAGIN_SOURCE_DIR "/include";
  ast::Program program;
  auto t0 = Clock::now();
  if (!parseText(name, text, parse, f.sources, diags, program)) {
    std::cerr << diagText.str();
    return false;
  }
  auto t1 = Clock::now();
  if (!lowerProgram(program, f.sources, diags, LowerOptions{}, f.module)) {
    std::cerr << diagText.str();
    return false;
  }
  auto t2 = Clock::now();
  f.parseMs = ms(t0, t1);
  f.lowerMs = ms(t1, t2);
  f.clockDependent = ir::moduleDependsOnClock(f.module);
  if (!f.clockDependent) {
    std::ostringstream out;
    ContextOptions o;
    o.out = &out;
    o.searchPath = {IMAGIN_SOURCE_DIR "/include"};
    ContextPtr ctx = createContext(o);
    if (!runScript(f.module, *ctx)) return false;
    f.scene = contextBuilder(*ctx).finish();
    f.evalMs = ms(t2, Clock::now());
  }
  return true;
}

CompileInput inputOf(const Frontend &f) {
  CompileInput in;
  in.module = &f.module;
  in.clockDependent = f.clockDependent;
  in.staticScene = f.clockDependent ? nullptr : &f.scene;
  in.sceneName = "bench.img";
  return in;
}

// Front end, evaluation and JIT of one scene, then the time to its first
// pixel (running the script when it is clock-dependent, a 1x1 render).
// The machine may be shared: the best of `runs` is printed.
void latencyOnce(const std::string &label, const std::string &text, int optLevel, std::string &line,
                 double &total) {
  auto start = Clock::now();
  Frontend f;
  if (!load(label, text, f)) {
    line = label + ": front end failed\n";
    return;
  }
  CodegenOptions options;
  options.optLevel = optLevel;
  CompileTimings t;
  std::string error;
  auto compiled = jitCompile(inputOf(f), options, error, &t);
  if (!compiled) {
    line = label + ": " + error + "\n";
    return;
  }
  auto compiledAt = Clock::now();
  // The static scene is rendered as it is; a clock scene runs its script.
  Scene fromScript;
  bool built = true;
  if (!compiled->staticScene()) {
    SceneRunSettings settings;
    std::ostringstream sink;
    settings.diagnostics = &sink;
    built = buildCompiledScene(compiled->descriptor(), settings, fromScript);
  }
  const Scene &scene = compiled->staticScene() ? *compiled->staticScene() : fromScript;
  auto builtAt = Clock::now();
  RenderOptions render;
  render.width = render.height = 1;
  render.quiet = true;
  render.shaders = compiled->descriptor().shaders;
  render.output = (fs::temp_directory_path() / "compile_bench_pixel.png").string();
  std::string renderError;
  bool rendered = built && imagin::render(scene, render, renderError);
  auto pixelAt = Clock::now();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%-26s -O%d  parse %6.2f  lower %6.2f  eval %7.2f | jit: setup %5.2f  emit %6.2f  "
                "optimise %6.2f  codegen %6.2f | script %6.2f  render 1x1 %6.2f | first pixel %7.2f ms%s\n",
                label.c_str(), optLevel, f.parseMs, f.lowerMs, f.evalMs, t.prepare * 1e3, t.emit * 1e3,
                t.optimize * 1e3, t.codegen * 1e3, ms(compiledAt, builtAt), ms(builtAt, pixelAt),
                ms(start, pixelAt), rendered ? "" : "  (render failed)");
  line = buf;
  total = ms(start, pixelAt);
}

void latency(const std::string &label, const std::string &text, int optLevel, int runs) {
  std::string best;
  double bestTotal = 1e30;
  for (int i = 0; i < runs; ++i) {
    std::string line;
    double total = 1e30;
    latencyOnce(label, text, optLevel, line, total);
    if (total < bestTotal) {
      bestTotal = total;
      best = line;
    }
  }
  std::fputs(best.c_str(), stdout);
}

// wood-like: sqrt(x² + y²)·k + a·sin(z·f) with captured k, a, f; and a
// 5-term sum of sines (a noise-like user function).
// rings: arithmetic only, floor(sqrt(x² + y²)·k) mod 2 plus a ternary.
// checker3d: only arithmetic and exact operations (floor, %, round, a
// Horner polynomial), no libm transcendental: the ratio of compiled
// arithmetic to the evaluator's dispatch, with no shared libm time in it.
ir::Module userFunctions(ir::FuncId &wood, ir::FuncId &waves, ir::FuncId &rings, ir::FuncId &checker3d) {
  ir::Module m;
  ir::FuncId main = ir::addFunction(m, "main", ir::FunctionKind::Script);
  ir::IRBuilder(m, main).ret();
  m.entry = main;
  using ir::Opcode;
  wood = ir::addFunction(m, "wood", ir::FunctionKind::UserFunction, {"x", "y", "z", "k", "a", "f"});
  {
    ir::IRBuilder b(m, wood);
    auto x = b.loadLocal(0), y = b.loadLocal(1), z = b.loadLocal(2);
    auto r = b.math(ir::MathFn::Sqrt, {b.binary(Opcode::Add, b.binary(Opcode::Mul, x, x), b.binary(Opcode::Mul, y, y))});
    auto s = b.math(ir::MathFn::Sin, {b.binary(Opcode::Mul, z, b.loadLocal(5))});
    b.ret(b.binary(Opcode::Add, b.binary(Opcode::Mul, r, b.loadLocal(3)), b.binary(Opcode::Mul, b.loadLocal(4), s)));
  }
  waves = ir::addFunction(m, "waves", ir::FunctionKind::UserFunction, {"x", "y", "z"});
  {
    ir::IRBuilder b(m, waves);
    auto sum = b.constant(0);
    double scale = 1;
    for (int o = 0; o < 5; ++o, scale *= 2) {
      auto arg = b.binary(Opcode::Add, b.binary(Opcode::Mul, b.loadLocal(0), b.constant(scale)),
                          b.binary(Opcode::Mul, b.loadLocal(1), b.constant(scale * 0.7)));
      auto term = b.binary(Opcode::Div, b.math(ir::MathFn::Sin, {arg}), b.constant(scale));
      sum = b.binary(Opcode::Add, sum, term);
    }
    b.ret(sum);
  }
  rings = ir::addFunction(m, "rings", ir::FunctionKind::UserFunction, {"x", "y", "z", "k"});
  {
    ir::IRBuilder b(m, rings);
    auto x = b.loadLocal(0), y = b.loadLocal(1), z = b.loadLocal(2);
    auto r2 = b.binary(Opcode::Add, b.binary(Opcode::Mul, x, x), b.binary(Opcode::Mul, y, y));
    auto band = b.binary(Opcode::Mod, b.math(ir::MathFn::Floor, {b.binary(Opcode::Mul, r2, b.loadLocal(3))}), b.constant(2));
    ir::LocalId bandLocal = b.newLocal("band"), out = b.newLocal("t");
    b.storeLocal(bandLocal, band);
    ir::BlockId hi = b.newBlock("hi"), lo = b.newBlock("lo"), join = b.newBlock("join");
    b.condBr(b.binary(Opcode::Gt, z, b.constant(0.5)), hi, lo);
    b.setBlock(hi);
    b.storeLocal(out, b.binary(Opcode::Add, b.loadLocal(bandLocal), b.binary(Opcode::Mul, b.loadLocal(2), b.constant(0.25))));
    b.br(join);
    b.setBlock(lo);
    b.storeLocal(out, b.binary(Opcode::Sub, b.loadLocal(bandLocal),
                               b.math(ir::MathFn::Abs, {b.binary(Opcode::Sub, b.loadLocal(0), b.loadLocal(2))})));
    b.br(join);
    b.setBlock(join);
    b.ret(b.loadLocal(out));
  }
  checker3d = ir::addFunction(m, "checker3d", ir::FunctionKind::UserFunction, {"x", "y", "z", "k"});
  {
    ir::IRBuilder b(m, checker3d);
    auto x = b.loadLocal(0), y = b.loadLocal(1), z = b.loadLocal(2), k = b.loadLocal(3);
    auto cell = [&](ir::Reg v) { return b.math(ir::MathFn::Floor, {b.binary(Opcode::Mul, v, k)}); };
    auto parity = b.binary(Opcode::Mod, b.binary(Opcode::Add, b.binary(Opcode::Add, cell(x), cell(y)), cell(z)),
                           b.constant(2));
    auto p = b.binary(Opcode::Add, b.binary(Opcode::Mul, x, b.constant(0.5)), y);
    p = b.binary(Opcode::Sub, b.binary(Opcode::Mul, p, x), z);
    p = b.binary(Opcode::Add, b.binary(Opcode::Mul, p, y), b.constant(0.25));
    p = b.binary(Opcode::Add, b.binary(Opcode::Mul, p, z), x);
    auto rounded = b.math(ir::MathFn::Round, {b.binary(Opcode::Sub, x, y)});
    b.ret(b.binary(Opcode::Add, b.binary(Opcode::Add, parity, b.binary(Opcode::Mul, p, b.constant(0.125))), rounded));
  }
  return m;
}

void perCallRatio(long calls) {
  ir::FuncId wood, waves, rings, checker3d;
  ir::Module m = userFunctions(wood, waves, rings, checker3d);
  CompileInput in;
  in.module = &m;
  in.clockDependent = true;
  std::string error;
  auto compiled = jitCompile(in, CodegenOptions{}, error);
  if (!compiled) {
    std::cout << "user functions: " << error << "\n";
    return;
  }
  const ShaderTable &t = *compiled->descriptor().shaders;
  for (auto [name, fn, captures] : {std::tuple{"wood (sqrt, sin, 3 captures)", wood, 3},
                                    std::tuple{"waves (5 sines)", waves, 0},
                                    std::tuple{"rings (arithmetic, ternary)", rings, 1},
                                    std::tuple{"checker3d (floor, %, round, poly)", checker3d, 1}}) {
    double args[6] = {0, 0, 0, 8, 0.5, 3};
    double sink = 0, sink2 = 0, evalNs = 1e30, jitNs = 1e30;
    ImgUserFn native = t.user_functions[fn];
    for (int run = 0; run < 3; ++run) {
      sink = sink2 = 0;
      auto t0 = Clock::now();
      for (long i = 0; i < calls; ++i) {
        args[0] = i * 1e-3;
        args[1] = 0.5 - i * 2e-4;
        args[2] = i * 7e-4;
        sink += evalUserFunction(m, fn, args);
      }
      auto t1 = Clock::now();
      for (long i = 0; i < calls; ++i)
        sink2 += native(i * 1e-3, 0.5 - i * 2e-4, i * 7e-4, args + 3);
      auto t2 = Clock::now();
      evalNs = std::min(evalNs, ms(t0, t1) * 1e6 / calls);
      jitNs = std::min(jitNs, ms(t1, t2) * 1e6 / calls);
    }
    std::printf("user function %-30s evaluator %7.1f ns/call  jit %6.1f ns/call  ratio %5.1fx  %s\n", name,
                evalNs, jitNs, evalNs / jitNs, sink == sink2 ? "(same sums)" : "(SUMS DIFFER)");
    (void)captures;
  }
}

void executableStart(const std::string &text) {
  Frontend f;
  if (!load("start.img", text, f)) return;
  fs::path exe = fs::temp_directory_path() / "compile_bench_exe";
  std::string error;
  CompileTimings t;
  if (!compileExecutableTimed(inputOf(f), CodegenOptions{}, exe.string(), error, &t)) {
    std::cout << "executable: " << error << "\n";
    return;
  }
  std::printf("executable: emit %.2f  optimise %.2f  object %.2f  link %.2f ms\n", t.emit * 1e3,
              t.optimize * 1e3, t.codegen * 1e3, t.link * 1e3);
  std::string cmd = exe.string() + " --size 1x1 --quiet -o " +
                    (fs::temp_directory_path() / "compile_bench_exe.png").string();
  double best = 1e9;
  for (int i = 0; i < 5; ++i) {
    auto a = Clock::now();
    if (std::system(cmd.c_str()) != 0) {
      std::cout << "executable failed to run\n";
      return;
    }
    best = std::min(best, ms(a, Clock::now()));
  }
  std::printf("executable start to first pixel (1x1 render, best of 5, incl. process start): %.2f ms\n", best);
  fs::remove(exe);
}

std::string manyObjects(int n, bool clock) {
  std::ostringstream s;
  s << "camera { [50, -60, 40], [50, 50, 0] }\npunctual_light { (1, 1, 1), 1, [50, 50, 100] }\n";
  s << "for (i, 0, " << n - 1 << ", 1)\n{\n  sphere { [i % 100, floor(i / 100), "
    << (clock ? "0.3 * sin(clock + i)" : "0") << "], 0.3 }\n}\n";
  return s.str();
}

} // namespace

int main(int argc, char **argv) {
  bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::string showcase = readFile(IMAGIN_SOURCE_DIR "/scenes/showcase.img");
  int n = quick ? 1000 : 10000;
  int runs = quick ? 1 : 5;
  std::printf("compile latency, best of %d (ms; 'eval': the evaluator builds a static scene at "
              "compile time; 'script': a clock scene's compiled script builds it):\n", runs);
  for (int opt : {0, 2}) {
    latency("showcase.img", showcase, opt, runs);
    latency(std::to_string(n) + " spheres (static)", manyObjects(n, false), opt, runs);
    latency(std::to_string(n) + " spheres (clock)", manyObjects(n, true), opt, runs);
  }
  perCallRatio(quick ? 200000 : 2000000);
  executableStart(showcase);
  return 0;
}
