#include "compiler/codegen/ShaderEmitter.h"

#include "compiler/codegen/BumpsEmitter.h"
#include "compiler/codegen/ForwardDiff.h"
#include "compiler/codegen/FunctionEmitter.h"
#include "compiler/codegen/TextureEmitter.h"

#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>

#include <bit>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace imagin::codegen {
namespace {

// Enough for any hand-written scene; a generated one with more distinct
// capture sets falls back to the generic function for the rest.
constexpr size_t kMaxCaptureVariants = 256;
// A compiled constant color saves little over the generic path's solid layer,
// while each one costs the JIT a function: scenes with thousands of colors
// (10^4 spheres colored by a loop) took seconds to compile at 4096.
constexpr size_t kMaxSolidTextures = 64;
// The same holds for other texture and bumps stacks: a scene built by a loop
// with a different texture per object keeps the generic path past these.
constexpr size_t kMaxTextureStacks = 64;
constexpr size_t kMaxBumpsStacks = 64;
// Generic gradient twins of user functions, emitted for every user function
// of the module (bumps in a clock-dependent scene are only known at run time).
constexpr size_t kMaxGenericGradients = 256;

// Keys by bit pattern: -0 and +0 (or two NaNs) are different constants.
std::vector<uint64_t> bitsOf(const std::vector<double> &v) {
  std::vector<uint64_t> bits;
  for (double d : v) bits.push_back(std::bit_cast<uint64_t>(d));
  return bits;
}

// The identity of a stack, as bytes: every field that its code depends on.
class KeyWriter {
public:
  void u(uint64_t v) { key_.append(reinterpret_cast<const char *>(&v), sizeof v); }
  void d(double v) { u(std::bit_cast<uint64_t>(v)); }
  void s(const std::string &text) {
    u(text.size());
    key_ += text;
  }
  void color(Color c) {
    d(c.x);
    d(c.y);
    d(c.z);
  }
  void affine(const Affine &a) {
    for (const auto &row : a.m)
      for (double v : row) d(v);
  }
  void function(const TextureFunction &f) {
    u(static_cast<uint64_t>(f.kind));
    u(f.userFunction);
    u(f.captures.size());
    for (double c : f.captures) d(c);
  }
  void noise(const std::optional<Noise> &n) {
    u(n.has_value());
    if (!n) return;
    d(n->amplitude);
    d(n->periodicity);
    u(static_cast<uint64_t>(static_cast<int64_t>(n->octaves)));
    u(n->positive);
    u(static_cast<uint64_t>(n->interpolation));
    u(n->blur);
  }
  void layer(const TextureLayer &l) {
    u(static_cast<uint64_t>(l.kind));
    u(static_cast<uint64_t>(l.op));
    u(static_cast<uint64_t>(l.side));
    color(l.color1);
    const TexturePattern &p = *l.pattern;
    color(p.color2);
    d(p.width);
    u(p.map.items.size());
    for (const ColorMap::Item &item : p.map.items) {
      d(item.position);
      color(item.color);
    }
    u(static_cast<uint64_t>(p.map.interpolation));
    function(p.function);
    noise(p.noise);
    affine(l.transform->backward);
    s(p.file);
    d(p.resolution);
    u(p.mosaic);
    u(static_cast<uint64_t>(p.interpolation));
  }
  void layer(const BumpsLayer &l) {
    u(static_cast<uint64_t>(l.kind));
    u(static_cast<uint64_t>(l.side));
    u(l.map.items.size());
    for (const HeightMap::Item &item : l.map.items) {
      d(item.position);
      d(item.height);
    }
    u(static_cast<uint64_t>(l.map.interpolation));
    function(l.function);
    noise(l.noise);
    affine(l.transform->backward);
    s(l.file);
    d(l.amplitude);
    d(l.resolution);
    u(l.mosaic);
    u(static_cast<uint64_t>(l.interpolation));
  }
  std::string take() { return std::move(key_); }

private:
  std::string key_;
};

class ShaderBuilder {
public:
  ShaderBuilder(ModuleState &state, const ShaderPlan &plan, ShaderStats &stats)
      : s_(state), plan_(plan), stats_(stats) {
    ptr_ = llvm::PointerType::get(state.context(), 0);
  }

  llvm::Constant *run(std::string &error);

private:
  bool emitGenericUserFunctions(std::string &error);
  bool specialize(Object &object, std::string &error);
  bool specializeFunction(TextureFunction &function, bool withGradient, std::string &error);
  llvm::Function *gradientOf(ir::FuncId source, const std::vector<double> *fixed, const std::string &name,
                             std::string &error);
  void specializeTextures(Object &object);
  void specializeStack(Object &object);
  void specializeBumps(Object &object);
  bool resolveUser(const TextureFunction &f, UserCallee &out);
  llvm::Constant *table();

  ModuleState &s_;
  const ShaderPlan &plan_;
  ShaderStats &stats_;
  llvm::PointerType *ptr_;
  std::vector<llvm::Constant *> user_;      // ShaderTable::user_functions, by index
  std::vector<llvm::Constant *> textures_;  // ShaderTable::textures
  std::vector<llvm::Constant *> bumps_;     // ShaderTable::bumps
  std::vector<uint8_t> bumpsTangents_;      // ShaderTable::bumps_tangents, by the index of bumps_
  std::vector<llvm::Function *> gradients_; // ShaderTable::user_gradients, by the index of user_
  std::map<std::pair<uint32_t, std::vector<uint64_t>>, uint32_t> variants_;
  std::map<std::tuple<uint64_t, uint64_t, uint64_t>, int32_t> solids_;
  std::map<std::string, int32_t> stacks_, bumpsStacks_;
  std::map<std::vector<uint64_t>, llvm::Constant *> captureArrays_;
  bool stackFailed_ = false;   // a stack could not be generated (left generic)
};

llvm::Function *ShaderBuilder::gradientOf(ir::FuncId source, const std::vector<double> *fixed,
                                          const std::string &name, std::string &error) {
  auto *fn = llvm::Function::Create(userGradientType(s_.context()), llvm::GlobalValue::InternalLinkage, name,
                                    s_.module());
  fn->addFnAttr(llvm::Attribute::NoUnwind);
  if (!emitUserGradient(s_, source, fn, fixed, error)) {
    fn->eraseFromParent();
    return nullptr;
  }
  ++stats_.userGradients;
  return fn;
}

bool ShaderBuilder::emitGenericUserFunctions(std::string &error) {
  const ir::Module &ir = s_.ir();
  user_.assign(ir.functions.size(), llvm::ConstantPointerNull::get(ptr_));
  FunctionEmitOptions generic;
  for (ir::FuncId f = 0; f < ir.functions.size(); ++f) {
    if (ir.functions[f].kind != ir::FunctionKind::UserFunction) continue;
    llvm::Function *fn = s_.function(f);
    if (!emitFunction(s_, f, fn, generic, error)) return false;
    user_[f] = fn;
    ++stats_.userFunctions;
  }
  gradients_.assign(user_.size(), nullptr);
  // A static scene says which functions bumps differentiate; a scene built
  // at run time could use any of them.
  std::set<uint32_t> bumpsFunctions;
  std::function<void(const Object &)> collect = [&](const Object &o) {
    for (const BumpsLayer &l : o.bumps)
      if (l.function.kind == TextureFunction::Kind::User) bumpsFunctions.insert(l.function.userFunction);
    for (const Object &c : o.children) collect(c);
  };
  if (plan_.scene)
    for (const Object &o : plan_.scene->objects) collect(o);
  size_t made = 0;
  for (ir::FuncId f = 0; f < ir.functions.size() && made < kMaxGenericGradients; ++f) {
    if (ir.functions[f].kind != ir::FunctionKind::UserFunction) continue;
    if (plan_.scene && !bumpsFunctions.count(f)) continue;
    gradients_[f] = gradientOf(f, nullptr, "user." + std::to_string(f) + "." + ir.functions[f].name + ".grad", error);
    if (!gradients_[f]) return false;
    ++made;
  }
  return true;
}

// A user function used with fixed captured values gets its own copy with
// those values as constants; the scene then points at the copy.
bool ShaderBuilder::specializeFunction(TextureFunction &function, bool withGradient, std::string &error) {
  if (function.kind != TextureFunction::Kind::User || function.captures.empty()) return true;
  const ir::Module &ir = s_.ir();
  if (function.userFunction >= ir.functions.size() ||
      ir.functions[function.userFunction].kind != ir::FunctionKind::UserFunction)
    return true;   // not ours to fix: the tracer reports it
  auto key = std::make_pair(function.userFunction, bitsOf(function.captures));
  auto it = variants_.find(key);
  if (it == variants_.end()) {
    if (variants_.size() >= kMaxCaptureVariants) return true;
    const ir::Function &src = ir.functions[function.userFunction];
    auto *fn = llvm::Function::Create(functionTypeOf(s_.context(), src),
                                      llvm::GlobalValue::InternalLinkage,
                                      "user." + std::to_string(function.userFunction) + "." +
                                          src.name + ".v" + std::to_string(variants_.size()),
                                      s_.module());
    fn->addFnAttr(llvm::Attribute::NoUnwind);
    FunctionEmitOptions fixed;
    fixed.fixedCaptures = &function.captures;
    if (!emitFunction(s_, function.userFunction, fn, fixed, error)) return false;
    it = variants_.emplace(key, static_cast<uint32_t>(user_.size())).first;
    user_.push_back(fn);
    gradients_.push_back(nullptr);
    ++stats_.captureVariants;
  }
  function.userFunction = it->second;
  // Bumps differentiate it: the variant's gradient twin, captures folded in too.
  if (withGradient && !gradients_[it->second]) {
    const ir::Function &src = ir.functions[key.first];
    gradients_[it->second] = gradientOf(key.first, &function.captures,
                                        "user." + std::to_string(key.first) + "." + src.name + ".v" +
                                            std::to_string(it->second - ir.functions.size()) + ".grad",
                                        error);
    if (!gradients_[it->second]) return false;
  }
  return true;
}

// What generated code calls for a (rewritten) user function reference.
bool ShaderBuilder::resolveUser(const TextureFunction &f, UserCallee &out) {
  const ir::Module &ir = s_.ir();
  if (f.userFunction >= user_.size()) return false;
  out.value = llvm::dyn_cast<llvm::Function>(user_[f.userFunction]);
  if (!out.value) return false;
  out.gradient = gradients_[f.userFunction];
  if (f.userFunction >= ir.functions.size() || f.captures.empty()) {
    out.captures = llvm::ConstantPointerNull::get(ptr_);   // a variant, or nothing to capture
    return true;
  }
  // The generic body with the captured values in a constant array.
  std::vector<uint64_t> bits = bitsOf(f.captures);
  llvm::Constant *&array = captureArrays_[bits];
  if (!array) {
    auto *type = llvm::ArrayType::get(llvm::Type::getDoubleTy(s_.context()), f.captures.size());
    std::vector<llvm::Constant *> values;
    for (double c : f.captures) values.push_back(llvm::ConstantFP::get(llvm::Type::getDoubleTy(s_.context()), c));
    array = new llvm::GlobalVariable(s_.module(), type, true, llvm::GlobalValue::PrivateLinkage,
                                     llvm::ConstantArray::get(type, values), "captures");
  }
  out.captures = array;
  return true;
}

// Any other stack of texture layers: one generated function per distinct stack.
void ShaderBuilder::specializeStack(Object &object) {
  if (object.textures.empty() || !textureStackIsCompilable(object.textures)) return;
  KeyWriter key;
  for (const TextureLayer &l : object.textures) key.layer(l);
  std::string k = key.take();
  auto it = stacks_.find(k);
  if (it == stacks_.end()) {
    if (stacks_.size() >= kMaxTextureStacks) return;
    UserResolver users = [this](const TextureFunction &f, UserCallee &c) { return resolveUser(f, c); };
    llvm::Function *fn =
        emitTextureStack(s_, object.textures, "texture.stack." + std::to_string(stacks_.size()), users);
    if (!fn) {
      stackFailed_ = true;
      return;
    }
    it = stacks_.emplace(k, static_cast<int32_t>(textures_.size())).first;
    textures_.push_back(fn);
    ++stats_.textureStacks;
  }
  object.textureShader = it->second;
}

// A bumps stack on an object: the object's transform is part of its code.
void ShaderBuilder::specializeBumps(Object &object) {
  if (!bumpsStackIsCompilable(object.bumps)) return;
  KeyWriter key;
  for (const BumpsLayer &l : object.bumps) key.layer(l);
  key.affine(object.worldFromObject->forward);
  key.affine(object.worldFromObject->backward);
  std::string k = key.take();
  auto it = bumpsStacks_.find(k);
  if (it == bumpsStacks_.end()) {
    if (bumpsStacks_.size() >= kMaxBumpsStacks) return;
    UserResolver users = [this](const TextureFunction &f, UserCallee &c) { return resolveUser(f, c); };
    llvm::Function *fn = emitBumpsStack(s_, object.bumps, object.worldFromObject,
                                        "bumps.stack." + std::to_string(bumpsStacks_.size()), users);
    if (!fn) {
      stackFailed_ = true;
      return;
    }
    it = bumpsStacks_.emplace(k, static_cast<int32_t>(bumps_.size())).first;
    bumps_.push_back(fn);
    bumpsTangents_.push_back(bumpsStackNeedsTangents(object.bumps) ? 1 : 0);
    ++stats_.bumpsStacks;
  }
  object.bumpsShader = it->second;
}

// A texture stack of one solid layer seen from every side is a constant color.
void ShaderBuilder::specializeTextures(Object &object) {
  if (object.textures.size() != 1) return specializeStack(object);
  const TextureLayer &layer = object.textures[0];
  if (layer.kind != TextureLayer::Kind::Solid || layer.side != Side::Both ||
      (layer.op != TextureLayer::Op::Add && layer.op != TextureLayer::Op::Only))
    return specializeStack(object);
  Color c = layer.color1;
  auto key = std::make_tuple(std::bit_cast<uint64_t>(c.x), std::bit_cast<uint64_t>(c.y),
                             std::bit_cast<uint64_t>(c.z));
  auto it = solids_.find(key);
  if (it == solids_.end()) {
    if (solids_.size() >= kMaxSolidTextures) return specializeStack(object);
    llvm::LLVMContext &ctx = s_.context();
    llvm::Type *f64 = llvm::Type::getDoubleTy(ctx);
    auto *type = llvm::FunctionType::get(llvm::Type::getVoidTy(ctx), {ptr_, ptr_}, false);
    auto *fn = llvm::Function::Create(type, llvm::GlobalValue::InternalLinkage,
                                      "texture.solid." + std::to_string(solids_.size()), s_.module());
    fn->addFnAttr(llvm::Attribute::NoUnwind);
    llvm::IRBuilder<> b(llvm::BasicBlock::Create(ctx, "entry", fn));
    llvm::Value *rgb = fn->getArg(1);
    double parts[3] = {c.x, c.y, c.z};
    for (int i = 0; i < 3; ++i)
      b.CreateStore(llvm::ConstantFP::get(f64, parts[i]), b.CreateConstInBoundsGEP1_64(f64, rgb, i));
    b.CreateRetVoid();
    it = solids_.emplace(key, static_cast<int32_t>(textures_.size())).first;
    textures_.push_back(fn);
    ++stats_.solidTextures;
  }
  object.textureShader = it->second;
}

bool ShaderBuilder::specialize(Object &object, std::string &error) {
  for (TextureLayer &layer : object.textures) {
    // Through a copy: the pattern (shared with the layers copied from this
    // one) is changed only where the function is.
    TextureFunction function = layer.pattern->function;
    if (!specializeFunction(function, false, error)) return false;
    if (function.userFunction != layer.pattern->function.userFunction)
      layer.pattern.edit().function = std::move(function);
  }
  for (BumpsLayer &layer : object.bumps)
    if (!specializeFunction(layer.function, true, error)) return false;
  // Composites and CSG pass their textures down to their leaves, which are
  // what the tracer shades.
  if (object.children.empty()) {
    specializeTextures(object);
    specializeBumps(object);
  }
  for (Object &child : object.children)
    if (!specialize(child, error)) return false;
  return true;
}

// struct ShaderTable { u32 count; ptr textures; u32 count; ptr bumps; u32 count; ptr user;
//                      u32 count; ptr user_gradients; u32 count; ptr bumps_tangents; }
llvm::Constant *ShaderBuilder::table() {
  llvm::LLVMContext &ctx = s_.context();
  llvm::Type *i32 = llvm::Type::getInt32Ty(ctx);
  auto array = [&](const std::vector<llvm::Constant *> &entries, const char *name) -> llvm::Constant * {
    if (entries.empty()) return llvm::ConstantPointerNull::get(ptr_);
    auto *type = llvm::ArrayType::get(ptr_, entries.size());
    return new llvm::GlobalVariable(s_.module(), type, true, llvm::GlobalValue::PrivateLinkage,
                                    llvm::ConstantArray::get(type, entries), name);
  };
  std::vector<llvm::Constant *> gradients;
  bool anyGradient = false;
  for (llvm::Function *g : gradients_) {
    gradients.push_back(g ? static_cast<llvm::Constant *>(g) : llvm::ConstantPointerNull::get(ptr_));
    anyGradient = anyGradient || g;
  }
  if (!anyGradient) gradients.clear();
  // Which bumps shaders read the tangents: one byte each, always present
  // with the bumps (a null array would make the tracer compute them for all).
  llvm::Constant *tangents = llvm::ConstantPointerNull::get(ptr_);
  if (!bumpsTangents_.empty())
    tangents = new llvm::GlobalVariable(s_.module(), llvm::ArrayType::get(llvm::Type::getInt8Ty(ctx), bumpsTangents_.size()),
                                        true, llvm::GlobalValue::PrivateLinkage,
                                        llvm::ConstantDataArray::get(ctx, bumpsTangents_), "shader.bumps.tangents");
  auto *tableType = llvm::StructType::get(ctx, {i32, ptr_, i32, ptr_, i32, ptr_, i32, ptr_, i32, ptr_});
  llvm::Constant *init = llvm::ConstantStruct::get(
      tableType, {llvm::ConstantInt::get(i32, textures_.size()), array(textures_, "shader.textures"),
                  llvm::ConstantInt::get(i32, bumps_.size()), array(bumps_, "shader.bumps"),
                  llvm::ConstantInt::get(i32, user_.size()), array(user_, "shader.user"),
                  llvm::ConstantInt::get(i32, gradients.size()), array(gradients, "shader.user.gradients"),
                  llvm::ConstantInt::get(i32, bumpsTangents_.size()), tangents});
  return new llvm::GlobalVariable(s_.module(), tableType, true, llvm::GlobalValue::PrivateLinkage,
                                  init, "shader.table");
}

llvm::Constant *ShaderBuilder::run(std::string &error) {
  if (!emitGenericUserFunctions(error)) return nullptr;
  if (plan_.scene && plan_.specialize)
    for (Object &object : plan_.scene->objects)
      if (!specialize(object, error)) return nullptr;
  return table();
}

} // namespace

llvm::Constant *emitShaders(ModuleState &state, const ShaderPlan &plan, ShaderStats &stats,
                            std::string &error) {
  ShaderBuilder builder(state, plan, stats);
  return builder.run(error);
}

} // namespace imagin::codegen
