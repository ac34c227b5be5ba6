// Why the fast path is exact. Let x, y be finite, y != 0, and let n =
// trunc(x / y) computed exactly, so that fmod(x, y) = r = x - n y, an exactly
// representable value with the sign of x and |r| < |y|.
//
// 1. The quotient. q = trunc(fl(x / y)). Rounding is monotonic and the
//    integers up to 2^53 are doubles, so with |fl(x / y)| < 2^52 (the guard)
//    the true |x / y| < 2^52 + 1, and |q| is |n| or |n| + 1 (fl can round
//    x / y up across the next integer, never down below n), with q of n's sign.
// 2. The remainder. t = fma(-q, y, x) rounds x - q y once, so t is exact when
//    x - q y is a double. For q = n it is r. For |q| = |n| + 1 it is
//    r - sign(x) |y|: let Q be the smaller of the quanta (unit in the last
//    place) of x and y; x, y, r and r - sign(x)|y| are all multiples of Q.
//    If Q is y's, |r - sign(x)|y|| <= |y| is a multiple of y's quantum no
//    larger than |y|: it fits in 53 bits. If Q is x's and smaller, |x| < |y|,
//    so n = 0 and |q| = 1, which needs fl(|x| / |y|) = 1, so |y| / 2 <= |x|
//    <= |y| and |x| - |y| is exact by Sterbenz's lemma.
// 3. The correction. In the second case t is nonzero with the sign opposite
//    to x's; t + copysign(|y|, x) = r, a double, so the addition is exact.
// 4. The sign of zero. fmod gives a zero result the sign of x; the fma gives
//    +0 for x - q y = 0 when x < 0 (e.g. fmod(-6, 3)): copysign(result, x)
//    restores it, and leaves nonzero results (already of x's sign) alone.
// The guard also requires |y| < inf: for an infinite y, fl(x / y) = 0 would
// pass, but fma(-0, inf, x) is NaN while fmod(x, inf) = x. Everything else
// (x infinite, y zero, a NaN, |x / y| >= 2^52, x / y overflowing) fails the
// guard and calls the library. No fast-math flag is used: fma is one
// correctly rounded operation (LLVM keeps llvm.fma, a hardware instruction or
// the C library's correctly rounded fma).
// 5. A constant divisor y = ±2^k, -1022 <= k <= 1023 (the common `% 2`). Then
//    x / y is exact, or below 2^-1022 in magnitude (|x| < |y|): either way
//    |fl(x / y)| never rounds up across an integer, q = n, and step 3's
//    correction never fires, so it is left out: t = fma(-q, y, x) = r, and
//    step 4's copysign remains. The guard is unchanged.
#include "compiler/codegen/ExactFmod.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/MDBuilder.h>

#include <cmath>
#include <limits>

namespace imagin::codegen {

namespace {
// A constant ±2^k with -1022 <= k <= 1023: division by it is exact (step 5).
bool isExactDivisor(llvm::Value *y) {
  auto *c = llvm::dyn_cast<llvm::ConstantFP>(y);
  if (!c) return false;
  double d = c->getValueAPF().convertToDouble();
  if (!std::isfinite(d) || d == 0) return false;
  int e = 0;
  double m = std::frexp(std::fabs(d), &e);   // |d| = m 2^e, m in [1/2, 1)
  return m == 0.5 && e - 1 >= -1022 && e - 1 <= 1023;
}
} // namespace

llvm::Value *emitExactFmod(llvm::IRBuilder<> &b, llvm::Value *x, llvm::Value *y, llvm::Function *libraryFmod) {
  llvm::LLVMContext &ctx = b.getContext();
  llvm::Type *f64 = b.getDoubleTy();
  llvm::Function *fn = b.GetInsertBlock()->getParent();
  auto num = [&](double v) { return llvm::ConstantFP::get(f64, v); };

  llvm::Value *q = b.CreateFDiv(x, y, "mod.q");
  llvm::Value *fastQuotient = b.CreateFCmpOLT(b.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, q), num(0x1p52));
  llvm::Value *absY = b.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, y);
  llvm::Value *finiteY = b.CreateFCmpOLT(absY, num(std::numeric_limits<double>::infinity()));
  llvm::BasicBlock *fast = llvm::BasicBlock::Create(ctx, "mod.fast", fn);
  llvm::BasicBlock *slow = llvm::BasicBlock::Create(ctx, "mod.library", fn);
  llvm::BasicBlock *done = llvm::BasicBlock::Create(ctx, "mod.done", fn);
  b.CreateCondBr(b.CreateAnd(fastQuotient, finiteY), fast, slow,
                 llvm::MDBuilder(ctx).createBranchWeights(1u << 20, 1));

  b.SetInsertPoint(fast);
  llvm::Value *n = b.CreateUnaryIntrinsic(llvm::Intrinsic::trunc, q);
  llvm::Value *t = b.CreateIntrinsic(llvm::Intrinsic::fma, {f64}, {b.CreateFNeg(n), y, x});
  llvm::Value *r = t;
  if (!isExactDivisor(y)) {
    // t overshot when it is nonzero with the sign opposite to x's.
    llvm::Value *xNegative = b.CreateFCmpOLT(x, num(0));
    llvm::Value *overshot = b.CreateSelect(xNegative, b.CreateFCmpOGT(t, num(0)), b.CreateFCmpOLT(t, num(0)));
    llvm::Value *step = b.CreateBinaryIntrinsic(llvm::Intrinsic::copysign, absY, x);
    r = b.CreateSelect(overshot, b.CreateFAdd(t, step), t);
  }
  llvm::Value *fastResult = b.CreateBinaryIntrinsic(llvm::Intrinsic::copysign, r, x);
  b.CreateBr(done);

  b.SetInsertPoint(slow);
  llvm::CallInst *call = b.CreateCall(libraryFmod, {x, y});
  b.CreateBr(done);

  b.SetInsertPoint(done);
  llvm::PHINode *phi = b.CreatePHI(f64, 2, "mod");
  phi->addIncoming(fastResult, fast);
  phi->addIncoming(call, slow);
  return phi;
}

} // namespace imagin::codegen
