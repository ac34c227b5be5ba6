// The interface every primitive implements, in its own object space.
//
// The tracer carries a world ray into an object's space with the object's
// inverse transform and does NOT normalise the direction: the parameter t of a
// hit is therefore the same in world and object space, and hits of different
// objects (CSG children, BVH leaves) compare directly. Every routine must so
// accept directions of any length.
//
// What a shape provides:
//   bounds()     object-space box (Bounds3::infinite() for unbounded shapes);
//   isSolid()    whether it encloses a volume (usable as a CSG operand);
//   intersect()  the nearest crossing with tMin < t < tMax;
//   intervals()  solids: the parameter intervals of the WHOLE line o + t d
//                (t from -inf to +inf) that lie inside the solid, sorted and
//                disjoint, each bounded by the crossings where the line enters
//                and leaves. For a bounded solid the line starts outside, so a
//                sorted list of all roots pairs up as enter, leave, enter, ...
//                (count a tangent double root twice or not at all). CSG is
//                boolean algebra on these lists. Surfaces (triangle,
//                parallelogram) return nothing; a plane returns its half-space.
//   crossings()  every crossing of the line with the surface, sorted by t (for
//                `cut`); the default takes the interval endpoints.
//   inside()     point membership (the same solid as intervals());
//   surface()    at a crossing, the outward object-space normal (any length),
//                the surface coordinates (u, v) in distance units
//                (docs/primitives.md) and the part (0 side, 1 caps);
//   tangents()   optional: dP/du and dP/dv there (surface bumps need them).
//   onSurface()  optional: the crossing point o + t d moved exactly onto the
//                surface (planar faces project it onto their plane).
//   convexInterval()  optional, convex solids: intervals()'s one interval
//                without a list.
// A Hit's `face` is private to the shape: it remembers which face or patch was
// crossed so that surface() need not find it again.
//
// Curved primitives (prism, surface of revolution, torus, text) implement the
// same interface; the object -> shape factory sends their kinds to
// makeCurvedShape() (CurvedShapeFactory.h).
#pragma once

#include "runtime/math/Bounds.h"
#include "runtime/math/Ray.h"
#include "runtime/shapes/SmallVector.h"

#include <cstdint>

namespace imagin {

struct Hit {
  double t = 0;
  uint32_t part = 0;   // 0: side, 1: caps
  uint32_t face = 0;   // shape-private
};

struct Interval {
  Hit enter, leave;
};

using IntervalList = SmallVector<Interval, 4>;
using HitList = SmallVector<Hit, 8>;

struct SurfacePoint {
  Vec3 normal;         // object space, outward, not necessarily unit
  double u = 0, v = 0;
  uint32_t part = 0;
};

class Shape {
public:
  virtual ~Shape() = default;
  virtual Bounds3 bounds() const = 0;
  virtual bool isSolid() const = 0;
  virtual bool intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const = 0;
  virtual void intervals(const Ray &ray, IntervalList &out) const = 0;
  virtual void crossings(const Ray &ray, HitList &out) const;
  virtual bool inside(Vec3 p) const = 0;
  virtual SurfacePoint surface(Vec3 p, const Hit &hit) const = 0;
  // surface() for a hit whose textures and bumps read no surface coordinates:
  // the same normal and part, and u, v left 0 by the shapes whose (u, v) cost
  // trigonometry (the others compute them anyway).
  virtual SurfacePoint surfaceNormal(Vec3 p, const Hit &hit) const { return surface(p, hit); }
  // The object-space tangents dP/du and dP/dv of the surface coordinates at a
  // crossing (for surface bumps). False where the shape does not provide them.
  virtual bool tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const { return false; }
  // The point o + t d of a crossing lies off the surface by the rounding error
  // of its computation, on either side at random. On a face that lies on a cell
  // boundary of a volume texture (the floor z = 0 under texture_checker, whose
  // cells change at z = 0), that noise flips the cell from pixel to pixel:
  // speckles. Shapes with planar faces put the point back onto the face's
  // plane (exactly, for an axis-aligned face); the default leaves it.
  virtual Vec3 onSurface(Vec3 p, const Hit &hit) const { return p; }
  // Convex solids, whose line is inside over one interval at most: that
  // interval, exactly as intervals() lists it, without building a list (CSG
  // asks it for every operand a ray meets). Returns 1 with `out` set, 0 when
  // intervals() lists nothing, -1 when the shape does not provide it (then
  // ask intervals()).
  virtual int convexInterval(const Ray &ray, Interval &out) const { return -1; }
};

// p moved along the unit normal n onto the plane n . x = offset. For a normal
// along a coordinate axis the coordinate is set exactly, so a face at z = 0
// gives z == 0 and not +-1e-17.
Vec3 projectOntoPlane(Vec3 p, Vec3 n, double offset);

// Solves a t^2 + 2 b t + c = 0 without cancellation. Returns the number of real
// roots (0 or 2; a double root is reported twice), t0 <= t1.
int solveQuadraticHalfB(double a, double b, double c, double &t0, double &t1);

} // namespace imagin
