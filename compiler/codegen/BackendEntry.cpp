// The table of BackendApi.h, exported by libimaginc_backend.so.
#include "compiler/codegen/BackendApi.h"
#include "compiler/codegen/ExecutableLinker.h"

namespace imagin {
namespace {

JitCompiledScene *jitCompileRaw(const CompileInput &input, const CodegenOptions &options, std::string &error,
                                CompileTimings *timings) {
  return jitCompile(input, options, error, timings).release();
}

void destroyJit(JitCompiledScene *scene) { delete scene; }

bool compileExecutableRaw(const CompileInput &input, const CodegenOptions &options, const std::string &outputPath,
                          std::string &error, CompileTimings *timings) {
  return compileExecutableTimed(input, options, outputPath, error, timings, nullptr);
}

const BackendApi kApi = {IMAGINC_BACKEND_API_VERSION, jitCompileRaw, destroyJit, compileExecutableRaw, emitLLVM,
                         codegen::linkSharedObject};

} // namespace
} // namespace imagin

extern "C" __attribute__((visibility("default"))) const imagin::BackendApi *imagin_backend_api() {
  return &imagin::kApi;
}
