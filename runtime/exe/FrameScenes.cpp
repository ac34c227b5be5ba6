// FrameScenes (FrameScenes.h): the first frame records, later frames replay.
#include "runtime/exe/FrameScenes.h"

#include "runtime/platform/Seconds.h"
#include "runtime/texture/SceneBitmaps.h"

#include <chrono>

namespace imagin {
namespace {

bool hasFrameScript(const ImgCompiledScene &compiled) {
  return compiled.version == IMG_COMPILED_SCENE_VERSION && compiled.frame_script && compiled.script &&
         compiled.frame_site_count > 0 && compiled.frame_site_locs;
}

} // namespace

FrameScenes::FrameScenes(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                         SceneGeometry::Warn warn)
    : compiled_(compiled), settings_(settings), warn_(std::move(warn)),
      replaying_(settings.replayStatic && !settings.prebuilt && hasFrameScript(compiled)) {
  if (replaying_)
    statics_.siteLocs.assign(compiled.frame_site_locs, compiled.frame_site_locs + compiled.frame_site_count);
}

bool FrameScenes::build(double clock, Scene &scene, FrameRunStats &stats) {
  SceneRunSettings frame = settings_;
  frame.clock = clock;
  auto start = std::chrono::steady_clock::now();
  bool ok;
  if (!replaying_) ok = buildCompiledScene(compiled_, frame, scene);
  else if (!recorded_) ok = buildFirst(frame, scene, stats);
  else ok = buildLater(frame, scene, stats);
  // buildFirst takes the static geometry's build back out: it is geometry.
  stats.script += secondsSince(start);
  if (!ok) return false;
  ++stats.sceneBuilds;
  if (replaying_) describe(scene);
  return true;
}

bool FrameScenes::buildFirst(const SceneRunSettings &frame, Scene &scene, FrameRunStats &stats) {
  if (!runCompiledScript(compiled_, frame, compiled_.script,
                         [&](SceneBuilder &b) { b.recordStatic(&statics_); }, scene))
    return false;
  ErrorSink sink;
  sink.error = [&](uint32_t loc, std::string_view msg) {
    reportSceneMessage(compiled_, settings_, loc, "error", msg);
  };
  sink.warning = [&](uint32_t loc, std::string_view msg) {
    reportSceneMessage(compiled_, settings_, loc, "warning", msg);
  };
  // The static objects' bitmaps, like the frame's own, are decoded once.
  if (!loadSceneBitmaps(statics_.fixed, sink)) return false;
  auto start = std::chrono::steady_clock::now();
  fixedGeometry_.buildFixed(statics_.fixed.objects, warn_);
  double seconds = secondsSince(start);
  stats.staticGeometry += seconds;
  stats.geometry += seconds;
  stats.script -= seconds;
  ++stats.staticGeometryBuilds;
  stats.staticSites = static_cast<int64_t>(statics_.siteLocs.size());
  stats.staticObjects = static_cast<int64_t>(statics_.fixed.objects.size());
  stats.firstFrameEvents = statics_.events;
  recorded_ = true;
  return true;
}

bool FrameScenes::buildLater(const SceneRunSettings &frame, Scene &scene, FrameRunStats &stats) {
  if (!runCompiledScript(compiled_, frame, compiled_.frame_script,
                         [&](SceneBuilder &b) { b.replayStatic(&statics_); }, scene))
    return false;
  if (!statics_.allReplayed()) {
    reportSceneMessage(compiled_, settings_, 0, "error",
                       "internal error: the per-frame script replayed fewer static constructs than "
                       "the first frame built");
    return false;
  }
  stats.laterFrameEvents += statics_.events;
  stats.replays += static_cast<int64_t>(statics_.replays);
  return true;
}

void FrameScenes::describe(const Scene &scene) {
  frame_.fixed = &fixedGeometry_;
  frame_.order.clear();
  frame_.order.reserve(statics_.order.size());
  for (const StaticConstructs::Slot &slot : statics_.order) {
    FrameObjects::Item item;
    if (slot.fixed) item.fixedIndex = slot.index;
    else if (slot.index < scene.objects.size()) item.moving = &scene.objects[slot.index];
    else continue;
    frame_.order.push_back(item);
  }
}

} // namespace imagin
