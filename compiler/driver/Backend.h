// The LLVM back end, opened on first use (compiler/codegen/BackendApi.h).
#pragma once

#include "compiler/codegen/BackendApi.h"

#include <memory>
#include <string>

namespace imagin {

// The back end's table, or null with `error` set (the module is missing or
// does not match this imaginc). It is looked for beside the binary: in
// ../lib/imaginc/ (the build tree and the installed layout alike), or where
// IMAGINC_BACKEND names it. Opened once; later calls return the same table.
const BackendApi *backend(std::string &error);

// Where the back end module is looked for (what backend() opens).
std::string backendModulePath();

// Starts opening the back end on another thread, for a command that will
// need it: libLLVM is mapped and relocated while this thread parses and
// evaluates the scene. backend() then waits for it.
void preloadBackend();

struct JitSceneDeleter {
  const BackendApi *api;
  void operator()(JitCompiledScene *scene) const { api->destroyJit(scene); }
};
using JitScenePtr = std::unique_ptr<JitCompiledScene, JitSceneDeleter>;

// backend()->jitCompile, owned; null with `error` set.
JitScenePtr backendJitCompile(const CompileInput &input, const CodegenOptions &options, std::string &error,
                              CompileTimings *timings = nullptr);

} // namespace imagin
