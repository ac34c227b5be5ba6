// Infinite plane (14.2.1). A surface; as a CSG operand (which the language
// forbids, but the tracer tolerates) it is the half-space behind its normal.
#pragma once

#include "runtime/math/Frame.h"
#include "runtime/shapes/Shape.h"

namespace imagin {

// The crossing of a ray with the plane through p0 of unit normal n, with
// tMin < t < tMax: PlaneShape::intersect's arithmetic, inline so that the
// tracer's unbounded planes (SceneGeometry) are tested without a virtual call.
inline bool planeCrossing(Vec3 n, Vec3 p0, const Ray &ray, double tMin, double tMax, double &t) {
  double denom = dot(n, ray.dir);
  if (denom == 0) return false;
  double num = dot(n, p0 - ray.origin);
  // t = num / denom is positive only where both have one sign: a plane behind
  // the ray (a shadow ray going up from the floor's side) needs no division.
  if (tMin >= 0 && !(denom > 0 ? num > 0 : num < 0)) return false;
  double tc = num / denom;
  if (!(tc > tMin && tc < tMax)) return false;
  t = tc;
  return true;
}

class PlaneShape final : public Shape {
public:
  PlaneShape(Vec3 point, Vec3 normal);
  Bounds3 bounds() const override { return Bounds3::infinite(); }
  bool isSolid() const override { return false; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  Vec3 point() const { return p0_; }
  Vec3 normal() const { return frame_.z; }
  void intervals(const Ray &ray, IntervalList &out) const override;
  int convexInterval(const Ray &ray, Interval &out) const override;   // the half-space
  void crossings(const Ray &ray, HitList &out) const override;
  bool inside(Vec3 p) const override { return dot(p - p0_, frame_.z) < 0; }
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  Vec3 onSurface(Vec3 p, const Hit &) const override { return projectOntoPlane(p, frame_.z, offset_); }
  bool tangents(Vec3, const Hit &, Vec3 &dPdu, Vec3 &dPdv) const override {
    dPdu = frame_.x;
    dPdv = frame_.y;
    return true;
  }

private:
  Vec3 p0_;
  Frame frame_;   // z: unit normal
  double offset_;  // frame_.z . p0_
};

} // namespace imagin
