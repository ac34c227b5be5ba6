// render(): geometry, cameras, tiles, picture.
#include "runtime/render/Renderer.h"

#include "runtime/image/PngStrips.h"
#include "runtime/platform/Seconds.h"
#include "runtime/render/AdaptiveSampler.h"
#include "runtime/render/CameraModel.h"
#include "runtime/render/Exposure.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/PixelSample.h"
#include "runtime/render/Progress.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/SubdivisionSampler.h"
#include "runtime/render/TileScheduler.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace imagin {

namespace {

// What one instant of the exposure traces with: its camera, its geometry
// (built here), and the integrator over them. Held by pointer: the
// integrator keeps references to the other two.
struct InstantTracer {
  CameraModel camera;
  SceneGeometry geometry;
  std::unique_ptr<Integrator> integrator;
};

} // namespace

bool renderImageWith(const ImgTracerVariant &tracer, const Scene &scene, const RenderOptions &options,
                     Image &image, std::string &error, RenderStats *stats,
                     const std::function<void(uint32_t, const std::string &)> &warn) {
  return renderImageWith(tracer, std::vector<SceneInstant>{{&scene, options.frameObjects}}, options, image, error,
                         stats, warn);
}

bool renderImageWith(const ImgTracerVariant &tracer, const std::vector<SceneInstant> &instants,
                     const RenderOptions &options, Image &image, std::string &error, RenderStats *stats,
                     const std::function<void(uint32_t, const std::string &)> &warn) {
  if (instants.empty()) {
    error = "no scene to render";
    return false;
  }
  for (const SceneInstant &instant : instants)
    if (!instant.scene->camera) {
      error = instants.size() > 1 ? "the scene has no camera at one of the exposure's instants"
                                  : "the scene has no camera";
      return false;
    }
  if (options.width < 1 || options.height < 1 || options.width > 65535 || options.height > 65535 ||
      double(options.width) * options.height > double(1u << 30)) {
    error = "the picture size must be between 1x1 and 65535x65535 pixels";
    return false;
  }
  if (options.spp < 1 || options.spp > (1 << 20)) {
    error = "the number of samples per pixel must be between 1 and 1048576";
    return false;
  }
  const bool adaptive = options.sppMax > 0;
  if (adaptive && (options.sppMax > (1 << 20) || !(options.adaptiveError > 0) || !std::isfinite(options.adaptiveError))) {
    error = "adaptive sampling needs --spp-max between 1 and 1048576 and a positive, finite --error";
    return false;
  }
  const bool subdivided = options.aaDepth > 0;
  if (subdivided && (options.aaDepth > kSubdivisionMaxDepth || !(options.aaThreshold > 0) ||
                     !std::isfinite(options.aaThreshold))) {
    error = "antialiasing by subdivision needs --aa-depth between 1 and " + std::to_string(kSubdivisionMaxDepth) +
            " and a positive, finite --aa-threshold";
    return false;
  }
  if (subdivided && adaptive) {
    error = RenderOptions::kTwoAntialiasingModes;
    return false;
  }
  if (adaptive && !adaptiveFirstRoundValid(options.sppMin)) {
    error = "adaptive sampling's first round (--spp-min) must be a power of two between 2 and 1048576";
    return false;
  }
  const bool cropped = options.cropWidth > 0;
  if (cropped && (options.cropHeight < 1 || options.cropX < 0 || options.cropY < 0 ||
                  options.cropX > options.width - options.cropWidth ||
                  options.cropY > options.height - options.cropHeight)) {
    error = "the crop region must lie inside the picture";
    return false;
  }
  if (cropped && adaptive) {
    // Adaptive decisions pool the error over neighbouring pixels, round after
    // round: a region's pixels depend on pixels around it. Render the whole
    // picture and cut the region out, so that it still equals the single render.
    RenderOptions whole = options;
    whole.cropWidth = whole.cropHeight = 0;
    Image full;
    if (!renderImageWith(tracer, instants, whole, full, error, stats, warn)) return false;
    image = Image(options.cropWidth, options.cropHeight);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) image.at(x, y) = full.at(options.cropX + x, options.cropY + y);
    return true;
  }
  // The traced region: the crop, or the whole picture.
  const int regionX = cropped ? options.cropX : 0, regionY = cropped ? options.cropY : 0;
  const int regionWidth = cropped ? options.cropWidth : options.width;
  const int regionHeight = cropped ? options.cropHeight : options.height;
  // Subdivision splits squares on spatial contrast: each of its points sees
  // one instant, and a pixel keeps the instants its few points drew.
  if (subdivided && instants.size() > 1 && warn)
    warn(0, "--aa-depth traces one instant of the exposure a point and does not average the motion blur over "
            "time; use --spp or --spp-max for a smooth blur");
  std::vector<std::unique_ptr<InstantTracer>> tracers;
  for (const SceneInstant &instant : instants) {
    tracers.push_back(std::make_unique<InstantTracer>());
    if (!tracers.back()->camera.setup(*instant.scene->camera, options.width, options.height, error)) return false;
  }

  auto buildStart = std::chrono::steady_clock::now();
  for (size_t k = 0; k < instants.size(); ++k) {
    SceneGeometry &geometry = tracers[k]->geometry;
    if (instants[k].frameObjects) geometry.buildFrame(*instants[k].frameObjects, warn);
    else geometry.build(instants[k].scene->objects, warn);
  }
  double buildSeconds = secondsSince(buildStart);

  auto renderStart = std::chrono::steady_clock::now();
  const double renderCpuStart = processCpuSeconds();
  RenderOptions opts = options;
  if (opts.maxDepth < 0) opts.maxDepth = 0;
  if (adaptive) opts.spp = opts.sppMax;   // shadow samples per pixel sample as for sppMax
  // A subdivided picture takes about one sample a pixel where it is flat:
  // four shadow samples of a soft light per sample (not sixteen as at --spp 1).
  if (subdivided) opts.spp = 4;
  Exposure exposure;
  for (size_t k = 0; k < instants.size(); ++k) {
    InstantTracer &t = *tracers[k];
    const Scene &scene = *instants[k].scene;
    const ImgTracerVariant *variant =
        resolveTracer(tracer, opts.genericTracer ? kAllTracerFeatures : tracerFeaturesOf(scene, t.geometry), error);
    if (!variant) return false;
    t.integrator = std::make_unique<Integrator>(scene, t.geometry, opts, *variant);
    exposure.add(t.camera, *t.integrator);
  }
  image = Image(regionWidth, regionHeight);
  const int threads = resolveThreadCount(options.threads);
  std::vector<uint64_t> rays(rayCounterSize(threads), 0);   // one line each (rayCounterSlot)
  const int spp = options.spp;

  Progress progress(!options.quiet);
  const std::function<void(double)> tick =
      progress.enabled() ? std::function<void(double)>([&](double f) { progress.update(f); })
                         : std::function<void(double)>();
  AdaptiveResult adaptiveResult;
  SubdivisionResult subdivisionResult;
  if (subdivided)
    renderSubdivided(exposure, opts, regionX, regionY, threads, image, rays, tick, &subdivisionResult);
  else if (adaptive)
    renderAdaptive(exposure, opts, threads, image, rays, tick, &adaptiveResult);
  else {
  TileBands bands(regionWidth, regionHeight, 16, opts.rowsFinal);
  runTiles(
      regionWidth, regionHeight, 16, threads,
      [&](const TileRect &r, int worker) {
        uint64_t &counter = rays[rayCounterSlot(worker)];
        PixelSampler sampler;
        sampler.seed = options.seed;
        for (int y = r.y0 + regionY; y < r.y1 + regionY; ++y) {
          for (int x = r.x0 + regionX; x < r.x1 + regionX; ++x) {
            sampler.px = uint32_t(x);
            sampler.py = uint32_t(y);
            Color sum{0, 0, 0};
            // One sample sits at the pixel's center; more are spread over it.
            for (int s = 0; s < spp; ++s)
              sum += pixelSample(exposure, sampler, x, y, uint32_t(s), spp == 1, counter);
            Color c = sum / double(spp);
            for (int k = 0; k < 3; ++k)
              if (!std::isfinite(c[k])) c[k] = 0;
            image.at(x - regionX, y - regionY) = c;
          }
        }
        bands.tileDone(r);
      },
      tick);
  }
  progress.finish();

  if (stats) {
    stats->buildSeconds = buildSeconds;
    stats->renderSeconds = secondsSince(renderStart);
    stats->renderCpuSeconds = processCpuSeconds() - renderCpuStart;
    stats->rays = 0;
    stats->samplesPerPixel =
        subdivided ? subdivisionResult.meanSamples : adaptive ? adaptiveResult.meanSamples : double(spp);
    stats->adaptiveSamples = subdivided ? std::move(subdivisionResult.samples) : std::move(adaptiveResult.samples);
    stats->cornerPassSeconds = subdivisionResult.cornerSeconds;
    stats->splitPassSeconds = subdivisionResult.splitSeconds;
    stats->adaptiveRounds = adaptiveResult.rounds;   // 0 unless adaptive
    for (int w = 0; w < threads; ++w) stats->rays += rays[rayCounterSlot(w)];
  }
  return true;
}

// render() and renderImage() pick the variant at run time: they reference the
// dispatcher, hence all sixteen variants. Render executables call the *With
// forms only, so that --gc-sections drops these three and the variants their
// module does not name.
bool renderImage(const Scene &scene, const RenderOptions &options, Image &image, std::string &error,
                 RenderStats *stats, const std::function<void(uint32_t, const std::string &)> &warn) {
  return renderImageWith(img_tracer_dispatch, scene, options, image, error, stats, warn);
}

bool renderImage(const std::vector<SceneInstant> &instants, const RenderOptions &options, Image &image,
                 std::string &error, RenderStats *stats,
                 const std::function<void(uint32_t, const std::string &)> &warn) {
  return renderImageWith(img_tracer_dispatch, instants, options, image, error, stats, warn);
}

bool render(const Scene &scene, const RenderOptions &options, std::string &error, RenderStats *stats,
            const std::function<void(uint32_t, const std::string &)> &warn) {
  return renderWith(img_tracer_dispatch, scene, options, error, stats, warn);
}

bool renderWith(const ImgTracerVariant &tracer, const Scene &scene, const RenderOptions &options,
                std::string &error, RenderStats *stats,
                const std::function<void(uint32_t, const std::string &)> &warn) {
  return renderWith(tracer, std::vector<SceneInstant>{{&scene, options.frameObjects}}, options, error, stats, warn);
}

bool renderWith(const ImgTracerVariant &tracer, const std::vector<SceneInstant> &instants,
                const RenderOptions &options, std::string &error, RenderStats *stats,
                const std::function<void(uint32_t, const std::string &)> &warn) {
  if (options.output.empty()) {
    error = "no output file given";
    return false;
  }
  if (!checkPicturePath(options.output, error)) return false;
  Image image;
  const int bits = options.pngDepth == 16 ? 16 : 8;
  const int threads = resolveThreadCount(options.threads);
  if (!isPngPath(options.output)) {
    if (!renderImageWith(tracer, instants, options, image, error, stats, warn)) return false;
    const auto start = std::chrono::steady_clock::now();
    const bool written = writeImage(image, options.output, bits, error, threads);
    if (stats) stats->outputSeconds = secondsSince(start);
    return written;
  }
  // A PNG's strips are encoded by the render workers as their rows are
  // finished; what is left, and the file, come after.
  const bool cropped = options.cropWidth > 0;
  PngStrips strips(image, cropped ? options.cropWidth : options.width, cropped ? options.cropHeight : options.height,
                   bits);
  RenderOptions streaming = options;
  streaming.rowsFinal = [&](int y0, int y1) { strips.rowsFinal(y0, y1); };
  if (!renderImageWith(tracer, instants, streaming, image, error, stats, warn)) return false;
  const auto start = std::chrono::steady_clock::now();
  const bool written = writePngStrips(strips, options.output, error, threads);
  if (stats) stats->outputSeconds = secondsSince(start);
  return written;
}

} // namespace imagin
