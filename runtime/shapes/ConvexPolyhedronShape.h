// Faceted solids (14.3): box, parallelepiped, pyramid3, pyramid4 and
// triangular prism are all convex polyhedra, intersected as the intersection
// of the half-spaces of their faces (Kay-Kajiya / Cyrus-Beck clipping): exact,
// branch-light, and it gives the entering and leaving face at once.
#pragma once

#include "runtime/shapes/Shape.h"

#include <vector>

namespace imagin {

class ConvexPolyhedronShape final : public Shape {
public:
  // Faces are loops of vertex indices; their orientation is fixed here so that
  // every normal points outward (away from the centroid).
  ConvexPolyhedronShape(std::vector<Vec3> vertices, const std::vector<std::vector<int>> &faces);

  Bounds3 bounds() const override { return bounds_; }
  bool isSolid() const override { return true; }
  bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const override;
  void intervals(const Ray &ray, IntervalList &out) const override;
  int convexInterval(const Ray &ray, Interval &out) const override { return clip(ray, out.enter, out.leave) ? 1 : 0; }
  bool inside(Vec3 p) const override;
  SurfacePoint surface(Vec3 p, const Hit &hit) const override;
  bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const override;
  Vec3 onSurface(Vec3 p, const Hit &hit) const override;

  // The solids of chapter 14.3 (docs/primitives.md gives the vertex conventions).
  static ConvexPolyhedronShape box(Vec3 origin, double length, double width, double height);
  static ConvexPolyhedronShape parallelepiped(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);
  static ConvexPolyhedronShape pyramid3(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);
  static ConvexPolyhedronShape pyramid4(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);
  static ConvexPolyhedronShape triangularPrism(Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3);

private:
  struct Face {
    Vec3 normal;       // unit, outward
    double offset;     // normal . p <= offset inside
    Vec3 origin, e1, e2;   // surface frame: a vertex, unit edge, in-plane unit normal to it
  };
  bool clip(const Ray &ray, Hit &enter, Hit &leave) const;
  std::vector<Face> faces_;
  Bounds3 bounds_;
};

} // namespace imagin
