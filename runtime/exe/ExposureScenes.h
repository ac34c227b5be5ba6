// The scenes of one picture's exposure (motion blur, render/Exposure.h): the
// script run at each instant's clock, through FrameScenes, so that the
// constructs that do not depend on clock are built into geometry once for
// every instant of every frame, and only the moving objects once an instant.
// An exposure of one instant is a frame as FrameScenes alone builds it.
#pragma once

#include "runtime/exe/FrameScenes.h"
#include "runtime/render/Renderer.h"

#include <memory>
#include <vector>

namespace imagin {

class ExposureScenes {
public:
  // Builds the scenes of the exposure of `shutter` centred on `clock`, at
  // `steps` instants (exposureClocks; one instant, `clock`, for shutter 0),
  // replacing those built before. False after printing errors (the instant's
  // clock is named when there are several).
  bool build(FrameScenes &scenes, const SceneRunSettings &settings, double clock, double shutter, int steps,
             FrameRunStats &stats);

  // The instants built, in time order; valid until the next build.
  const std::vector<SceneInstant> &instants() const { return instants_; }

private:
  // Held by pointer: the instants and the frame objects point into them.
  // Kept from one build to the next (a scene is rebuilt in place, as an
  // animation's frames are).
  std::vector<std::unique_ptr<Scene>> scenes_;
  // Each instant's render order but the last's, which is FrameScenes' own
  // (it describes only the scene it built last): no copy for one instant.
  std::vector<std::unique_ptr<FrameObjects>> frames_;
  std::vector<SceneInstant> instants_;
};

// What a still at settings.clock is rendered from, and what holds it: the
// prebuilt scene; the exposure's instants when motion blur is asked for and
// the scene depends on clock; else the scene built at the clock. `settings`
// must outlive it (FrameScenes keeps a reference).
class StillScenes {
public:
  StillScenes(const ImgCompiledScene &compiled, const SceneRunSettings &settings, SceneGeometry::Warn warn)
      : compiled_(compiled), settings_(settings), frames_(compiled, settings, std::move(warn)) {}

  // The instants; empty after printing errors. Valid while this lives.
  const std::vector<SceneInstant> &build(FrameRunStats &stats);

private:
  const ImgCompiledScene &compiled_;
  const SceneRunSettings &settings_;
  FrameScenes frames_;        // the exposure's static geometry
  ExposureScenes exposure_;
  Scene built_;
  std::vector<SceneInstant> instants_;
};

} // namespace imagin
