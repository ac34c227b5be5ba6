// The runtime's generic (not compiled) evaluation of an object's texture and
// bumps stacks at a hit, used when the object has no compiled shader
// (Object::textureShader / bumpsShader < 0).
//
// Every kind (texture_bitmap and bumps_bitmap included), the add / sub / mul
// / only operators and side / caps application (docs/textures.md). The map
// input, the predefined functions, noise and height map bumps come from the
// shared definitions of runtime/noise/TextureEval.h; bitmaps from
// BitmapSampling.h, decoded beforehand by SceneBitmaps.h.
#pragma once

#include "runtime/abi/ShaderABI.h"
#include "runtime/scene/Scene.h"

#include <span>
#include <vector>

namespace imagin {

// F(x, y, z) of a color map or height map; user functions through `shaders`.
double evaluateTextureFunction(const TextureFunction &f, Vec3 p, const ShaderTable *shaders);

// One layer at a hit: its color and how much of the hit it covers, in [0, 1]
// (1 for every procedural kind; a bitmap: its interpolated alpha inside the
// picture, 0 outside it without mosaic and when its file is unusable). A
// layer whose side / caps application excludes the hit's part covers 0.
struct LayerColor {
  Color color{0, 0, 0};
  double coverage = 0;
};
LayerColor textureLayerColor(const TextureLayer &layer, const ImgHit &hit, const ShaderTable *shaders);

// Combines the layer colors in order, each with its operator, starting from
// nothing (black); a layer that covers only part of the hit mixes its result
// with what was there (white where nothing was yet); white when no layer
// covers the hit at all.
Color combineTextureLayers(std::span<const TextureLayer> layers, const std::vector<LayerColor> &colors);

// The color of the stack at the hit.
Color evaluateGenericTexture(std::span<const TextureLayer> layers, const ImgHit &hit,
                             const ShaderTable *shaders);

// The elevation of a bumps_bitmap layer at a hit: amplitude times the gray
// level of its picture (0 outside the picture without mosaic), and its
// object-space gradient added into *gradientObject (needs the tangents).
double bitmapBumpsElevation(const BumpsLayer &layer, const ImgHit &hit, const Vec3 *dPdu, const Vec3 *dPdv,
                            Vec3 *gradientObject);

// The world normal of the hit (hit.normal) perturbed by the bumps stack; the
// object-space tangents of the surface coordinates serve surface bumps (null:
// those layers add nothing).
Vec3 applyGenericBumps(const std::vector<BumpsLayer> &layers, const ImgHit &hit, const Transform &worldFromObject,
                       const Vec3 *dPdu, const Vec3 *dPdv, const ShaderTable *shaders);

} // namespace imagin
