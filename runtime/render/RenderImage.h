// Rendering into memory (what render() does before writing the file); also
// the entry point of tests and benchmarks.
#pragma once

#include "runtime/image/Image.h"
#include "runtime/render/Renderer.h"

namespace imagin {

bool renderImage(const Scene &scene, const RenderOptions &options, Image &image, std::string &error,
                 RenderStats *stats = nullptr,
                 const std::function<void(uint32_t locId, const std::string &)> &warn = {});

// As renderImage(), tracing with `tracer` (renderWith in Renderer.h).
bool renderImageWith(const ImgTracerVariant &tracer, const Scene &scene, const RenderOptions &options,
                     Image &image, std::string &error, RenderStats *stats = nullptr,
                     const std::function<void(uint32_t locId, const std::string &)> &warn = {});

// As renderImage(), over the instants of an exposure (renderWith in Renderer.h).
bool renderImage(const std::vector<SceneInstant> &instants, const RenderOptions &options, Image &image,
                 std::string &error, RenderStats *stats = nullptr,
                 const std::function<void(uint32_t locId, const std::string &)> &warn = {});

// As renderImageWith(), over the instants of an exposure.
bool renderImageWith(const ImgTracerVariant &tracer, const std::vector<SceneInstant> &instants,
                     const RenderOptions &options, Image &image, std::string &error, RenderStats *stats = nullptr,
                     const std::function<void(uint32_t locId, const std::string &)> &warn = {});

} // namespace imagin
