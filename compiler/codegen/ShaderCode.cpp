// Building blocks of generated per-hit code (ShaderCode.h). Each piece names
// the runtime function whose operations it repeats, in the same order.
#include "compiler/codegen/ShaderCode.h"

#include "runtime/noise/Noise.h"
#include "runtime/noise/TextureEval.h"

#include <llvm/IR/Function.h>
#include <llvm/IR/Intrinsics.h>

#include <cmath>
#include <limits>

namespace imagin::codegen {

bool mapIsCompilable(const std::vector<double> &positions) {
  // Each item is a block of code: a map built by a loop with thousands of
  // items would cost the JIT more than it saves.
  if (positions.size() > kMaxCompiledMapItems) return false;
  for (double p : positions)
    if (std::isnan(p)) return false;
  return true;
}

ShaderCode::ShaderCode(ModuleState &state, llvm::Function *fn, llvm::Value *hit)
    : b(state.context()), s_(state), fn_(fn), hit_(hit) {
  llvm::LLVMContext &ctx = state.context();
  f64_ = llvm::Type::getDoubleTy(ctx);
  i32_ = llvm::Type::getInt32Ty(ctx);
  ptr_ = llvm::PointerType::get(ctx, 0);
  // struct ImgHit { double world[3], object[3], surface[2], normal[3]; uint32_t part, object_id;
  //                 double du[3], dv[3]; uint32_t has_tangents; }
  llvm::Type *v3 = llvm::ArrayType::get(f64_, 3);
  hitType_ = llvm::StructType::get(ctx, {v3, v3, llvm::ArrayType::get(f64_, 2), v3, i32_, i32_, v3, v3, i32_});
  b.SetInsertPoint(llvm::BasicBlock::Create(ctx, "entry", fn));
}

llvm::Constant *ShaderCode::num(double v) { return llvm::ConstantFP::get(f64_, v); }

llvm::BasicBlock *ShaderCode::block(const char *name) {
  return llvm::BasicBlock::Create(s_.context(), name, fn_);
}

llvm::CallInst *ShaderCode::call(AbiFn fn, std::initializer_list<llvm::Value *> args) {
  return b.CreateCall(s_.abi().get(fn), args);
}

// ---------------------------------------------------------------- the hit

namespace {
constexpr unsigned kObject = 1, kSurface = 2, kNormal = 3, kPart = 4, kDu = 6, kDv = 7, kHasTangents = 8;
}

V3 ShaderCode::hitObject() {
  llvm::Value *base = b.CreateStructGEP(hitType_, hit_, kObject);
  return {b.CreateLoad(f64_, base), b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, base, 1)),
          b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, base, 2))};
}

llvm::Value *ShaderCode::entryAlloca(llvm::Type *type) {
  // In the entry block, so that mem2reg / SROA see it.
  llvm::IRBuilder<> e(&fn_->getEntryBlock(), fn_->getEntryBlock().begin());
  return e.CreateAlloca(type);
}

V3 ShaderCode::load3(llvm::Value *array) {
  return {b.CreateLoad(f64_, array), b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, array, 1)),
          b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, array, 2))};
}

void ShaderCode::store3(V3 v, llvm::Value *array) {
  b.CreateStore(v.x, array);
  b.CreateStore(v.y, b.CreateConstInBoundsGEP1_64(f64_, array, 1));
  b.CreateStore(v.z, b.CreateConstInBoundsGEP1_64(f64_, array, 2));
}

V3 ShaderCode::hitSurface() {
  llvm::Value *base = b.CreateStructGEP(hitType_, hit_, kSurface);
  return {b.CreateLoad(f64_, base), b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, base, 1)), num(0)};
}

V3 ShaderCode::hitNormal() { return load3(b.CreateStructGEP(hitType_, hit_, kNormal)); }

llvm::Value *ShaderCode::hitPart() { return b.CreateLoad(i32_, b.CreateStructGEP(hitType_, hit_, kPart)); }

V3 ShaderCode::hitDu() { return load3(b.CreateStructGEP(hitType_, hit_, kDu)); }
V3 ShaderCode::hitDv() { return load3(b.CreateStructGEP(hitType_, hit_, kDv)); }

llvm::Value *ShaderCode::hitHasTangents() {
  return b.CreateICmpNE(b.CreateLoad(i32_, b.CreateStructGEP(hitType_, hit_, kHasTangents)),
                        llvm::ConstantInt::get(i32_, 0));
}

// runtime/texture/TextureEval.cpp applies().
llvm::Value *ShaderCode::applies(Side side) {
  switch (side) {
  case Side::Both: return b.getTrue();
  case Side::SideOnly: return b.CreateICmpEQ(hitPart(), llvm::ConstantInt::get(i32_, 0));
  case Side::CapsOnly: return b.CreateICmpEQ(hitPart(), llvm::ConstantInt::get(i32_, 1));
  }
  return b.getTrue();
}

// ---------------------------------------------------------------- vectors

V3 ShaderCode::add(V3 a, V3 c) { return {b.CreateFAdd(a.x, c.x), b.CreateFAdd(a.y, c.y), b.CreateFAdd(a.z, c.z)}; }
V3 ShaderCode::sub(V3 a, V3 c) { return {b.CreateFSub(a.x, c.x), b.CreateFSub(a.y, c.y), b.CreateFSub(a.z, c.z)}; }
V3 ShaderCode::mul(V3 a, V3 c) { return {b.CreateFMul(a.x, c.x), b.CreateFMul(a.y, c.y), b.CreateFMul(a.z, c.z)}; }
V3 ShaderCode::scale(V3 a, llvm::Value *s) { return {b.CreateFMul(a.x, s), b.CreateFMul(a.y, s), b.CreateFMul(a.z, s)}; }
V3 ShaderCode::select(llvm::Value *cond, V3 a, V3 c) {
  return {b.CreateSelect(cond, a.x, c.x), b.CreateSelect(cond, a.y, c.y), b.CreateSelect(cond, a.z, c.z)};
}

llvm::Value *ShaderCode::dot(V3 a, V3 c) {
  return b.CreateFAdd(b.CreateFAdd(b.CreateFMul(a.x, c.x), b.CreateFMul(a.y, c.y)), b.CreateFMul(a.z, c.z));
}

V3 ShaderCode::normalize(V3 v) {
  llvm::Value *l = unary(llvm::Intrinsic::sqrt, dot(v, v));
  V3 divided{b.CreateFDiv(v.x, l), b.CreateFDiv(v.y, l), b.CreateFDiv(v.z, l)};
  return select(b.CreateFCmpOGT(l, num(0)), divided, v);
}

llvm::Value *ShaderCode::isFinite(llvm::Value *v) {
  return b.CreateFCmpOLT(unary(llvm::Intrinsic::fabs, v), num(std::numeric_limits<double>::infinity()));
}

llvm::Value *ShaderCode::finite3(V3 v) { return b.CreateAnd(b.CreateAnd(isFinite(v.x), isFinite(v.y)), isFinite(v.z)); }

// Affine::point, ::vector, ::transposedVector.
V3 ShaderCode::point(const Affine &a, V3 p) {
  V3 l = vector(a, p);
  return {b.CreateFAdd(l.x, num(a.m[0][3])), b.CreateFAdd(l.y, num(a.m[1][3])), b.CreateFAdd(l.z, num(a.m[2][3]))};
}

V3 ShaderCode::vector(const Affine &a, V3 v) {
  auto row = [&](int r) {
    return b.CreateFAdd(b.CreateFAdd(b.CreateFMul(num(a.m[r][0]), v.x), b.CreateFMul(num(a.m[r][1]), v.y)),
                        b.CreateFMul(num(a.m[r][2]), v.z));
  };
  return {row(0), row(1), row(2)};
}

V3 ShaderCode::transposedVector(const Affine &a, V3 v) {
  auto column = [&](int c) {
    return b.CreateFAdd(b.CreateFAdd(b.CreateFMul(num(a.m[0][c]), v.x), b.CreateFMul(num(a.m[1][c]), v.y)),
                        b.CreateFMul(num(a.m[2][c]), v.z));
  };
  return {column(0), column(1), column(2)};
}

V3 ShaderCode::texturePoint(const Transform &layer, bool surface) {
  V3 q = point(layer.backward, surface ? hitSurface() : hitObject());
  if (surface) q.z = num(0);
  return q;
}

// ---------------------------------------------------------------- F(q)

bool ShaderCode::functionValue(const TextureFunction &f, V3 q, const UserResolver &users, llvm::Value *&value,
                               V3 *gradient) {
  llvm::Value *zero = num(0);
  if (f.kind == TextureFunction::Kind::User) {
    // runtime/noise callUser: the native function, a non-finite result as 0.
    UserCallee callee;
    if (!users(f, callee) || !callee.value || (gradient && !callee.gradient)) return false;
    llvm::Value *v = b.CreateCall(callee.value, {q.x, q.y, q.z, callee.captures});
    value = b.CreateSelect(isFinite(v), v, zero);
    if (gradient) {
      // The analytic gradient (ForwardDiff.h), a non-finite one as 0.
      llvm::Value *out = entryAlloca(llvm::ArrayType::get(f64_, 3));
      b.CreateCall(callee.gradient, {q.x, q.y, q.z, callee.captures, out});
      V3 g = load3(out);
      *gradient = select(finite3(g), g, V3{zero, zero, zero});
    }
    return true;
  }
  // img_texture_predefined.
  V3 g{zero, zero, zero};
  llvm::Value *v = zero;
  auto distance = [&](llvm::Value *cx, llvm::Value *cy, llvm::Value *cz) {
    V3 c{cx, cy, cz};
    llvm::Value *d = unary(llvm::Intrinsic::sqrt, dot(c, c));
    V3 dg{b.CreateFDiv(cx, d), b.CreateFDiv(cy, d), b.CreateFDiv(cz, d)};
    g = select(b.CreateFCmpOGT(d, zero), dg, V3{zero, zero, zero});
    return d;
  };
  auto offset = [&](llvm::Value *c) { return b.CreateFSub(c, unary(llvm::Intrinsic::round, c)); };
  switch (f.kind) {
  case TextureFunction::Kind::Identity:
    v = q.x;
    g = {num(1), zero, zero};
    break;
  case TextureFunction::Kind::Null: break;
  case TextureFunction::Kind::DistanceXAxis: v = distance(zero, q.y, q.z); break;
  case TextureFunction::Kind::DistanceYAxis: v = distance(q.x, zero, q.z); break;
  case TextureFunction::Kind::DistanceZAxis: v = distance(q.x, q.y, zero); break;
  case TextureFunction::Kind::DistanceOrigin: v = distance(q.x, q.y, q.z); break;
  case TextureFunction::Kind::DistanceNearInt: v = distance(offset(q.x), offset(q.y), offset(q.z)); break;
  case TextureFunction::Kind::User: break;
  }
  llvm::Value *finite = isFinite(v);
  value = b.CreateSelect(finite, v, zero);
  if (gradient) {
    auto clean = [&](llvm::Value *c) { return b.CreateSelect(b.CreateAnd(finite, isFinite(c)), c, zero); };
    *gradient = {clean(g.x), clean(g.y), clean(g.z)};
  }
  return true;
}

// img_noise / img_noise_value_gradient (runtime/noise/Noise.cpp evaluate())
// with the parameters folded: the checks on them, the octave count, the
// frequencies and weights of the octaves and their sum W are worked out here
// (in the same IEEE operations, so to the same bits); the octaves come from
// one call of img_noise_octaves, the lattice hashing that stays C code.
llvm::Value *ShaderCode::noise(const Noise &params, V3 q, V3 *gradient) {
  ImgNoiseParams p = toNoiseParams(params);
  llvm::Value *zero = num(0);
  if (gradient) *gradient = {zero, zero, zero};
  double A = p.amplitude, P = p.periodicity;
  if (!(A > 0) || !(P > 0) || !std::isfinite(A) || !std::isfinite(P)) return zero;
  double f0 = 1 / P;
  if (!std::isfinite(f0)) return zero;
  int octaves = p.octaves < 1 ? 1 : p.octaves > 20 ? 20 : p.octaves;
  int32_t interpolation = p.interpolation == IMG_NOISE_COSINE ? IMG_NOISE_COSINE : IMG_NOISE_LINEAR;
  int32_t blur = p.blur ? 1 : 0;

  // All octaves in one call (four side by side on an AVX2 CPU), into e[k]
  // and, for the gradient, g[3k …]; then the weighted sum in octave order.
  llvm::Value *values = entryAlloca(llvm::ArrayType::get(f64_, uint64_t(octaves)));
  llvm::Value *grads = gradient ? entryAlloca(llvm::ArrayType::get(f64_, 3 * uint64_t(octaves))) : nullptr;
  llvm::CallInst *all = call(AbiFn::img_noise_octaves,
                             {q.x, q.y, q.z, num(f0), llvm::ConstantInt::get(i32_, static_cast<uint32_t>(octaves)),
                              llvm::ConstantInt::get(i32_, static_cast<uint32_t>(interpolation)),
                              llvm::ConstantInt::get(i32_, static_cast<uint32_t>(blur)), values,
                              grads ? grads : llvm::ConstantPointerNull::get(ptr_)});
  all->addFnAttr(llvm::Attribute::NoUnwind);
  all->addFnAttr(llvm::Attribute::WillReturn);
  // It writes only its two arrays (and reads the CPU check, memory the module
  // cannot see).
  all->setMemoryEffects(llvm::MemoryEffects::argMemOnly() | llvm::MemoryEffects::inaccessibleMemOnly());
  llvm::Value *S = zero;
  V3 G{zero, zero, zero};
  double W = 0, w = 1;
  for (int k = 0; k < octaves; ++k) {
    llvm::Value *e = b.CreateLoad(f64_, b.CreateConstInBoundsGEP1_64(f64_, values, uint64_t(k)));
    S = b.CreateFAdd(S, b.CreateFMul(num(w), e));
    W = W + w;
    if (grads) G = add(G, load3(b.CreateConstInBoundsGEP1_64(f64_, grads, 3 * uint64_t(k))));
    w = w * 0.5;
  }
  llvm::Value *n = b.CreateFDiv(S, num(W));
  n = b.CreateSelect(b.CreateFCmpOGT(n, num(1)), num(1), n);
  n = b.CreateSelect(b.CreateFCmpOLT(n, num(-1)), num(-1), n);
  n = b.CreateSelect(b.CreateFCmpUNO(n, n), zero, n);
  bool positive = p.range == IMG_NOISE_RANGE_POSITIVE;
  llvm::Value *value = positive ? b.CreateFMul(num(A), b.CreateFMul(b.CreateFAdd(n, num(1)), num(0.5)))
                                : b.CreateFMul(num(A), n);
  // A non-finite point gives 0 (and gradient 0) before anything else.
  llvm::Value *finitePoint = finite3(q);
  if (gradient) {
    double c = (A / W) * f0;
    if (positive) c = c * 0.5;
    auto component = [&](llvm::Value *g) {
      llvm::Value *gi = b.CreateFMul(num(c), g);
      return b.CreateSelect(b.CreateAnd(finitePoint, isFinite(gi)), gi, zero);
    };
    *gradient = {component(G.x), component(G.y), component(G.z)};
  }
  return b.CreateSelect(finitePoint, value, zero);
}

bool ShaderCode::mapInput(const TextureFunction &f, const std::optional<Noise> &noise, V3 q,
                          const UserResolver &users, llvm::Value *&value, V3 *gradient) {
  if (!functionValue(f, q, users, value, gradient)) return false;
  if (!noise) return true;
  V3 g{};
  value = b.CreateFAdd(value, this->noise(*noise, q, gradient ? &g : nullptr));
  if (gradient) *gradient = add(*gradient, g);
  return true;
}

// ---------------------------------------------------------------- maps (MapEval.cpp)

// buildStencil at a known segment: j is the first item after v.
void ShaderCode::stencilLeaf(const std::vector<double> &p, Interpolation interpolation, llvm::Value *v, uint32_t j,
                             std::vector<Entry> &entries) {
  auto addWeight = [&](uint32_t index, llvm::Value *w, llvm::Value *dw) {
    for (Entry &e : entries)
      if (e.index == index) {
        e.w = b.CreateFAdd(e.w, w);
        e.dw = b.CreateFAdd(e.dw, dw);
        return;
      }
    entries.push_back({index, w, dw});
  };
  uint32_t n = static_cast<uint32_t>(p.size());
  if (j == 0) return addWeight(0, num(1), num(0));
  if (j == n) return addWeight(n - 1, num(1), num(0));
  uint32_t i = j - 1;
  double pi = p[i], pj = p[j];
  llvm::Value *h = b.CreateFSub(num(pj), num(pi));
  llvm::Value *t = b.CreateFDiv(b.CreateFSub(v, num(pi)), h);
  t = b.CreateSelect(b.CreateFCmpOGE(t, num(0)), t, num(0));
  t = b.CreateSelect(b.CreateFCmpOGT(t, num(1)), num(1), t);

  if (interpolation == Interpolation::Cubic) {
    uint32_t prev = (i > 0 && p[i - 1] < pi) ? i - 1 : i;
    uint32_t next = (j + 1 < n && p[j + 1] > pj) ? j + 1 : j;
    llvm::Value *alpha = b.CreateFDiv(num(1), b.CreateFSub(num(pj), num(p[prev])));
    llvm::Value *beta = b.CreateFDiv(num(1), b.CreateFSub(num(p[next]), num(pi)));
    llvm::Value *t2 = b.CreateFMul(t, t), *t3 = b.CreateFMul(t2, t);
    auto m = [&](double c, llvm::Value *x) { return b.CreateFMul(num(c), x); };
    llvm::Value *h00 = b.CreateFAdd(b.CreateFSub(m(2, t3), m(3, t2)), num(1));
    llvm::Value *h10 = b.CreateFAdd(b.CreateFSub(t3, m(2, t2)), t);
    llvm::Value *h01 = b.CreateFAdd(m(-2, t3), m(3, t2));
    llvm::Value *h11 = b.CreateFSub(t3, t2);
    llvm::Value *d00 = b.CreateFSub(m(6, t2), m(6, t));
    llvm::Value *d10 = b.CreateFAdd(b.CreateFSub(m(3, t2), m(4, t)), num(1));
    llvm::Value *d01 = b.CreateFAdd(m(-6, t2), m(6, t));
    llvm::Value *d11 = b.CreateFSub(m(3, t2), m(2, t));
    llvm::Value *a = b.CreateFMul(h, alpha), *bb = b.CreateFMul(h, beta);
    auto over = [&](llvm::Value *x) { return b.CreateFDiv(x, h); };
    addWeight(prev, b.CreateFMul(b.CreateFNeg(h10), a), over(b.CreateFMul(b.CreateFNeg(d10), a)));
    addWeight(i, h00, over(d00));
    addWeight(i, b.CreateFMul(b.CreateFNeg(h11), bb), over(b.CreateFMul(b.CreateFNeg(d11), bb)));
    addWeight(j, h01, over(d01));
    addWeight(j, b.CreateFMul(h10, a), over(b.CreateFMul(d10, a)));
    addWeight(next, b.CreateFMul(h11, bb), over(b.CreateFMul(d11, bb)));
    return;
  }
  llvm::Value *w, *dw;
  if (interpolation == Interpolation::Cosine) {
    llvm::CallInst *cw = call(AbiFn::img_cosine_weight, {t});
    llvm::CallInst *cd = call(AbiFn::img_cosine_weight_derivative, {t});
    for (llvm::CallInst *c : {cw, cd}) {
      c->setDoesNotAccessMemory();   // a polynomial: lets LLVM drop an unused derivative
      c->addFnAttr(llvm::Attribute::WillReturn);
      c->addFnAttr(llvm::Attribute::NoUnwind);
    }
    w = cw;
    dw = b.CreateFDiv(cd, h);
  } else {
    w = t;
    dw = b.CreateFDiv(num(1), h);
  }
  addWeight(i, b.CreateFSub(num(1), w), b.CreateFNeg(dw));
  addWeight(j, w, dw);
}

std::vector<llvm::Value *> ShaderCode::mapStencil(const std::vector<double> &p, Interpolation interpolation,
                                                  llvm::Value *v, size_t outputs, const Apply &apply) {
  uint32_t n = static_cast<uint32_t>(p.size());
  if (n == 0) return std::vector<llvm::Value *>(outputs, num(0));   // an empty map: 0 (black)
  // wrapInput.
  llvm::Value *zero = num(0);
  v = b.CreateSelect(isFinite(v), v, zero);
  llvm::Value *outside = b.CreateOr(b.CreateFCmpOLT(v, zero), b.CreateFCmpOGT(v, num(1)));
  v = b.CreateSelect(outside, b.CreateFSub(v, unary(llvm::Intrinsic::floor, v)), v);

  // The upper-bound search over the constant positions, unrolled into a tree
  // of comparisons; each leaf is one segment's code.
  llvm::BasicBlock *join = block("map.join");
  std::vector<std::pair<std::vector<llvm::Value *>, llvm::BasicBlock *>> results;
  std::function<void(uint32_t, uint32_t)> search = [&](uint32_t lo, uint32_t hi) {
    if (lo == hi) {
      std::vector<Entry> entries;
      stencilLeaf(p, interpolation, v, lo, entries);
      results.push_back({apply(entries), b.GetInsertBlock()});
      b.CreateBr(join);
      return;
    }
    uint32_t mid = lo + (hi - lo) / 2;
    llvm::BasicBlock *left = block("map.below"), *right = block("map.above");
    b.CreateCondBr(b.CreateFCmpOGT(num(p[mid]), v), left, right);
    b.SetInsertPoint(left);
    search(lo, mid);
    b.SetInsertPoint(right);
    search(mid + 1, hi);
  };
  search(0, n);
  b.SetInsertPoint(join);
  std::vector<llvm::Value *> out;
  for (size_t k = 0; k < outputs; ++k) {
    llvm::PHINode *phi = b.CreatePHI(f64_, static_cast<unsigned>(results.size()));
    for (auto &[values, from] : results) phi->addIncoming(values[k], from);
    out.push_back(phi);
  }
  return out;
}

namespace {
// MapEval apply(): sum of weight * value in stencil order.
template <class Weight, class Value>
llvm::Value *applyStencil(llvm::IRBuilder<> &b, const std::vector<Weight> &entries, bool derivative, Value value) {
  llvm::Value *acc = nullptr;
  for (const auto &e : entries) {
    llvm::Value *term = b.CreateFMul(derivative ? e.dw : e.w, value(e.index));
    acc = acc ? b.CreateFAdd(acc, term) : term;
  }
  return acc;
}
} // namespace

V3 ShaderCode::colorMap(const ColorMap &map, llvm::Value *v) {
  std::vector<double> positions;
  for (const ColorMap::Item &item : map.items) positions.push_back(item.position);
  std::vector<llvm::Value *> rgb = mapStencil(positions, map.interpolation, v, 3, [&](const std::vector<Entry> &e) {
    std::vector<llvm::Value *> out;
    for (int c = 0; c < 3; ++c)
      out.push_back(applyStencil(b, e, false, [&](uint32_t m) { return num(map.items[m].color[c]); }));
    return out;
  });
  return {rgb[0], rgb[1], rgb[2]};
}

llvm::Value *ShaderCode::heightMap(const HeightMap &map, llvm::Value *v, llvm::Value **slope) {
  std::vector<double> positions;
  for (const HeightMap::Item &item : map.items) positions.push_back(item.position);
  std::vector<llvm::Value *> r = mapStencil(positions, map.interpolation, v, 2, [&](const std::vector<Entry> &e) {
    auto height = [&](uint32_t m) { return num(map.items[m].height); };
    return std::vector<llvm::Value *>{applyStencil(b, e, false, height), applyStencil(b, e, true, height)};
  });
  if (slope) *slope = r[1];
  return r[0];
}

} // namespace imagin::codegen
