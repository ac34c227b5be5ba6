// A whole generated module: the script and templates (when the scene must be
// built at run time), the shaders, the embedded static scene, and the
// descriptor `imagin_compiled_scene` (runtime/exe/CompiledScene.h) that ties
// them together for the JIT and for render executables.
#pragma once

#include "compiler/codegen/ShaderEmitter.h"
#include "ir/IR.h"
#include "runtime/scene/Scene.h"

#include <llvm/IR/DataLayout.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace imagin::codegen {

struct ModulePlan {
  bool emitScript = true;            // the script runs when the program runs
  Scene *scene = nullptr;            // the static scene (shader references rewritten)
  bool embedScene = false;           // serialize *scene for the program (render executables)
  // Where the serialised scene goes: with no path, into the module as a
  // constant; else straight into a data object written there for ELF machine
  // sceneObjectMachine (DataObject.h), defining kEmbeddedSceneSymbol, which
  // the module references. Streamed as it is serialised: a scene of 10^6
  // objects is 200 MB, which held whole (in a string that doubled its way
  // there) was half of the compile's peak memory.
  std::string sceneObjectPath;
  unsigned sceneObjectMachine = 0;
  bool sceneDependsOnSeed = false;   // *scene used rnd: valid only for staticSeed
  uint64_t staticSeed = 0;
  bool specialize = true;
  bool defineMain = false;           // main() calling imagin_executable_main (executables)
  std::string sceneName;
  std::vector<std::string> searchPath;
};

struct ModuleReport {
  ShaderStats shaders;
  size_t embeddedSceneBytes = 0;
  bool wroteSceneObject = false;     // ModulePlan::sceneObjectPath was written
  std::string tracerSymbol;          // the tracer variant the descriptor names
};

inline constexpr const char *kEmbeddedSceneSymbol = "img_embedded_scene";

std::unique_ptr<llvm::Module> emitModule(llvm::LLVMContext &context, const ir::Module &ir,
                                         const ModulePlan &plan, const llvm::DataLayout &layout,
                                         const std::string &triple, ModuleReport &report,
                                         std::string &error);

// True when a script or template function calls rnd or irnd.
bool moduleUsesRandom(const ir::Module &ir);

} // namespace imagin::codegen
