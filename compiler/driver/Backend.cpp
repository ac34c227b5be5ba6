// dlopen of libimaginc_backend.so, once, possibly started early on a thread.
#include "compiler/driver/Backend.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>

namespace imagin {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  const BackendApi *api = nullptr;
  std::string error;
};

} // namespace

std::string backendModulePath() {
  if (const char *explicitPath = std::getenv("IMAGINC_BACKEND"); explicitPath && *explicitPath)
    return explicitPath;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "libimaginc_backend.so";
  return (self.parent_path().parent_path() / "lib" / "imaginc" / "libimaginc_backend.so").string();
}

namespace {

Loaded load() {
  Loaded result;
  const std::string path = backendModulePath();
  // RTLD_NOW: a missing symbol is an error now, not a crash mid-compile.
  void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char *why = dlerror();
    result.error = "cannot load the LLVM back end: " + std::string(why ? why : path);
    return result;
  }
  using Entry = const BackendApi *(*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, IMAGINC_BACKEND_API_SYMBOL));
  const BackendApi *api = entry ? entry() : nullptr;
  if (!api || api->version != IMAGINC_BACKEND_API_VERSION) {
    result.error = "the LLVM back end '" + path + "' does not belong to this imaginc";
    return result;
  }
  result.api = api;
  return result;   // the handle stays open for the life of the process
}

std::once_flag gStarted;
std::shared_future<Loaded> gLoaded;

void start(std::launch policy) {
  std::call_once(gStarted, [policy] { gLoaded = std::async(policy, load).share(); });
}

} // namespace

void preloadBackend() { start(std::launch::async); }

const BackendApi *backend(std::string &error) {
  start(std::launch::deferred);
  const Loaded &loaded = gLoaded.get();
  if (!loaded.api) error = loaded.error;
  return loaded.api;
}

JitScenePtr backendJitCompile(const CompileInput &input, const CodegenOptions &options, std::string &error,
                              CompileTimings *timings) {
  const BackendApi *api = backend(error);
  if (!api) return JitScenePtr(nullptr, JitSceneDeleter{nullptr});
  return JitScenePtr(api->jitCompile(input, options, error, timings), JitSceneDeleter{api});
}

} // namespace imagin
