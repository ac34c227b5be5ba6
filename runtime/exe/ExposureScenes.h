// The scenes of one picture's exposure (motion blur, render/Exposure.h): the
// script run at each instant's clock, through FrameScenes, so that the
// constructs that do not depend on clock are built into geometry once for
// every instant of every frame, and only the moving objects once an instant.
#pragma once

#include "runtime/exe/FrameScenes.h"
#include "runtime/render/Renderer.h"

#include <memory>
#include <vector>

namespace imagin {

class ExposureScenes {
public:
  // Builds the scenes of the exposure centred on `clock` (the settings'
  // shutter and motion steps, exposureClocks), replacing those built before.
  // False after printing errors (the instant's clock is named).
  bool build(FrameScenes &scenes, const SceneRunSettings &settings, double clock, FrameRunStats &stats);

  // The instants built, in time order; valid until the next build.
  const std::vector<SceneInstant> &instants() const { return instants_; }

private:
  // Held by pointer: the instants and the frame objects point into them.
  std::vector<std::unique_ptr<Scene>> scenes_;
  std::vector<std::unique_ptr<FrameObjects>> frames_;
  std::vector<SceneInstant> instants_;
};

} // namespace imagin
