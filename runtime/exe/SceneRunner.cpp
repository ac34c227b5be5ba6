#include "runtime/exe/SceneRunner.h"
#include "runtime/exe/ExposureScenes.h"
#include "runtime/exe/FrameRunner.h"
#include "runtime/exe/StatsReport.h"
#include "runtime/texture/SceneBitmaps.h"

#include "runtime/abi/ScriptContext.h"

#if __has_include("runtime/scene/SceneSerialize.h")
#include "runtime/scene/SceneSerialize.h"
#define IMAGIN_HAVE_SCENE_SERIALIZE 1
#endif

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace imagin {
namespace {

std::ostream &diagStream(const SceneRunSettings &s) {
  return s.diagnostics ? *s.diagnostics : std::cerr;
}

void report(const ImgCompiledScene &compiled, const SceneRunSettings &settings, uint32_t locId,
            std::string_view severity, std::string_view message) {
  std::ostream &out = diagStream(settings);
  std::string where = describeLocation(compiled, locId);
  if (where.empty() && compiled.scene_name) where = compiled.scene_name;
  if (settings.reportedWarnings && severity == "warning" &&
      !settings.reportedWarnings->insert(where + "\n" + std::string(message)).second)
    return;
  if (!where.empty()) out << where << ": ";
  out << severity << ": " << message << "\n";
}

bool staticSceneUsable(const ImgCompiledScene &compiled, const SceneRunSettings &settings) {
  if (!compiled.static_scene) return false;
  if ((compiled.flags & IMG_SCENE_STATIC_DEPENDS_ON_SEED) && settings.seed != compiled.static_seed)
    return compiled.script == nullptr;   // nothing else to run: use it anyway
  return true;
}

bool decodeStaticScene(const ImgCompiledScene &compiled, Scene &scene, std::string &error) {
#ifdef IMAGIN_HAVE_SCENE_SERIALIZE
  std::string_view data(reinterpret_cast<const char *>(compiled.static_scene),
                        static_cast<size_t>(compiled.static_scene_size));
  // The bytes are the executable's own read-only data: their pages go back
  // as they are decoded (a third of the 10^6-sphere field's peak).
  return deserializeScene(data, scene, error, ReadBytes::DropPages);
#else
  error = "this runtime was built without scene deserialization";
  return false;
#endif
}

} // namespace

bool runCompiledScript(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                       int (*script)(ImgContext *), const std::function<void(SceneBuilder &)> &prepare,
                       Scene &scene) {
  if (!script) {
    report(compiled, settings, 0, "error", "compiled scene has no such script");
    return false;
  }
  ContextOptions options;
  options.clock = settings.clock;
  options.seed = settings.seed;
  options.loopLimit = settings.loopLimit;
  for (uint32_t i = 0; i < compiled.search_path_count; ++i)
    options.searchPath.emplace_back(compiled.search_path[i]);
  for (uint32_t i = 0; i < compiled.global_count; ++i)
    options.arrayNames.emplace_back(compiled.global_names[i]);
  bool failed = false;
  options.sink.error = [&](uint32_t loc, std::string_view msg) {
    failed = true;
    report(compiled, settings, loc, "error", msg);
  };
  options.sink.warning = [&](uint32_t loc, std::string_view msg) {
    report(compiled, settings, loc, "warning", msg);
  };
  ContextPtr ctx = createContext(options);
  if (prepare) prepare(contextBuilder(*ctx));
  int status = script(ctx.get());
  std::cout.flush();
  if (status != 0 || failed || contextFailed(*ctx)) return false;
  scene = contextBuilder(*ctx).finish();
  // Bitmaps are decoded now, so a bad file is reported at its scene line.
  if (!loadSceneBitmaps(scene, options.sink)) return false;
  return !failed;
}

namespace {

bool runScriptFunction(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                       Scene &scene) {
  return runCompiledScript(compiled, settings, compiled.script, {}, scene);
}

} // namespace

void reportSceneMessage(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                        uint32_t locId, std::string_view severity, std::string_view message) {
  report(compiled, settings, locId, severity, message);
}

bool sceneIsClockIndependent(const ImgCompiledScene &compiled, const SceneRunSettings &settings) {
  return settings.prebuilt || staticSceneUsable(compiled, settings);
}

SceneRunSettings sceneRunSettings(const RenderArgs &args) {
  SceneRunSettings s;
  s.render = args.render;
  s.clock = args.clock;
  s.seed = args.seed;
  s.loopLimit = args.loopLimit;
  s.frames = args.frames;
  s.clockFrom = args.clockFrom;
  s.clockTo = args.clockTo;
  s.frameRange = args.frameRange;
  s.fps = args.fps;
  s.codec = args.codec;
  s.tile = args.tile;
  s.stats = args.stats;
  s.shutter = args.shutter;
  s.motionSteps = args.motionSteps;
  s.reportedWarnings = std::make_shared<std::set<std::string>>();
  if (const char *full = std::getenv("IMAGINC_FULL_FRAMES")) s.replayStatic = std::string_view(full) != "1";
  return s;
}

std::string defaultPictureName(const std::string &sceneName, int64_t frames) {
  std::filesystem::path name = std::filesystem::path(sceneName).filename();
  if (frames > 1) return name.replace_extension().string() + "-%04d.png";
  return name.replace_extension(".png").string();
}

std::string describeLocation(const ImgCompiledScene &compiled, uint32_t locId) {
  if (locId == 0 || locId >= compiled.location_count) return "";
  const ImgSourceLocation &l = compiled.locations[locId];
  std::ostringstream s;
  s << (l.file < compiled.file_count ? compiled.files[l.file] : "?") << ":" << l.line << ":"
    << l.column;
  return s.str();
}

bool buildCompiledScene(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                        Scene &scene) {
  if (compiled.version != IMG_COMPILED_SCENE_VERSION) {
    report(compiled, settings, 0, "error", "compiled scene has an unknown layout version");
    return false;
  }
  if (settings.prebuilt) {
    scene = *settings.prebuilt;
    return true;
  }
  if (staticSceneUsable(compiled, settings)) {
    std::string error;
    if (!decodeStaticScene(compiled, scene, error)) {
      report(compiled, settings, 0, "error", "cannot read the embedded scene: " + error);
      return false;
    }
    ErrorSink sink;
    sink.error = [&](uint32_t loc, std::string_view msg) { report(compiled, settings, loc, "error", msg); };
    sink.warning = [&](uint32_t loc, std::string_view msg) { report(compiled, settings, loc, "warning", msg); };
    return loadSceneBitmaps(scene, sink);
  }
  if (!compiled.script) {
    report(compiled, settings, 0, "error", "compiled scene holds neither a scene nor a script");
    return false;
  }
  return runScriptFunction(compiled, settings, scene);
}

int runCompiledScene(const ImgCompiledScene &compiled, const SceneRunSettings &settings) {
  if (settings.frames > 0) return renderFrames(compiled, settings);
  if (settings.tile) return renderTile(compiled, settings);
  // IMAGINC_TIMING: the still's phases on the diagnostics stream, as
  // renderFrames prints an animation's.
  const bool timing = std::getenv("IMAGINC_TIMING") != nullptr;
  const auto start = std::chrono::steady_clock::now();
  auto warn = [&](uint32_t loc, const std::string &msg) {
    report(compiled, settings, loc, "warning", msg);
  };
  // A prebuilt scene is rendered where it is: copying 10,000 objects costs
  // tens of milliseconds, a visible part of the JIT's time to first pixel.
  // A motion-blurred one is its exposure's instants (ExposureScenes.h).
  StillScenes still(compiled, settings, warn);
  FrameRunStats exposureStats;
  const std::vector<SceneInstant> &instants = still.build(exposureStats);
  if (instants.empty()) return 1;
  const auto sceneReady = std::chrono::steady_clock::now();
  RenderOptions options = settings.render;
  options.shaders = compiled.shaders;
  std::string error;
  // The variant the module names (ImgCompiledScene::tracer): render() would
  // link every variant into the executable.
  if (!compiled.tracer) error = "the compiled scene names no tracer variant";
  RenderStats stats;
  const bool measured = timing || settings.stats;
  if (!compiled.tracer || !renderWith(*compiled.tracer, instants, options, error, measured ? &stats : nullptr, warn)) {
    report(compiled, settings, 0, "error", error);
    return 1;
  }
  // The static part of a blurred exposure, built once for its instants, is geometry.
  const double sceneSeconds = std::chrono::duration<double>(sceneReady - start).count() - exposureStats.geometry;
  stats.buildSeconds += exposureStats.geometry;
  if (settings.stats) {
    std::ostream &out = diagStream(settings);
    if (!settings.prebuilt) printStatTime(out, "scene", sceneSeconds);
    if (instants.size() > 1) printStatCount(out, "instants", uint64_t(instants.size()));
    printRenderStats(out, stats);
    printPeakMemory(out);
  }
  if (timing) {
    using Ms = std::chrono::duration<double, std::milli>;
    const double sceneMs = sceneSeconds * 1e3;
    const double renderMs = Ms(std::chrono::steady_clock::now() - sceneReady).count();
    const double geometryMs = stats.buildSeconds * 1e3, traceMs = stats.renderSeconds * 1e3;
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "imaginc: still: scene " << sceneMs << " ms"
         << (settings.prebuilt ? " (built before)" : "") << ", geometry " << geometryMs << " ms, trace " << traceMs
         << " ms, output " << std::max(0.0, renderMs - geometryMs - traceMs) << " ms\n";
    diagStream(settings) << line.str();
  }
  return 0;
}

} // namespace imagin
