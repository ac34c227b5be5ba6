// FreeType opened on first use (FreeTypeLibrary.h).
#include "runtime/shapes/FreeTypeLibrary.h"

#include <dlfcn.h>

#include <mutex>

namespace imagin {

namespace {

// FreeType 2's soname, the same since its 2.0 (the headers' version below).
static_assert(FREETYPE_MAJOR == 2, "the soname is FreeType 2's");
constexpr const char *kSoname = "libfreetype.so.6";

} // namespace

const FreeTypeFunctions *freeType(std::string &why) {
  static FreeTypeFunctions functions;
  static std::string failure;
  static bool loaded = false;
  static std::once_flag once;
  std::call_once(once, [] {
    const std::string name = kSoname;
    void *handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char *e = dlerror();
      failure = "cannot load FreeType (" + name + "): " + (e ? e : "not found");
      return;
    }
#define IMG_FREETYPE_LOAD(fn)                                                                      \
  functions.fn = reinterpret_cast<decltype(functions.fn)>(dlsym(handle, #fn));                     \
  if (!functions.fn) {                                                                             \
    failure = "cannot load FreeType (" + name + "): it has no " #fn;                              \
    return;                                                                                        \
  }
    IMG_FREETYPE_FUNCTIONS(IMG_FREETYPE_LOAD)
#undef IMG_FREETYPE_LOAD
    loaded = true;   // the handle stays open for the life of the process
  });
  if (!loaded) {
    why = failure;
    return nullptr;
  }
  return &functions;
}

} // namespace imagin
