// imaginc: the driver. Parses the command line and runs the pipeline
// (Pipeline.h) once, or once per change of the scene in watch mode
// (WatchMode.h); merge-tiles, encode-frames and video-info are sub-commands
// of the video library (runtime/video/VideoCommands.h).
#include "compiler/driver/DriverOptions.h"
#include "compiler/driver/Pipeline.h"
#include "compiler/driver/WatchMode.h"
#include "runtime/platform/HugePages.h"
#include "runtime/video/VideoCommands.h"

#include <iostream>
#include <string>
#include <vector>

#ifndef IMAGINC_VERSION
#define IMAGINC_VERSION "0"
#endif

using namespace imagin;

int main(int argc, char **argv) {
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
  if (opt.watch) return runWatchMode(opt);

  SourceManager sources;
  Diagnostics diags(sources, std::cerr);
  return runPipeline(opt, sources, diags,
                     [&](const CompileInput &input) { return jitRenderNow(opt, input); });
}
