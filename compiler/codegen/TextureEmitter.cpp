// Texture stacks as generated code (TextureEmitter.h). The structure follows
// runtime/texture/TextureEval.cpp: textureLayerColor per layer, then the
// TextureStack running result, with its state (the color so far, whether any
// layer covered the hit yet) in stack slots that mem2reg turns into SSA.
#include "compiler/codegen/TextureEmitter.h"

#include <llvm/IR/Function.h>
#include <llvm/IR/Intrinsics.h>
#include <span>

namespace imagin::codegen {

bool textureStackIsCompilable(std::span<const TextureLayer> layers) {
  if (layers.size() > kMaxCompiledLayers) return false;
  for (const TextureLayer &l : layers) {
    if (l.kind == TextureLayer::Kind::ColorMap || l.kind == TextureLayer::Kind::SurfaceColorMap) {
      std::vector<double> positions;
      for (const ColorMap::Item &item : l.pattern->map.items) positions.push_back(item.position);
      if (!mapIsCompilable(positions)) return false;
    }
  }
  return true;
}

namespace {

class TextureBuilder {
public:
  TextureBuilder(ShaderCode &code, const UserResolver &users) : c_(code), users_(users) {}
  bool run(std::span<const TextureLayer> layers, llvm::Value *rgbOut);

private:
  struct LayerColor {
    V3 color;
    llvm::Value *coverage;   // null: 1 (every procedural kind)
  };
  bool layerColor(const TextureLayer &layer, LayerColor &out);
  llvm::Value *evenCell(llvm::Value *x, llvm::Value *y, llvm::Value *z, double width);
  V3 combine(TextureLayer::Op op, V3 before, V3 layer);
  void addToStack(TextureLayer::Op op, const LayerColor &l);
  V3 constant(Color c) { return {c_.num(c.x), c_.num(c.y), c_.num(c.z)}; }

  ShaderCode &c_;
  const UserResolver &users_;
  llvm::Value *color_ = nullptr;   // [3 x double]: the running color
  llvm::Value *any_ = nullptr;     // i1: some layer covered the hit
};

// runtime/texture evenCell: even cells take color1.
llvm::Value *TextureBuilder::evenCell(llvm::Value *x, llvm::Value *y, llvm::Value *z, double width) {
  llvm::IRBuilder<> &b = c_.b;
  if (!(width > 0)) return b.getTrue();
  llvm::Value *w = c_.num(width);
  auto cell = [&](llvm::Value *v) { return c_.unary(llvm::Intrinsic::floor, b.CreateFDiv(v, w)); };
  llvm::Value *s = b.CreateFAdd(b.CreateFAdd(cell(x), cell(y)), cell(z));
  // fmod(|s|, 2) == 0 for the whole number s: |s| / 2 is exact and whole
  // exactly when s is even (every double from 2^53 on is even).
  llvm::Value *half = b.CreateFMul(c_.unary(llvm::Intrinsic::fabs, s), c_.num(0.5));
  llvm::Value *even = b.CreateFCmpOEQ(c_.unary(llvm::Intrinsic::floor, half), half);
  return b.CreateOr(b.CreateNot(c_.isFinite(s)), even);
}

bool TextureBuilder::layerColor(const TextureLayer &layer, LayerColor &out) {
  out.coverage = nullptr;
  llvm::IRBuilder<> &b = c_.b;
  const TexturePattern &p = *layer.pattern;
  switch (layer.kind) {
  case TextureLayer::Kind::Solid: out.color = constant(layer.color1); return true;
  case TextureLayer::Kind::Checker: {
    V3 q = c_.point(layer.transform->backward, c_.hitObject());
    out.color = c_.select(evenCell(q.x, q.y, q.z, p.width), constant(layer.color1), constant(p.color2));
    return true;
  }
  case TextureLayer::Kind::SurfaceChecker: {
    V3 q = c_.point(layer.transform->backward, c_.hitSurface());
    out.color = c_.select(evenCell(q.x, q.y, c_.num(0), p.width), constant(layer.color1), constant(p.color2));
    return true;
  }
  case TextureLayer::Kind::ColorMap:
  case TextureLayer::Kind::SurfaceColorMap: {
    V3 q = c_.texturePoint(layer.transform, layer.kind == TextureLayer::Kind::SurfaceColorMap);
    llvm::Value *v = nullptr;
    if (!c_.mapInput(p.function, p.noise, q, users_, v, nullptr)) return false;
    out.color = c_.colorMap(p.map, v);
    return true;
  }
  case TextureLayer::Kind::Bitmap: {
    V3 q = c_.texturePoint(layer.transform, true);
    llvm::Value *rgb = c_.entryAlloca(llvm::ArrayType::get(c_.f64(), 3));
    llvm::Type *i32 = b.getInt32Ty();
    out.coverage = c_.call(AbiFn::img_texture_bitmap,
                           {c_.state().string(p.file), q.x, q.y, c_.num(p.resolution),
                            llvm::ConstantInt::get(i32, p.mosaic ? 1 : 0),
                            llvm::ConstantInt::get(i32, static_cast<uint32_t>(p.interpolation)), rgb});
    out.color = c_.load3(rgb);
    return true;
  }
  }
  return false;
}

V3 TextureBuilder::combine(TextureLayer::Op op, V3 before, V3 layer) {
  llvm::IRBuilder<> &b = c_.b;
  switch (op) {
  case TextureLayer::Op::Add: return c_.add(before, layer);
  case TextureLayer::Op::Sub: return c_.sub(before, layer);
  case TextureLayer::Op::Mul: return c_.mul(before, layer);
  case TextureLayer::Op::Only: {
    llvm::Value *zero = c_.num(0);
    llvm::Value *nonBlack = b.CreateOr(b.CreateOr(b.CreateFCmpUNE(layer.x, zero), b.CreateFCmpUNE(layer.y, zero)),
                                       b.CreateFCmpUNE(layer.z, zero));
    return c_.select(nonBlack, layer, before);
  }
  }
  return before;
}

// TextureStack::add.
void TextureBuilder::addToStack(TextureLayer::Op op, const LayerColor &l) {
  llvm::IRBuilder<> &b = c_.b;
  llvm::BasicBlock *done = nullptr;
  if (l.coverage) {
    llvm::BasicBlock *covers = c_.block("layer.covers");
    done = c_.block("layer.done");
    b.CreateCondBr(b.CreateFCmpOGT(l.coverage, c_.num(0)), covers, done);
    b.SetInsertPoint(covers);
  }
  V3 before = c_.load3(color_);
  llvm::Value *any = b.CreateLoad(b.getInt1Ty(), any_);
  V3 full = combine(op, before, l.color);
  // The first layer combines with nothing: for mul that is the layer itself.
  if (op == TextureLayer::Op::Mul) full = c_.select(any, full, l.color);
  V3 result = full;
  if (l.coverage) {
    V3 white = constant({1, 1, 1});
    V3 under = c_.select(any, before, white);
    V3 mixed = c_.add(under, c_.scale(c_.sub(full, under), l.coverage));
    result = c_.select(b.CreateFCmpOGE(l.coverage, c_.num(1)), full, mixed);
  }
  c_.store3(result, color_);
  b.CreateStore(b.getTrue(), any_);
  if (done) {
    b.CreateBr(done);
    b.SetInsertPoint(done);
  }
}

bool TextureBuilder::run(std::span<const TextureLayer> layers, llvm::Value *rgbOut) {
  llvm::IRBuilder<> &b = c_.b;
  color_ = c_.entryAlloca(llvm::ArrayType::get(c_.f64(), 3));
  any_ = c_.entryAlloca(b.getInt1Ty());
  c_.store3(constant({0, 0, 0}), color_);
  b.CreateStore(b.getFalse(), any_);
  for (const TextureLayer &layer : layers) {
    llvm::BasicBlock *next = nullptr;
    if (layer.side != Side::Both) {
      // A layer whose side / caps application excludes the hit covers nothing.
      llvm::BasicBlock *apply = c_.block("layer");
      next = c_.block("layer.next");
      b.CreateCondBr(c_.applies(layer.side), apply, next);
      b.SetInsertPoint(apply);
    }
    LayerColor l;
    if (!layerColor(layer, l)) return false;
    addToStack(layer.op, l);
    if (next) {
      b.CreateBr(next);
      b.SetInsertPoint(next);
    }
  }
  V3 result = c_.select(b.CreateLoad(b.getInt1Ty(), any_), c_.load3(color_), constant({1, 1, 1}));
  c_.store3(result, rgbOut);
  b.CreateRetVoid();
  return true;
}

} // namespace

llvm::Function *emitTextureStack(ModuleState &state, std::span<const TextureLayer> layers,
                                 const std::string &name, const UserResolver &users) {
  llvm::LLVMContext &ctx = state.context();
  llvm::Type *ptr = llvm::PointerType::get(ctx, 0);
  auto *type = llvm::FunctionType::get(llvm::Type::getVoidTy(ctx), {ptr, ptr}, false);
  auto *fn = llvm::Function::Create(type, llvm::GlobalValue::InternalLinkage, name, state.module());
  fn->addFnAttr(llvm::Attribute::NoUnwind);
  ShaderCode code(state, fn, fn->getArg(0));
  TextureBuilder builder(code, users);
  if (!builder.run(layers, fn->getArg(1))) {
    fn->eraseFromParent();
    return nullptr;
  }
  return fn;
}

} // namespace imagin::codegen
