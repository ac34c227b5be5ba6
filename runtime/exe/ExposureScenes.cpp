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

std::vector<SceneInstant> stillInstants(const ImgCompiledScene &compiled, const SceneRunSettings &settings,
                                        FrameScenes &frames, ExposureScenes &exposure, Scene &built,
                                        FrameRunStats &stats) {
  if (settings.prebuilt) return {{settings.prebuilt, nullptr}};
  if (settings.motionBlurred() && !sceneIsClockIndependent(compiled, settings)) {
    if (!exposure.build(frames, settings, settings.clock, settings.shutter, settings.motionSteps, stats)) return {};
    return exposure.instants();
  }
  if (!buildCompiledScene(compiled, settings, built)) return {};
  return {{&built, nullptr}};
}

} // namespace imagin
