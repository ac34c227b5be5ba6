// Animations and tiles of a compiled scene: the parts of runCompiledScene
// that render more (or less) than one whole still.
//
// An animation's scene is built once when it does not depend on clock (it is
// prebuilt by the JIT or embedded as data): the frames are then identical, so
// it is also rendered once and that picture handed to every frame. A
// clock-dependent scene runs compiled code once per frame with the frame's
// clock (the code is compiled once, never per frame) and is rendered per
// frame: the first frame runs the full script, later ones its per-frame
// script, in which the constructs that do not depend on clock are replays of
// what the first frame built; their geometry is built once and only the
// moving objects' per frame (FrameScenes.h, docs/animation.md).
#pragma once

#include "runtime/exe/SceneRunner.h"

namespace imagin {

// What an animation cost, summed over its frames (seconds).
struct FrameRunStats {
  int64_t frames = 0;          // frames written
  int64_t sceneBuilds = 0;     // scripts run (or the scene decoded)
  int64_t renders = 0;         // pictures traced
  double script = 0;           // building the scene (script, bitmaps)
  double geometry = 0;         // the tracer's geometry and BVH build
  double trace = 0;            // tracing
  double output = 0;           // writing pictures / encoding video
  uint64_t rays = 0;           // rays traced (camera, reflected, refracted, shadow), all renders
  // Replaying the static constructs (FrameScenes.h); zero when not replaying.
  int64_t staticSites = 0;          // top-level constructs the per-frame script replays
  int64_t staticObjects = 0;        // objects they built (in the first frame)
  int64_t staticGeometryBuilds = 0; // builds of those objects' geometry: once an animation
  double staticGeometry = 0;        // its time (seconds, also counted in `geometry`)
  uint64_t firstFrameEvents = 0;    // scene events the first frame's full script sent
  uint64_t laterFrameEvents = 0;    // those of the later frames' per-frame script, summed
  int64_t replays = 0;              // constructs replayed, summed over the later frames
};

// settings.frames > 0: renders the frames (settings.frameRange's, or all) to
// settings.render.output (a frame pattern, a video, or one picture when one
// frame is rendered). Returns the exit status. `stats` (optional) receives the
// cost; IMAGINC_TIMING=1 prints it on stderr.
int renderFrames(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                 FrameRunStats *stats = nullptr);

// settings.tile set: renders the still and writes tile settings.tile of it as
// a tile file (Tiles.h) to settings.render.output.
int renderTile(const ImgCompiledScene &compiled, const SceneRunSettings &settings);

} // namespace imagin
