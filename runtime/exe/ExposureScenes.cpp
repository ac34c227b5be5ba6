// ExposureScenes (ExposureScenes.h): one scene an instant.
#include "runtime/exe/ExposureScenes.h"

#include "runtime/render/Exposure.h"

#include <iostream>

namespace imagin {

bool ExposureScenes::build(FrameScenes &scenes, const SceneRunSettings &settings, double clock, double shutter,
                           int steps, FrameRunStats &stats) {
  const std::vector<double> clocks = exposureClocks(clock, shutter, steps);
  while (scenes_.size() < clocks.size()) scenes_.push_back(std::make_unique<Scene>());
  frames_.clear();
  instants_.clear();
  for (size_t k = 0; k < clocks.size(); ++k) {
    Scene &scene = *scenes_[k];
    if (!scenes.build(clocks[k], scene, stats)) {
      if (clocks.size() > 1)
        (settings.diagnostics ? *settings.diagnostics : std::cerr)
            << "(while building the instant at clock " << clocks[k] << " of the exposure)\n";
      return false;
    }
    const FrameObjects *frame = scenes.frameObjects();
    if (frame && k + 1 < clocks.size()) {
      frames_.push_back(std::make_unique<FrameObjects>(*frame));
      frame = frames_.back().get();
    }
    instants_.push_back({&scene, frame});
  }
  return true;
}

const std::vector<SceneInstant> &StillScenes::build(FrameRunStats &stats) {
  instants_.clear();
  if (settings_.prebuilt) {
    instants_ = {{settings_.prebuilt, nullptr}};
  } else if (settings_.motionBlurred() && !sceneIsClockIndependent(compiled_, settings_)) {
    if (exposure_.build(frames_, settings_, settings_.clock, settings_.shutter, settings_.motionSteps, stats))
      instants_ = exposure_.instants();
  } else if (buildCompiledScene(compiled_, settings_, built_)) {
    instants_ = {{&built_, nullptr}};
  }
  return instants_;
}

} // namespace imagin
