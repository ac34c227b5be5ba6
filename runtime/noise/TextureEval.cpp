// Generic texture and bumps functions (TextureEval.h, docs/textures.md).
#include "runtime/noise/TextureEval.h"

#include "runtime/abi/ShaderABI.h"
#include "runtime/noise/MapEval.h"
#include "runtime/noise/Noise.h"
#include "runtime/scene/Scene.h"

#include <cmath>

namespace {

void setGradient(double grad[3], double gx, double gy, double gz) {
  if (!grad) return;
  grad[0] = gx;
  grad[1] = gy;
  grad[2] = gz;
}

// sqrt(sum c_i^2) and its gradient c_i / d (0 at d = 0, where the distance has
// no derivative).
double distance(double cx, double cy, double cz, double grad[3]) {
  double d = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (d > 0) setGradient(grad, cx / d, cy / d, cz / d);
  else setGradient(grad, 0, 0, 0);
  return d;
}

// round() rounds half away from zero, as NOTES.md settles for distance_near_int.
double offsetFromNearestInteger(double c) { return c - std::round(c); }

bool finite3(const imagin::Vec3 &v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

extern "C" double img_texture_predefined(int32_t kind, double x, double y, double z, double grad[3]) {
  double v = 0;
  setGradient(grad, 0, 0, 0);
  switch (kind) {
  case IMG_FN_IDENTITY:
    v = x;
    setGradient(grad, 1, 0, 0);
    break;
  case IMG_FN_NULL: break;
  case IMG_FN_DISTANCE_X_AXIS: v = distance(0, y, z, grad); break;
  case IMG_FN_DISTANCE_Y_AXIS: v = distance(x, 0, z, grad); break;
  case IMG_FN_DISTANCE_Z_AXIS: v = distance(x, y, 0, grad); break;
  case IMG_FN_DISTANCE_ORIGIN: v = distance(x, y, z, grad); break;
  case IMG_FN_DISTANCE_NEAR_INT:
    // round() is piecewise constant: the gradient is that of the distance to
    // the nearest lattice point (undefined on the half-integer planes, where
    // the nearest point jumps; the formula picks the side round() picks).
    v = distance(offsetFromNearestInteger(x), offsetFromNearestInteger(y), offsetFromNearestInteger(z), grad);
    break;
  default: break;
  }
  if (!std::isfinite(v)) {
    setGradient(grad, 0, 0, 0);
    return 0;   // a non-finite result counts as 0 in per-hit code (NOTES.md)
  }
  if (grad)
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(grad[i])) grad[i] = 0;
  return v;
}

extern "C" void img_perturb_normal(const double n[3], const double g[3], double out[3]) {
  double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  double p[3];
  for (int i = 0; i < 3; ++i) p[i] = n[i] - (g[i] - gn * n[i]);   // n minus the tangential gradient
  double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  if (!(len > 0) || !std::isfinite(len)) {
    for (int i = 0; i < 3; ++i) out[i] = n[i];
    return;
  }
  for (int i = 0; i < 3; ++i) out[i] = p[i] / len;
}

extern "C" void img_surface_gradient(double dEdu, double dEdv, const double dPdu[3], const double dPdv[3],
                                     double out[3]) {
  // g = a a_u + b a_v with [a b]^T = G^-1 [dE/du dE/dv]^T, G the metric of (dP/du, dP/dv).
  double guu = 0, guv = 0, gvv = 0;
  for (int i = 0; i < 3; ++i) {
    guu += dPdu[i] * dPdu[i];
    guv += dPdu[i] * dPdv[i];
    gvv += dPdv[i] * dPdv[i];
  }
  double det = guu * gvv - guv * guv;
  // Parallel or vanishing tangents (a pole): no usable frame.
  if (!(det > 1e-24 * guu * gvv) || !std::isfinite(det)) {
    out[0] = out[1] = out[2] = 0;
    return;
  }
  double a = (gvv * dEdu - guv * dEdv) / det;
  double b = (guu * dEdv - guv * dEdu) / det;
  for (int i = 0; i < 3; ++i) {
    out[i] = a * dPdu[i] + b * dPdv[i];
    if (!std::isfinite(out[i])) out[i] = 0;
  }
}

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

double callUser(const TextureFunction &f, Vec3 q, const ShaderTable *shaders) {
  if (!shaders || f.userFunction >= shaders->user_count || !shaders->user_functions ||
      !shaders->user_functions[f.userFunction])
    return 0;
  double v = shaders->user_functions[f.userFunction](q.x, q.y, q.z, f.captures.data());
  return std::isfinite(v) ? v : 0;
}

} // namespace

double textureFunctionValue(const TextureFunction &f, Vec3 q, const ShaderTable *shaders, Vec3 *gradient) {
  if (f.kind != TextureFunction::Kind::User) {
    double g[3];
    double v = img_texture_predefined(static_cast<int32_t>(f.kind), q.x, q.y, q.z, gradient ? g : nullptr);
    if (gradient) *gradient = {g[0], g[1], g[2]};
    return v;
  }
  double v = callUser(f, q, shaders);
  if (gradient && shaders && f.userFunction < shaders->user_gradient_count && shaders->user_gradients &&
      shaders->user_gradients[f.userFunction]) {
    // The compiled forward-mode gradient (compiler/codegen/ForwardDiff.h),
    // the one a compiled bumps shader uses too.
    double g[3];
    shaders->user_gradients[f.userFunction](q.x, q.y, q.z, f.captures.data(), g);
    Vec3 gv{g[0], g[1], g[2]};
    *gradient = finite3(gv) ? gv : Vec3{};
  } else if (gradient) {
    // No compiled gradient (a table without one, or none at all): central
    // differences, step relative to the coordinate's magnitude.
    Vec3 g;
    for (int i = 0; i < 3; ++i) {
      double h = 1e-6 * std::fmax(1.0, std::fabs(q[i]));
      Vec3 plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      g[i] = (callUser(f, plus, shaders) - callUser(f, minus, shaders)) / (plus[i] - minus[i]);
    }
    *gradient = finite3(g) ? g : Vec3{};
  }
  return v;
}

double mapInput(const TextureFunction &f, const Noise *noiseParams, Vec3 q, const ShaderTable *shaders,
                Vec3 *gradient) {
  double v = textureFunctionValue(f, q, shaders, gradient);
  if (noiseParams) {
    if (gradient) {
      Vec3 g;
      v += noise(*noiseParams, q, g);
      *gradient += g;
    } else {
      v += noise(*noiseParams, q);
    }
  }
  return v;
}

Vec3 texturePoint(const Transform &layerTransform, bool surface, const ImgHit &hit) {
  Vec3 p = surface ? Vec3{hit.surface[0], hit.surface[1], 0} : Vec3{hit.object[0], hit.object[1], hit.object[2]};
  Vec3 q = layerTransform.backward.point(p);
  if (surface) q.z = 0;
  return q;
}

Color colorMapLayerColor(const TextureLayer &layer, const ImgHit &hit, const ShaderTable *shaders) {
  bool surface = layer.kind == TextureLayer::Kind::SurfaceColorMap;
  Vec3 q = texturePoint(layer.transform, surface, hit);
  const TexturePattern &p = *layer.pattern;
  double v = mapInput(p.function, p.noise ? &*p.noise : nullptr, q, shaders);
  return evalColorMap(p.map, v);
}

double bumpsLayerElevation(const BumpsLayer &layer, const ImgHit &hit, const SurfaceTangents *tangents,
                           const ShaderTable *shaders, Vec3 *gradientObject) {
  if (layer.kind == BumpsLayer::Kind::Bitmap) return 0;
  bool surface = layer.kind == BumpsLayer::Kind::SurfaceHeightMap;
  Vec3 q = texturePoint(layer.transform, surface, hit);
  Vec3 gq;
  double v = mapInput(layer.function, layer.noise ? &*layer.noise : nullptr, q, shaders,
                      gradientObject ? &gq : nullptr);
  double slope = 0;
  double elevation = evalHeightMap(layer.map, v, gradientObject ? &slope : nullptr);
  if (!std::isfinite(elevation)) elevation = 0;
  if (!gradientObject) return elevation;

  // Gradients are covectors: q = backward(p) gives grad_p = backward^T grad_q.
  Vec3 gradQ = gq * slope;
  Vec3 g = surface ? surfaceGradientToObject(gradQ, layer.transform, tangents)
                   : layer.transform->backward.transposedVector(gradQ);
  if (finite3(g)) *gradientObject += g;
  return elevation;
}

Vec3 surfaceGradientToObject(Vec3 gradQ, const Transform &layerTransform, const SurfaceTangents *tangents) {
  if (!tangents) return {};
  gradQ.z = 0;   // q.z is held at 0: F's z-derivative does not count
  Vec3 gradSurface = layerTransform.backward.transposedVector(gradQ);
  double du[3] = {tangents->dPdu.x, tangents->dPdu.y, tangents->dPdu.z};
  double dv[3] = {tangents->dPdv.x, tangents->dPdv.y, tangents->dPdv.z};
  double out[3];
  img_surface_gradient(gradSurface.x, gradSurface.y, du, dv, out);
  Vec3 g{out[0], out[1], out[2]};
  return finite3(g) ? g : Vec3{};
}

Vec3 perturbNormal(Vec3 n, Vec3 gradientWorld) {
  double nn[3] = {n.x, n.y, n.z}, g[3] = {gradientWorld.x, gradientWorld.y, gradientWorld.z}, out[3];
  img_perturb_normal(nn, g, out);
  return {out[0], out[1], out[2]};
}

Vec3 bumpedNormal(const std::vector<BumpsLayer> &layers, const ImgHit &hit, const Transform &worldFromObject,
                  const SurfaceTangents *tangents, const ShaderTable *shaders) {
  Vec3 n{hit.normal[0], hit.normal[1], hit.normal[2]};
  Vec3 g;
  bool any = false;
  for (const BumpsLayer &layer : layers)
    if (applies(layer.side, hit.part)) {
      bumpsLayerElevation(layer, hit, tangents, shaders, &g);
      any = true;
    }
  if (!any) return n;
  return perturbObjectNormal(hit, worldFromObject, g);
}

Vec3 perturbObjectNormal(const ImgHit &hit, const Transform &worldFromObject, Vec3 g) {
  Vec3 n{hit.normal[0], hit.normal[1], hit.normal[2]};
  if (!finite3(g) || (g.x == 0 && g.y == 0 && g.z == 0)) return n;
  // Normals map from world to object space by the transpose of the forward
  // linear part (the inverse of the inverse transpose), and back by the
  // transpose of the backward one.
  Vec3 nObject = normalize(worldFromObject.forward.transposedVector(n));
  Vec3 bumped = normalize(worldFromObject.normal(perturbNormal(nObject, g)));
  return finite3(bumped) && dot(bumped, bumped) > 0 ? bumped : n;
}

} // namespace imagin
