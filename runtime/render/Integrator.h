// Whitted-style shading (chapter 15): at each hit, direct light from every
// source (diffusion, Phong-like specular with the brightness exponent, shadow
// rays attenuated by transparent objects), plus recursive mirror reflection
// (scaled by (1 - cos a)^k and tinted by metallicity m (cos a)^k) and
// transparency split between reflection and refraction by the Fresnel
// equations (total internal reflection included), with Beer absorption
// inside. Recursion stops at RenderOptions::maxDepth or when a ray's weight in
// the pixel falls under half a quantisation step (kCutoff).
#pragma once

#include "runtime/render/LightModel.h"
#include "runtime/render/PixelSampler.h"
#include "runtime/render/Renderer.h"
#include "runtime/render/SceneGeometry.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

struct ImgTracerVariant;   // below

namespace imagin {

// The parts of shading a scene may not need. The integrator is compiled once
// for every combination (Integrator.cpp) and a render runs the variant its
// scene selects: a scene without fog, mirrors, transparency or bumps runs
// code with no trace of them (no per-ray test, no dead branch in the hot
// loop). RenderOptions::genericTracer (--no-specialize) runs the variant with
// every feature, for the benchmark's comparison; both give the same pixels.
//
// Each variant is a C symbol (ImgTracerVariant below: img_tracer_none,
// img_tracer_fog_reflection, …) so that a compiled scene can name the one it
// needs and a render executable links that one alone (the runtime is built
// with -ffunction-sections -fdata-sections and linked with --gc-sections);
// img_tracer_dispatch picks one per render from all sixteen and is what
// render()/renderImage() and clock-dependent scenes use.
enum TracerFeature : unsigned {
  kTraceFog = 1u << 0,            // fog or ground fog
  kTraceReflection = 1u << 1,     // some material reflects (mirror rays)
  kTraceTransparency = 1u << 2,   // some material is transparent (Fresnel, refraction, absorption)
  kTraceBumps = 1u << 3,          // some object has bumps (compiled or generic)
};
constexpr unsigned kAllTracerFeatures = 15;

// The features `scene` needs, from its fogs and the leaves `geometry` built.
unsigned tracerFeaturesOf(const Scene &scene, const SceneGeometry &geometry);
// "fog+reflection", "none", ….
std::string tracerFeatureNames(unsigned features);
// The C symbol of the variant with exactly `features`: "img_tracer_none",
// "img_tracer_fog_reflection", … (bits in TracerFeature order).
std::string tracerVariantSymbol(unsigned features);
// The symbol of the run-time dispatcher.
inline constexpr const char *kTracerDispatchSymbol = "img_tracer_dispatch";
// The features a static scene needs, as tracerFeaturesOf computes them when it
// is rendered: builds the scene's geometry (no warnings) and asks it. The
// compiler calls this to pick the variant a compiled scene links.
unsigned tracerFeaturesOfScene(const Scene &scene);
// Every variant and the dispatcher by symbol (the JIT defines them for the
// modules it loads). Referencing this links all sixteen.
struct TracerSymbol {
  const char *name;
  const ImgTracerVariant *variant;
};
std::span<const TracerSymbol> tracerSymbols();
// The variant to run: the dispatcher's choice for `needed`, or `linked` itself
// when it has every needed feature. Null with a message when it lacks one (a
// compiled scene whose compile-time features disagree with the run time's:
// rendering without them would give wrong pictures).
const ImgTracerVariant *resolveTracer(const ImgTracerVariant &linked, unsigned needed, std::string &error);

class Integrator {
public:
  static constexpr double kCutoff = 1.0 / 512;

  // `variant`: a fixed variant (resolveTracer's result, not the dispatcher).
  Integrator(const Scene &scene, const SceneGeometry &geometry, const RenderOptions &options,
             const ImgTracerVariant &variant);

  // Radiance along a primary ray for sample `sampleIndex` of the pixel.
  Color radiance(const Ray &ray, const PixelSampler &sampler, uint32_t sampleIndex, uint64_t &rays) const;

  // Shadow samples per light per pixel sample for lights with an extent.
  int shadowSamples() const { return shadowSamples_; }
  // The variant this integrator runs (TracerFeature bits).
  unsigned features() const { return features_; }

private:
  struct Medium {
    double absorptivity = 0;   // of the transparent object the ray travels in
    bool insideObject = false; // fogs apply outside objects only
  };
  struct Context {
    const PixelSampler &sampler;
    uint32_t sampleIndex;
    uint64_t &rays;
  };
public:
  // Variant F's entry (ImgTracerVariant::radiance).
  template <unsigned F>
  Color radianceOf(const Ray &ray, const PixelSampler &sampler, uint32_t sampleIndex, uint64_t &rays) const;
  using RadianceFn = Color (Integrator::*)(const Ray &, const PixelSampler &, uint32_t, uint64_t &) const;

private:
  template <unsigned F>
  Color trace(const Ray &ray, int depth, double weight, Medium medium, Context &ctx) const;
  template <unsigned F>
  Color shade(const Ray &ray, const SceneHit &hit, int depth, double weight, Medium medium,
              Context &ctx) const;

  const Scene &scene_;
  const SceneGeometry &geometry_;
  const RenderOptions &options_;
  std::vector<LightModel> lights_;
  int shadowSamples_ = 1;
  unsigned features_ = kAllTracerFeatures;
  RadianceFn radiance_ = nullptr;
};

// Distance by which a secondary ray leaves the surface it starts on: relative to
// the magnitude of the hit point and to the distance the ray travelled, the two
// sources of its rounding error (never one fixed epsilon).
double surfaceOffset(Vec3 p, double travelled);

} // namespace imagin

// A tracer variant as a compiled scene names it (CompiledScene.h declares the
// type opaque). A fixed variant has `radiance` and no `choices`; the
// dispatcher has `choices`, indexed by TracerFeature bits, and no `radiance`.
struct ImgTracerVariant {
  unsigned features;
  imagin::Integrator::RadianceFn radiance;
  const ImgTracerVariant *const *choices;
};

// The dispatcher (render() and renderImage() trace with it).
extern "C" const ImgTracerVariant img_tracer_dispatch;
