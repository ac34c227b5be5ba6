// A relocatable ELF object holding one read-only byte array under a global
// symbol: how a render executable carries its serialised scene. Written
// directly, not through LLVM: a scene of 10^6 objects is hundreds of MB, which
// as an IR constant would be copied into the module, its bitcode, the module
// cache's hash and entry, and the object (28 s and 4.7 GB for 10^6 spheres).
#pragma once

#include <cstdint>
#include <functional>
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

// Takes the data's bytes in order, a piece at a time; false: a write failed.
using DataSink = std::function<bool(std::string_view)>;
// Hands the data to the sink it is given; false: it could not be made, or the
// sink refused a piece.
using DataSource = std::function<bool(const DataSink &)>;

// The same object, its data streamed from `produce` to the file as it comes
// (a scene of 10^6 objects is 200 MB that need not be held whole); `size`
// gets the data's size. On failure nothing is left at `path`, and `error`
// says why (what `produce` put there, else that the file could not be written).
bool writeDataObject(const std::string &path, std::string_view symbol, unsigned machine, const DataSource &produce,
                     uint64_t &size, std::string &error);

} // namespace imagin::codegen
