#include "compiler/codegen/FunctionEmitter.h"

#include "compiler/codegen/ExactFmod.h"

#include "ir/OpcodeInfo.h"
#include "runtime/abi/ScriptErrors.h"

#include <llvm/IR/BasicBlock.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/MDBuilder.h>

#include <limits>

namespace imagin::codegen {
namespace {

using ir::FunctionKind;
using ir::MathFn;
using ir::Opcode;

class FunctionEmitter {
public:
  FunctionEmitter(ModuleState &state, ir::FuncId id, llvm::Function *target,
                  const FunctionEmitOptions &options)
      : s_(state), fn_(state.ir().functions[id]), F_(target), b_(state.context()),
        options_(options), checked_(fn_.kind != FunctionKind::UserFunction) {
    f64_ = llvm::Type::getDoubleTy(state.context());
    i32_ = llvm::Type::getInt32Ty(state.context());
    ptr_ = llvm::PointerType::get(state.context(), 0);
  }

  bool run(std::string &error);

private:
  // ---------------------------------------------------------------- helpers
  llvm::Constant *num(double v) { return llvm::ConstantFP::get(f64_, v); }
  llvm::Constant *u32(uint32_t v) { return llvm::ConstantInt::get(i32_, v); }
  llvm::Value *reg(ir::Reg r) { return regs_.at(r); }
  llvm::Value *boolToNum(llvm::Value *i1) { return b_.CreateUIToFP(i1, f64_); }

  llvm::CallInst *call(AbiFn fn, std::initializer_list<llvm::Value *> args) {
    llvm::CallInst *c = b_.CreateCall(s_.abi().get(fn), args);
    // Calls into libm stay calls: LLVM must not replace them by its own
    // folding or intrinsics, so the result is the evaluator's to the bit.
    if (static_cast<size_t>(fn) >= static_cast<size_t>(AbiFn::libm_sin))
      c->addFnAttr(llvm::Attribute::NoBuiltin);
    return c;
  }
  llvm::Value *unaryIntrinsic(llvm::Intrinsic::ID id, llvm::Value *x) {
    return b_.CreateUnaryIntrinsic(id, x);
  }

  // A value computed once in the prologue (allocas, the loop limit).
  template <typename Fn> llvm::Value *inPrologue(Fn make) {
    llvm::IRBuilderBase::InsertPointGuard guard(b_);
    b_.SetInsertPoint(prologue_->getTerminator());
    return make();
  }
  llvm::AllocaInst *slot(llvm::Type *type, const char *name) {
    return static_cast<llvm::AllocaInst *>(
        inPrologue([&] { return static_cast<llvm::Value *>(b_.CreateAlloca(type, nullptr, name)); }));
  }

  // The block every failed check ends in: `ret i32 1`.
  llvm::BasicBlock *failBlock() {
    if (!fail_) {
      fail_ = llvm::BasicBlock::Create(s_.context(), "fail", F_);
      llvm::IRBuilder<> fb(fail_);
      fb.CreateRet(u32(1));
    }
    return fail_;
  }
  // Branches to a cold block that reports `kind` when `bad` holds.
  void check(llvm::Value *bad, uint32_t kind, ir::LocId loc, llvm::Value *value = nullptr,
             const std::string *name = nullptr) {
    llvm::BasicBlock *err = llvm::BasicBlock::Create(s_.context(), "error", F_);
    llvm::BasicBlock *ok = llvm::BasicBlock::Create(s_.context(), "ok", F_);
    b_.CreateCondBr(bad, err, ok, unlikely());
    b_.SetInsertPoint(err);
    call(AbiFn::img_error_detail,
         {ctx_, u32(kind), value ? value : num(0), name ? s_.string(*name) : nullPtr(), u32(loc)});
    b_.CreateBr(failBlock());
    b_.SetInsertPoint(ok);
  }
  // The evaluator stops the script as soon as the builder reported an error
  // (a radius of 0, …): so does compiled code, after the same events.
  void checkBuilder() { checkStatus(call(AbiFn::img_scene_failed, {ctx_})); }
  // After a runtime call that reports its own errors: non-zero status fails.
  void checkStatus(llvm::Value *status) {
    llvm::BasicBlock *ok = llvm::BasicBlock::Create(s_.context(), "ok", F_);
    b_.CreateCondBr(b_.CreateICmpNE(status, u32(0)), failBlock(), ok, unlikely());
    b_.SetInsertPoint(ok);
  }
  llvm::MDNode *unlikely() { return llvm::MDBuilder(s_.context()).createBranchWeights(1, 1u << 20); }
  llvm::Constant *nullPtr() { return llvm::ConstantPointerNull::get(ptr_); }

  bool fail(std::string &error, const ir::Instr &in, std::string_view what) {
    error = "function '" + fn_.name + "': " + std::string(what) + " (" +
            std::string(ir::opcodeName(in.op)) + ")";
    return false;
  }

  void prologue();
  bool emitInstr(const ir::Instr &in, std::string &error);
  llvm::Value *emitMath(const ir::Instr &in);
  void emitRet(const ir::Instr &in);

  ModuleState &s_;
  const ir::Function &fn_;
  llvm::Function *F_;
  llvm::IRBuilder<> b_;
  const FunctionEmitOptions &options_;
  bool checked_;
  llvm::Type *f64_, *i32_;
  llvm::PointerType *ptr_;

  llvm::Value *ctx_ = nullptr;
  llvm::BasicBlock *prologue_ = nullptr, *fail_ = nullptr;
  std::vector<llvm::BasicBlock *> blocks_;
  std::vector<llvm::AllocaInst *> locals_;
  std::vector<llvm::Value *> regs_;
  llvm::AllocaInst *outSlot_ = nullptr;    // img_array_load / img_for_count results
  llvm::Value *loopLimit_ = nullptr;       // img_loop_limit as a double
};

bool usesContext(const ir::Function &f) { return f.kind != FunctionKind::UserFunction; }

// ---------------------------------------------------------------- prologue

void FunctionEmitter::prologue() {
  prologue_ = llvm::BasicBlock::Create(s_.context(), "prologue", F_);
  for (size_t i = 0; i < fn_.blocks.size(); ++i)
    blocks_.push_back(llvm::BasicBlock::Create(
        s_.context(), fn_.blocks[i].label.empty() ? "b" : fn_.blocks[i].label, F_));
  b_.SetInsertPoint(prologue_);
  llvm::BranchInst *toEntry = b_.CreateBr(blocks_[0]);
  b_.SetInsertPoint(toEntry);

  if (usesContext(fn_)) ctx_ = F_->getArg(0);

  // Every local starts as 0; parameters take their arguments.
  for (size_t i = 0; i < fn_.localNames.size(); ++i) {
    llvm::AllocaInst *a = b_.CreateAlloca(f64_, nullptr, fn_.localNames[i]);
    locals_.push_back(a);
    llvm::Value *init = num(0);
    if (i < fn_.numParams) {
      if (fn_.kind == FunctionKind::Template) {
        init = F_->getArg(1 + i);
      } else if (fn_.kind == FunctionKind::UserFunction) {
        if (i < 3) {
          init = F_->getArg(i);
        } else if (options_.fixedCaptures && i - 3 < options_.fixedCaptures->size()) {
          init = num((*options_.fixedCaptures)[i - 3]);
        } else {
          llvm::Value *p = b_.CreateConstInBoundsGEP1_64(f64_, F_->getArg(3), i - 3);
          init = b_.CreateLoad(f64_, p, fn_.localNames[i]);
        }
      }
    }
    b_.CreateStore(init, a);
  }

  // Each run of the script starts afresh: no global assigned, no template open.
  if (fn_.kind == FunctionKind::Script) {
    for (ir::GlobalId g : s_.scalarGlobals())
      b_.CreateStore(llvm::ConstantInt::getFalse(s_.context()), s_.globalAssigned(g));
    b_.CreateStore(u32(0), s_.templateDepth());
  }
}

// ---------------------------------------------------------------- math

llvm::Value *FunctionEmitter::emitMath(const ir::Instr &in) {
  auto fn = static_cast<MathFn>(in.imm);
  llvm::Value *x = reg(in.ops[0]);
  llvm::Value *y = in.ops.size() > 1 ? reg(in.ops[1]) : nullptr;
  // Domain checks of the script (NOTES.md "Expressions"); per-hit code has none.
  if (checked_) {
    switch (fn) {
    case MathFn::Sqrt:
      check(b_.CreateFCmpOLT(x, num(0)), IMG_ERR_SQRT_NEGATIVE, in.loc, x);
      break;
    case MathFn::Log:
    case MathFn::Log10:
      check(b_.CreateFCmpOLE(x, num(0)), IMG_ERR_LOG_NON_POSITIVE, in.loc, x);
      break;
    case MathFn::Asin:
    case MathFn::Asind:
    case MathFn::Acos:
    case MathFn::Acosd: {
      bool isAsin = fn == MathFn::Asin || fn == MathFn::Asind;
      llvm::Value *out = b_.CreateOr(b_.CreateFCmpOLT(x, num(-1)), b_.CreateFCmpOGT(x, num(1)));
      check(out, isAsin ? IMG_ERR_ASIN_DOMAIN : IMG_ERR_ACOS_DOMAIN, in.loc, x);
      break;
    }
    case MathFn::Mod:
      check(b_.CreateFCmpOEQ(y, num(0)), IMG_ERR_MODULO_BY_ZERO, in.loc);
      break;
    default:
      break;
    }
  }
  switch (fn) {
  // Correctly rounded or exact in IEEE arithmetic: an LLVM intrinsic gives
  // the same bits as the C library.
  case MathFn::Sqrt: return unaryIntrinsic(llvm::Intrinsic::sqrt, x);
  case MathFn::Abs: return unaryIntrinsic(llvm::Intrinsic::fabs, x);
  case MathFn::Floor: return unaryIntrinsic(llvm::Intrinsic::floor, x);
  case MathFn::Ceil: return unaryIntrinsic(llvm::Intrinsic::ceil, x);
  // The C library, as the evaluator calls it.
  case MathFn::Sin: return call(AbiFn::libm_sin, {x});
  case MathFn::Cos: return call(AbiFn::libm_cos, {x});
  case MathFn::Tan: return call(AbiFn::libm_tan, {x});
  case MathFn::Asin: return call(AbiFn::libm_asin, {x});
  case MathFn::Acos: return call(AbiFn::libm_acos, {x});
  case MathFn::Atan: return call(AbiFn::libm_atan, {x});
  case MathFn::Sinh: return call(AbiFn::libm_sinh, {x});
  case MathFn::Cosh: return call(AbiFn::libm_cosh, {x});
  case MathFn::Tanh: return call(AbiFn::libm_tanh, {x});
  case MathFn::Exp: return call(AbiFn::libm_exp, {x});
  case MathFn::Log: return call(AbiFn::libm_log, {x});
  case MathFn::Log10: return call(AbiFn::libm_log10, {x});
  // The script's own definitions (runtime/abi/ScriptMath.h).
  case MathFn::Sind: return call(AbiFn::img_math_sind, {x});
  case MathFn::Cosd: return call(AbiFn::img_math_cosd, {x});
  case MathFn::Tand: return call(AbiFn::img_math_tand, {x});
  case MathFn::Asind: return call(AbiFn::img_math_asind, {x});
  case MathFn::Acosd: return call(AbiFn::img_math_acosd, {x});
  case MathFn::Atand: return call(AbiFn::img_math_atand, {x});
  case MathFn::Deg2Rad: return call(AbiFn::img_math_deg2rad, {x});
  case MathFn::Rad2Deg: return call(AbiFn::img_math_rad2deg, {x});
  // C round (half away from zero) is llvm.round's definition: exact.
  case MathFn::Round: return unaryIntrinsic(llvm::Intrinsic::round, x);
  case MathFn::Atan2: return call(AbiFn::img_math_atan2, {x, y});
  case MathFn::Mod: return emitExactFmod(b_, x, y, s_.abi().get(AbiFn::img_math_mod));
  case MathFn::Pow: return call(AbiFn::img_math_pow, {x, y});
  // fmax/fmin of the C library, not llvm.maxnum: on x86 the two differ in the
  // sign of a zero result when the operands are -0 and +0.
  case MathFn::Max: return call(AbiFn::libm_fmax, {x, y});
  case MathFn::Min: return call(AbiFn::libm_fmin, {x, y});
  }
  return num(0);
}

// ---------------------------------------------------------------- instructions

void FunctionEmitter::emitRet(const ir::Instr &in) {
  if (fn_.kind != FunctionKind::UserFunction) {
    b_.CreateRet(u32(0));
    return;
  }
  // A non-finite result counts as 0: |v| < inf is false for inf and NaN.
  llvm::Value *v = in.ops.empty() ? num(0) : reg(in.ops[0]);
  llvm::Value *finite =
      b_.CreateFCmpOLT(unaryIntrinsic(llvm::Intrinsic::fabs, v),
                       num(std::numeric_limits<double>::infinity()));
  b_.CreateRet(b_.CreateSelect(finite, v, num(0)));
}

bool FunctionEmitter::emitInstr(const ir::Instr &in, std::string &error) {
  const ir::Module &m = s_.ir();
  // What per-hit code cannot do: it has no context to report to or build with.
  if (!usesContext(fn_)) {
    switch (in.op) {
    case Opcode::LoadClock: case Opcode::LoadGlobal: case Opcode::StoreGlobal:
    case Opcode::ArrayNew: case Opcode::ArrayLoad: case Opcode::ArrayStore:
    case Opcode::Rnd: case Opcode::Irnd: case Opcode::ForCount: case Opcode::LoopGuard:
    case Opcode::Print: case Opcode::PrintStr: case Opcode::SceneBegin: case Opcode::SceneEnd:
    case Opcode::SceneNum: case Opcode::SceneVec: case Opcode::SceneColor: case Opcode::SceneEnum:
    case Opcode::SceneStr: case Opcode::SceneFn: case Opcode::DeclBegin: case Opcode::DeclEnd:
    case Opcode::SceneUse: case Opcode::CallTemplate:
      return fail(error, in, "not available in a user function");
    default:
      break;
    }
  }
  llvm::Value *result = nullptr;
  switch (in.op) {
  // Values
  case Opcode::Const: result = num(in.num); break;
  case Opcode::LoadClock: result = call(AbiFn::img_clock, {ctx_}); break;
  case Opcode::LoadGlobal: {
    llvm::Value *set = b_.CreateLoad(b_.getInt1Ty(), s_.globalAssigned(in.imm));
    check(b_.CreateNot(set), IMG_ERR_UNASSIGNED, in.loc, nullptr, &m.globals.at(in.imm).name);
    result = b_.CreateLoad(f64_, s_.globalValue(in.imm), m.globals[in.imm].name);
    break;
  }
  case Opcode::StoreGlobal:
    b_.CreateStore(reg(in.ops[0]), s_.globalValue(in.imm));
    b_.CreateStore(b_.getTrue(), s_.globalAssigned(in.imm));
    break;
  case Opcode::LoadLocal: result = b_.CreateLoad(f64_, locals_.at(in.imm)); break;
  case Opcode::StoreLocal: b_.CreateStore(reg(in.ops[0]), locals_.at(in.imm)); break;
  case Opcode::ArrayNew:
    checkStatus(call(AbiFn::img_array_new, {ctx_, u32(in.imm), reg(in.ops[0]), u32(in.loc)}));
    break;
  case Opcode::ArrayLoad:
    if (!outSlot_) outSlot_ = slot(f64_, "out");
    checkStatus(call(AbiFn::img_array_load, {ctx_, u32(in.imm), reg(in.ops[0]), outSlot_, u32(in.loc)}));
    result = b_.CreateLoad(f64_, outSlot_);
    break;
  case Opcode::ArrayStore:
    checkStatus(call(AbiFn::img_array_store,
                     {ctx_, u32(in.imm), reg(in.ops[0]), reg(in.ops[1]), u32(in.loc)}));
    break;

  // Arithmetic
  case Opcode::Neg: result = b_.CreateFNeg(reg(in.ops[0])); break;
  case Opcode::Not: result = boolToNum(b_.CreateFCmpOEQ(reg(in.ops[0]), num(0))); break;
  case Opcode::Add: result = b_.CreateFAdd(reg(in.ops[0]), reg(in.ops[1])); break;
  case Opcode::Sub: result = b_.CreateFSub(reg(in.ops[0]), reg(in.ops[1])); break;
  case Opcode::Mul: result = b_.CreateFMul(reg(in.ops[0]), reg(in.ops[1])); break;
  case Opcode::Div:
    if (checked_) check(b_.CreateFCmpOEQ(reg(in.ops[1]), num(0)), IMG_ERR_DIVISION_BY_ZERO, in.loc);
    result = b_.CreateFDiv(reg(in.ops[0]), reg(in.ops[1]));
    break;
  case Opcode::Mod:
    if (checked_) check(b_.CreateFCmpOEQ(reg(in.ops[1]), num(0)), IMG_ERR_MODULO_BY_ZERO, in.loc);
    result = emitExactFmod(b_, reg(in.ops[0]), reg(in.ops[1]), s_.abi().get(AbiFn::img_math_mod));
    break;
  case Opcode::Pow: result = call(AbiFn::img_math_pow, {reg(in.ops[0]), reg(in.ops[1])}); break;
  case Opcode::Lt: result = boolToNum(b_.CreateFCmpOLT(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Gt: result = boolToNum(b_.CreateFCmpOGT(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Le: result = boolToNum(b_.CreateFCmpOLE(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Ge: result = boolToNum(b_.CreateFCmpOGE(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Eq: result = boolToNum(b_.CreateFCmpOEQ(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Ne: result = boolToNum(b_.CreateFCmpUNE(reg(in.ops[0]), reg(in.ops[1]))); break;
  case Opcode::Math: result = emitMath(in); break;
  case Opcode::Rnd: result = call(AbiFn::img_rnd, {ctx_, reg(in.ops[0])}); break;
  case Opcode::Irnd: result = call(AbiFn::img_irnd, {ctx_, reg(in.ops[0])}); break;

  // Loops: the pass count comes from the runtime, as in the evaluator.
  case Opcode::ForCount:
    if (!outSlot_) outSlot_ = slot(f64_, "out");
    checkStatus(call(AbiFn::img_for_count, {ctx_, reg(in.ops[0]), reg(in.ops[1]), reg(in.ops[2]),
                                            outSlot_, u32(in.loc)}));
    result = b_.CreateLoad(f64_, outSlot_);
    break;
  case Opcode::LoopGuard: {
    if (!loopLimit_)
      loopLimit_ = inPrologue([&] { return b_.CreateUIToFP(call(AbiFn::img_loop_limit, {ctx_}), f64_); });
    // The comparison inline (it runs every pass); the report by the runtime's
    // own rule, which checks again and writes the message.
    llvm::BasicBlock *over = llvm::BasicBlock::Create(s_.context(), "loop.over", F_);
    llvm::BasicBlock *ok = llvm::BasicBlock::Create(s_.context(), "ok", F_);
    b_.CreateCondBr(b_.CreateFCmpOGT(reg(in.ops[0]), loopLimit_), over, ok, unlikely());
    b_.SetInsertPoint(over);
    call(AbiFn::img_loop_guard, {ctx_, reg(in.ops[0]), u32(in.loc)});
    b_.CreateBr(failBlock());
    b_.SetInsertPoint(ok);
    break;
  }

  // Terminators
  case Opcode::Br: b_.CreateBr(blocks_.at(in.target)); break;
  case Opcode::CondBr:
    b_.CreateCondBr(b_.CreateFCmpUNE(reg(in.ops[0]), num(0)), blocks_.at(in.target),
                    blocks_.at(in.target2));
    break;
  case Opcode::Ret: emitRet(in); break;

  // Output
  case Opcode::Print: call(AbiFn::img_print_num, {ctx_, reg(in.ops[0])}); break;
  case Opcode::PrintStr: call(AbiFn::img_print_str, {ctx_, s_.irString(in.imm)}); break;

  // Scene construction
  case Opcode::SceneBegin:
    call(AbiFn::img_scene_begin, {ctx_, u32(static_cast<uint32_t>(in.kind)),
                                  u32(static_cast<uint32_t>(in.field)), u32(in.loc)});
    checkBuilder();
    break;
  case Opcode::SceneEnd:
    call(AbiFn::img_scene_end, {ctx_});
    checkBuilder();
    break;
  case Opcode::SceneNum:
    call(AbiFn::img_scene_num, {ctx_, u32(static_cast<uint32_t>(in.field)), reg(in.ops[0]), u32(in.loc)});
    checkBuilder();
    break;
  case Opcode::SceneVec:
  case Opcode::SceneColor:
    call(in.op == Opcode::SceneVec ? AbiFn::img_scene_vec : AbiFn::img_scene_color,
         {ctx_, u32(static_cast<uint32_t>(in.field)), reg(in.ops[0]), reg(in.ops[1]), reg(in.ops[2]),
          u32(in.loc)});
    checkBuilder();
    break;
  case Opcode::SceneEnum:
    call(AbiFn::img_scene_enum, {ctx_, u32(static_cast<uint32_t>(in.field)), u32(in.imm), u32(in.loc)});
    break;
  case Opcode::SceneStr:
    call(AbiFn::img_scene_str, {ctx_, u32(static_cast<uint32_t>(in.field)), s_.irString(in.imm), u32(in.loc)});
    break;
  case Opcode::SceneFn: {
    llvm::Value *captures = nullPtr();
    if (!in.ops.empty()) {
      llvm::AllocaInst *arr = slot(llvm::ArrayType::get(f64_, in.ops.size()), "captures");
      for (size_t i = 0; i < in.ops.size(); ++i)
        b_.CreateStore(reg(in.ops[i]), b_.CreateConstInBoundsGEP2_64(arr->getAllocatedType(), arr, 0, i));
      captures = arr;
    }
    call(AbiFn::img_scene_fn, {ctx_, u32(static_cast<uint32_t>(in.field)), u32(in.callee), captures,
                               u32(static_cast<uint32_t>(in.ops.size())), u32(in.loc)});
    checkBuilder();
    break;
  }
  case Opcode::DeclBegin:
    call(AbiFn::img_decl_begin, {ctx_, s_.irString(in.imm), u32(static_cast<uint32_t>(in.kind)), u32(in.loc)});
    break;
  case Opcode::DeclEnd:
    call(AbiFn::img_decl_end, {ctx_});
    checkBuilder();
    break;
  case Opcode::SceneUse:
    checkStatus(call(AbiFn::img_scene_use, {ctx_, s_.irString(in.imm), u32(in.loc)}));
    break;
  case Opcode::CallTemplate: {
    if (in.callee >= m.functions.size() || m.functions[in.callee].kind != FunctionKind::Template)
      return fail(error, in, "callee is not a template");
    // Nesting depth, as the evaluator counts it: entering one more than the
    // limit is an error at the instantiation.
    llvm::GlobalVariable *depthVar = s_.templateDepth();
    llvm::Value *depth = b_.CreateLoad(i32_, depthVar);
    check(b_.CreateICmpUGE(depth, u32(IMG_TEMPLATE_DEPTH_LIMIT)), IMG_ERR_TEMPLATE_DEPTH, in.loc);
    b_.CreateStore(b_.CreateAdd(depth, u32(1)), depthVar);
    std::vector<llvm::Value *> args{ctx_};
    for (ir::Reg r : in.ops) args.push_back(reg(r));
    llvm::Value *status = b_.CreateCall(s_.function(in.callee), args);
    b_.CreateStore(depth, depthVar);
    checkStatus(status);
    break;
  }
  }
  if (in.result != ir::kNoReg) {
    if (!result) return fail(error, in, "instruction defines no value");
    if (in.result >= regs_.size()) return fail(error, in, "register out of range");
    regs_[in.result] = result;
  }
  return true;
}

bool FunctionEmitter::run(std::string &error) {
  if (fn_.blocks.empty()) {
    error = "function '" + fn_.name + "' has no blocks";
    return false;
  }
  regs_.assign(fn_.numRegs, nullptr);
  prologue();
  for (size_t bi = 0; bi < fn_.blocks.size(); ++bi) {
    b_.SetInsertPoint(blocks_[bi]);
    const ir::Block &block = fn_.blocks[bi];
    for (const ir::Instr &in : block.instrs) {
      for (ir::Reg r : in.ops)
        if (r >= regs_.size() || !regs_[r]) {
          error = "function '" + fn_.name + "': register used before it is defined";
          return false;
        }
      if (!emitInstr(in, error)) return false;
      if (ir::isTerminator(in.op)) break;
    }
    // A block the lowering left open: treat as returning (verify() rejects it).
    if (!b_.GetInsertBlock()->getTerminator()) {
      error = "function '" + fn_.name + "': block '" + block.label + "' has no terminator";
      return false;
    }
  }
  return true;
}

} // namespace

bool emitFunction(ModuleState &state, ir::FuncId id, llvm::Function *target,
                  const FunctionEmitOptions &options, std::string &error) {
  FunctionEmitter emitter(state, id, target, options);
  return emitter.run(error);
}

} // namespace imagin::codegen
