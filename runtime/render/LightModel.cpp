// Light sampling.
#include "runtime/render/LightModel.h"

#include "runtime/math/Frame.h"
#include "runtime/math/Sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imagin {

namespace {
constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180; }

// Any frame around a unit vector (orientation irrelevant for sampling disks).
Frame frameAround(Vec3 n) { return frameFromAxis(n); }
} // namespace

LightModel::LightModel(const Light &light) : light_(light) {
  switch (light.kind) {
  case Light::Kind::Spot: {
    axis_ = normalize(light.lookAt - light.location);
    double op = std::clamp(light.opening, 0.0, 180.0), fo = std::clamp(light.falloff, 0.0, 180.0);
    if (fo < op) fo = op;
    openingRad_ = rad(op);
    falloffRad_ = rad(fo);
    cosOpening_ = std::cos(openingRad_);
    cosFalloff_ = std::cos(falloffRad_);
    soft_ = light.dimension > 0;
    break;
  }
  case Light::Kind::Punctual: soft_ = light.dimension > 0; break;
  case Light::Kind::Distant:
    axis_ = -normalize(light.direction);
    soft_ = light.dimension > 0;
    cosCone_ = std::cos(rad(std::clamp(light.dimension, 0.0, 180.0) / 2));
    coneFrame_ = frameAround(axis_);
    break;
  case Light::Kind::Ambient: break;
  }
}

double LightModel::fade(double intensity, double d, double f, double k) {
  if (!(f > 0)) return intensity;
  // pow(x, 1) is x exactly (the true result is a double, and the C
  // library's pow is within one ulp); fade_pow 1 is the common case.
  double r = k == 1 ? d / f : std::pow(d / f, k);
  double v = 2 * intensity / (1 + r);
  return std::isfinite(v) ? v : 0;
}

double LightModel::spotFactor(Vec3 fromLight) const {
  double c = dot(normalize(fromLight), axis_);
  if (c >= cosOpening_) return 1;
  if (c <= cosFalloff_) return 0;
  double angle = std::acos(std::clamp(c, -1.0, 1.0));
  double x = (angle - openingRad_) / (falloffRad_ - openingRad_);   // 0 at opening, 1 at falloff
  x = std::clamp(x, 0.0, 1.0);
  if (light_.interpolation == Interpolation::Cosine) return (1 + std::cos(kPi * x)) / 2;
  return 1 - x;
}

bool LightModel::sample(Vec3 p, Sample2 s, LightSample &out) const {
  const Light &l = light_;
  if (l.kind == Light::Kind::Ambient) return false;
  if (l.kind == Light::Kind::Distant) {
    Vec3 dir = axis_;
    if (soft_) dir = normalize(coneFrame_.toWorld(squareToCone(s, cosCone_)));
    out = {dir, std::numeric_limits<double>::infinity(), l.color * l.intensity};
    return true;
  }
  Vec3 toCenter = l.location - p;
  double dCenter = length(toCenter);
  if (!(dCenter > 0)) return false;
  double intensity = fade(l.intensity, dCenter, l.fadeDistance, l.fadePower);
  if (l.kind == Light::Kind::Spot) {
    intensity *= spotFactor(-toCenter);
    if (!(intensity > 0)) return false;
  }
  if (!soft_) {   // the centre is the target: its distance is known
    out = {toCenter / dCenter, dCenter, l.color * intensity};
    return true;
  }
  // The disk the sphere presents to p (its silhouette, for p well outside it).
  double dx, dy;
  squareToDisk(s, dx, dy);
  Frame f = frameAround(toCenter / dCenter);
  Vec3 target = l.location + (f.x * dx + f.y * dy) * l.dimension;
  Vec3 d = target - p;
  double dist = length(d);
  if (!(dist > 0)) return false;
  out = {d / dist, dist, l.color * intensity};
  return true;
}

} // namespace imagin
