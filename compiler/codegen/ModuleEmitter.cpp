#include "compiler/codegen/ModuleEmitter.h"

#include "compiler/codegen/DataObject.h"
#include "compiler/codegen/FunctionEmitter.h"
#include "compiler/codegen/ModuleState.h"
#include "compiler/codegen/SceneEmbedding.h"
#include "ir/FrameSlice.h"
#include "runtime/exe/CompiledScene.h"
#include "runtime/render/Integrator.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/GlobalVariable.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/raw_ostream.h>

namespace imagin::codegen {
namespace {

// Emits the descriptor's pieces; the field order mirrors ImgCompiledScene.
class DescriptorBuilder {
public:
  explicit DescriptorBuilder(ModuleState &s) : s_(s) {
    llvm::LLVMContext &ctx = s.context();
    i32_ = llvm::Type::getInt32Ty(ctx);
    i64_ = llvm::Type::getInt64Ty(ctx);
    ptr_ = llvm::PointerType::get(ctx, 0);
  }

  llvm::Constant *u32(uint64_t v) { return llvm::ConstantInt::get(i32_, v); }
  llvm::Constant *u64(uint64_t v) { return llvm::ConstantInt::get(i64_, v); }
  llvm::Constant *null() { return llvm::ConstantPointerNull::get(ptr_); }

  llvm::Constant *stringArray(const std::vector<std::string> &items, const char *name) {
    if (items.empty()) return null();
    std::vector<llvm::Constant *> ptrs;
    for (const std::string &s : items) ptrs.push_back(s_.string(s));
    auto *type = llvm::ArrayType::get(ptr_, ptrs.size());
    return new llvm::GlobalVariable(s_.module(), type, true, llvm::GlobalValue::PrivateLinkage,
                                    llvm::ConstantArray::get(type, ptrs), name);
  }

  llvm::Constant *locations() {
    const auto &locs = s_.ir().locations;
    if (locs.empty()) return null();
    std::vector<uint32_t> flat;
    flat.reserve(locs.size() * 4);
    for (const ir::Location &l : locs) flat.insert(flat.end(), {l.file, l.line, l.column, l.length});
    llvm::Constant *data = llvm::ConstantDataArray::get(s_.context(), flat);
    return new llvm::GlobalVariable(s_.module(), data->getType(), true,
                                    llvm::GlobalValue::PrivateLinkage, data, "locations");
  }

  llvm::Constant *u32Array(const std::vector<uint32_t> &items, const char *name) {
    if (items.empty()) return null();
    llvm::Constant *data = llvm::ConstantDataArray::get(s_.context(), items);
    return new llvm::GlobalVariable(s_.module(), data->getType(), true,
                                    llvm::GlobalValue::PrivateLinkage, data, name);
  }

  llvm::Constant *bytes(const std::string &data) {
    llvm::Constant *init = llvm::ConstantDataArray::getString(s_.context(), data, false);
    auto *gv = new llvm::GlobalVariable(s_.module(), init->getType(), true,
                                        llvm::GlobalValue::PrivateLinkage, init, "static.scene");
    gv->setAlignment(llvm::Align(16));
    return gv;
  }

  llvm::GlobalVariable *define(const std::vector<llvm::Constant *> &fields) {
    std::vector<llvm::Type *> types;
    for (llvm::Constant *c : fields) types.push_back(c->getType());
    auto *type = llvm::StructType::create(s_.context(), types, "ImgCompiledScene");
    auto *gv = new llvm::GlobalVariable(s_.module(), type, true, llvm::GlobalValue::ExternalLinkage,
                                        llvm::ConstantStruct::get(type, fields), kDescriptorSymbol);
    gv->setAlignment(llvm::Align(8));
    return gv;
  }

  llvm::Type *i32_, *i64_;
  llvm::PointerType *ptr_;

private:
  ModuleState &s_;
};

// The replay stub of the per-frame script (ir/FrameSlice.h):
//   i32 (ptr ctx, double site) { return img_scene_replay(ctx, (i32)site); }
void defineReplayStub(ModuleState &state, llvm::Function *stub) {
  llvm::IRBuilder<> b(llvm::BasicBlock::Create(state.context(), "entry", stub));
  llvm::Value *site = b.CreateFPToUI(stub->getArg(1), b.getInt32Ty());
  b.CreateRet(b.CreateCall(state.abi().get(AbiFn::img_scene_replay), {stub->getArg(0), site}));
}

bool emitScriptFunctions(ModuleState &state, llvm::Function *&script, llvm::Function *&frameScript,
                         std::string &error) {
  const ir::Module &ir = state.ir();
  const ir::FrameSlice slice = ir::findFrameSlice(ir);
  FunctionEmitOptions options;
  for (ir::FuncId f = 0; f < ir.functions.size(); ++f) {
    ir::FunctionKind kind = ir.functions[f].kind;
    if (kind == ir::FunctionKind::UserFunction) continue;
    if (slice.present() && f == slice.replay) {
      defineReplayStub(state, state.function(f));
      continue;
    }
    if (kind == ir::FunctionKind::Script && f != ir.entry && !(slice.present() && f == slice.frameScript))
      continue;
    if (!emitFunction(state, f, state.function(f), options, error)) return false;
  }
  script = state.function(ir.entry);
  frameScript = slice.present() ? state.function(slice.frameScript) : nullptr;
  return true;
}

// int main(int argc, char **argv) { return imagin_executable_main(argc, argv, &descriptor); }
void defineMain(llvm::Module &module, llvm::GlobalVariable *descriptor) {
  llvm::LLVMContext &ctx = module.getContext();
  llvm::Type *i32 = llvm::Type::getInt32Ty(ctx);
  llvm::Type *ptr = llvm::PointerType::get(ctx, 0);
  auto *runType = llvm::FunctionType::get(i32, {i32, ptr, ptr}, false);
  llvm::FunctionCallee run = module.getOrInsertFunction("imagin_executable_main", runType);
  auto *mainFn = llvm::Function::Create(llvm::FunctionType::get(i32, {i32, ptr}, false),
                                        llvm::GlobalValue::ExternalLinkage, "main", module);
  llvm::IRBuilder<> b(llvm::BasicBlock::Create(ctx, "entry", mainFn));
  b.CreateRet(b.CreateCall(run, {mainFn->getArg(0), mainFn->getArg(1), descriptor}));
}

// The tracer variant the module names (ImgCompiledScene::tracer). A static
// scene gets the one with exactly the features it needs, computed by the
// function the renderer uses (tracerFeaturesOfScene), so that the executable
// links that variant alone; a scene that reads clock, or whose static form is
// valid for one seed only, gets the dispatcher; --no-specialize the variant
// with every feature.
std::string tracerSymbolFor(const ModulePlan &plan) {
  if (!plan.specialize) return tracerVariantSymbol(kAllTracerFeatures);
  if (plan.scene && !plan.sceneDependsOnSeed) return tracerVariantSymbol(tracerFeaturesOfScene(*plan.scene));
  return kTracerDispatchSymbol;
}

// An external constant of the runtime's (opaque here: only its address is used).
llvm::Constant *runtimeConstant(llvm::Module &module, const std::string &name) {
  if (llvm::GlobalVariable *gv = module.getNamedGlobal(name)) return gv;
  return new llvm::GlobalVariable(module, llvm::Type::getInt8Ty(module.getContext()), true,
                                  llvm::GlobalValue::ExternalLinkage, nullptr, name);
}

} // namespace

bool moduleUsesRandom(const ir::Module &ir) {
  for (const ir::Function &f : ir.functions) {
    if (f.kind == ir::FunctionKind::UserFunction) continue;
    for (const ir::Block &b : f.blocks)
      for (const ir::Instr &in : b.instrs)
        if (in.op == ir::Opcode::Rnd || in.op == ir::Opcode::Irnd) return true;
  }
  return false;
}

std::unique_ptr<llvm::Module> emitModule(llvm::LLVMContext &context, const ir::Module &ir,
                                         const ModulePlan &plan, const llvm::DataLayout &layout,
                                         const std::string &triple, ModuleReport &report,
                                         std::string &error) {
  if (ir.entry >= ir.functions.size() || ir.functions[ir.entry].kind != ir::FunctionKind::Script) {
    error = "the module has no script function";
    return nullptr;
  }
  auto module = std::make_unique<llvm::Module>(plan.sceneName.empty() ? "scene" : plan.sceneName, context);
  module->setDataLayout(layout);
  module->setTargetTriple(triple);
  ModuleState state(*module, ir);

  llvm::Function *script = nullptr, *frameScript = nullptr;
  if (plan.emitScript && !emitScriptFunctions(state, script, frameScript, error)) return nullptr;

  ShaderPlan shaderPlan;
  shaderPlan.specialize = plan.specialize;
  shaderPlan.scene = plan.scene;
  llvm::Constant *shaders = emitShaders(state, shaderPlan, report.shaders, error);
  if (!shaders) return nullptr;

  // The scene is serialized after the shaders rewrote its references.
  DescriptorBuilder d(state);
  llvm::Constant *sceneData = d.null();
  uint64_t sceneSize = 0;
  if (plan.embedScene && plan.scene) {
    if (!plan.sceneObjectPath.empty()) {
      const Scene &scene = *plan.scene;
      if (!writeDataObject(
              plan.sceneObjectPath, kEmbeddedSceneSymbol, plan.sceneObjectMachine,
              [&](const DataSink &sink) { return serializeSceneForEmbedding(scene, sink, error); },
              sceneSize, error))
        return nullptr;
      report.wroteSceneObject = true;
      sceneData = new llvm::GlobalVariable(*module, llvm::Type::getInt8Ty(context), true,
                                           llvm::GlobalValue::ExternalLinkage, nullptr, kEmbeddedSceneSymbol);
    } else {
      std::string bytes;
      if (!serializeSceneForEmbedding(*plan.scene, bytes, error)) return nullptr;
      sceneSize = bytes.size();
      sceneData = d.bytes(bytes);
    }
    report.embeddedSceneBytes = sceneSize;
  }
  std::vector<std::string> globalNames;
  for (const ir::Global &g : ir.globals) globalNames.push_back(g.name);
  report.tracerSymbol = tracerSymbolFor(plan);
  llvm::Constant *tracer = runtimeConstant(*module, report.tracerSymbol);
  uint32_t flags = plan.sceneDependsOnSeed ? IMG_SCENE_STATIC_DEPENDS_ON_SEED : 0;
  const std::vector<uint32_t> frameSites = ir::findFrameSlice(ir).sites;
  llvm::GlobalVariable *descriptor = d.define({d.u32(IMG_COMPILED_SCENE_VERSION), d.u32(flags), state.string(plan.sceneName), sceneData,
            d.u64(sceneSize), d.u64(plan.staticSeed), script ? static_cast<llvm::Constant *>(script) : d.null(),
            shaders, tracer, d.u32(globalNames.size()), d.stringArray(globalNames, "global.names"),
            d.u32(ir.files.size()), d.stringArray(ir.files, "files"), d.u32(ir.locations.size()),
            d.locations(), d.u32(plan.searchPath.size()), d.stringArray(plan.searchPath, "search.path"),
            frameScript ? static_cast<llvm::Constant *>(frameScript) : d.null(),
            d.u32(frameScript ? frameSites.size() : 0), frameScript ? d.u32Array(frameSites, "frame.sites") : d.null()});

  if (plan.defineMain) defineMain(*module, descriptor);

  std::string problems;
  llvm::raw_string_ostream os(problems);
  if (llvm::verifyModule(*module, &os)) {
    error = "internal error: generated LLVM IR is invalid: " + os.str();
    return nullptr;
  }
  return module;
}

} // namespace imagin::codegen
