// Torus (14.2.9): the points at distance `internalRadius` from the circle of
// radius `radius` around `center` in the plane perpendicular to `normal`.
// A solid (usable in CSG).
//
// Intersection: the ray is carried into the torus's canonical frame (axis +z,
// unit direction), its origin moved to where it enters the torus's box, and
// the quartic in the distance from there is solved on the box's interval by
// runtime/solvers/ — closed form with fall-back, the robust isolation with
// `sturm on`, double-double in the reference mode. A ray whose origin lies on
// the surface (within rounding) has that root removed by exact deflation
// instead of relying on an offset.
#pragma once

#include "runtime/math/Frame.h"
#include "runtime/scene/Scene.h"
#include "runtime/shapes/Shape.h"
#include "runtime/solvers/RootSolver.h"

#include <memory>
#include <string>

namespace imagin {

class TorusShape final : public Shape {
public:
  // normal: nonzero, any length; 0 < internalRadius < radius.
  TorusShape(Vec3 center, Vec3 normal, double radius, double internalRadius, bool sturm);
  Bounds3 bounds() const override;
  bool isSolid() const override { return true; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  void intervals(const Ray &ray, IntervalList &out) const override;
  bool inside(Vec3 p) const override;
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  SurfacePoint surfaceNormal(Vec3 p, const Hit &hit) const override;
  // dP/du = (rho / R) e_phi along the core circle, dP/dv unit around the tube
  // (surface bumps; added for the textures issue).
  bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const override;

  // Every crossing with tMin <= t <= tMax (sorted, a tangent root twice) by
  // the given solver mode; roots needs room for 4. For tests, bench/ and the
  // stress suite, which compare the modes ray by ray.
  int roots(const Ray &ray, double tMin, double tMax, SolverMode mode, double roots[4]) const;

private:
  // roots(), or with firstOnly just the smallest crossing (preceded by the
  // exact root at the start of a ray leaving the surface).
  int crossingsOnRay(const Ray &ray, double tMin, double tMax, SolverMode mode, bool firstOnly, double out[4]) const;

  Vec3 center_;
  Frame frame_;        // z along the normal
  double R_, r_;
  bool sturm_;
};

// The torus of a scene object, or null with the reason (internal radius not
// below the radius, a radius not positive, a zero normal, non-finite values).
std::unique_ptr<Shape> makeTorusShape(const Object &object, std::string &why);

} // namespace imagin
