#include "compiler/driver/WatchMode.h"

#include "compiler/driver/Backend.h"
#include "compiler/driver/FileWatcher.h"
#include "compiler/driver/Pipeline.h"
#include "runtime/exe/ExposureScenes.h"
#include "runtime/exe/SceneRunner.h"
#include "runtime/image/Image.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/TileScheduler.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace imagin {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t gStopRequested = 0;

extern "C" void onStopSignal(int) { gStopRequested = 1; }

// SIGINT and SIGTERM ask the loop to stop after the current step. The
// handler is reset by its first call, so a second signal ends the process
// at once (an impatient Ctrl-C during a long refinement).
void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;   // no SA_RESTART: the wait's sleep returns early
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void sleepSeconds(double s) {
  struct timespec ts;
  ts.tv_sec = static_cast<time_t>(s);
  ts.tv_nsec = static_cast<long>((s - double(ts.tv_sec)) * 1e9);
  nanosleep(&ts, nullptr);   // a signal cuts it short
}

// `small` scaled up to width x height by repeating pixels.
Image enlarge(const Image &small, int width, int height) {
  Image big(width, height);
  for (int y = 0; y < height; ++y) {
    int sy = std::min(small.height - 1, int(int64_t(y) * small.height / height));
    for (int x = 0; x < width; ++x) {
      int sx = std::min(small.width - 1, int(int64_t(x) * small.width / width));
      big.at(x, y) = small.at(sx, sy);
    }
  }
  return big;
}

void say(const char *format, const std::string &picture, double a, double b, int w, int h) {
  char line[512];
  std::snprintf(line, sizeof line, format, picture.c_str(), w, h, a, b);
  std::cerr << "imaginc: watch: " << line << "\n" << std::flush;
}

class WatchSession {
public:
  explicit WatchSession(const DriverOptions &options) : options_(options) {
    output_ = options.run.render.output.empty() ? defaultPictureName(options.scene, 1)
                                                 : options.run.render.output;
  }

  int run() {
    std::string bad;
    if (!checkPicturePath(output_, bad)) {
      std::cerr << "imaginc: error: " << bad << "\n";
      return 1;
    }
    installStopHandlers();
    int64_t rebuilds = 0;
    int status = 0;
    bool announced = false;
    changeSeen_ = Clock::now();
    while (!gStopRequested) {
      SourceManager sources;
      Diagnostics diags(sources, std::cerr);
      watcher_ = FileWatcher();
      status = runPipeline(options_, sources, diags, [&](const CompileInput &input) {
        watchFilesOf(sources);
        return preview(input);
      });
      if (!watcher_.watching()) watchFilesOf(sources);   // stopped before the back end
      ++rebuilds;
      if (status != 0)
        std::cerr << "imaginc: watch: rebuild " << rebuilds << " failed; watching for changes\n"
                  << std::flush;
      if (!announced) {
        std::cerr << "imaginc: watch: watching " << watcher_.size()
                  << " file(s); Ctrl-C stops\n" << std::flush;
        announced = true;
      }
      if (options_.watchCount > 0 && rebuilds >= options_.watchCount) return status;
      while (!gStopRequested && !watcher_.changed()) sleepSeconds(options_.watchPollSeconds);
      changeSeen_ = Clock::now();   // latency counts the settle time too
      waitUntilSettled();
    }
    return 0;
  }

private:
  // Rebuilds only once the files have stayed unchanged for the settle time:
  // compiling a file caught between an editor's truncate and its write
  // reports an error the user never made, and costs a rebuild.
  void waitUntilSettled() {
    auto before = watcher_.statusNow();
    while (!gStopRequested) {
      sleepSeconds(options_.watchSettleSeconds);
      auto after = watcher_.statusNow();
      if (after == before) return;
      before = std::move(after);
    }
  }

  // Every file the compiler read this time, and the scene itself even when
  // it could not be read.
  void watchFilesOf(const SourceManager &sources) {
    std::vector<std::string> paths, texts;
    bool sceneRead = false;
    for (size_t f = 0; f < sources.fileCount(); ++f) {
      sceneRead = sceneRead || sources.file(FileId(f)).path == options_.scene;
      paths.push_back(sources.file(FileId(f)).path);
      texts.push_back(sources.file(FileId(f)).text);
    }
    if (!sceneRead) paths.push_back(options_.scene);   // no text: compared by status only
    watcher_.watch(paths, &texts);
  }

  int preview(const CompileInput &input) {
    std::string error;
    auto compiled = backendJitCompile(input, options_.codegen, error);
    if (!compiled) {
      std::cerr << "imaginc: error: " << error << "\n";
      return 1;
    }
    SceneRunSettings settings = sceneRunSettings(options_.run);
    settings.render.output = output_;
    settings.render.quiet = true;
    settings.render.shaders = compiled->descriptor().shaders;
    const ImgCompiledScene &descriptor = compiled->descriptor();
    auto warn = [&](uint32_t loc, const std::string &msg) {
      reportSceneMessage(descriptor, settings, loc, "warning", msg);
    };
    // What the render sees: the static scene, the scene built at the clock,
    // or a motion-blurred exposure's instants, built as a single render
    // builds them (so the last picture is that render's, pixel for pixel).
    settings.prebuilt = compiled->staticScene();
    StillScenes still(descriptor, settings, warn);
    FrameRunStats ignored;
    const std::vector<SceneInstant> &instants = still.build(ignored);
    if (instants.empty()) return 1;
    const int width = settings.render.width, height = settings.render.height;
    const int bits = settings.render.pngDepth == 16 ? 16 : 8;
    const int threads = resolveThreadCount(settings.render.threads);

    // Coarse: 1/16 of the pixels, one sample each, no adaptive sampling.
    RenderOptions coarse = settings.render;
    coarse.width = std::max(1, width / 4);
    coarse.height = std::max(1, height / 4);
    coarse.spp = 1;
    coarse.sppMax = 0;
    coarse.aaDepth = 0;
    auto start = Clock::now();
    Image picture;
    if (!renderImage(instants, coarse, picture, error, nullptr, warn) ||
        !writeImage(enlarge(picture, width, height), output_, bits, error, threads)) {
      reportSceneMessage(descriptor, settings, 0, "error", error);
      return 1;
    }
    say("%s: coarse %dx%d in %.1f ms (%.1f ms after the change)", output_, msSince(start),
        msSince(changeSeen_), coarse.width, coarse.height);
    if (gStopRequested || watcher_.changed()) return 0;   // the next rebuild supersedes it

    start = Clock::now();
    if (!renderImage(instants, settings.render, picture, error, nullptr, {}) ||
        !writeImage(picture, output_, bits, error, threads)) {
      reportSceneMessage(descriptor, settings, 0, "error", error);
      return 1;
    }
    say("%s: %dx%d in %.1f ms (%.1f ms after the change)", output_, msSince(start),
        msSince(changeSeen_), width, height);
    return 0;
  }

  const DriverOptions &options_;
  std::string output_;
  FileWatcher watcher_;
  Clock::time_point changeSeen_;
};

} // namespace

int runWatchMode(const DriverOptions &options) { return WatchSession(options).run(); }

} // namespace imagin
