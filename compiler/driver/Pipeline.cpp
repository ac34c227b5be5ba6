// runPipeline and jitRenderNow (Pipeline.h).
#include "compiler/driver/Pipeline.h"

#include "compiler/cache/CacheDirectory.h"
#include "compiler/cache/SceneCache.h"
#include "compiler/driver/Backend.h"
#include "compiler/frontend/Frontend.h"
#include "compiler/lower/Lower.h"
#include "ir/ClockDependence.h"
#include "ir/FrameSlice.h"
#include "ir/eval/Evaluator.h"
#include "runtime/abi/ScriptContext.h"
#include "runtime/exe/SceneRunner.h"
#include "runtime/exe/StatsReport.h"
#include "runtime/platform/Seconds.h"
#include "runtime/scene/SceneDump.h"
#include "runtime/texture/SceneBitmaps.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

#ifndef IMAGINC_SOURCE_INCLUDE_DIR
#define IMAGINC_SOURCE_INCLUDE_DIR ""
#endif

namespace imagin {

namespace fs = std::filesystem;

namespace {

// The product's own include directory (colors.i): beside the installed
// binary first (PREFIX/bin/imaginc -> PREFIX/share/imaginc/include), then the
// source tree the binary was built from.
std::string productIncludeDir() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path installed = self.parent_path().parent_path() / "share" / "imaginc" / "include";
    if (fs::exists(installed / "colors.i", ec)) return installed.string();
  }
  return IMAGINC_SOURCE_INCLUDE_DIR;
}

std::vector<std::string> splitPath(const char *value) {
  std::vector<std::string> dirs;
  if (!value) return dirs;
  std::string_view s = value;
  while (!s.empty()) {
    size_t colon = s.find(':');
    std::string_view part = s.substr(0, colon);
    if (!part.empty()) dirs.emplace_back(part);
    if (colon == std::string_view::npos) break;
    s.remove_prefix(colon + 1);
  }
  return dirs;
}

// Maps an IR location back to a source range, for errors found while the
// script runs (evaluator, builder) to be reported like compile errors. The
// module numbers its files in order of first use; the SourceManager in order
// of reading: they meet by path.
class LocationMapper {
public:
  LocationMapper(const ir::Module &module, const SourceManager &sources) : module_(module) {
    for (const std::string &path : module.files) {
      FileId id = kNoFile;
      for (FileId f = 0; f < sources.fileCount(); ++f)
        if (sources.file(f).path == path) id = f;
      fileIds_.push_back(id);
    }
  }
  SourceRange range(uint32_t locId) const {
    SourceRange r;
    if (locId == 0 || locId >= module_.locations.size()) return r;
    const ir::Location &l = module_.locations[locId];
    if (l.file >= fileIds_.size() || fileIds_[l.file] == kNoFile) return r;
    r.begin.file = r.end.file = fileIds_[l.file];
    r.begin.line = r.end.line = l.line;
    r.begin.column = l.column;
    r.end.column = l.column + l.length;
    return r;
  }

private:
  const ir::Module &module_;
  std::vector<FileId> fileIds_;
};

std::string defaultOutput(const std::string &scene, const char *extension) {
  fs::path p(scene);
  p.replace_extension(extension);
  return p.filename().string();
}

// --stats: the back end's stages (CompileTimings).
void printCompileStats(const CompileTimings &t, bool linked) {
  printStatTime(std::cerr, "prepare", t.prepare);
  printStatTime(std::cerr, "emit", t.emit);
  if (t.cacheHit) {
    printStatTime(std::cerr, "module cache lookup", t.cacheLookup);
    printStatNote(std::cerr, "compiled code", "from the module cache (no optimise, no codegen)");
  } else {
    printStatTime(std::cerr, "optimise", t.optimize);
    printStatTime(std::cerr, "codegen", t.codegen);
  }
  if (linked) printStatTime(std::cerr, "link", t.link);
}

} // namespace

int runPipeline(const DriverOptions &opt, SourceManager &sources, Diagnostics &diags,
                const JitStep &jit) {
  // --stats: each stage's time as it ends (StatsReport.h).
  auto stageStart = std::chrono::steady_clock::now();
  auto stageEnd = [&](std::string_view name) {
    if (opt.run.stats) printStatTime(std::cerr, name, secondsSince(stageStart));
    stageStart = std::chrono::steady_clock::now();
  };

  // Front end
  ParseOptions parse;
  parse.includeDirs = opt.includeDirs;
  parse.envPath = splitPath(std::getenv("IMAGIN_PATH"));
  parse.productIncludeDir = productIncludeDir();
  ast::Program program;
  if (!parseProgram(opt.scene, parse, sources, diags, program)) return 1;
  stageEnd("parse");
  if (opt.action == Action::EmitAst) {
    printAST(program, sources, std::cout);
    return 0;
  }

  // Checks and lowering
  ir::Module module;
  if (!lowerProgram(program, sources, diags, LowerOptions{}, module)) return 1;
  stageEnd("lower");
  if (opt.action == Action::SyntaxOnly) return 0;
  // A clock-dependent scene's per-frame script, which animations run after
  // the first frame (ir/FrameSlice.h): in executables (any run may be an
  // animation), JIT animations and the listings.
  bool animates = opt.action == Action::Compile || opt.action == Action::EmitIr ||
                  opt.action == Action::EmitLlvm || (opt.action == Action::Jit && opt.run.frames > 1);
  if (animates) ir::addFrameSlice(module);
  if (opt.action == Action::EmitIr) {
    std::cout << ir::print(module);
    return 0;
  }

  // Where fonts and bitmaps are looked for: as for imports.
  std::vector<std::string> searchPath;
  searchPath.push_back(fs::path(opt.scene).parent_path().string());
  searchPath.push_back(".");
  for (const auto &d : parse.includeDirs) searchPath.push_back(d);
  for (const auto &d : parse.envPath) searchPath.push_back(d);
  searchPath.push_back(parse.productIncludeDir);

  // Evaluate the script when the scene is needed now: --eval, --emit=scene,
  // and (for a scene that never reads clock) compile-time evaluation.
  bool clockDependent = ir::moduleDependsOnClock(module);
  bool needsScene = opt.action == Action::Eval || opt.action == Action::EmitScene || !clockDependent;
  Scene scene;
  if (needsScene) {
    ContextOptions ctxOptions;
    ctxOptions.clock = opt.run.clock;
    ctxOptions.seed = opt.run.seed;
    ctxOptions.loopLimit = opt.run.loopLimit;
    ctxOptions.searchPath = searchPath;
    for (const auto &g : module.globals)
      ctxOptions.arrayNames.push_back(g.name);
    LocationMapper locations(module, sources);
    ctxOptions.sink.error = [&](uint32_t loc, std::string_view msg) {
      diags.error(locations.range(loc), msg);
    };
    ctxOptions.sink.warning = [&](uint32_t loc, std::string_view msg) {
      diags.warning(locations.range(loc), msg);
    };
    ContextPtr ctx = createContext(ctxOptions);
    bool ok = runScript(module, *ctx);
    std::cout.flush();
    if (!ok || contextFailed(*ctx)) return 1;
    scene = contextBuilder(*ctx).finish();
    // Bitmaps are decoded now, so a bad file is reported at its scene line.
    if (!loadSceneBitmaps(scene, ctxOptions.sink) || diags.hasErrors()) return 1;
    stageEnd("evaluate");
  }
  if (opt.action == Action::Eval) {
    if (opt.run.stats) printPeakMemory(std::cerr);
    return 0;
  }
  if (opt.action == Action::EmitScene) {
    dumpScene(scene, std::cout);
    return 0;
  }

  // Back end
  CompileInput input;
  input.module = &module;
  input.clockDependent = clockDependent;
  input.staticScene = clockDependent ? nullptr : &scene;
  input.consumableStaticScene = clockDependent ? nullptr : &scene;   // compiled once below, not used after
  input.staticSeed = opt.run.seed;
  input.searchPath = searchPath;
  input.sceneName = opt.scene;
  std::string error;
  if (opt.action == Action::Jit) return jit(input);
  const BackendApi *api = backend(error);
  if (!api) {
    std::cerr << "imaginc: error: " << error << "\n";
    return 1;
  }
  stageEnd("load back end");
  if (opt.action == Action::EmitLlvm) {
    if (!api->emitLLVM(input, opt.codegen, std::cout, error)) {
      std::cerr << "imaginc: error: " << error << "\n";
      return 1;
    }
    return 0;
  }
  std::string exe = opt.run.render.output.empty() ? defaultOutput(opt.scene, "") : opt.run.render.output;
  if (exe == opt.scene) exe += ".out";
  CompileTimings timings;
  if (!api->compileExecutable(input, opt.codegen, exe, error, &timings)) {
    std::cerr << "imaginc: error: " << error << "\n";
    return 1;
  }
  if (opt.run.stats) {
    printCompileStats(timings, true);
    printPeakMemory(std::cerr);
  }
  return 0;
}

int jitRenderNow(const DriverOptions &opt, const CompileInput &input) {
  const bool timing = std::getenv("IMAGINC_TIMING") != nullptr;
  SceneRunSettings settings = sceneRunSettings(opt.run);
  if (settings.render.output.empty())
    settings.render.output = defaultPictureName(opt.scene, settings.frames);
  settings.render.quiet = settings.render.quiet || !isatty(2);
  // --no-specialize: the generic shaders and the all-features tracer.
  settings.render.genericTracer = !opt.codegen.specialize;

  // A scene compiled before is opened from the scene cache: no back end, no
  // LLVM. The key is taken now, before the back end consumes the scene.
  const SceneCache cache = SceneCache::fromEnvironment(opt.codegen.moduleCache);
  std::string key;
  auto lookupStart = std::chrono::steady_clock::now();
  if (cache.enabled()) {
    key = cache.keyOf(input, opt.codegen,
                      fileIdentity("/proc/self/exe") + "|" + fileIdentity(backendModulePath()));
    // The evaluated scene itself when the pipeline gives it up, else a copy.
    std::optional<Scene> copy;
    Scene *scene = input.consumableStaticScene;
    if (!scene && input.staticScene) scene = &copy.emplace(*input.staticScene);
    if (const ImgCompiledScene *descriptor = cache.load(key, scene)) {
      if (timing) std::cerr << "imaginc: jit: scene cache hit (the back end is not loaded)\n";
      if (settings.stats) {
        printStatTime(std::cerr, "scene cache load", secondsSince(lookupStart));
        printStatNote(std::cerr, "compiled code", "from the scene cache (the back end is not loaded)");
      }
      settings.prebuilt = scene;
      return runCompiledScene(*descriptor, settings);
    }
  }

  std::string error;
  if (settings.stats) {
    // Opened apart to be timed (backendJitCompile reports a failure).
    auto loadStart = std::chrono::steady_clock::now();
    std::string ignored;
    if (backend(ignored)) printStatTime(std::cerr, "load back end", secondsSince(loadStart));
  }
  CompileTimings t;
  auto compiled = backendJitCompile(input, opt.codegen, error, &t);
  if (!compiled) {
    std::cerr << "imaginc: error: " << error << "\n";
    return 1;
  }
  if (settings.stats) printCompileStats(t, false);
  if (timing)
    std::cerr << "imaginc: jit: prepare " << t.prepare * 1e3 << " ms, emit " << t.emit * 1e3
              << " ms, optimise " << t.optimize * 1e3 << " ms, codegen " << t.codegen * 1e3
              << " ms" << (t.cacheHit ? " (module cache hit)" : "") << "\n";
  settings.prebuilt = compiled->staticScene();
  int status = runCompiledScene(compiled->descriptor(), settings);
  // Kept after the picture is written, so the first render does not wait for the linker.
  if (status == 0 && !key.empty()) cache.store(key, *compiled.get_deleter().api, *compiled);
  return status;
}

} // namespace imagin
