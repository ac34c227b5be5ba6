// Generic texture stacks.
#include "runtime/texture/TextureEval.h"

#include "runtime/noise/TextureEval.h"
#include "runtime/texture/BitmapSampling.h"
#include "runtime/texture/SceneBitmaps.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace imagin {

namespace {

bool applies(Side side, uint32_t part) {
  switch (side) {
  case Side::Both: return true;
  case Side::SideOnly: return part == 0;
  case Side::CapsOnly: return part == 1;
  }
  return true;
}

// Checker parity of a point: even cells take color1.
bool evenCell(double x, double y, double z, double width) {
  if (!(width > 0)) return true;
  double s = std::floor(x / width) + std::floor(y / width) + std::floor(z / width);
  if (!std::isfinite(s)) return true;
  return std::fmod(std::fabs(s), 2.0) == 0;
}

LayerColor bitmapLayerColor(const TextureLayer &layer, const ImgHit &hit) {
  const TexturePattern &p = *layer.pattern;
  const BitmapImage *image = layerBitmap(p.bitmap, p.file);
  if (!image) return {};
  Vec3 q = texturePoint(layer.transform, true, hit);
  BitmapStencil s = bitmapStencil(*image, q.x, q.y, p.resolution, p.mosaic, p.interpolation);
  if (!s.inside) return {};
  LayerColor out;
  out.color = bitmapColor(*image, s, &out.coverage);
  return out;
}

Color combine(TextureLayer::Op op, Color before, Color layer) {
  switch (op) {
  case TextureLayer::Op::Add: return before + layer;
  case TextureLayer::Op::Sub: return before - layer;
  case TextureLayer::Op::Mul: return before * layer;
  case TextureLayer::Op::Only: return layer.x != 0 || layer.y != 0 || layer.z != 0 ? layer : before;
  }
  return before;
}

// The running result of a stack (combineTextureLayers).
class TextureStack {
public:
  void add(TextureLayer::Op op, const LayerColor &l) {
    if (!(l.coverage > 0)) return;
    // The first layer combines with "nothing": black for add, sub and only;
    // for mul there is nothing to multiply, so it is the layer itself.
    Color full = !any_ && op == TextureLayer::Op::Mul ? l.color : combine(op, c_, l.color);
    if (l.coverage >= 1) {
      c_ = full;
    } else {
      Color under = any_ ? c_ : Color{1, 1, 1};   // an untextured object is white
      c_ = under + (full - under) * l.coverage;
    }
    any_ = true;
  }
  Color result() const { return any_ ? c_ : Color{1, 1, 1}; }

private:
  Color c_{0, 0, 0};
  bool any_ = false;
};

} // namespace

double evaluateTextureFunction(const TextureFunction &f, Vec3 p, const ShaderTable *shaders) {
  return textureFunctionValue(f, p, shaders);
}

LayerColor textureLayerColor(const TextureLayer &layer, const ImgHit &hit, const ShaderTable *shaders) {
  if (!applies(layer.side, hit.part)) return {};
  Vec3 object{hit.object[0], hit.object[1], hit.object[2]};
  Vec3 surface{hit.surface[0], hit.surface[1], 0};
  const Affine &toTexture = layer.transform->backward;
  switch (layer.kind) {
  case TextureLayer::Kind::Solid: return {layer.color1, 1};
  case TextureLayer::Kind::Checker: {
    Vec3 q = toTexture.point(object);
    const TexturePattern &p = *layer.pattern;
    return {evenCell(q.x, q.y, q.z, p.width) ? layer.color1 : p.color2, 1};
  }
  case TextureLayer::Kind::SurfaceChecker: {
    Vec3 q = toTexture.point(surface);
    const TexturePattern &p = *layer.pattern;
    return {evenCell(q.x, q.y, 0, p.width) ? layer.color1 : p.color2, 1};
  }
  case TextureLayer::Kind::ColorMap:
  case TextureLayer::Kind::SurfaceColorMap:
    // v = F(q) + noise(q) through the shared definition (docs/textures.md).
    return {colorMapLayerColor(layer, hit, shaders), 1};
  case TextureLayer::Kind::Bitmap: return bitmapLayerColor(layer, hit);
  }
  return {};
}

Color combineTextureLayers(std::span<const TextureLayer> layers, const std::vector<LayerColor> &colors) {
  TextureStack stack;
  for (size_t k = 0; k < layers.size() && k < colors.size(); ++k) stack.add(layers[k].op, colors[k]);
  return stack.result();
}

Color evaluateGenericTexture(std::span<const TextureLayer> layers, const ImgHit &hit,
                             const ShaderTable *shaders) {
  TextureStack stack;
  for (const TextureLayer &layer : layers) stack.add(layer.op, textureLayerColor(layer, hit, shaders));
  return stack.result();
}

double bitmapBumpsElevation(const BumpsLayer &layer, const ImgHit &hit, const Vec3 *dPdu, const Vec3 *dPdv,
                            Vec3 *gradientObject) {
  const BitmapImage *image = layerBitmap(layer.bitmap, layer.file);
  if (!image) return 0;
  Vec3 q = texturePoint(layer.transform, true, hit);
  BitmapStencil s = bitmapStencil(*image, q.x, q.y, layer.resolution, layer.mosaic, layer.interpolation);
  if (!s.inside) return 0;
  double g[2];
  double elevation = layer.amplitude * bitmapGrayLevel(*image, s, gradientObject ? g : nullptr);
  if (!std::isfinite(elevation)) return 0;
  if (gradientObject && dPdu && dPdv) {
    SurfaceTangents t{*dPdu, *dPdv};
    *gradientObject += surfaceGradientToObject(Vec3{g[0], g[1], 0} * layer.amplitude, layer.transform, &t);
  }
  return elevation;
}

Vec3 applyGenericBumps(const std::vector<BumpsLayer> &layers, const ImgHit &hit, const Transform &worldFromObject,
                       const Vec3 *dPdu, const Vec3 *dPdv, const ShaderTable *shaders) {
  SurfaceTangents t;
  bool haveTangents = dPdu && dPdv;
  if (haveTangents) t = {*dPdu, *dPdv};
  // Several bumps add their elevations, so their gradients add.
  Vec3 g;
  for (const BumpsLayer &layer : layers) {
    if (!applies(layer.side, hit.part)) continue;
    if (layer.kind == BumpsLayer::Kind::Bitmap)
      bitmapBumpsElevation(layer, hit, dPdu, dPdv, &g);
    else
      bumpsLayerElevation(layer, hit, haveTangents ? &t : nullptr, shaders, &g);
  }
  return perturbObjectNormal(hit, worldFromObject, g);
}

} // namespace imagin
