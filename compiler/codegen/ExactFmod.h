// C fmod emitted inline: a quotient, a fused multiply-add and one correction,
// exact (so bit-identical to the C library's fmod, which is exact too) for
// every operand pair where it applies; the other pairs (huge quotients,
// infinities, NaNs, a zero divisor) call the library. Private to
// compiler/codegen (LLVM types).
#pragma once

#include <llvm/IR/IRBuilder.h>

namespace imagin::codegen {

// fmod(x, y) at the builder's insertion point, which ends up in a new block
// after the call; `libraryFmod` is img_math_mod (the evaluator's fmod).
llvm::Value *emitExactFmod(llvm::IRBuilder<> &b, llvm::Value *x, llvm::Value *y, llvm::Function *libraryFmod);

} // namespace imagin::codegen
