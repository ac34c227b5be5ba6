// Bumps stacks as generated code (BumpsEmitter.h): bumpsLayerElevation,
// bitmapBumpsElevation and surfaceGradientToObject per layer and
// perturbObjectNormal (runtime/noise/TextureEval.cpp, runtime/texture/
// TextureEval.cpp) unrolled, operation for operation.
#include "compiler/codegen/BumpsEmitter.h"

#include <llvm/IR/Function.h>
#include <llvm/IR/Intrinsics.h>

namespace imagin::codegen {

bool bumpsStackIsCompilable(const std::vector<BumpsLayer> &layers) {
  if (layers.empty() || layers.size() > kMaxCompiledLayers) return false;
  for (const BumpsLayer &l : layers) {
    if (l.kind == BumpsLayer::Kind::Bitmap) continue;   // no map: a picture
    std::vector<double> positions;
    for (const HeightMap::Item &item : l.map.items) positions.push_back(item.position);
    if (!mapIsCompilable(positions)) return false;
  }
  return true;
}

bool bumpsStackNeedsTangents(const std::vector<BumpsLayer> &layers) {
  for (const BumpsLayer &l : layers)
    if (l.kind != BumpsLayer::Kind::HeightMap) return true;
  return false;
}

namespace {

// img_perturb_normal: normalize(n - (g - (g . n) n)), n itself when that fails.
V3 perturb(ShaderCode &c, V3 n, V3 g) {
  llvm::IRBuilder<> &b = c.b;
  llvm::Value *gn = c.dot(g, n);
  V3 p{};
  for (int i = 0; i < 3; ++i) {
    llvm::Value *pi = b.CreateFSub(n[i], b.CreateFSub(g[i], b.CreateFMul(gn, n[i])));
    (i == 0 ? p.x : i == 1 ? p.y : p.z) = pi;
  }
  llvm::Value *len = c.unary(llvm::Intrinsic::sqrt, c.dot(p, p));
  llvm::Value *ok = b.CreateAnd(b.CreateFCmpOGT(len, c.num(0)), c.isFinite(len));
  V3 unit{b.CreateFDiv(p.x, len), b.CreateFDiv(p.y, len), b.CreateFDiv(p.z, len)};
  return c.select(ok, unit, n);
}

// img_surface_gradient: the vector g of the tangent plane with g . du = dE/du
// and g . dv = dE/dv (the metric inverse); 0 for degenerate tangents and per
// non-finite component. The sums start from +0 as the C loop's do, so a -0
// product gives the same bits.
V3 surfaceGradient(ShaderCode &c, llvm::Value *dEdu, llvm::Value *dEdv, V3 du, V3 dv) {
  llvm::IRBuilder<> &b = c.b;
  llvm::Value *zero = c.num(0);
  llvm::Value *guu = zero, *guv = zero, *gvv = zero;
  for (int i = 0; i < 3; ++i) {
    guu = b.CreateFAdd(guu, b.CreateFMul(du[i], du[i]));
    guv = b.CreateFAdd(guv, b.CreateFMul(du[i], dv[i]));
    gvv = b.CreateFAdd(gvv, b.CreateFMul(dv[i], dv[i]));
  }
  llvm::Value *det = b.CreateFSub(b.CreateFMul(guu, gvv), b.CreateFMul(guv, guv));
  llvm::Value *floor = b.CreateFMul(b.CreateFMul(c.num(1e-24), guu), gvv);
  llvm::Value *usable = b.CreateAnd(b.CreateFCmpOGT(det, floor), c.isFinite(det));
  llvm::Value *a = b.CreateFDiv(b.CreateFSub(b.CreateFMul(gvv, dEdu), b.CreateFMul(guv, dEdv)), det);
  llvm::Value *bb = b.CreateFDiv(b.CreateFSub(b.CreateFMul(guu, dEdv), b.CreateFMul(guv, dEdu)), det);
  V3 out{};
  for (int i = 0; i < 3; ++i) {
    llvm::Value *oi = b.CreateFAdd(b.CreateFMul(a, du[i]), b.CreateFMul(bb, dv[i]));
    oi = b.CreateSelect(b.CreateAnd(usable, c.isFinite(oi)), oi, zero);
    (i == 0 ? out.x : i == 1 ? out.y : out.z) = oi;
  }
  return out;
}

// surfaceGradientToObject with the tangents present: the texture-space
// gradient (its z ignored, q.z being held at 0) back through the layer's
// transform to (u, v), then into object space along the tangents.
V3 surfaceGradientToObject(ShaderCode &c, V3 gradQ, const Transform &layer, V3 du, V3 dv) {
  gradQ.z = c.num(0);
  V3 gradSurface = c.transposedVector(layer.backward, gradQ);
  V3 g = surfaceGradient(c, gradSurface.x, gradSurface.y, du, dv);
  V3 zero{c.num(0), c.num(0), c.num(0)};
  return c.select(c.finite3(g), g, zero);
}

// The object gradient of one layer added into `sum`; false when a user
// function has no native gradient. Surface layers run only where the
// tangents are known: without them the generic path adds nothing for them
// (a +0 gradient, which leaves a sum that starts at +0 bit for bit as it was).
bool emitLayer(ShaderCode &c, const BumpsLayer &layer, llvm::Value *sum, const UserResolver &users) {
  llvm::IRBuilder<> &b = c.b;
  bool surface = layer.kind != BumpsLayer::Kind::HeightMap;
  llvm::Value *when = nullptr;
  if (layer.side != Side::Both) when = c.applies(layer.side);
  if (surface) when = when ? b.CreateAnd(when, c.hitHasTangents()) : c.hitHasTangents();
  llvm::BasicBlock *next = nullptr;
  if (when) {
    llvm::BasicBlock *apply = c.block("bumps.layer");
    next = c.block("bumps.next");
    b.CreateCondBr(when, apply, next);
    b.SetInsertPoint(apply);
  }
  V3 before = c.load3(sum);
  if (layer.kind == BumpsLayer::Kind::Bitmap) {
    // bitmapBumpsElevation: amplitude times the gray level, its gradient
    // amplitude times the gray level's, where the picture is sampled and the
    // elevation is finite.
    V3 q = c.texturePoint(layer.transform, true);
    llvm::Value *out = c.entryAlloca(llvm::ArrayType::get(c.f64(), 3));
    llvm::Type *i32 = b.getInt32Ty();
    llvm::Value *inside = c.call(AbiFn::img_bumps_bitmap,
                                 {c.state().string(layer.file), q.x, q.y, c.num(layer.resolution),
                                  llvm::ConstantInt::get(i32, layer.mosaic ? 1 : 0),
                                  llvm::ConstantInt::get(i32, static_cast<uint32_t>(layer.interpolation)), out});
    V3 sample = c.load3(out);   // gray, d/dx, d/dy
    llvm::Value *amplitude = c.num(layer.amplitude);
    llvm::Value *elevation = b.CreateFMul(amplitude, sample.x);
    V3 gradQ = c.scale(V3{sample.y, sample.z, c.num(0)}, amplitude);
    V3 g = surfaceGradientToObject(c, gradQ, layer.transform, c.hitDu(), c.hitDv());
    llvm::Value *counts = b.CreateAnd(b.CreateICmpNE(inside, llvm::ConstantInt::get(i32, 0)), c.isFinite(elevation));
    c.store3(c.select(counts, c.add(before, g), before), sum);
  } else {
    V3 q = c.texturePoint(layer.transform, surface);
    llvm::Value *v = nullptr;
    V3 gq{};
    if (!c.mapInput(layer.function, layer.noise, q, users, v, &gq)) return false;
    llvm::Value *slope = nullptr;
    c.heightMap(layer.map, v, &slope);
    V3 gradQ = c.scale(gq, slope);
    // Gradients are covectors: q = backward(p) gives grad_p = backward^T grad_q.
    V3 g = surface ? surfaceGradientToObject(c, gradQ, layer.transform, c.hitDu(), c.hitDv())
                   : c.transposedVector(layer.transform->backward, gradQ);
    c.store3(c.select(c.finite3(g), c.add(before, g), before), sum);
  }
  if (next) {
    b.CreateBr(next);
    b.SetInsertPoint(next);
  }
  return true;
}

} // namespace

llvm::Function *emitBumpsStack(ModuleState &state, const std::vector<BumpsLayer> &layers,
                               const Transform &worldFromObject, const std::string &name,
                               const UserResolver &users) {
  llvm::LLVMContext &ctx = state.context();
  llvm::Type *ptr = llvm::PointerType::get(ctx, 0);
  auto *type = llvm::FunctionType::get(llvm::Type::getVoidTy(ctx), {ptr, ptr}, false);
  auto *fn = llvm::Function::Create(type, llvm::GlobalValue::InternalLinkage, name, state.module());
  fn->addFnAttr(llvm::Attribute::NoUnwind);
  ShaderCode c(state, fn, fn->getArg(0));
  llvm::IRBuilder<> &b = c.b;
  llvm::Value *zero = c.num(0);

  // The object-space gradient of the summed elevations.
  llvm::Value *sum = c.entryAlloca(llvm::ArrayType::get(c.f64(), 3));
  c.store3({zero, zero, zero}, sum);
  for (const BumpsLayer &layer : layers)
    if (!emitLayer(c, layer, sum, users)) {
      fn->eraseFromParent();
      return nullptr;
    }

  // perturbObjectNormal: in object space, where the elevation is measured.
  V3 n = c.hitNormal();
  V3 g = c.load3(sum);
  llvm::Value *isZero =
      b.CreateAnd(b.CreateAnd(b.CreateFCmpOEQ(g.x, zero), b.CreateFCmpOEQ(g.y, zero)), b.CreateFCmpOEQ(g.z, zero));
  llvm::Value *flat = b.CreateOr(b.CreateNot(c.finite3(g)), isZero);
  V3 nObject = c.normalize(c.transposedVector(worldFromObject.forward, n));
  V3 bumped = c.normalize(c.transposedVector(worldFromObject.backward, perturb(c, nObject, g)));
  llvm::Value *usable = b.CreateAnd(c.finite3(bumped), b.CreateFCmpOGT(c.dot(bumped, bumped), zero));
  V3 out = c.select(b.CreateAnd(b.CreateNot(flat), usable), bumped, n);
  c.store3(out, fn->getArg(1));
  b.CreateRetVoid();
  return fn;
}

} // namespace imagin::codegen
