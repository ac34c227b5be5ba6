// Links a generated object file with the runtime's static libraries into a
// render executable, by running the system C++ compiler driver. The runtime
// libraries come from the build tree imaginc was built in, or from the
// installed layout (PREFIX/lib/imaginc), or $IMAGINC_RUNTIME_DIR.
#pragma once

#include <string>
#include <vector>

namespace imagin::codegen {

// The runtime libraries in link order, or empty with a message.
std::vector<std::string> findRuntimeLibraries(std::string &error);

// objects: the module's object first (its directory holds the link log).
bool linkExecutable(const std::vector<std::string> &objects, const std::string &outputPath, std::string &error);

// Links `objectPath` (position-independent code) into a shared object that
// binds its undefined symbols when it is opened (the --jit scene cache).
bool linkSharedObject(const std::string &objectPath, const std::string &outputPath, std::string &error);

} // namespace imagin::codegen
