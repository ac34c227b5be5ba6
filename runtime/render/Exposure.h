// Motion blur: a picture whose samples see the scene at several instants of
// its exposure (`--shutter S`, `--motion-steps K`; docs/animation.md,
// "Motion blur").
//
// A scene script may move anything with `clock`: objects, the camera, the
// lights, the fog. Nothing of that can be interpolated between two clock
// values (the script decides what each clock builds), so the exposure is K
// scenes, built at the instants exposureClocks() gives, and each sample of a
// pixel looks at one of them: the one its time sample falls in, the time
// sample being a dimension of the pixel's low-discrepancy stream of its own
// (PixelSampler::kTimePair). Over 2^m samples of a pixel the time samples are
// one in each 2^-m of [0, 1), so with K a power of two up to 2^m every
// instant gets exactly 2^m / K of them: the blur is stratified in time.
//
// A render of one instant (no --shutter) is an Exposure of one: no time
// sample is drawn, and the samples are the bits they were before.
#pragma once

#include "runtime/render/CameraModel.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/PixelSampler.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace imagin {

// The clock of each of the `steps` instants of an exposure of `shutter`
// centred on `clock`: the midpoints of `steps` equal parts of
// [clock - shutter / 2, clock + shutter / 2]. One instant, `clock` itself,
// when shutter is 0 or steps is 1.
inline std::vector<double> exposureClocks(double clock, double shutter, int steps) {
  if (!(shutter > 0) || steps <= 1) return {clock};
  std::vector<double> clocks(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k) clocks[size_t(k)] = clock + shutter * ((k + 0.5) / steps - 0.5);
  return clocks;
}

// What the samplers trace through: the camera and integrator of each instant.
class Exposure {
public:
  void add(const CameraModel &camera, const Integrator &integrator) { instants_.push_back({&camera, &integrator}); }

  uint32_t count() const { return uint32_t(instants_.size()); }
  const CameraModel &camera(uint32_t k) const { return *instants_[k].camera; }
  const Integrator &integrator(uint32_t k) const { return *instants_[k].integrator; }

  // The instant sample `s` of the pixel whose stream is `sampler` sees.
  uint32_t instantOf(const PixelSampler &sampler, uint32_t s) const {
    const uint32_t n = count();
    if (n <= 1) return 0;
    const double t = sampler.get(PixelSampler::kTimePair, s).x;   // in [0, 1)
    return std::min(n - 1, uint32_t(t * n));
  }

private:
  struct Instant {
    const CameraModel *camera;
    const Integrator *integrator;
  };
  std::vector<Instant> instants_;
};

} // namespace imagin
