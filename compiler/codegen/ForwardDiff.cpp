// Dual-number emission of user functions (ForwardDiff.h).
#include "compiler/codegen/ForwardDiff.h"

#include "compiler/codegen/ExactFmod.h"

#include "ir/OpcodeInfo.h"

#include <llvm/IR/BasicBlock.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace imagin::codegen {

llvm::FunctionType *userGradientType(llvm::LLVMContext &ctx) {
  llvm::Type *f64 = llvm::Type::getDoubleTy(ctx);
  llvm::Type *ptr = llvm::PointerType::get(ctx, 0);
  return llvm::FunctionType::get(f64, {f64, f64, f64, ptr, ptr}, false);
}

namespace {

using ir::MathFn;
using ir::Opcode;

// A value and its partial derivatives along x, y, z.
struct Dual {
  llvm::Value *v = nullptr;
  std::array<llvm::Value *, 3> d{};
};

class GradientEmitter {
public:
  GradientEmitter(ModuleState &state, ir::FuncId id, llvm::Function *target, const std::vector<double> *fixed)
      : s_(state), fn_(state.ir().functions[id]), F_(target), b_(state.context()), fixed_(fixed) {
    f64_ = llvm::Type::getDoubleTy(state.context());
  }

  bool run(std::string &error);

private:
  llvm::Constant *num(double v) { return llvm::ConstantFP::get(f64_, v); }
  Dual constant(llvm::Value *v) { return {v, {num(0), num(0), num(0)}}; }

  // The plain function's calls, made the same way (FunctionEmitter::call).
  llvm::Value *call(AbiFn fn, std::initializer_list<llvm::Value *> args) {
    llvm::CallInst *c = b_.CreateCall(s_.abi().get(fn), args);
    if (static_cast<size_t>(fn) >= static_cast<size_t>(AbiFn::libm_sin)) c->addFnAttr(llvm::Attribute::NoBuiltin);
    return c;
  }
  llvm::Value *intrinsic(llvm::Intrinsic::ID id, llvm::Value *x) { return b_.CreateUnaryIntrinsic(id, x); }

  // r = f(x) with f'(x) = k: dr = k dx.
  Dual chain(llvm::Value *r, llvm::Value *k, const Dual &x) {
    Dual out{r, {}};
    for (int i = 0; i < 3; ++i) out.d[i] = b_.CreateFMul(k, x.d[i]);
    return out;
  }
  // dr = ka dx + kb dy.
  Dual chain2(llvm::Value *r, llvm::Value *ka, const Dual &a, llvm::Value *kb, const Dual &c) {
    Dual out{r, {}};
    for (int i = 0; i < 3; ++i) out.d[i] = b_.CreateFAdd(b_.CreateFMul(ka, a.d[i]), b_.CreateFMul(kb, c.d[i]));
    return out;
  }
  Dual pick(llvm::Value *r, llvm::Value *takeFirst, const Dual &a, const Dual &c) {
    Dual out{r, {}};
    for (int i = 0; i < 3; ++i) out.d[i] = b_.CreateSelect(takeFirst, a.d[i], c.d[i]);
    return out;
  }
  Dual comparison(llvm::Value *i1) { return constant(b_.CreateUIToFP(i1, f64_)); }

  Dual math(const ir::Instr &in);
  Dual modulo(const Dual &a, const Dual &c);
  Dual power(const Dual &a, const Dual &c);
  bool instr(const ir::Instr &in, std::string &error);
  void ret(const ir::Instr &in);

  ModuleState &s_;
  const ir::Function &fn_;
  llvm::Function *F_;
  llvm::IRBuilder<> b_;
  const std::vector<double> *fixed_;
  llvm::Type *f64_;
  std::vector<llvm::BasicBlock *> blocks_;
  std::vector<std::array<llvm::AllocaInst *, 4>> locals_;   // value, d/dx, d/dy, d/dz
  std::vector<Dual> regs_;
};

Dual GradientEmitter::math(const ir::Instr &in) {
  constexpr double kDeg = std::numbers::pi / 180, kRad = 180 / std::numbers::pi;
  auto fn = static_cast<MathFn>(in.imm);
  const Dual &x = regs_[in.ops[0]];
  Dual y = in.ops.size() > 1 ? regs_[in.ops[1]] : constant(num(0));
  llvm::Value *one = num(1);
  auto sq = [&](llvm::Value *a) { return b_.CreateFMul(a, a); };
  auto inv = [&](llvm::Value *a) { return b_.CreateFDiv(one, a); };
  // 1 / sqrt(1 - x^2), the derivative of asin.
  auto asinSlope = [&] { return inv(intrinsic(llvm::Intrinsic::sqrt, b_.CreateFSub(one, sq(x.v)))); };
  switch (fn) {
  case MathFn::Sqrt: {
    llvm::Value *r = intrinsic(llvm::Intrinsic::sqrt, x.v);
    return chain(r, b_.CreateFDiv(num(0.5), r), x);
  }
  case MathFn::Abs:
    return chain(intrinsic(llvm::Intrinsic::fabs, x.v),
                 b_.CreateSelect(b_.CreateFCmpOLT(x.v, num(0)), num(-1), one), x);
  case MathFn::Floor: return constant(intrinsic(llvm::Intrinsic::floor, x.v));
  case MathFn::Ceil: return constant(intrinsic(llvm::Intrinsic::ceil, x.v));
  case MathFn::Round: return constant(intrinsic(llvm::Intrinsic::round, x.v));
  case MathFn::Sin: return chain(call(AbiFn::libm_sin, {x.v}), call(AbiFn::libm_cos, {x.v}), x);
  case MathFn::Cos: return chain(call(AbiFn::libm_cos, {x.v}), b_.CreateFNeg(call(AbiFn::libm_sin, {x.v})), x);
  case MathFn::Tan: {
    llvm::Value *r = call(AbiFn::libm_tan, {x.v});
    return chain(r, b_.CreateFAdd(one, sq(r)), x);
  }
  case MathFn::Asin: return chain(call(AbiFn::libm_asin, {x.v}), asinSlope(), x);
  case MathFn::Acos: return chain(call(AbiFn::libm_acos, {x.v}), b_.CreateFNeg(asinSlope()), x);
  case MathFn::Atan: return chain(call(AbiFn::libm_atan, {x.v}), inv(b_.CreateFAdd(one, sq(x.v))), x);
  case MathFn::Sind:
    return chain(call(AbiFn::img_math_sind, {x.v}), b_.CreateFMul(call(AbiFn::img_math_cosd, {x.v}), num(kDeg)), x);
  case MathFn::Cosd:
    return chain(call(AbiFn::img_math_cosd, {x.v}),
                 b_.CreateFNeg(b_.CreateFMul(call(AbiFn::img_math_sind, {x.v}), num(kDeg))), x);
  case MathFn::Tand: {
    llvm::Value *r = call(AbiFn::img_math_tand, {x.v});
    return chain(r, b_.CreateFMul(b_.CreateFAdd(one, sq(r)), num(kDeg)), x);
  }
  case MathFn::Asind: return chain(call(AbiFn::img_math_asind, {x.v}), b_.CreateFMul(asinSlope(), num(kRad)), x);
  case MathFn::Acosd:
    return chain(call(AbiFn::img_math_acosd, {x.v}), b_.CreateFNeg(b_.CreateFMul(asinSlope(), num(kRad))), x);
  case MathFn::Atand:
    return chain(call(AbiFn::img_math_atand, {x.v}), b_.CreateFDiv(num(kRad), b_.CreateFAdd(one, sq(x.v))), x);
  case MathFn::Sinh: return chain(call(AbiFn::libm_sinh, {x.v}), call(AbiFn::libm_cosh, {x.v}), x);
  case MathFn::Cosh: return chain(call(AbiFn::libm_cosh, {x.v}), call(AbiFn::libm_sinh, {x.v}), x);
  case MathFn::Tanh: {
    llvm::Value *r = call(AbiFn::libm_tanh, {x.v});
    return chain(r, b_.CreateFSub(one, sq(r)), x);
  }
  case MathFn::Exp: {
    llvm::Value *r = call(AbiFn::libm_exp, {x.v});
    return chain(r, r, x);
  }
  case MathFn::Log: return chain(call(AbiFn::libm_log, {x.v}), inv(x.v), x);
  case MathFn::Log10:
    return chain(call(AbiFn::libm_log10, {x.v}), inv(b_.CreateFMul(x.v, num(std::numbers::ln10))), x);
  case MathFn::Deg2Rad: return chain(call(AbiFn::img_math_deg2rad, {x.v}), num(kDeg), x);
  case MathFn::Rad2Deg: return chain(call(AbiFn::img_math_rad2deg, {x.v}), num(kRad), x);
  case MathFn::Max: {
    // fmax returns x when y is NaN and y when x is NaN.
    llvm::Value *takeX = b_.CreateOr(b_.CreateFCmpOGE(x.v, y.v), b_.CreateFCmpUNO(y.v, y.v));
    return pick(call(AbiFn::libm_fmax, {x.v, y.v}), takeX, x, y);
  }
  case MathFn::Min: {
    llvm::Value *takeX = b_.CreateOr(b_.CreateFCmpOLE(x.v, y.v), b_.CreateFCmpUNO(y.v, y.v));
    return pick(call(AbiFn::libm_fmin, {x.v, y.v}), takeX, x, y);
  }
  case MathFn::Atan2: {
    // atan2(a, b) is the angle of (a, b): d = (a db - b da) / (a^2 + b^2).
    llvm::Value *r2 = b_.CreateFAdd(sq(x.v), sq(y.v));
    return chain2(call(AbiFn::img_math_atan2, {x.v, y.v}), b_.CreateFDiv(b_.CreateFNeg(y.v), r2), x,
                  b_.CreateFDiv(x.v, r2), y);
  }
  case MathFn::Mod: return modulo(x, y);
  case MathFn::Pow: return power(x, y);
  }
  return constant(num(0));
}

// fmod(a, b) = a - trunc(a / b) b: d = da - trunc(a / b) db.
Dual GradientEmitter::modulo(const Dual &a, const Dual &c) {
  llvm::Value *k = intrinsic(llvm::Intrinsic::trunc, b_.CreateFDiv(a.v, c.v));
  llvm::Value *value = emitExactFmod(b_, a.v, c.v, s_.abi().get(AbiFn::img_math_mod));
  return chain2(value, num(1), a, b_.CreateFNeg(k), c);
}

// a^b: d = b a^(b-1) da + a^b ln(a) db (the second term only where a > 0,
// the only place a varying exponent has a derivative).
Dual GradientEmitter::power(const Dual &a, const Dual &c) {
  llvm::Value *r = call(AbiFn::img_math_pow, {a.v, c.v});
  llvm::Value *ka = b_.CreateFMul(c.v, call(AbiFn::img_math_pow, {a.v, b_.CreateFSub(c.v, num(1))}));
  llvm::Value *kb = b_.CreateSelect(b_.CreateFCmpOGT(a.v, num(0)),
                                    b_.CreateFMul(r, call(AbiFn::libm_log, {a.v})), num(0));
  return chain2(r, ka, a, kb, c);
}

bool GradientEmitter::instr(const ir::Instr &in, std::string &error) {
  auto r = [&](size_t k) -> const Dual & { return regs_[in.ops[k]]; };
  Dual result;
  bool defines = true;
  switch (in.op) {
  case Opcode::Const: result = constant(num(in.num)); break;
  case Opcode::LoadLocal: {
    const auto &slot = locals_.at(in.imm);
    result.v = b_.CreateLoad(f64_, slot[0]);
    for (int i = 0; i < 3; ++i) result.d[i] = b_.CreateLoad(f64_, slot[1 + i]);
    break;
  }
  case Opcode::StoreLocal: {
    const auto &slot = locals_.at(in.imm);
    b_.CreateStore(r(0).v, slot[0]);
    for (int i = 0; i < 3; ++i) b_.CreateStore(r(0).d[i], slot[1 + i]);
    defines = false;
    break;
  }
  case Opcode::Neg: {
    result.v = b_.CreateFNeg(r(0).v);
    for (int i = 0; i < 3; ++i) result.d[i] = b_.CreateFNeg(r(0).d[i]);
    break;
  }
  case Opcode::Not: result = comparison(b_.CreateFCmpOEQ(r(0).v, num(0))); break;
  case Opcode::Add:
  case Opcode::Sub: {
    bool add = in.op == Opcode::Add;
    result.v = add ? b_.CreateFAdd(r(0).v, r(1).v) : b_.CreateFSub(r(0).v, r(1).v);
    for (int i = 0; i < 3; ++i)
      result.d[i] = add ? b_.CreateFAdd(r(0).d[i], r(1).d[i]) : b_.CreateFSub(r(0).d[i], r(1).d[i]);
    break;
  }
  case Opcode::Mul: result = chain2(b_.CreateFMul(r(0).v, r(1).v), r(1).v, r(0), r(0).v, r(1)); break;
  case Opcode::Div: {
    // d(a/b) = (da - (a/b) db) / b.
    llvm::Value *q = b_.CreateFDiv(r(0).v, r(1).v);
    result.v = q;
    for (int i = 0; i < 3; ++i)
      result.d[i] = b_.CreateFDiv(b_.CreateFSub(r(0).d[i], b_.CreateFMul(q, r(1).d[i])), r(1).v);
    break;
  }
  case Opcode::Mod: result = modulo(r(0), r(1)); break;
  case Opcode::Pow: result = power(r(0), r(1)); break;
  case Opcode::Lt: result = comparison(b_.CreateFCmpOLT(r(0).v, r(1).v)); break;
  case Opcode::Gt: result = comparison(b_.CreateFCmpOGT(r(0).v, r(1).v)); break;
  case Opcode::Le: result = comparison(b_.CreateFCmpOLE(r(0).v, r(1).v)); break;
  case Opcode::Ge: result = comparison(b_.CreateFCmpOGE(r(0).v, r(1).v)); break;
  case Opcode::Eq: result = comparison(b_.CreateFCmpOEQ(r(0).v, r(1).v)); break;
  case Opcode::Ne: result = comparison(b_.CreateFCmpUNE(r(0).v, r(1).v)); break;
  case Opcode::Math: result = math(in); break;
  case Opcode::Br: b_.CreateBr(blocks_.at(in.target)); defines = false; break;
  case Opcode::CondBr:
    b_.CreateCondBr(b_.CreateFCmpUNE(r(0).v, num(0)), blocks_.at(in.target), blocks_.at(in.target2));
    defines = false;
    break;
  case Opcode::Ret: ret(in); defines = false; break;
  default:
    error = "function '" + fn_.name + "': " + std::string(ir::opcodeName(in.op)) +
            " is not available in a user function";
    return false;
  }
  if (defines && in.result != ir::kNoReg) {
    if (in.result >= regs_.size()) {
      error = "function '" + fn_.name + "': register out of range";
      return false;
    }
    regs_[in.result] = result;
  }
  return true;
}

void GradientEmitter::ret(const ir::Instr &in) {
  Dual v = in.ops.empty() ? constant(num(0)) : regs_[in.ops[0]];
  llvm::Value *inf = num(std::numeric_limits<double>::infinity());
  auto finite = [&](llvm::Value *a) { return b_.CreateFCmpOLT(intrinsic(llvm::Intrinsic::fabs, a), inf); };
  llvm::Value *valueFinite = finite(v.v);
  llvm::Value *out = F_->getArg(4);
  for (int i = 0; i < 3; ++i) {
    llvm::Value *ok = b_.CreateAnd(valueFinite, finite(v.d[i]));
    b_.CreateStore(b_.CreateSelect(ok, v.d[i], num(0)), b_.CreateConstInBoundsGEP1_64(f64_, out, i));
  }
  b_.CreateRet(b_.CreateSelect(valueFinite, v.v, num(0)));
}

bool GradientEmitter::run(std::string &error) {
  if (fn_.kind != ir::FunctionKind::UserFunction || fn_.blocks.empty()) {
    error = "function '" + fn_.name + "' is not a user function";
    return false;
  }
  llvm::LLVMContext &ctx = s_.context();
  llvm::BasicBlock *prologue = llvm::BasicBlock::Create(ctx, "prologue", F_);
  for (const ir::Block &block : fn_.blocks)
    blocks_.push_back(llvm::BasicBlock::Create(ctx, block.label.empty() ? "b" : block.label, F_));
  b_.SetInsertPoint(prologue);
  // Locals start at 0; x, y, z are the seeds (1 along their own axis); the
  // captured parameters are constants of the function.
  for (size_t i = 0; i < fn_.localNames.size(); ++i) {
    std::array<llvm::AllocaInst *, 4> slot;
    for (auto &a : slot) a = b_.CreateAlloca(f64_, nullptr, fn_.localNames[i]);
    locals_.push_back(slot);
    Dual init = constant(num(0));
    if (i < fn_.numParams) {
      if (i < 3) {
        init.v = F_->getArg(i);
        init.d[i] = num(1);
      } else if (fixed_ && i - 3 < fixed_->size()) {
        init.v = num((*fixed_)[i - 3]);
      } else {
        init.v = b_.CreateLoad(f64_, b_.CreateConstInBoundsGEP1_64(f64_, F_->getArg(3), i - 3));
      }
    }
    b_.CreateStore(init.v, slot[0]);
    for (int k = 0; k < 3; ++k) b_.CreateStore(init.d[k], slot[1 + k]);
  }
  b_.CreateBr(blocks_[0]);
  regs_.assign(fn_.numRegs, Dual{});
  for (size_t bi = 0; bi < fn_.blocks.size(); ++bi) {
    b_.SetInsertPoint(blocks_[bi]);
    for (const ir::Instr &in : fn_.blocks[bi].instrs) {
      for (ir::Reg r : in.ops)
        if (r >= regs_.size() || !regs_[r].v) {
          error = "function '" + fn_.name + "': register used before it is defined";
          return false;
        }
      if (!instr(in, error)) return false;
      if (ir::isTerminator(in.op)) break;
    }
    if (!b_.GetInsertBlock()->getTerminator()) {
      error = "function '" + fn_.name + "': a block has no terminator";
      return false;
    }
  }
  return true;
}

} // namespace

bool emitUserGradient(ModuleState &state, ir::FuncId id, llvm::Function *target,
                      const std::vector<double> *fixedCaptures, std::string &error) {
  if (id >= state.ir().functions.size()) {
    error = "no such function";
    return false;
  }
  GradientEmitter emitter(state, id, target, fixedCaptures);
  return emitter.run(error);
}

} // namespace imagin::codegen
