// Surface of revolution (14.2.8): a profile turned about the base -> cap axis.
// A solid when closed (caps at the base and the cap), a surface when open.
//
// Formulation (docs/curved.md): the profile is a spline of the SQUARED
// distance to the axis as a function of the height, r^2 = P_j(z) on segment j,
// a cubic Hermite through (z_i, r_i^2) and (z_{i+1}, r_{i+1}^2) whose end
// slopes are the Catmull-Rom differences of the neighbouring points (the first
// and last points are only control points). Positions must increase so that r^2
// is a function of z. On a ray x^2 + y^2 is quadratic and P_j(z(t)) cubic in t,
// so each segment gives a CUBIC ray equation x^2 + y^2 - P_j(z) = 0, solved by
// runtime/solvers on the part of the ray inside the segment's box, with the
// origin moved to that box's entry. (Splining r itself would give degree 6.)
// Where P_j < 0 the profile has crossed the axis: there is no surface there.
#pragma once

#include "runtime/math/Frame.h"
#include "runtime/scene/Scene.h"
#include "runtime/shapes/Shape.h"
#include "runtime/solvers/RootSolver.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace imagin {

class SorShape final : public Shape {
public:
  // profile: (position, distance) pairs, at least 4, positions strictly
  // increasing, distances >= 0 (makeSorShape checks); base != cap.
  SorShape(Vec3 base, Vec3 cap, const std::vector<std::pair<double, double>> &profile, bool closed,
           bool sturm);
  Bounds3 bounds() const override;
  bool isSolid() const override { return closed_; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  void intervals(const Ray &ray, IntervalList &out) const override;
  void crossings(const Ray &ray, HitList &out) const override;
  bool inside(Vec3 p) const override;
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  SurfacePoint surfaceNormal(Vec3 p, const Hit &hit) const override;
  // Sides: with u = r(z) phi and v = z, P(u, v) = (r cos(u / r), r sin(u / r), v),
  // so dP/du is the unit circumferential direction and
  // dP/dv = r' (e_rho - phi e_phi) + z (the exact derivative at constant u,
  // r' = P'(w) / 2r). Caps: the frame's x and y. False on the axis (r = 0).
  bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const override;

  // Every crossing (sides and caps) with tMin <= t <= tMax by the given solver
  // mode, sorted by t. For tests, bench/ and the stress suite.
  void roots(const Ray &ray, double tMin, double tMax, SolverMode mode, HitList &out) const;

  // r^2 of the profile at height z in [0, H] (object space, from the base);
  // negative where the profile has crossed the axis.
  double squaredRadiusAt(double z) const;
  double height() const { return height_; }
  double radiusBound() const { return rho_; }

  enum Face : uint32_t { kBaseCap = 0, kTopCap = 1, kFirstSide = 2 };

private:
  // roots(), or with firstOnly just each segment's smallest crossing (after
  // the exact root at the start of a ray leaving the surface); *incomplete is
  // then set when such a crossing is not beyond tMin.
  void crossingsOnRay(const Ray &ray, double tMin, double tMax, SolverMode mode, bool firstOnly, HitList &out,
                      bool *incomplete) const;

  struct Segment {
    double z0, z1;       // heights, z0 < z1
    double p[4];         // P(w) = p0 + p1 w + p2 w^2 + p3 w^3, w = z - z0
    double maxP;         // max of P on [0, z1 - z0]
    double rho;          // sqrt(max(maxP, 0)): the segment's radius bound
  };
  int segmentAt(double z) const;
  bool boxInterval(const Vec3 &o, const Vec3 &u, double rho, double z0, double z1, double &lo,
                   double &hi) const;

  Vec3 base_;
  Frame frame_;
  double height_;
  bool closed_, sturm_;
  std::vector<Segment> segments_;
  double rho_;             // radius bound of the whole surface
  double size_;            // max(rho, H): every tolerance is relative to it
  double baseR2_, capR2_;  // r^2 of the caps
};

// The surface of revolution of a scene object, or null with the reason
// (fewer than 4 points, positions not increasing, a negative distance, base
// equal to cap, a profile that never leaves the axis, non-finite values).
std::unique_ptr<Shape> makeSorShape(const Object &object, std::string &why);

} // namespace imagin
