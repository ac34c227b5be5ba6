// The LLVM back end: IR module -> LLVM module -> native code, in memory (ORC
// LLJIT) or as an object file linked into a standalone render executable.
// This header stays free of LLVM headers.
#pragma once

#include "ir/IR.h"
#include "runtime/render/Renderer.h"
#include "runtime/scene/Scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace imagin {

struct CodegenOptions {
  int optLevel = 2;            // -O0 … -O3
  bool specialize = true;      // false: --no-specialize (generic shading path)
  std::string cpu;             // empty: host; tests pin "x86-64"
  std::string triple;          // empty: host
  bool moduleCache = true;     // false: --no-cache (compiled modules are not looked up or kept)
};

// Everything the driver knows when it hands a scene to the back end.
struct CompileInput {
  const ir::Module *module = nullptr;
  bool clockDependent = false;        // the script reads clock (ir/ClockDependence)
  const Scene *staticScene = nullptr; // the scene evaluated at compile time when it does not
  std::vector<std::string> searchPath;
  std::string sceneName;              // for messages and default output names
  uint64_t staticSeed = 0;            // the seed staticScene was evaluated with (rnd/irnd)
  // Set to staticScene (made non-const) when the caller has no further use for
  // it: the back end then moves the scene into what it compiles instead of
  // copying it (at 10^5 objects the copy was a fifth of --jit's setup time).
  // The input must then be compiled only once.
  Scene *consumableStaticScene = nullptr;
};

// --emit=llvm: the optimised module as text.
bool emitLLVM(const CompileInput &input, const CodegenOptions &options, std::ostream &out,
              std::string &error);

// --jit: compile in memory and render now with `render` options (clock,
// seed, loop limit in `ctx`). Returns the process exit status.
struct JitRunOptions {
  RenderOptions render;
  double clock = 0;
  uint64_t seed = 0;
  uint64_t loopLimit = 100000000;
};
int jitRender(const CompileInput &input, const CodegenOptions &options, const JitRunOptions &run,
              std::string &error);

// imaginc SCENE.img -o EXE: write a standalone render executable.
bool compileExecutable(const CompileInput &input, const CodegenOptions &options,
                       const std::string &outputPath, std::string &error);

} // namespace imagin
