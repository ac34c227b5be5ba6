// One sample of one pixel, shared by uniform sampling (Renderer.cpp) and
// adaptive sampling (AdaptiveSampler.cpp): where in the pixel, where on the
// lens, the primary ray, and the radiance along it.
#pragma once

#include "runtime/render/CameraModel.h"
#include "runtime/render/Exposure.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/PixelSampler.h"

#include <cstdint>

namespace imagin {

// Sample s of pixel (x, y), whose stream `sampler` is: at the pixel's center
// when `centered` (a pixel of one sample), else at the sample's position in
// the pixel. The lens sample is drawn only for a camera with depth of field (a
// pinhole ignores it). Black where the camera sees nothing (outside a full
// fisheye's circle). `rays` counts the rays traced.
inline Color pixelSample(const CameraModel &camera, const Integrator &integrator, const PixelSampler &sampler,
                         int x, int y, uint32_t s, bool centered, uint64_t &rays) {
  Sample2 pix = centered ? Sample2{0.5, 0.5} : sampler.get(PixelSampler::kPixelPair, s);
  Sample2 lens = camera.hasDepthOfField() ? sampler.get(PixelSampler::kLensPair, s) : Sample2{0.5, 0.5};
  Ray ray;
  if (!camera.primaryRay(x + pix.x, y + pix.y, lens, ray)) return Color{0, 0, 0};
  return integrator.radiance(ray, sampler, s, rays);
}

// As above, at the instant of the exposure the sample's time falls in
// (Exposure::instantOf; the only one without motion blur).
inline Color pixelSample(const Exposure &exposure, const PixelSampler &sampler, int x, int y, uint32_t s,
                         bool centered, uint64_t &rays) {
  const uint32_t k = exposure.instantOf(sampler, s);
  return pixelSample(exposure.camera(k), exposure.integrator(k), sampler, x, y, s, centered, rays);
}

} // namespace imagin
