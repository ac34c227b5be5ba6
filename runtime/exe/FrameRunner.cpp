// renderFrames and renderTile (FrameRunner.h).
#include "runtime/exe/FrameRunner.h"

#include "runtime/exe/ExposureScenes.h"
#include "runtime/exe/FrameScenes.h"
#include "runtime/exe/StatsReport.h"
#include "runtime/image/Image.h"
#include "runtime/image/PngStrips.h"
#include "runtime/platform/Seconds.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/TileScheduler.h"
#include "runtime/video/FrameSink.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <set>
#include <utility>

namespace imagin {
namespace {

using Clock = std::chrono::steady_clock;

std::ostream &diagStream(const SceneRunSettings &s) {
  return s.diagnostics ? *s.diagnostics : std::cerr;
}

// Renders `scene` into memory with the compiled shaders. Warnings repeated by
// every frame (a degenerate object that never moves) are reported once.
class FrameTracer {
public:
  FrameTracer(const ImgCompiledScene &compiled, const SceneRunSettings &settings)
      : compiled_(compiled), settings_(settings) {}

  // `frameObjects`: the frame's static geometry and render order (FrameScenes), or null.
  bool trace(const Scene &scene, Image &image, FrameRunStats &stats,
             const FrameObjects *frameObjects = nullptr) {
    return trace(std::vector<SceneInstant>{{&scene, frameObjects}}, image, stats);
  }

  // The instants of a motion-blurred picture's exposure (ExposureScenes), or one.
  bool trace(const std::vector<SceneInstant> &instants, Image &image, FrameRunStats &stats) {
    RenderOptions options = settings_.render;
    options.shaders = compiled_.shaders;
    std::string error;
    RenderStats rs;
    auto start = Clock::now();
    if (!compiled_.tracer) error = "the compiled scene names no tracer variant";
    if (!compiled_.tracer || !renderImageWith(*compiled_.tracer, instants, options, image, error, &rs, warner())) {
      reportSceneMessage(compiled_, settings_, 0, "error", error);
      return false;
    }
    double total = secondsSince(start);
    stats.geometry += rs.buildSeconds;
    stats.trace += total - rs.buildSeconds;
    stats.rays += rs.rays;
    ++stats.renders;
    return true;
  }

  std::function<void(uint32_t, const std::string &)> warner() {
    return [this](uint32_t loc, const std::string &msg) {
      if (seenWarnings_.insert({loc, msg}).second)
        reportSceneMessage(compiled_, settings_, loc, "warning", msg);
    };
  }

private:
  const ImgCompiledScene &compiled_;
  const SceneRunSettings &settings_;
  std::set<std::pair<uint32_t, std::string>> seenWarnings_;
};

void printStats(const FrameRunStats &s, std::ostream &out) {
  out << "imaginc: frames: " << s.frames << " written, " << s.sceneBuilds << " scene build(s), "
      << s.renders << " render(s); script " << s.script * 1e3 << " ms, geometry "
      << s.geometry * 1e3 << " ms, trace " << s.trace * 1e3 << " ms, output " << s.output * 1e3
      << " ms\n";
  if (s.staticGeometryBuilds == 0) return;
  const int64_t later = s.sceneBuilds - 1;
  out << "imaginc: static part: " << s.staticSites << " construct site(s), " << s.staticObjects
      << " object(s), geometry built " << s.staticGeometryBuilds << " time(s) in "
      << s.staticGeometry * 1e3 << " ms; scene events: " << s.firstFrameEvents
      << " in the first frame, " << (later > 0 ? double(s.laterFrameEvents) / double(later) : 0.0)
      << " a frame after, with " << (later > 0 ? double(s.replays) / double(later) : 0.0)
      << " replay(s)\n";
}

// --stats (StatsReport.h): an animation's or a tile's figures, summed over its renders.
void printRunStats(const FrameRunStats &s, bool animation, std::ostream &out) {
  if (animation) {
    printStatCount(out, "frames", uint64_t(s.frames));
    printStatCount(out, "renders", uint64_t(s.renders));
  }
  printStatTime(out, "scene", s.script);
  printStatTime(out, "bvh build", s.geometry);
  printStatTime(out, "render", s.trace);
  printStatTime(out, "output", s.output);
  printRayStats(out, s.rays, s.trace);
  printPeakMemory(out);
}

} // namespace

int renderFrames(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                 FrameRunStats *statsOut) {
  FrameRunStats stats;
  const int64_t count = settings.frames;
  if (count <= 0 || count > kMaxFrames) {
    reportSceneMessage(compiled, settings, 0, "error", "the frame count must be from 1 to " +
                                                           std::to_string(kMaxFrames));
    return 1;
  }
  FrameRange range = settings.frameRange.value_or(FrameRange{0, count - 1});
  if (range.first < 0 || range.last >= count || range.first > range.last) {
    reportSceneMessage(compiled, settings, 0, "error", "the frame range lies outside the frames");
    return 1;
  }
  FrameSinkOptions sinkOptions;
  sinkOptions.video.fps = settings.fps;
  sinkOptions.video.codec = settings.codec;
  sinkOptions.pngDepth = settings.render.pngDepth;
  sinkOptions.threads = resolveThreadCount(settings.render.threads);
  std::string error;
  // Opened before the first frame is traced, so a bad name or a missing
  // encoder is reported at once, not after the first render.
  auto sink = FrameSink::open(settings.render.output, range.size(), settings.render.width,
                              settings.render.height, sinkOptions, error);
  if (!sink) {
    reportSceneMessage(compiled, settings, 0, "error", error);
    return 1;
  }

  FrameTracer tracer(compiled, settings);
  const bool once = sceneIsClockIndependent(compiled, settings);
  // A scene that never changes has no motion to blur: one instant a frame.
  const double shutter = settings.motionBlurred() && !once ? settings.shutter : 0;
  FrameScenes scenes(compiled, settings, tracer.warner());
  ExposureScenes exposure;   // the scenes of the current frame (unless prebuilt)
  const bool verbose = !settings.render.quiet;
  Image picture;          // the current frame's picture
  for (int64_t k = range.first; k <= range.last; ++k) {
    const double clock = frameClock(k, count, settings.clockFrom, settings.clockTo);
    auto frameStart = Clock::now();
    if (!once || k == range.first) {
      if (settings.prebuilt) {
        ++stats.sceneBuilds;
        if (!tracer.trace(*settings.prebuilt, picture, stats)) return 1;
      } else {
        if (!exposure.build(scenes, settings, clock, shutter, settings.motionSteps, stats)) {
          diagStream(settings) << "(while building frame " << k << ", clock " << clock << ")\n";
          return 1;
        }
        if (!tracer.trace(exposure.instants(), picture, stats)) return 1;
      }
    }
    auto start = Clock::now();
    if (!sink->add(k, picture, error)) {
      reportSceneMessage(compiled, settings, 0, "error", "frame " + std::to_string(k) + ": " + error);
      return 1;
    }
    stats.output += secondsSince(start);
    ++stats.frames;
    if (verbose) {
      char line[160];
      std::snprintf(line, sizeof line, "frame %lld (clock %g)%s: %.0f ms\n", (long long)k, clock,
                    once && k != range.first ? ", same picture" : "",
                    secondsSince(frameStart) * 1e3);
      diagStream(settings) << line << std::flush;
    }
  }
  auto start = Clock::now();
  if (!sink->finish(error)) {
    reportSceneMessage(compiled, settings, 0, "error", error);
    return 1;
  }
  stats.output += secondsSince(start);
  if (std::getenv("IMAGINC_TIMING")) printStats(stats, diagStream(settings));
  if (settings.stats) printRunStats(stats, true, diagStream(settings));
  if (statsOut) *statsOut = stats;
  return 0;
}

int renderTile(const ImgCompiledScene &compiled, const SceneRunSettings &settings) {
  std::string error;
  const TileSpec spec = *settings.tile;
  // Refuse a split with an empty tile before tracing anything.
  auto rect = tileRect(spec, settings.render.width, settings.render.height, error);
  if (!rect) {
    reportSceneMessage(compiled, settings, 0, "error", "--tile: " + error);
    return 1;
  }
  // A tile is a PNG (merge-tiles reads its placement from the file).
  const std::string &name = settings.render.output;
  if (!checkPicturePath(name, error)) {
    reportSceneMessage(compiled, settings, 0, "error", error);
    return 1;
  }
  if (!isPngPath(name)) {
    reportSceneMessage(compiled, settings, 0, "error",
                       "cannot write '" + name + "': a tile is a .png picture (merge-tiles assembles them)");
    return 1;
  }
  // Only the tile's pixels are traced (RenderOptions' crop region): they are
  // those of the single render, each pixel depending only on its position.
  SceneRunSettings tile = settings;
  tile.render.cropX = rect->x0;
  tile.render.cropY = rect->y0;
  tile.render.cropWidth = rect->width;
  tile.render.cropHeight = rect->height;
  FrameTracer tracer(compiled, tile);
  FrameRunStats stats;
  // The scene (or a blurred exposure's instants) as the whole still builds it.
  StillScenes still(compiled, settings, tracer.warner());
  const auto sceneStart = Clock::now();
  const std::vector<SceneInstant> &instants = still.build(stats);
  if (instants.empty()) return 1;
  const double sceneSeconds = settings.prebuilt ? 0.0 : secondsSince(sceneStart) - stats.geometry;
  Image pixels;
  if (!tracer.trace(instants, pixels, stats)) return 1;
  int bits = settings.render.pngDepth == 16 ? 16 : 8;
  TilePlacement placement{spec, settings.render.width, settings.render.height, rect->x0, rect->y0};
  const auto outputStart = Clock::now();
  if (!writeTilePng(pixels, placement, bits, settings.render.output, error)) {
    reportSceneMessage(compiled, settings, 0, "error", error);
    return 1;
  }
  stats.output = secondsSince(outputStart);
  stats.script = sceneSeconds;
  if (settings.stats) printRunStats(stats, false, diagStream(settings));
  return 0;
}

} // namespace imagin
