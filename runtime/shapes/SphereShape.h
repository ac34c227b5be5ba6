// Sphere (14.2.4).
#pragma once

#include "runtime/shapes/Shape.h"

namespace imagin {

class SphereShape final : public Shape {
public:
  SphereShape(Vec3 center, double radius) : c_(center), r_(radius) {}
  Bounds3 bounds() const override;
  bool isSolid() const override { return true; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  void intervals(const Ray &ray, IntervalList &out) const override;
  int convexInterval(const Ray &ray, Interval &out) const override;
  bool inside(Vec3 p) const override;
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  SurfacePoint surfaceNormal(Vec3 p, const Hit &hit) const override;
  bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const override;

private:
  // Both roots of the ray; false when the line misses or only touches.
  bool roots(const Ray &ray, double &t0, double &t1) const;
  Vec3 c_;
  double r_;
};

} // namespace imagin
