// Where imaginc keeps what it compiled, and the small file helpers its two
// caches share (the module cache of the back end, codegen/ModuleCache.h, and
// the scene cache of --jit, SceneCache.h). Free of LLVM.
#pragma once

#include <string>
#include <string_view>

namespace imagin {

// IMAGINC_CACHE_DIR, else $XDG_CACHE_HOME/imaginc, else $HOME/.cache/imaginc;
// empty (no cache) when `enabled` is false, when IMAGINC_CACHE_DIR is "off",
// or when none of them is set.
std::string cacheDirectory(bool enabled);

// Size and modification time of a file, as text ("unknown" when it cannot be
// read): what identifies a build of imaginc or of its back end, since a
// rebuilt compiler may generate other code.
std::string fileIdentity(const std::string &path);

// fileIdentity of the binary or shared module that holds the code at
// `address` (found with dladdr; the running executable when it cannot be).
std::string identityOfCodeAt(const void *address);

// Writes `bytes` to `path` whole or not at all (a temporary file renamed
// into place). False on any failure, which leaves no file behind.
bool writeFileAtomically(const std::string &path, std::string_view bytes);

// Reads the whole file; false when it cannot be read.
bool readWholeFile(const std::string &path, std::string &bytes);

// Keeps the `keep` newest files of `directory` whose names end in `suffix`,
// removing the others together with their siblings that share the name
// before the suffix and end in one of `siblingSuffixes`.
void pruneCache(const std::string &directory, const std::string &suffix, size_t keep,
                std::initializer_list<const char *> siblingSuffixes = {});

} // namespace imagin
