// The texture shader of one texture stack: an ImgTextureFn (ShaderABI.h)
// with the stack's layers unrolled and every constant folded in - the layer
// transforms as constant matrices, checker sizes, color-map items as
// piecewise code over their positions, noise parameters as a constant block,
// user functions called (and inlined by LLVM) through their specialised
// variants, the add / sub / mul / only operators and side / caps application
// as straight-line code. It computes what runtime/texture's
// evaluateGenericTexture computes for the same layers, to the bit.
#pragma once

#include "compiler/codegen/ShaderCode.h"

#include <span>
#include <string>
#include <vector>

namespace imagin::codegen {

// True when every layer of the stack can be generated (a map with a NaN
// position cannot: it stays on the generic path).
bool textureStackIsCompilable(std::span<const TextureLayer> layers);

// Emits `void NAME(const ImgHit *hit, double rgb[3])`; null when a user
// function it needs has no native code.
llvm::Function *emitTextureStack(ModuleState &state, std::span<const TextureLayer> layers,
                                 const std::string &name, const UserResolver &users);

} // namespace imagin::codegen
