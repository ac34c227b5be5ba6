// A relocatable ELF object holding one read-only byte array under a global
// symbol: how a render executable carries its serialised scene. Written
// directly, not through LLVM: a scene of 10^6 objects is hundreds of MB, which
// as an IR constant would be copied into the module, its bitcode, the module
// cache's hash and entry, and the object (28 s and 4.7 GB for 10^6 spheres).
#pragma once

#include <string>
#include <string_view>

namespace imagin::codegen {

// The ELF machine of an LLVM target triple's architecture, or 0 where this
// writer does not support it (the caller then embeds the bytes in the module).
unsigned elfMachineOf(std::string_view triple);

// Writes `path`: section .rodata.<symbol> (16-byte aligned) holding `bytes`,
// and the global object symbol `symbol` at its start, of size bytes.size().
bool writeDataObject(const std::string &path, std::string_view symbol, std::string_view bytes, unsigned machine,
                     std::string &error);

} // namespace imagin::codegen
