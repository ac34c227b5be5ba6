// Infinite plane n . (p - p0) = 0.
#include "runtime/shapes/PlaneShape.h"

#include <cmath>
#include <limits>

namespace imagin {

PlaneShape::PlaneShape(Vec3 point, Vec3 normal)
    : p0_(point), frame_(frameFromAxis(normalize(normal))), offset_(dot(frame_.z, p0_)) {}

bool PlaneShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  double t;
  if (!planeCrossing(frame_.z, p0_, ray, tMin, tMax, t)) return false;
  hit = {t, 0, 0};
  return true;
}

void PlaneShape::intervals(const Ray &ray, IntervalList &out) const {
  Interval i;
  if (convexInterval(ray, i) == 1) out.push_back(i);
}

int PlaneShape::convexInterval(const Ray &ray, Interval &out) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double denom = dot(frame_.z, ray.dir);
  if (denom == 0) {
    if (!inside(ray.origin)) return 0;
    out = {{-kInf, 0, 0}, {kInf, 0, 0}};
    return 1;
  }
  double t = dot(frame_.z, p0_ - ray.origin) / denom;
  if (denom < 0) out = {{t, 0, 0}, {kInf, 0, 0}};
  else out = {{-kInf, 0, 0}, {t, 0, 0}};
  return 1;
}

void PlaneShape::crossings(const Ray &ray, HitList &out) const {
  double denom = dot(frame_.z, ray.dir);
  if (denom != 0) out.push_back({dot(frame_.z, p0_ - ray.origin) / denom, 0, 0});
}

SurfacePoint PlaneShape::surface(Vec3 p, const Hit &) const {
  SurfacePoint s;
  s.normal = frame_.z;
  s.u = dot(p - p0_, frame_.x);
  s.v = dot(p - p0_, frame_.y);
  return s;
}

} // namespace imagin
