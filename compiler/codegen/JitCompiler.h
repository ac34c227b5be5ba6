// The JIT half of the back end as a library call: compile a scene in memory
// and hand back its descriptor (runtime/exe/CompiledScene.h), so that
// jitRender, the tests and bench/compile can run its script and call its
// shaders directly. Free of LLVM headers.
#pragma once

#include "compiler/codegen/Codegen.h"
#include "runtime/exe/CompiledScene.h"
#include "runtime/scene/Scene.h"

#include <memory>
#include <optional>
#include <string>

namespace imagin {

// Where the time of a compilation goes (seconds).
struct CompileTimings {
  double prepare = 0;    // checks, copying the static scene
  double emit = 0;       // IR -> LLVM IR
  double optimize = 0;   // the -O pipeline
  double codegen = 0;    // LLVM IR -> machine code (JIT materialisation or object file)
  double link = 0;       // compileExecutable: the system linker
  double cacheLookup = 0;  // hashing the module and reading the module cache
  bool cacheHit = false;   // the object came from the module cache: no optimise, no codegen
};

struct CodegenSummary {
  unsigned userFunctions = 0, captureVariants = 0, solidTextures = 0;
  bool hasScript = false;
  size_t embeddedSceneBytes = 0;
};

class JitCompiledScene {
public:
  ~JitCompiledScene();
  const ImgCompiledScene &descriptor() const { return *descriptor_; }
  // The static scene with its shader references rewritten for this code; null
  // when the scene is built by the script at run time.
  const Scene *staticScene() const { return scene_ ? &*scene_ : nullptr; }
  const CodegenSummary &summary() const { return summary_; }
  // The object file the JIT linked (position-independent), for the scene
  // cache to keep as a shared object.
  const std::string &objectCode() const { return object_; }

private:
  friend std::unique_ptr<JitCompiledScene> jitCompile(const CompileInput &, const CodegenOptions &,
                                                      std::string &, CompileTimings *);
  JitCompiledScene() = default;
  struct Session;
  std::unique_ptr<Session> session_;
  const ImgCompiledScene *descriptor_ = nullptr;
  std::optional<Scene> scene_;
  CodegenSummary summary_;
  std::string object_;
};

std::unique_ptr<JitCompiledScene> jitCompile(const CompileInput &input, const CodegenOptions &options,
                                             std::string &error, CompileTimings *timings = nullptr);

// compileExecutable with its timings.
bool compileExecutableTimed(const CompileInput &input, const CodegenOptions &options,
                            const std::string &outputPath, std::string &error,
                            CompileTimings *timings, CodegenSummary *summary = nullptr);

} // namespace imagin
