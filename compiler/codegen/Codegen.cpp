// The back end's entry points: --emit=llvm, --jit and render executables.
// Each one decides what the module must hold (ScenePlan below), emits it,
// runs the -O pipeline, and hands it to the JIT or to the object writer.
#include "compiler/codegen/Codegen.h"

#include "compiler/codegen/DataObject.h"
#include "compiler/codegen/ExecutableLinker.h"
#include "compiler/codegen/JitCompiler.h"
#include "compiler/codegen/JitSession.h"
#include "compiler/codegen/ModuleCache.h"
#include "compiler/codegen/ModuleEmitter.h"
#include "compiler/codegen/ModuleState.h"
#include "compiler/codegen/ObjectEmitter.h"
#include "compiler/codegen/SceneEmbedding.h"
#include "compiler/codegen/Optimizer.h"
#include "runtime/abi/ScriptContext.h"
#include "runtime/exe/SceneRunner.h"
#include "runtime/platform/Seconds.h"

#ifdef IMAGIN_HAVE_EVAL
#include "ir/eval/Evaluator.h"
#endif

#include <llvm/Support/raw_os_ostream.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace imagin {
namespace {

using Clock = std::chrono::steady_clock;

enum class Target { Jit, Executable, Listing };

// What goes into the module, from what the driver knows about the scene.
struct ScenePlan {
  std::optional<Scene> scene;      // the static scene (a copy: shaders rewrite it)
  codegen::ModulePlan module;
};

// A scene that never reads clock is evaluated now (unless the driver did) and
// becomes data; its script is compiled only when it also draws random numbers
// and a render executable may be run with another --seed.
bool planScene(const CompileInput &input, const CodegenOptions &options, Target target,
               ScenePlan &plan, std::string &error) {
  if (!input.module) {
    error = "no IR module to compile";
    return false;
  }
  std::string problems = ir::verify(*input.module);
  if (!problems.empty()) {
    error = "internal error: invalid IR: " + problems;
    return false;
  }
  if (options.optLevel < 0 || options.optLevel > 3) {
    error = "optimisation level must be 0 to 3";
    return false;
  }
  const ir::Module &ir = *input.module;
  codegen::ModulePlan &m = plan.module;
  m.specialize = options.specialize;
  m.sceneName = input.sceneName;
  m.searchPath = input.searchPath;
  m.staticSeed = input.staticSeed;
  m.defineMain = target == Target::Executable;
  bool random = codegen::moduleUsesRandom(ir);

  if (!input.clockDependent) {
    if (input.staticScene && input.consumableStaticScene == input.staticScene) {
      plan.scene = std::move(*input.consumableStaticScene);
    } else if (input.staticScene) {
      plan.scene = *input.staticScene;
    } else {
#ifdef IMAGIN_HAVE_EVAL
      ContextOptions ctxOptions;
      ctxOptions.seed = input.staticSeed;
      ctxOptions.searchPath = input.searchPath;
      for (const ir::Global &g : ir.globals) ctxOptions.arrayNames.push_back(g.name);
      bool failed = false;
      ctxOptions.sink.error = [&](uint32_t, std::string_view msg) {
        failed = true;
        if (error.empty()) error = std::string(msg);
      };
      ContextPtr ctx = createContext(ctxOptions);
      if (!runScript(ir, *ctx) || failed || contextFailed(*ctx)) {
        if (error.empty()) error = "the scene script failed";
        return false;
      }
      plan.scene = contextBuilder(*ctx).finish();
#endif
    }
  }
  if (plan.scene) {
    m.scene = &*plan.scene;
    m.sceneDependsOnSeed = random;
    // The JIT renders the scene it holds; an executable reads it from its data
    // and needs the script only for a --seed other than the one it was built with.
    m.embedScene = target == Target::Executable && codegen::canEmbedScenes();
    m.emitScript = target == Target::Executable && (random || !m.embedScene);
  } else {
    m.emitScript = true;
  }
  return true;
}

struct BuiltModule {
  std::unique_ptr<llvm::LLVMContext> context;
  std::unique_ptr<llvm::Module> module;
  codegen::ModuleReport report;
  std::string cacheKey;                        // empty: no module cache
  std::unique_ptr<llvm::MemoryBuffer> cached;  // the cached object: nothing to optimise or compile
};

// Emits the module; then either finds its object in the module cache (and
// skips the -O pipeline) or optimises it.
bool buildModule(const CompileInput &input, const ScenePlan &plan, const llvm::DataLayout &layout,
                 const std::string &triple, llvm::TargetMachine &machine, int optLevel,
                 const codegen::ModuleCache *cache, BuiltModule &out, CompileTimings &t,
                 std::string &error) {
  auto start = Clock::now();
  out.context = std::make_unique<llvm::LLVMContext>();
  out.module = codegen::emitModule(*out.context, *input.module, plan.module, layout, triple, out.report, error);
  t.emit = secondsSince(start);
  if (!out.module) return false;
  start = Clock::now();
  if (cache && cache->enabled()) {
    out.cacheKey = cache->keyOf(*out.module, machine, optLevel);
    out.cached = cache->load(out.cacheKey);
    t.cacheHit = out.cached != nullptr;
    t.cacheLookup = secondsSince(start);
    if (out.cached) return true;
    start = Clock::now();
  }
  codegen::optimizeModule(*out.module, machine, optLevel);
  t.optimize = secondsSince(start);
  return true;
}

// The object code of `built`: the cached object, or the optimised module
// compiled now by `machine` (and stored in the cache).
bool objectOf(BuiltModule &built, llvm::TargetMachine &machine, const codegen::ModuleCache &cache,
              std::unique_ptr<llvm::MemoryBuffer> &object, std::string &error) {
  if (built.cached) {
    object = std::move(built.cached);
    return true;
  }
  llvm::SmallVector<char, 0> bytes;
  if (!codegen::emitObjectToMemory(*built.module, machine, bytes, error)) return false;
  llvm::StringRef view(bytes.data(), bytes.size());
  if (!built.cacheKey.empty()) cache.store(built.cacheKey, view);
  object = llvm::MemoryBuffer::getMemBufferCopy(view, "imaginc-scene");
  return true;
}

CodegenSummary summarize(const BuiltModule &m, const ScenePlan &plan) {
  CodegenSummary s;
  s.userFunctions = m.report.shaders.userFunctions;
  s.captureVariants = m.report.shaders.captureVariants;
  s.solidTextures = m.report.shaders.solidTextures;
  s.hasScript = plan.module.emitScript;
  s.embeddedSceneBytes = m.report.embeddedSceneBytes;
  return s;
}

// A private directory for the object file, removed on every path out.
struct TempDir {
  fs::path path;
  bool create(std::string &error) {
    std::string pattern = (fs::temp_directory_path() / "imaginc-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      error = "cannot create a temporary directory";
      return false;
    }
    path = pattern;
    return true;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

} // namespace

// ---------------------------------------------------------------- JIT

struct JitCompiledScene::Session {
  std::unique_ptr<codegen::JitSession> jit;
};

JitCompiledScene::~JitCompiledScene() = default;

std::unique_ptr<JitCompiledScene> jitCompile(const CompileInput &input, const CodegenOptions &options,
                                             std::string &error, CompileTimings *timings) {
  CompileTimings local;
  CompileTimings &t = timings ? *timings : local;
  auto start = Clock::now();
  std::unique_ptr<JitCompiledScene> result(new JitCompiledScene());
  ScenePlan plan;
  if (!planScene(input, options, Target::Jit, plan, error)) return nullptr;
  result->session_ = std::make_unique<JitCompiledScene::Session>();
  result->session_->jit = codegen::JitSession::create(options, error);
  if (!result->session_->jit) return nullptr;
  codegen::JitSession &jit = *result->session_->jit;
  t.prepare = secondsSince(start);

  BuiltModule built;
  const auto cache = codegen::ModuleCache::fromEnvironment(options.moduleCache);
  if (!buildModule(input, plan, jit.dataLayout(), jit.triple(), jit.targetMachine(), options.optLevel,
                   &cache, built, t, error))
    return nullptr;
  result->summary_ = summarize(built, plan);
  start = Clock::now();
  // Compiled here (or taken from the cache) rather than by the JIT's own
  // compile layer, so that the object can be kept.
  std::unique_ptr<llvm::MemoryBuffer> object;
  if (!objectOf(built, jit.targetMachine(), cache, object, error)) return nullptr;
  result->object_ = object->getBuffer().str();
  if (!jit.addObject(std::move(object), error)) return nullptr;
  result->descriptor_ =
      static_cast<const ImgCompiledScene *>(jit.lookup(codegen::kDescriptorSymbol, error));
  t.codegen = secondsSince(start);
  if (!result->descriptor_) return nullptr;
  result->scene_ = std::move(plan.scene);
  return result;
}

int jitRender(const CompileInput &input, const CodegenOptions &options, const JitRunOptions &run,
              std::string &error) {
  CompileTimings t;
  auto compiled = jitCompile(input, options, error, &t);
  if (!compiled) return 1;
  if (std::getenv("IMAGINC_TIMING"))
    std::cerr << "imaginc: jit: prepare " << t.prepare * 1e3 << " ms, emit " << t.emit * 1e3
              << " ms, optimise " << t.optimize * 1e3 << " ms, codegen " << t.codegen * 1e3
              << " ms" << (t.cacheHit ? " (module cache hit)" : "") << "\n";
  SceneRunSettings settings;
  settings.render = run.render;
  settings.render.seed = run.seed;
  settings.clock = run.clock;
  settings.seed = run.seed;
  settings.loopLimit = run.loopLimit;
  settings.prebuilt = compiled->staticScene();
  return runCompiledScene(compiled->descriptor(), settings);
}

// ---------------------------------------------------------------- listing

bool emitLLVM(const CompileInput &input, const CodegenOptions &options, std::ostream &out,
              std::string &error) {
  ScenePlan plan;
  if (!planScene(input, options, Target::Listing, plan, error)) return false;
  auto machine = codegen::createTargetMachine(options, error);
  if (!machine) return false;
  BuiltModule built;
  CompileTimings t;
  if (!buildModule(input, plan, machine->createDataLayout(), machine->getTargetTriple().str(), *machine,
                   options.optLevel, nullptr, built, t, error))
    return false;
  llvm::raw_os_ostream os(out);
  built.module->print(os, nullptr);
  return true;
}

// ---------------------------------------------------------------- executables

bool compileExecutableTimed(const CompileInput &input, const CodegenOptions &options,
                            const std::string &outputPath, std::string &error,
                            CompileTimings *timings, CodegenSummary *summary) {
  CompileTimings local;
  CompileTimings &t = timings ? *timings : local;
  auto start = Clock::now();
  ScenePlan plan;
  if (!planScene(input, options, Target::Executable, plan, error)) return false;
  auto machine = codegen::createTargetMachine(options, error);
  if (!machine) return false;
  const unsigned elfMachine = codegen::elfMachineOf(machine->getTargetTriple().str());
  TempDir dir;
  if (!dir.create(error)) return false;
  if (elfMachine != 0) {
    plan.module.sceneObjectPath = (dir.path / "scene-data.o").string();
    plan.module.sceneObjectMachine = elfMachine;
  }
  t.prepare = secondsSince(start);
  BuiltModule built;
  const auto cache = codegen::ModuleCache::fromEnvironment(options.moduleCache);
  if (!buildModule(input, plan, machine->createDataLayout(), machine->getTargetTriple().str(), *machine,
                   options.optLevel, &cache, built, t, error))
    return false;
  if (summary) *summary = summarize(built, plan);

  std::string object = (dir.path / "scene.o").string();
  start = Clock::now();
  std::unique_ptr<llvm::MemoryBuffer> bytes;
  if (!objectOf(built, *machine, cache, bytes, error)) return false;
  {
    std::ofstream file(object, std::ios::binary);
    file.write(bytes->getBufferStart(), std::streamsize(bytes->getBufferSize()));
    if (!file.flush()) {
      error = "cannot write " + object;
      return false;
    }
  }
  std::vector<std::string> objects{object};
  if (built.report.wroteSceneObject) objects.push_back(plan.module.sceneObjectPath);   // written by emitModule
  t.codegen = secondsSince(start);
  start = Clock::now();
  // Link beside the target and rename, so a failed link leaves no half file.
  std::string partial = (dir.path / "scene.exe").string();
  if (!codegen::linkExecutable(objects, partial, error)) return false;
  std::error_code ec;
  fs::rename(partial, outputPath, ec);
  if (ec) {
    // Another file system: copy instead.
    fs::copy_file(partial, outputPath, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      error = "cannot write " + outputPath + ": " + ec.message();
      return false;
    }
    fs::permissions(outputPath, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec, ec);
  }
  t.link = secondsSince(start);
  return true;
}

bool compileExecutable(const CompileInput &input, const CodegenOptions &options,
                       const std::string &outputPath, std::string &error) {
  return compileExecutableTimed(input, options, outputPath, error, nullptr, nullptr);
}

} // namespace imagin
