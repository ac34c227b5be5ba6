// The back end as the driver reaches it: a table of entry points that the
// shared module libimaginc_backend.so exports (BackendEntry.cpp), which the
// driver opens with dlopen only when a command needs LLVM
// (compiler/driver/Backend.h). imaginc itself does not link libLLVM, whose
// loading costs 60-75 ms of every process (343,000 relocations, 2,600 page
// faults): --eval, --syntax-only, --emit=ir|scene, the video sub-commands and
// a --jit render served from the scene cache never load it.
//
// The module and imaginc come from one build: the table passes C++ types, and
// the module resolves the runtime, IR and front-end symbols it uses against
// imaginc's (which exports them). Free of LLVM headers.
#pragma once

#include "compiler/codegen/JitCompiler.h"

#include <ostream>
#include <string>

namespace imagin {

#define IMAGINC_BACKEND_API_VERSION 3u
#define IMAGINC_BACKEND_API_SYMBOL "imagin_backend_api"

struct BackendApi {
  unsigned version;   // IMAGINC_BACKEND_API_VERSION
  // jitCompile(); the result is released with destroyJit (its destructor
  // lives in the module).
  JitCompiledScene *(*jitCompile)(const CompileInput &input, const CodegenOptions &options,
                                  std::string &error, CompileTimings *timings);
  void (*destroyJit)(JitCompiledScene *scene);
  // compileExecutableTimed(); `timings` may be null.
  bool (*compileExecutable)(const CompileInput &input, const CodegenOptions &options,
                            const std::string &outputPath, std::string &error, CompileTimings *timings);
  bool (*emitLLVM)(const CompileInput &input, const CodegenOptions &options, std::ostream &out,
                   std::string &error);
  // The object file of a JitCompiledScene (objectCode()) into a shared object
  // for the scene cache (compiler/cache/SceneCache.h).
  bool (*linkSharedObject)(const std::string &objectPath, const std::string &outputPath, std::string &error);
};

} // namespace imagin

extern "C" const imagin::BackendApi *imagin_backend_api();
