// Cylinder (14.2.5) and cone (14.2.6): a truncated cone of revolution between
// a base and a cap center with a radius at each, closed by two disks or open.
// A cylinder is the case of equal radii. Closed ones are solids; open ones are
// surfaces (no volume for CSG).
#pragma once

#include "runtime/math/Frame.h"
#include "runtime/shapes/Shape.h"

namespace imagin {

class ConeShape final : public Shape {
public:
  ConeShape(Vec3 base, Vec3 cap, double baseRadius, double capRadius, bool closed);
  Bounds3 bounds() const override;
  bool isSolid() const override { return closed_; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  void intervals(const Ray &ray, IntervalList &out) const override;
  int convexInterval(const Ray &ray, Interval &out) const override;
  void crossings(const Ray &ray, HitList &out) const override;
  bool inside(Vec3 p) const override;
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  SurfacePoint surfaceNormal(Vec3 p, const Hit &hit) const override;
  bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const override;
  Vec3 onSurface(Vec3 p, const Hit &hit) const override;   // the end disks' planes

  enum Face : uint32_t { kSide = 0, kBaseCap = 1, kTopCap = 2 };

private:
  double radiusAt(double z) const { return r0_ + slope_ * z; }
  // Every crossing of the line, unsorted: emit(hit) for the side's roots,
  // then the base disk's, then the top disk's (the queries below rely on
  // this order only to break ties as a list of them would).
  template <class Emit> void forEachCrossing(const Ray &ray, Emit emit) const;

  Vec3 base_;
  Frame frame_;        // z along base -> cap
  double h_, r0_, r1_, slope_;
  bool closed_;
};

} // namespace imagin
