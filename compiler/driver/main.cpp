// imaginc: the driver. Parses the command line and runs the pipeline
// (Pipeline.h) once, or once per change of the scene in watch mode
// (WatchMode.h); merge-tiles, encode-frames and video-info are sub-commands
// of the video library (runtime/video/VideoCommands.h).
#include "compiler/driver/Backend.h"
#include "compiler/driver/DriverOptions.h"
#include "compiler/driver/Pipeline.h"
#include "compiler/driver/WatchMode.h"
#include "runtime/platform/HugePages.h"
#include "runtime/video/VideoCommands.h"

#include <iostream>
#include <new>
#include <string>
#include <vector>

#ifndef IMAGINC_VERSION
#define IMAGINC_VERSION "0"
#endif

using namespace imagin;

namespace {

int runDriver(int argc, char **argv) {
  preferHugePages();   // big scenes: one page fault per 2 MiB of heap, not per 4 KiB
  if (argc > 1 && isVideoCommand(argv[1]))
    return runVideoCommand(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);

  DriverOptions opt;
  std::string usageError;
  if (!parseDriverOptions(argc, argv, opt, usageError)) {
    std::cerr << "imaginc: error: " << usageError << "\n";
    return 1;
  }
  if (opt.action == Action::Help) {
    std::cout << driverUsage();
    return 0;
  }
  if (opt.action == Action::Version) {
    std::cout << "imaginc " << IMAGINC_VERSION << "\n";
    return 0;
  }
  // Executables and listings always need LLVM: open it while the scene is
  // parsed and evaluated. (--jit opens it only when the scene cache misses.)
  if (opt.watch || opt.action == Action::Compile || opt.action == Action::EmitLlvm) preloadBackend();
  if (opt.watch) return runWatchMode(opt);

  SourceManager sources;
  Diagnostics diags(sources, std::cerr);
  return runPipeline(opt, sources, diags,
                     [&](const CompileInput &input) { return jitRenderNow(opt, input); });
}

} // namespace

int main(int argc, char **argv) {
  // A scene too large for the machine (the object limit is in objects, not
  // bytes) ends with a message, not an abort; partial outputs are removed by
  // their owners as the stack unwinds.
  try {
    return runDriver(argc, argv);
  } catch (const std::bad_alloc &) {
    std::cerr << "imaginc: error: out of memory\n";
    return 1;
  }
}
