// --jit's scene cache: a scene compiled once is kept as a shared object, so
// that rendering it again (another --spp, --size, output, a re-run of the
// benchmark) opens that object with dlopen and loads neither the back end
// nor libLLVM, whose loading alone is 60-75 ms of every --jit command.
//
// The key is computed before anything of LLVM is loaded, from what the JIT's
// code is a function of: the IR module (every field), the scene evaluated
// at compile time (the fingerprint of its serialised form), the compile input (clock
// dependence, seed, search path, scene name), the code generation options,
// the host CPU (the JIT generates code for it), and the build of imaginc and
// of its back end (size and modification time). An entry is
//   KEY.scene.so   the JIT's object linked into a shared object,
//   KEY.bindings   for a static scene, the shader references the back end
//                  wrote into it (ShaderBindings.h), applied on a hit to the
//                  scene the driver evaluated,
//   KEY.entry      written last: the key and each file's size and fingerprint.
// A missing, damaged or foreign entry is a miss: the scene is compiled as
// without a cache and the entry replaced. The directory is the module
// cache's (CacheDirectory.h); --no-cache, IMAGINC_CACHE_DIR=off or
// IMAGINC_SCENE_CACHE=off turn the scene cache off. At most 64 entries.
#pragma once

#include "compiler/codegen/BackendApi.h"
#include "runtime/exe/CompiledScene.h"
#include "runtime/scene/Scene.h"

#include <optional>
#include <string>

namespace imagin {

class SceneCache {
public:
  static SceneCache fromEnvironment(bool enabled);
  bool enabled() const { return !directory_.empty(); }

  // `buildIdentity`: what identifies this imaginc and its back end.
  std::string keyOf(const CompileInput &input, const CodegenOptions &options,
                    const std::string &buildIdentity) const;

  // The descriptor of the entry under `key`, in the shared object now opened
  // (for the life of the process), with its shader bindings written into
  // `staticScene` (which must be the scene the key was taken of, or null for
  // a scene built at run time). Null on a miss, `staticScene` unchanged.
  const ImgCompiledScene *load(const std::string &key, Scene *staticScene) const;

  // Keeps `compiled` under `key`, its object linked by the back end's
  // linker. Failures only mean that the next run compiles again.
  void store(const std::string &key, const BackendApi &api, const JitCompiledScene &compiled) const;

private:
  std::string path(const std::string &key, const char *suffix) const;
  std::string directory_;
};

} // namespace imagin
