// Sphere: |p - c| = r.
#include "runtime/shapes/SphereShape.h"

#include <algorithm>
#include <cmath>

namespace imagin {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

Bounds3 SphereShape::bounds() const {
  Vec3 r{r_, r_, r_};
  return {c_ - r, c_ + r};
}

bool SphereShape::roots(const Ray &ray, double &t0, double &t1) const {
  Vec3 oc = ray.origin - c_;
  double a = dot(ray.dir, ray.dir);
  if (!(a > 0)) return false;
  double b = dot(oc, ray.dir);
  // Discriminant from the squared distance of the line to the center, which
  // does not cancel for a far origin (Haines et al., Ray Tracing Gems ch. 7).
  Vec3 l = oc - ray.dir * (b / a);
  double disc = a * (r_ * r_ - dot(l, l));
  if (!(disc > 0)) return false;
  double q = -(b + std::copysign(std::sqrt(disc), b));
  double c = dot(oc, oc) - r_ * r_;
  if (q == 0) return false;
  t0 = q / a;
  t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

bool SphereShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  double t0, t1;
  if (!roots(ray, t0, t1)) return false;
  double t = t0 > tMin ? t0 : t1;
  if (!(t > tMin && t < tMax)) return false;
  hit = {t, 0, 0};
  return true;
}

void SphereShape::intervals(const Ray &ray, IntervalList &out) const {
  Interval i;
  if (convexInterval(ray, i) == 1) out.push_back(i);
}

int SphereShape::convexInterval(const Ray &ray, Interval &out) const {
  double t0, t1;
  if (!roots(ray, t0, t1) || !(t0 < t1)) return 0;
  out = {{t0, 0, 0}, {t1, 0, 0}};
  return 1;
}

bool SphereShape::inside(Vec3 p) const {
  Vec3 d = p - c_;
  return dot(d, d) < r_ * r_;
}

SurfacePoint SphereShape::surfaceNormal(Vec3 p, const Hit &) const {
  SurfacePoint s;
  s.normal = p - c_;
  return s;
}

SurfacePoint SphereShape::surface(Vec3 p, const Hit &hit) const {
  Vec3 d = p - c_;
  SurfacePoint s;
  s.normal = d;
  double phi = std::atan2(d.y, d.x);
  if (phi < 0) phi += 2 * kPi;
  double len = length(d);
  double cz = len > 0 ? std::clamp(-d.z / len, -1.0, 1.0) : 1.0;
  s.u = r_ * phi;                 // along the parallel, from +x towards +y
  s.v = r_ * std::acos(cz);       // along the meridian, from the south pole
  s.part = 0;
  return s;
}

bool SphereShape::tangents(Vec3 p, const Hit &, Vec3 &dPdu, Vec3 &dPdv) const {
  // u and v are arc lengths: both tangents are unit vectors, along the
  // parallel and along the meridian towards the north pole.
  Vec3 d = p - c_;
  double rho = std::hypot(d.x, d.y);
  if (!(rho > 0)) return false;
  dPdu = {-d.y / rho, d.x / rho, 0};
  dPdv = normalize(cross(d, dPdu));
  return true;
}

} // namespace imagin
