// ExposureScenes (ExposureScenes.h): one scene an instant.
#include "runtime/exe/ExposureScenes.h"

#include "runtime/render/Exposure.h"

#include <iostream>

namespace imagin {

bool ExposureScenes::build(FrameScenes &scenes, const SceneRunSettings &settings, double clock,
                           FrameRunStats &stats) {
  const std::vector<double> clocks = exposureClocks(clock, settings.shutter, settings.motionSteps);
  scenes_.clear();
  frames_.clear();
  instants_.clear();
  for (double at : clocks) {
    scenes_.push_back(std::make_unique<Scene>());
    Scene &scene = *scenes_.back();
    if (!scenes.build(at, scene, stats)) {
      (settings.diagnostics ? *settings.diagnostics : std::cerr)
          << "(while building the instant at clock " << at << " of the exposure)\n";
      return false;
    }
    // FrameScenes describes only the scene it built last: each instant keeps its own copy.
    const FrameObjects *frame = scenes.frameObjects();
    frames_.push_back(frame ? std::make_unique<FrameObjects>(*frame) : nullptr);
    instants_.push_back({&scene, frames_.back().get()});
  }
  return true;
}

} // namespace imagin
