// Builds the scene of a compiled scene (ImgCompiledScene) and renders it:
// the common back half of `imaginc --jit` and of render executables.
#pragma once

#include "runtime/exe/CompiledScene.h"
#include "runtime/exe/RenderArgs.h"
#include "runtime/render/Renderer.h"
#include "runtime/scene/Scene.h"
#include "runtime/scene/SceneBuilder.h"
#include "runtime/video/FramePattern.h"
#include "runtime/video/Tiles.h"

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace imagin {

struct SceneRunSettings {
  RenderOptions render;                 // output must be set
  double clock = 0;
  uint64_t seed = 0;
  uint64_t loopLimit = 100000000;
  // The scene already evaluated in this process (the JIT of a static scene):
  // used instead of the embedded data or the script.
  const Scene *prebuilt = nullptr;
  std::ostream *diagnostics = nullptr;  // script and render errors; null: std::cerr
  bool stats = false;                   // --stats: the run's figures on diagnostics (StatsReport.h)

  // Animation (FrameRunner.h): frames > 0 renders frames of clock clockFrom
  // .. clockTo (only frameRange's when set) to render.output, a frame
  // pattern or a video; 0 renders a still at `clock`.
  int64_t frames = 0;
  double clockFrom = 0, clockTo = 1;
  std::optional<FrameRange> frameRange;
  double fps = 25;
  std::string codec;
  // A still's tile: only that tile is written, as a tile file (Tiles.h).
  std::optional<TileSpec> tile;
  // Animations of a clock-dependent scene with a per-frame script
  // (ImgCompiledScene::frame_script): after the first frame, run it and
  // replay the static constructs, whose geometry is built once. False: run
  // the full script and build everything every frame (IMAGINC_FULL_FRAMES=1
  // on the command line, for comparison).
  bool replayStatic = true;
  // Motion blur (render/Exposure.h): the exposure of each picture, in clock
  // units centred on its clock, and the instants it is seen at. A scene that
  // does not depend on clock has nothing to blur: it is built once.
  double shutter = 0;
  int motionSteps = 1;
  bool motionBlurred() const { return shutter > 0 && motionSteps > 1; }
  // The warnings reported so far (where, and the text), shared by the copies
  // of these settings: a run reports each warning once, however many scenes
  // it builds (frames, the instants of an exposure). Null: all of them.
  std::shared_ptr<std::set<std::string>> reportedWarnings;
};

// The settings a command line asks for (output: as given, maybe empty).
SceneRunSettings sceneRunSettings(const RenderArgs &args);

// The picture name used when -o is not given: the scene's file name with
// .png in the current directory, or, for an animation of more than one
// frame, numbered pictures NAME-%04d.png.
std::string defaultPictureName(const std::string &sceneName, int64_t frames);

// Obtains the scene (prebuilt, embedded data, or by running the script with
// the settings' clock and seed) and renders it with the compiled shaders.
// Returns the process exit status: 0, or 1 after printing what went wrong.
int runCompiledScene(const ImgCompiledScene &compiled, const SceneRunSettings &settings);

// Only the first half: the scene, or false after printing errors.
bool buildCompiledScene(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                        Scene &scene);

// Runs `script` (the compiled scene's script or its frame_script) with the
// settings' clock and seed into `scene`, its bitmaps loaded; `prepare` sees
// the builder before the script runs (animations attach their recording).
// False after printing errors.
bool runCompiledScript(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                       int (*script)(ImgContext *), const std::function<void(SceneBuilder &)> &prepare,
                       Scene &scene);

// True when buildCompiledScene gives the same scene whatever the clock (the
// scene is prebuilt or embedded as data): an animation builds it once.
bool sceneIsClockIndependent(const ImgCompiledScene &compiled, const SceneRunSettings &settings);

// Reports `message` as the runner reports script errors (FILE:LINE:COL when
// locId is known, else the scene's name).
void reportSceneMessage(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                        uint32_t locId, std::string_view severity, std::string_view message);

// "FILE:LINE:COL" of a location id of the compiled module ("" when unknown).
std::string describeLocation(const ImgCompiledScene &compiled, uint32_t locId);

} // namespace imagin
