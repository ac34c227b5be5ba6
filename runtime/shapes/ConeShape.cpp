// Truncated cone of revolution x^2 + y^2 = (r0 + s z)^2, 0 <= z <= h, in the
// frame of its axis (Frame.h), with optional end disks.
#include "runtime/shapes/ConeShape.h"

#include <algorithm>
#include <cmath>

namespace imagin {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

ConeShape::ConeShape(Vec3 base, Vec3 cap, double baseRadius, double capRadius, bool closed)
    : base_(base), closed_(closed) {
  Vec3 axis = cap - base;
  h_ = length(axis);
  frame_ = frameFromAxis(axis / h_);
  r0_ = baseRadius;
  r1_ = capRadius;
  slope_ = (r1_ - r0_) / h_;
}

Bounds3 ConeShape::bounds() const {
  Bounds3 b;
  Vec3 a = frame_.z;
  Vec3 cap = base_ + a * h_;
  // A disk of radius r about axis a extends r * sqrt(1 - a_i^2) along axis i.
  Vec3 e{std::sqrt(std::fmax(0.0, 1 - a.x * a.x)), std::sqrt(std::fmax(0.0, 1 - a.y * a.y)),
         std::sqrt(std::fmax(0.0, 1 - a.z * a.z))};
  b.extend(base_ - e * r0_);
  b.extend(base_ + e * r0_);
  b.extend(cap - e * r1_);
  b.extend(cap + e * r1_);
  return b;
}

template <class Emit> void ConeShape::forEachCrossing(const Ray &ray, Emit emit) const {
  Vec3 o = frame_.toLocal(ray.origin - base_);
  Vec3 d = frame_.toLocal(ray.dir);
  double s = slope_;
  double ro = r0_ + s * o.z;   // radius of the cone at the origin's height
  double a = d.x * d.x + d.y * d.y - s * s * d.z * d.z;
  double b = o.x * d.x + o.y * d.y - s * d.z * ro;
  double c = o.x * o.x + o.y * o.y - ro * ro;
  double t0, t1;
  int n = 0;
  if (a != 0) {
    n = solveQuadraticHalfB(a, b, c, t0, t1);
    if (n == 2 && t0 == t1) n = 0;   // tangent: no crossing
  } else if (b != 0) {
    // A ray parallel to a generating line of the cone crosses it once.
    t0 = -c / (2 * b);
    n = 1;
  }
  for (int i = 0; i < n; ++i) {
    double t = i == 0 ? t0 : t1;
    double z = o.z + t * d.z;
    if (z >= 0 && z <= h_ && radiusAt(z) >= 0) emit(Hit{t, 0, kSide});
  }
  if (closed_ && d.z != 0) {
    for (int k = 0; k < 2; ++k) {
      double zc = k == 0 ? 0 : h_, rc = k == 0 ? r0_ : r1_;
      if (!(rc > 0)) continue;
      double t = (zc - o.z) / d.z;
      double x = o.x + t * d.x, y = o.y + t * d.y;
      if (x * x + y * y <= rc * rc) emit(Hit{t, 1, k == 0 ? kBaseCap : kTopCap});
    }
  }
}

bool ConeShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  bool found = false;
  forEachCrossing(ray, [&](const Hit &h) {
    if (h.t > tMin && h.t < tMax) {
      tMax = h.t;
      hit = h;
      found = true;
    }
  });
  return found;
}

void ConeShape::intervals(const Ray &ray, IntervalList &out) const {
  Interval i;
  if (convexInterval(ray, i) == 1) out.push_back(i);
}

int ConeShape::convexInterval(const Ray &ray, Interval &out) const {
  if (!closed_) return 0;
  // The solid is convex: the line is inside between its first and last
  // crossing (the earliest listed of equal ones).
  int count = 0;
  Hit first, last;
  forEachCrossing(ray, [&](const Hit &h) {
    if (count++ == 0) {
      first = last = h;
      return;
    }
    if (h.t < first.t) first = h;
    if (h.t > last.t) last = h;
  });
  if (count < 2 || !(first.t < last.t)) return 0;
  out = {first, last};
  return 1;
}

void ConeShape::crossings(const Ray &ray, HitList &out) const {
  HitList all;
  forEachCrossing(ray, [&](const Hit &h) { all.push_back(h); });
  std::sort(all.begin(), all.end(), [](const Hit &a, const Hit &b) { return a.t < b.t; });
  for (const Hit &h : all) out.push_back(h);
}

bool ConeShape::inside(Vec3 p) const {
  Vec3 q = frame_.toLocal(p - base_);
  if (!(q.z > 0 && q.z < h_)) return false;
  double r = radiusAt(q.z);
  return q.x * q.x + q.y * q.y < r * r;
}

SurfacePoint ConeShape::surfaceNormal(Vec3 p, const Hit &hit) const {
  SurfacePoint s;
  if (hit.face == kSide) {
    Vec3 q = frame_.toLocal(p - base_);
    s.normal = frame_.toWorld({q.x, q.y, -slope_ * radiusAt(std::clamp(q.z, 0.0, h_))});
  } else {
    s.normal = hit.face == kBaseCap ? -frame_.z : frame_.z;
    s.part = 1;
  }
  return s;
}

SurfacePoint ConeShape::surface(Vec3 p, const Hit &hit) const {
  Vec3 q = frame_.toLocal(p - base_);
  SurfacePoint s;
  if (hit.face == kSide) {
    double z = std::clamp(q.z, 0.0, h_);
    s.normal = frame_.toWorld({q.x, q.y, -slope_ * radiusAt(z)});
    double phi = std::atan2(q.y, q.x);
    if (phi < 0) phi += 2 * kPi;
    s.u = radiusAt(z) * phi;                            // along the circumference
    s.v = z * std::sqrt(1 + slope_ * slope_);           // along the slant, from the base
    s.part = 0;
  } else {
    s.normal = hit.face == kBaseCap ? -frame_.z : frame_.z;
    s.u = q.x;
    s.v = q.y;
    s.part = 1;
  }
  return s;
}

Vec3 ConeShape::onSurface(Vec3 p, const Hit &hit) const {
  if (hit.face == kSide) return p;
  Vec3 center = hit.face == kBaseCap ? base_ : base_ + frame_.z * h_;
  return projectOntoPlane(p, frame_.z, dot(frame_.z, center));
}

bool ConeShape::tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const {
  Vec3 q = frame_.toLocal(p - base_);
  if (hit.face != kSide) {
    dPdu = frame_.x;
    dPdv = frame_.y;
    return true;
  }
  double rho = std::hypot(q.x, q.y);
  if (!(rho > 0)) return false;
  // u = r(z) φ: along the circumference at fixed height; v along the slant.
  dPdu = frame_.toWorld({-q.y / rho, q.x / rho, 0});
  dPdv = normalize(frame_.toWorld({q.x / rho * slope_, q.y / rho * slope_, 1}));
  return true;
}

} // namespace imagin
