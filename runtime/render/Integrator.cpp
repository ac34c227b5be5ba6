// The shading of one ray tree.
#include "runtime/render/Integrator.h"

#include "runtime/math/MaterialPow.h"
#include "runtime/render/Media.h"
#include "runtime/render/Optics.h"
#include "runtime/texture/LocalBase.h"
#include "runtime/texture/TextureEval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace imagin {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Called on every ray's result: the finite case inline, the repair apart.
[[gnu::always_inline]] inline Color sanitize(Color c) {
  if (isFinite(c)) [[likely]]
    return c;
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(c[i])) c[i] = 0;
  return c;
}

} // namespace

double surfaceOffset(Vec3 p, double travelled) {
  double scale = maxAbsComponent(p) + (std::isfinite(travelled) ? travelled : 0);
  return 1e-9 * scale + 1e-300;
}

unsigned tracerFeaturesOf(const Scene &scene, const SceneGeometry &geometry) {
  unsigned f = scene.fogs.empty() ? 0u : unsigned(kTraceFog);
  for (const auto &leaf : geometry.leaves()) {
    // The material and bumps that shade this leaf (an extraction's second
    // operand takes the first operand's).
    const Leaf &owner = *leaf->shading;
    if (maxComponent(owner.material().reflection) > 0) f |= kTraceReflection;
    if (maxComponent(owner.material().transparency) > 0) f |= kTraceTransparency;
    if (!owner.object->bumps.empty() || owner.object->bumpsShader >= 0) f |= kTraceBumps;
  }
  return f;
}

std::string tracerFeatureNames(unsigned features) {
  std::string s;
  auto add = [&](unsigned bit, const char *name) {
    if (features & bit) s += (s.empty() ? "" : "+") + std::string(name);
  };
  add(kTraceFog, "fog");
  add(kTraceReflection, "reflection");
  add(kTraceTransparency, "transparency");
  add(kTraceBumps, "bumps");
  return s.empty() ? "none" : s;
}

std::string tracerVariantSymbol(unsigned features) {
  std::string s = "img_tracer_" + tracerFeatureNames(features & kAllTracerFeatures);
  for (char &c : s)
    if (c == '+') c = '_';
  return s;
}

unsigned tracerFeaturesOfScene(const Scene &scene) {
  SceneGeometry geometry;
  geometry.buildLeaves(scene.objects);   // the leaves are what the rule reads: no BVH
  return tracerFeaturesOf(scene, geometry);
}

const ImgTracerVariant *resolveTracer(const ImgTracerVariant &linked, unsigned needed, std::string &error) {
  needed &= kAllTracerFeatures;
  if (linked.choices) return linked.choices[needed];
  if ((needed & ~linked.features) == 0 && linked.radiance) return &linked;
  error = "internal error: the scene needs the tracer features " + tracerFeatureNames(needed) +
          " but the compiled program links only the variant " + tracerVariantSymbol(linked.features);
  return nullptr;
}

Integrator::Integrator(const Scene &scene, const SceneGeometry &geometry, const RenderOptions &options,
                       const ImgTracerVariant &variant)
    : scene_(scene), geometry_(geometry), options_(options) {
  for (const Light &l : scene.lights) lights_.emplace_back(l);
  // About 16 shadow rays per light per pixel in all, stratified over the light's
  // extent by the (0,2)-sequence; more pixel samples need fewer each.
  int spp = std::max(1, options.spp);
  shadowSamples_ = std::max(1, (16 + spp - 1) / spp);
  features_ = variant.features;
  radiance_ = variant.radiance;
}

Color Integrator::radiance(const Ray &ray, const PixelSampler &sampler, uint32_t sampleIndex,
                           uint64_t &rays) const {
  return (this->*radiance_)(ray, sampler, sampleIndex, rays);
}

template <unsigned F>
Color Integrator::radianceOf(const Ray &ray, const PixelSampler &sampler, uint32_t sampleIndex,
                             uint64_t &rays) const {
  Context ctx{sampler, sampleIndex, rays};
  return sanitize(trace<F>(ray, 0, 1.0, Medium{}, ctx));
}

template <unsigned F>
Color Integrator::trace(const Ray &ray, int depth, double weight, Medium medium, Context &ctx) const {
  ++ctx.rays;
  SceneHit hit;
  Color c;
  double distance;
  if (geometry_.nearest(ray, 0, kInf, hit)) {
    distance = hit.t;   // directions are unit
    c = shade<F>(ray, hit, depth, weight, medium, ctx);
  } else {
    distance = kInf;
    c = backgroundColor(scene_.background, ray.dir);
  }
  if constexpr ((F & kTraceTransparency) != 0)
    if (medium.absorptivity > 0) c *= std::exp(-medium.absorptivity * distance);
  if constexpr ((F & kTraceFog) != 0)
    if (!medium.insideObject && !scene_.fogs.empty())
      c = applyFogs(scene_.fogs, c, ray.origin, ray.dir, distance);
  return sanitize(c);
}

template <unsigned F>
Color Integrator::shade(const Ray &ray, const SceneHit &hit, int depth, double weight, Medium medium,
                        Context &ctx) const {
  const Leaf &leaf = *hit.leaf;
  const LeafShape shape(leaf);
  const Leaf &owner = *leaf.shading;
  const Object &surfaceObject = *owner.object;
  const Material &m = owner.material();

  // Geometry at the hit.
  Vec3 p = ray.at(hit.t);
  // Onto the surface: textures evaluated on a face lying on a cell boundary
  // (a checker on the floor z = 0) must not see the rounding noise of o + t d.
  Vec3 pObject = shape->onSurface(leaf.identity ? p : leaf.toObject(ray).at(hit.t), hit.hit);
  if (leaf.identity) p = pObject;
  // (u, v) are read by the owner's textures and bumps, on this leaf's surface.
  const bool coords = owner.readsSurfaceCoords;
  SurfacePoint sp = coords ? shape->surface(pObject, hit.hit) : shape->surfaceNormal(pObject, hit.hit);
  Vec3 n = normalize(leaf.identity ? sp.normal : leaf.worldFromObject().normal(sp.normal));
  if (hit.flip) n = -n;
  if (!isFinite(n) || dot(n, n) == 0) n = -ray.dir;
  bool entering = dot(n, ray.dir) < 0;   // n is the outward normal of the solid

  ImgHit ih{};
  Vec3 pOwner = &owner == &leaf ? pObject : owner.worldFromObject().backward.point(p);
  for (int i = 0; i < 3; ++i) {
    ih.world[i] = p[i];
    ih.object[i] = pOwner[i];
    ih.normal[i] = n[i];
  }
  ih.surface[0] = sp.u;
  ih.surface[1] = sp.v;
  ih.part = sp.part;
  ih.object_id = leaf.id;
  // local_base: one surface coordinate system for an object with caps (LocalBase.h).
  Vec3 baseDu, baseDv;
  bool baseTangents = false;
  bool rebased = coords && &owner == &leaf && applyLocalBase(surfaceObject, ih, baseDu, baseDv, baseTangents);

  // Textures and bumps: the compiled shader when the scene has one, else the generic path.
  const ShaderTable *shaders = options_.shaders;
  Color tex;
  if (surfaceObject.textureShader >= 0 && shaders && uint32_t(surfaceObject.textureShader) < shaders->texture_count &&
      shaders->textures[surfaceObject.textureShader]) {
    double rgb[3] = {1, 1, 1};
    shaders->textures[surfaceObject.textureShader](&ih, rgb);
    tex = {rgb[0], rgb[1], rgb[2]};
  } else {
    tex = evaluateGenericTexture(surfaceObject.textures, ih, shaders);
  }
  tex = sanitize(tex);
  Vec3 shadingN = n;
  if constexpr ((F & kTraceBumps) != 0) {
  // Surface bumps need the tangents of (u, v), in the owner's object space;
  // computed only for a stack that reads them.
  auto surfaceTangents = [&](Vec3 &du, Vec3 &dv) {
    du = baseDu;
    dv = baseDv;
    bool have = rebased ? baseTangents : shape->tangents(pObject, hit.hit, du, dv);
    if (have && &owner != &leaf) {
      du = owner.worldFromObject().backward.vector(leaf.worldFromObject().forward.vector(du));
      dv = owner.worldFromObject().backward.vector(leaf.worldFromObject().forward.vector(dv));
    }
    return have;
  };
  if (surfaceObject.bumpsShader >= 0 && shaders && uint32_t(surfaceObject.bumpsShader) < shaders->bumps_count &&
      shaders->bumps[surfaceObject.bumpsShader]) {
    uint32_t index = uint32_t(surfaceObject.bumpsShader);
    bool wantsTangents = !shaders->bumps_tangents || index >= shaders->bumps_tangents_count ||
                         shaders->bumps_tangents[index] != 0;
    Vec3 du, dv;
    if (wantsTangents && surfaceTangents(du, dv)) {
      for (int i = 0; i < 3; ++i) {
        ih.du[i] = du[i];
        ih.dv[i] = dv[i];
      }
      ih.has_tangents = 1;
    }
    double nn[3] = {n.x, n.y, n.z};
    shaders->bumps[surfaceObject.bumpsShader](&ih, nn);
    shadingN = normalize(Vec3{nn[0], nn[1], nn[2]});
  } else if (!surfaceObject.bumps.empty()) {
    Vec3 du, dv;
    bool haveTangents = surfaceTangents(du, dv);
    shadingN = applyGenericBumps(surfaceObject.bumps, ih, owner.worldFromObject(), haveTangents ? &du : nullptr,
                                 haveTangents ? &dv : nullptr, shaders);
  }
  if (!isFinite(shadingN) || dot(shadingN, shadingN) == 0) shadingN = n;
  }
  // Both normals face the viewer from here on.
  Vec3 facing = entering ? n : -n;
  Vec3 ns = entering ? shadingN : -shadingN;
  Vec3 v = -ray.dir;
  double cosV = std::clamp(dot(ns, v), 0.0, 1.0);

  double eps = surfaceOffset(p, hit.t);
  Vec3 outside = p + facing * eps;   // the viewer's side of the surface
  Vec3 behind = p - facing * eps;

  // Metallicity tints every reflection but the Fresnel one of transparency.
  // With no metallicity and a non-negative exponent the power is in [0, 1]
  // and the product +0: the pow (a few percent of a render) is skipped, not
  // approximated.
  double metal = m.metallicity == 0 && m.metallicityAngular >= 0
                     ? 0.0
                     : std::clamp(m.metallicity * materialPow(cosV, m.metallicityAngular), 0.0, 1.0);
  // Likewise a black specular colour with an exponent in [0, 1e6] (the
  // power of a cosine is then finite) adds nothing.
  const bool specular = !(m.specular == Color{0, 0, 0} && m.brightness >= 0 && m.brightness <= 1e6);
  Color tint = Color{1, 1, 1} * (1 - metal) + tex * metal;

  Color c{0, 0, 0};
  Color diffuse = m.diffusion * tex;
  for (size_t li = 0; li < lights_.size(); ++li) {
    const LightModel &light = lights_[li];
    if (light.isAmbient()) {
      c += diffuse * light.ambient();
      continue;
    }
    int count = light.isSoft() ? shadowSamples_ : 1;
    Color sum{0, 0, 0};
    uint32_t pair = PixelSampler::lightPair(depth, int(li));
    for (int j = 0; j < count; ++j) {
      Sample2 s = light.isSoft() ? ctx.sampler.get(pair, ctx.sampleIndex * uint32_t(count) + uint32_t(j))
                                 : Sample2{0.5, 0.5};
      LightSample ls;
      if (!light.sample(outside, s, ls)) continue;
      double nl = dot(ns, ls.toLight);
      if (nl <= 0 || dot(facing, ls.toLight) <= 0) continue;
      ++ctx.rays;
      Color t = geometry_.transmittance({outside, ls.toLight}, 0, ls.distance);
      if (maxComponent(t) <= 0) continue;
      Color li_ = ls.radiance * t;
      Color lit = diffuse * nl;
      if (specular) {
        Vec3 r = reflect(-ls.toLight, ns);
        double cosR = maxNum(0.0, dot(r, v));
        // cos^b <= exp(-b (1 - cos)): past b (1 - cos) > 36 the highlight is
        // below 2^-52 of the light, under the rounding of the sum it would
        // join, and its pow (a few percent of a render) is not computed.
        if (!(m.brightness > 0 && m.brightness * (1 - cosR) > 36)) {
          double spec = materialPow(cosR, m.brightness);
          lit = lit + m.specular * tint * spec;
        }
      }
      sum += lit * li_;
    }
    c += sum / double(count);
  }

  if (depth >= options_.maxDepth) return c;

  // Mirror reflection.
  // (A black reflection colour with a non-negative exponent gives kr = 0,
  // which the cutoff drops: it is not computed.)
  if constexpr ((F & kTraceReflection) != 0) {
    if (!(m.reflection == Color{0, 0, 0} && m.angularReflectivity >= 0)) {
      Color kr = m.reflection * tint * materialPow(1 - cosV, m.angularReflectivity);
      double wr = weight * maxComponent(kr);
      if (wr > kCutoff) {
        Ray r{outside, normalize(reflect(ray.dir, ns))};
        c += kr * trace<F>(r, depth + 1, wr, medium, ctx);
      }
    }
  }

  // Transparency: Fresnel split between reflection and refraction.
  if constexpr ((F & kTraceTransparency) == 0) {
    (void)behind;
    return c;
  } else {
  const Color &kt = m.transparency;
  if (maxComponent(kt) > 0 && weight * maxComponent(kt) > kCutoff) {
    double ior = m.refractionIndex > 0 ? m.refractionIndex : 1;
    double n1 = entering ? 1 : ior, n2 = entering ? ior : 1;
    double f = fresnelDielectric(cosV, n1, n2);
    double wf = weight * maxComponent(kt) * f;
    if (wf > kCutoff) {
      Ray r{outside, normalize(reflect(ray.dir, ns))};
      c += kt * f * trace<F>(r, depth + 1, wf, medium, ctx);
    }
    double wt = weight * maxComponent(kt) * (1 - f);
    Vec3 dirT;
    // A surface without volume (triangle, plane, open cylinder) is a thin sheet:
    // light passes straight through it and stays in the medium it was in.
    bool thin = !shape->isSolid();
    bool transmits = thin ? (dirT = ray.dir, true) : refract(ray.dir, ns, n1 / n2, dirT);
    if (wt > kCutoff && transmits) {
      Medium next = thin ? medium : entering ? Medium{m.absorptivity, true} : Medium{};
      // Refracted rays leave from the far side of the surface.
      Ray r{dot(dirT, facing) < 0 ? behind : outside, dirT};
      c += kt * (1 - f) * trace<F>(r, depth + 1, wt, next, ctx);
    }
  }
  return c;
  }
}

} // namespace imagin

// The sixteen variants as C symbols, and the dispatcher over them. Each is
// its own data section (-fdata-sections): a render executable keeps the one
// its module names and the template instantiation it reaches, and
// --gc-sections drops the rest (with applyFogs, Fresnel and refraction when
// no kept variant calls them).
extern "C" {
#define IMAGIN_TRACER_VARIANT(name, bits) \
  extern const ImgTracerVariant name;     \
  const ImgTracerVariant name = {bits, &imagin::Integrator::radianceOf<bits>, nullptr};
IMAGIN_TRACER_VARIANT(img_tracer_none, 0u)
IMAGIN_TRACER_VARIANT(img_tracer_fog, 1u)
IMAGIN_TRACER_VARIANT(img_tracer_reflection, 2u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_reflection, 3u)
IMAGIN_TRACER_VARIANT(img_tracer_transparency, 4u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_transparency, 5u)
IMAGIN_TRACER_VARIANT(img_tracer_reflection_transparency, 6u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_reflection_transparency, 7u)
IMAGIN_TRACER_VARIANT(img_tracer_bumps, 8u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_bumps, 9u)
IMAGIN_TRACER_VARIANT(img_tracer_reflection_bumps, 10u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_reflection_bumps, 11u)
IMAGIN_TRACER_VARIANT(img_tracer_transparency_bumps, 12u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_transparency_bumps, 13u)
IMAGIN_TRACER_VARIANT(img_tracer_reflection_transparency_bumps, 14u)
IMAGIN_TRACER_VARIANT(img_tracer_fog_reflection_transparency_bumps, 15u)
#undef IMAGIN_TRACER_VARIANT

static const ImgTracerVariant *const kTracerChoices[] = {
    &img_tracer_none, &img_tracer_fog, &img_tracer_reflection, &img_tracer_fog_reflection,
    &img_tracer_transparency, &img_tracer_fog_transparency, &img_tracer_reflection_transparency,
    &img_tracer_fog_reflection_transparency, &img_tracer_bumps, &img_tracer_fog_bumps,
    &img_tracer_reflection_bumps, &img_tracer_fog_reflection_bumps, &img_tracer_transparency_bumps,
    &img_tracer_fog_transparency_bumps, &img_tracer_reflection_transparency_bumps,
    &img_tracer_fog_reflection_transparency_bumps};
static_assert(std::size(kTracerChoices) == imagin::kAllTracerFeatures + 1);

extern const ImgTracerVariant img_tracer_dispatch;
const ImgTracerVariant img_tracer_dispatch = {imagin::kAllTracerFeatures, nullptr, kTracerChoices};
}

namespace imagin {

std::span<const TracerSymbol> tracerSymbols() {
  // The names as the definitions above spell them (a unit test checks that
  // they are tracerVariantSymbol's).
#define IMAGIN_TRACER_SYMBOL(name) {#name, &name}
  static const TracerSymbol table[] = {
      IMAGIN_TRACER_SYMBOL(img_tracer_none), IMAGIN_TRACER_SYMBOL(img_tracer_fog),
      IMAGIN_TRACER_SYMBOL(img_tracer_reflection), IMAGIN_TRACER_SYMBOL(img_tracer_fog_reflection),
      IMAGIN_TRACER_SYMBOL(img_tracer_transparency), IMAGIN_TRACER_SYMBOL(img_tracer_fog_transparency),
      IMAGIN_TRACER_SYMBOL(img_tracer_reflection_transparency),
      IMAGIN_TRACER_SYMBOL(img_tracer_fog_reflection_transparency), IMAGIN_TRACER_SYMBOL(img_tracer_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_fog_bumps), IMAGIN_TRACER_SYMBOL(img_tracer_reflection_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_fog_reflection_bumps), IMAGIN_TRACER_SYMBOL(img_tracer_transparency_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_fog_transparency_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_reflection_transparency_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_fog_reflection_transparency_bumps),
      IMAGIN_TRACER_SYMBOL(img_tracer_dispatch)};
#undef IMAGIN_TRACER_SYMBOL
  static_assert(std::size(table) == kAllTracerFeatures + 2);
  return table;
}

} // namespace imagin
