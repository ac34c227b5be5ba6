// How objects look, from construct trees: materials, texture and bumps
// layers, color and height maps, noise, texture functions, and the files
// (bitmaps) they name.
#include "runtime/abi/ScriptErrors.h"
#include "runtime/scene/SceneConvert.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace imagin {

using namespace scenetree;

// ---------------------------------------------------------------- references

const Node *SceneConverter::referenced(const Node &n, Category category) {
  if (n.ref) return n.ref->node.get();
  if (n.unresolved) return nullptr;   // the builder reported it at the use
  // A template instantiation: the template's construct arrived nested in
  // the reference construct (the modifiers of an instance are of other
  // categories, so the first construct of the reference's own category is it).
  for (const auto &c : n.children)
    if (nodeSpec(c->kind).category == category) return c.get();
  error(n.loc, "internal error: a " + std::string(categoryName(category)) +
                   " reference without a declaration or template");
  return nullptr;
}

bool SceneConverter::enter(uint32_t loc) {
  if (depth_ >= kMaxDepth) {
    if (!depthReported_) error(loc, "declarations refer to each other more than " +
                                        std::to_string(kMaxDepth) + " deep");
    depthReported_ = true;
    return false;
  }
  ++depth_;
  return true;
}

// ---------------------------------------------------------------- materials

Material SceneConverter::material(const Node &n) {
  if (nodeSpec(n.kind).syntax == Syntax::Reference) {
    const Node *base = referenced(n, Category::Material);
    if (!base || !enter(n.loc)) return Material{};
    Material m = material(*base);
    leave();
    return m;
  }
  Material m;
  m.diffusion = vecOr(n, Field::Diffusion, m.diffusion);
  m.specular = vecOr(n, Field::Specular, m.specular);
  m.reflection = vecOr(n, Field::Reflection, m.reflection);
  m.transparency = vecOr(n, Field::Transparency, m.transparency);
  m.angularReflectivity = numOr(n, Field::AngularReflectivity, m.angularReflectivity);
  m.brightness = numOr(n, Field::Brightness, m.brightness);
  m.refractionIndex = numOr(n, Field::RefractionIndex, m.refractionIndex);
  m.absorptivity = numOr(n, Field::Absorptivity, m.absorptivity);
  if (const Node *metal = n.firstChild(Field::MetallicityField)) {
    m.metallicity = numOr(*metal, Field::MetalCoefficient, 0);
    m.metallicityAngular = numOr(*metal, Field::MetalAngular, 0);
  }
  return m;
}

// ---------------------------------------------------------------- maps and noise

ColorMap SceneConverter::colorMap(const Node &n) {
  ColorMap map;
  for (const auto &c : n.children)
    if (c->kind == NodeKind::ColorMapItem)
      map.items.push_back({numOr(*c, Field::MapPosition, 0), vecOr(*c, Field::Color)});
  std::stable_sort(map.items.begin(), map.items.end(),
                   [](const ColorMap::Item &a, const ColorMap::Item &b) { return a.position < b.position; });
  map.interpolation = static_cast<Interpolation>(std::min<uint32_t>(enumOr(n, Field::Interpolation, 0), 2));
  if (map.items.empty()) error(n.loc, "the color map has no items");
  return map;
}

HeightMap SceneConverter::heightMap(const Node &n) {
  HeightMap map;
  for (const auto &c : n.children)
    if (c->kind == NodeKind::HeightMapItem)
      map.items.push_back({numOr(*c, Field::MapPosition, 0), numOr(*c, Field::Value, 0)});
  std::stable_sort(map.items.begin(), map.items.end(),
                   [](const HeightMap::Item &a, const HeightMap::Item &b) { return a.position < b.position; });
  map.interpolation = static_cast<Interpolation>(std::min<uint32_t>(enumOr(n, Field::Interpolation, 0), 2));
  if (map.items.empty()) error(n.loc, "the height map has no items");
  return map;
}

std::optional<Noise> SceneConverter::noise(const Node *n) {
  if (!n) return std::nullopt;
  Noise z;
  z.amplitude = numOr(*n, Field::Amplitude, 0);
  z.periodicity = numOr(*n, Field::Periodicity, 0);
  double octaves = numOr(*n, Field::Octaves, 1);
  if (z.amplitude < 0)
    error(locOf(*n, Field::Amplitude), "the noise amplitude must not be negative (" + formatNumber(z.amplitude) + ")");
  if (z.periodicity < 0)
    error(locOf(*n, Field::Periodicity),
          "the noise periodicity must not be negative (" + formatNumber(z.periodicity) + ")");
  if (!(octaves >= 1 && octaves <= 20 && octaves == std::floor(octaves))) {
    error(locOf(*n, Field::Octaves),
          "the number of noise octaves must be a whole number from 1 to 20, not " + formatNumber(octaves));
    octaves = 1;
  }
  z.octaves = static_cast<int>(octaves);
  z.positive = enumOr(*n, Field::Range, 0) == 1;
  z.interpolation = enumOr(*n, Field::Interpolation, 0) == 1 ? Interpolation::Cosine : Interpolation::Linear;
  z.blur = enumOr(*n, Field::Blur, 0) != 0;
  return z;
}

TextureFunction SceneConverter::function(const Node &n) {
  TextureFunction f;
  const Value *v = n.find(Field::Function);
  if (!v) return f;
  if (v->type == Value::Type::Fn) {
    f.kind = TextureFunction::Kind::User;
    f.userFunction = v->e;
    f.captures = v->captures();
  } else {
    // PredefFunction words in order: null, distance_x_axis … distance_near_int.
    f.kind = static_cast<TextureFunction::Kind>(1 + std::min<uint32_t>(v->e, 5));
  }
  return f;
}

// ---------------------------------------------------------------- files

std::optional<std::string> SceneConverter::resolveFile(std::string_view name, std::string_view what, uint32_t loc) {
  namespace fs = std::filesystem;
  auto isFile = [](const fs::path &p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  fs::path p{std::string(name)};
  if (!name.empty()) {
    if (p.is_absolute()) {
      if (isFile(p)) return p.lexically_normal().string();
    } else {
      // The scene's directory, -I and IMAGIN_PATH (in the order the driver
      // gives them), then the current directory.
      for (const std::string &dir : searchPath_) {
        fs::path q = fs::path(dir) / p;
        if (isFile(q)) return q.lexically_normal().string();
      }
      if (isFile(p)) return p.lexically_normal().string();
    }
  }
  std::string searched;
  if (!p.is_absolute()) {
    for (const std::string &dir : searchPath_) searched += dir + ", ";
    searched = " (searched " + searched + "and the current directory)";
  }
  error(loc, std::string(what) + " file '" + std::string(name) + "' was not found" + searched);
  return std::nullopt;
}

// ---------------------------------------------------------------- textures

void SceneConverter::textureLayers(const Node &n, TextureLayers &out) {
  if (layersReported_) return;   // past the limit: the scene has failed, stop early
  size_t first = out.size();
  if (n.kind == NodeKind::TextureComposite) {
    for (const auto &c : n.children)
      if (nodeSpec(c->kind).category == Category::Texture) textureLayers(*c, out);
  } else if (nodeSpec(n.kind).syntax == Syntax::Reference) {
    const Node *base = referenced(n, Category::Texture);
    if (!base || !enter(n.loc)) return;
    textureLayers(*base, out);
    leave();
  } else {
    if (out.size() >= kMaxLayers) {
      error(n.loc, "an object has more than " + std::to_string(kMaxLayers) + " texture layers");
      layersReported_ = true;
      return;
    }
    TextureLayer L{};
    L.loc.locId = n.loc;
    L.transform = transforms_(transformsOf(n));
    switch (n.kind) {
    case NodeKind::TextureSolid:
      L.kind = TextureLayer::Kind::Solid;
      L.color1 = vecOr(n, Field::Color);
      break;
    case NodeKind::TextureChecker:
    case NodeKind::TextureSurfaceChecker:
      L.kind = n.kind == NodeKind::TextureChecker ? TextureLayer::Kind::Checker
                                                  : TextureLayer::Kind::SurfaceChecker;
      L.color1 = vecOr(n, Field::Color1);
      {
        TexturePattern &p = L.pattern.edit();
        p.color2 = vecOr(n, Field::Color2);
        p.width = numOr(n, Field::Width, 1);
        if (!(p.width > 0))
          error(locOf(n, Field::Width), "the checker's tile width must be positive, not " + formatNumber(p.width));
      }
      break;
    case NodeKind::TextureColorMap:
    case NodeKind::TextureSurfaceColorMap: {
      L.kind = n.kind == NodeKind::TextureColorMap ? TextureLayer::Kind::ColorMap
                                                   : TextureLayer::Kind::SurfaceColorMap;
      TexturePattern &p = L.pattern.edit();
      const Node *map = n.firstChild(Field::ColorMapField);
      if (map) p.map = colorMap(*map);
      else error(n.loc, "internal error: a color map texture without its color map");
      p.function = function(n);
      p.noise = noise(n.firstChild(Field::NoiseField));
      break;
    }
    case NodeKind::TextureBitmap: {
      L.kind = TextureLayer::Kind::Bitmap;
      const Value *file = n.find(Field::File);
      TexturePattern &p = L.pattern.edit();
      p.file = resolveFile(file ? file->text() : std::string(), "bitmap", locOf(n, Field::File)).value_or("");
      p.resolution = numOr(n, Field::Resolution, p.resolution);
      p.mosaic = enumOr(n, Field::Mosaic, 0) != 0;
      p.interpolation = enumOr(n, Field::Interpolation, 0) == 1 ? Interpolation::Cosine : Interpolation::Linear;
      if (!(p.resolution > 0))
        error(locOf(n, Field::Resolution), "the bitmap resolution must be positive, not " + formatNumber(p.resolution));
      break;
    }
    default:
      error(n.loc, "internal error: not a texture");
      return;
    }
    out.push_back(std::move(L));
  }
  // The prefix written before this element (or on the object's modifier).
  if (out.size() > first) {
    if (const Value *op = n.find(Field::Operator))
      out[first].op = static_cast<TextureLayer::Op>(std::min<uint32_t>(op->e, 3));
    if (const Value *side = n.find(Field::Apply))
      for (size_t i = first; i < out.size(); ++i)
        out[i].side = side->e == 1 ? Side::CapsOnly : Side::SideOnly;
  }
}

// ---------------------------------------------------------------- bumps

void SceneConverter::bumpsLayers(const Node &n, std::vector<BumpsLayer> &out) {
  if (layersReported_) return;   // past the limit: the scene has failed, stop early
  size_t first = out.size();
  if (n.kind == NodeKind::BumpsComposite) {
    for (const auto &c : n.children)
      if (nodeSpec(c->kind).category == Category::Bumps) bumpsLayers(*c, out);
  } else if (nodeSpec(n.kind).syntax == Syntax::Reference) {
    const Node *base = referenced(n, Category::Bumps);
    if (!base || !enter(n.loc)) return;
    bumpsLayers(*base, out);
    leave();
  } else {
    if (out.size() >= kMaxLayers) {
      error(n.loc, "an object has more than " + std::to_string(kMaxLayers) + " bumps layers");
      layersReported_ = true;
      return;
    }
    BumpsLayer L{};
    L.loc.locId = n.loc;
    L.transform = transforms_(transformsOf(n));
    switch (n.kind) {
    case NodeKind::BumpsHeightMap:
    case NodeKind::BumpsSurfaceHeightMap: {
      L.kind = n.kind == NodeKind::BumpsHeightMap ? BumpsLayer::Kind::HeightMap
                                                  : BumpsLayer::Kind::SurfaceHeightMap;
      const Node *map = n.firstChild(Field::HeightMapField);
      if (map) L.map = heightMap(*map);
      else error(n.loc, "internal error: height map bumps without their height map");
      L.function = function(n);
      L.noise = noise(n.firstChild(Field::NoiseField));
      break;
    }
    case NodeKind::BumpsBitmap: {
      L.kind = BumpsLayer::Kind::Bitmap;
      const Value *file = n.find(Field::File);
      L.file = resolveFile(file ? file->text() : std::string(), "bitmap", locOf(n, Field::File)).value_or("");
      L.amplitude = numOr(n, Field::Amplitude, 0);
      L.resolution = numOr(n, Field::Resolution, L.resolution);
      L.mosaic = enumOr(n, Field::Mosaic, 0) != 0;
      L.interpolation = enumOr(n, Field::Interpolation, 0) == 1 ? Interpolation::Cosine : Interpolation::Linear;
      if (!(L.resolution > 0))
        error(locOf(n, Field::Resolution), "the bitmap resolution must be positive, not " + formatNumber(L.resolution));
      break;
    }
    default:
      error(n.loc, "internal error: not bumps");
      return;
    }
    out.push_back(std::move(L));
  }
  if (out.size() > first)
    if (const Value *side = n.find(Field::Apply))
      for (size_t i = first; i < out.size(); ++i)
        out[i].side = side->e == 1 ? Side::CapsOnly : Side::SideOnly;
}

} // namespace imagin
