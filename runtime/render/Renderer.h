// Rendering an evaluated scene to a picture.
#pragma once

#include "runtime/abi/ShaderABI.h"
#include "runtime/scene/Scene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

struct ImgTracerVariant;   // Integrator.h: one variant of the tracer, or the dispatcher

namespace imagin {

struct FrameObjects;   // SceneGeometry.h

// Adaptive sampling's default first round (AdaptiveSampler.h says why 2).
constexpr int kAdaptiveDefaultFirstRound = 2;

struct RenderOptions {
  int width = 640, height = 480;
  int spp = 1;                 // samples per pixel
  int threads = 0;             // 0: every core
  int maxDepth = 10;           // recursion limit of reflection and refraction
  uint64_t seed = 0;
  int pngDepth = 8;            // 8 or 16 bits a channel
  bool quiet = false;          // no progress on stderr
  std::string output;          // .png or .bmp; written atomically
  // Per-hit shading hooks compiled for the scene (textures, bumps); null: the
  // runtime's generic implementation. Filled in by the code generator.
  const ShaderTable *shaders = nullptr;
  // Adaptive sampling (AdaptiveSampler.h) when sppMax > 0: up to sppMax samples
  // per pixel, more only where the estimated relative error exceeds adaptiveError;
  // `spp` is then ignored.
  int sppMax = 0;
  double adaptiveError = 0.01;
  // Adaptive sampling's first round (`--spp-min`): the samples every pixel
  // takes before any decision, a power of two >= 2 (by default
  // kAdaptiveDefaultFirstRound; min(sppMin, sppMax) when sppMax is smaller).
  int sppMin = kAdaptiveDefaultFirstRound;
  // Antialiasing by recursive subdivision (SubdivisionSampler.h) when aaDepth
  // > 0: pixel corners shared between pixels, a square split in four while its
  // corners differ by more than aaThreshold, down to aaDepth levels; `spp`
  // and the adaptive options are then not used.
  int aaDepth = 0;
  double aaThreshold = 0.1;
  // Why aaDepth > 0 with sppMax > 0 is refused (renderImage, and the
  // executables' option check, which refuses it before compiling anything).
  static constexpr const char *kTwoAntialiasingModes =
      "--aa-depth and --spp-max are two ways of antialiasing: give one of them";
  // Only the region [cropX, cropX + cropWidth) x [cropY, cropY + cropHeight)
  // of the width x height picture is rendered (`--tile`); the image is then of
  // the region's size and equal to that region of the whole picture, pixel for
  // pixel. cropWidth = 0: the whole picture.
  int cropX = 0, cropY = 0, cropWidth = 0, cropHeight = 0;
  // An animation's frame whose unmoving objects were built once (FrameRunner):
  // the geometry is built from this instead of the scene's objects, which
  // then hold only the moving ones. Null: from scene.objects.
  const FrameObjects *frameObjects = nullptr;
  // Trace with the integrator variant that has every feature (fog,
  // reflection, transparency, bumps) instead of the one the scene selects
  // (Integrator.h): --no-specialize, for the benchmark. Same pixels.
  bool genericTracer = false;
  // Called from the render workers with rows [y0, y1) of the image (the
  // region's rows when cropped) as they become final, each row once, in any
  // order: the PNG writer encodes strips meanwhile (PngStrips.h). Not called
  // by adaptive sampling, whose rows are final only when it ends.
  std::function<void(int y0, int y1)> rowsFinal;
};

struct RenderStats {
  double buildSeconds = 0, renderSeconds = 0;
  double renderCpuSeconds = 0;   // CPU time of the process over renderSeconds (all threads)
  double outputSeconds = 0;     // render(): writing the picture
  uint64_t rays = 0;
  double samplesPerPixel = 0;   // mean over the picture (spp, or what adaptive sampling took)
  // The sampler's passes: subdivision's corner and split passes (wall
  // seconds, zero otherwise), adaptive sampling's rounds (zero otherwise).
  double cornerPassSeconds = 0, splitPassSeconds = 0;
  int adaptiveRounds = 0;
  // Adaptive sampling: the samples each pixel of the whole picture took (a
  // crop is cut from a whole render), row-major, for the benchmark's and the
  // tests' view of where they went; with --aa-depth the samples each pixel of
  // the rendered region traced, plus one for its corner; empty for uniform
  // sampling.
  std::vector<uint32_t> adaptiveSamples;
};

// One instant of a motion-blurred picture's exposure (Exposure.h) as the
// renderer is given it: its scene and, when its unmoving objects were built
// once (an animation's, FrameScenes.h), their geometry and the render order
// (as RenderOptions::frameObjects, which the instants' own replace).
struct SceneInstant {
  const Scene *scene = nullptr;
  const FrameObjects *frameObjects = nullptr;
};

// Renders `scene` and writes the picture. Returns false with a message in
// `error` when the scene cannot be rendered (no camera, a file that cannot be
// written); warnings (degenerate objects) go to `warn`.
bool render(const Scene &scene, const RenderOptions &options, std::string &error,
            RenderStats *stats = nullptr,
            const std::function<void(uint32_t locId, const std::string &)> &warn = {});

// As render(), tracing with `tracer`: the variant a compiled scene names
// (ImgCompiledScene::tracer), or the dispatcher. render() is this with the
// dispatcher; render executables call this form so that they link only the
// variant their module names (Integrator.h).
bool renderWith(const ImgTracerVariant &tracer, const Scene &scene, const RenderOptions &options,
                std::string &error, RenderStats *stats = nullptr,
                const std::function<void(uint32_t locId, const std::string &)> &warn = {});

// As renderWith(), each sample seeing one of `instants`, the scenes of equal
// parts of the exposure in time order (motion blur, Exposure.h). Their
// cameras must give pictures of the same size: they do, the size being the
// options'. One instant is a still.
bool renderWith(const ImgTracerVariant &tracer, const std::vector<SceneInstant> &instants,
                const RenderOptions &options, std::string &error, RenderStats *stats = nullptr,
                const std::function<void(uint32_t locId, const std::string &)> &warn = {});

} // namespace imagin
