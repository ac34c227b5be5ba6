// Torus: (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2) in its canonical frame.
#include "runtime/shapes/TorusShape.h"

#include "runtime/solvers/DoubleDouble.h"
#include "runtime/solvers/IntervalRoots.h"
#include "runtime/solvers/Polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace imagin {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The canonical box is padded by this fraction of the torus's size so that a
// root at a point where the torus touches the box (its top and bottom circles,
// its outer equator) lies strictly inside the solving interval, not within
// rounding of its end.
constexpr double kBoxPadding = 1e-6;

// The quartic F(o + s d) = sum c_i s^i of the canonical torus, and the signed
// gap (distance to the core circle) - r at s = 0 with its rounding noise.
// c_0 = F(o) is computed factored, (dist - r)(dist + r)((rho + R)^2 + z^2 - r^2),
// so that it does not cancel when o is near the surface.
template <class Real> struct TorusQuartic {
  Real c[5];
  Real gap, gapNoise;
};

template <class Real>
TorusQuartic<Real> torusQuartic(const Real o[3], const Real d[3], Real R, Real r) {
  using std::abs;
  using std::sqrt;
  TorusQuartic<Real> q;
  const Real oo = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
  const Real dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const Real g = oo + R * R - r * r;
  const Real h = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const Real dxy = d[0] * d[0] + d[1] * d[1];
  const Real oxy = o[0] * d[0] + o[1] * d[1];
  const Real rho = sqrt(o[0] * o[0] + o[1] * o[1]);
  const Real fourR2 = Real(4) * R * R;
  q.c[4] = dd * dd;
  q.c[3] = Real(4) * dd * h;
  q.c[2] = Real(4) * h * h + Real(2) * dd * g - fourR2 * dxy;
  q.c[1] = Real(4) * h * g - Real(2) * fourR2 * oxy;
  const Real core = (rho - R) * (rho - R) + o[2] * o[2];
  const Real dist = sqrt(core);
  const Real outer = (rho + R) * (rho + R) + o[2] * o[2] - r * r;
  q.gap = dist - r;
  q.c[0] = (dist - r) * (dist + r) * outer;
  // rho - R cancels to within eps * R; dist inherits that and its own rounding.
  q.gapNoise = Real(8) * std::numeric_limits<Real>::epsilon() * (R + dist + r);
  return q;
}

// The part [lo, hi] of the ray o + s u (u unit, o already at the box entry)
// where x^2 + y^2 <= rr, the squared radius of a cylinder about the axis;
// false when the ray stays outside it. Convex in s, so the part is one
// interval (solved without cancellation).
bool insideCylinder(const Vec3 &o, const Vec3 &u, double rr, double &lo, double &hi) {
  const double a = u.x * u.x + u.y * u.y, b = o.x * u.x + o.y * u.y, c = o.x * o.x + o.y * o.y - rr;
  if (a == 0) return c <= 0;   // parallel to the axis: the radius does not change
  const double disc = b * b - a * c;
  if (!(disc >= 0)) return false;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double s0 = q / a, s1 = q != 0 ? c / q : s0;
  if (s0 > s1) std::swap(s0, s1);
  lo = s0;
  hi = s1;
  return true;
}

} // namespace

TorusShape::TorusShape(Vec3 center, Vec3 normal, double radius, double internalRadius, bool sturm)
    : center_(center), frame_(frameFromAxis(normalize(normal))), R_(radius), r_(internalRadius),
      sturm_(sturm) {}

Bounds3 TorusShape::bounds() const {
  // A circle of radius R perpendicular to the unit axis a reaches R sqrt(1 - a_i^2)
  // along axis i; the tube adds r.
  Vec3 a = frame_.z;
  double pad = kBoxPadding * (R_ + r_);
  Vec3 e{R_ * std::sqrt(std::fmax(0.0, 1 - a.x * a.x)) + r_ + pad,
         R_ * std::sqrt(std::fmax(0.0, 1 - a.y * a.y)) + r_ + pad,
         R_ * std::sqrt(std::fmax(0.0, 1 - a.z * a.z)) + r_ + pad};
  return {center_ - e, center_ + e};
}

int TorusShape::roots(const Ray &ray, double tMin, double tMax, SolverMode mode, double out[4]) const {
  return crossingsOnRay(ray, tMin, tMax, mode, false, out);
}

int TorusShape::crossingsOnRay(const Ray &ray, double tMin, double tMax, SolverMode mode, bool firstOnly,
                               double out[4]) const {
  const Vec3 o = frame_.toLocal(ray.origin - center_);
  const Vec3 d = frame_.toLocal(ray.dir);
  const double len = length(d);
  if (!(len > 0) || !isFinite(o) || !isFinite(d)) return 0;
  const Vec3 u = d / len;

  // The padded canonical box, in distance along the ray.
  const double pad = kBoxPadding * (R_ + r_);
  const double extent[3] = {R_ + r_ + pad, R_ + r_ + pad, r_ + pad};
  double lo = tMin * len, hi = tMax * len;
  for (int k = 0; k < 3; ++k) {
    if (u[k] == 0) {
      if (std::fabs(o[k]) > extent[k]) return 0;
      continue;
    }
    double a = (-extent[k] - o[k]) / u[k], b = (extent[k] - o[k]) / u[k];
    if (a > b) std::swap(a, b);
    lo = std::fmax(lo, a);
    hi = std::fmin(hi, b);
  }
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return 0;
  // Tighter than the box: the tube lies between the cylinders of radii
  // R - r and R + r (padded like the box). A ray that misses the outer one,
  // or whose stretch in the slab stays inside the inner one (through the
  // hole), is rejected with no quartic at all; otherwise the interval shrinks
  // to the outer cylinder and loses a leading or trailing stretch inside the
  // inner one. Computed from the box entry, so nothing cancels for far rays.
  {
    const Vec3 entry = o + u * lo;
    double c0, c1;
    const double outer = R_ + r_ + pad;
    if (!insideCylinder(entry, u, outer * outer, c0, c1)) return 0;
    if (u.x != 0 || u.y != 0) {
      double newLo = std::fmax(lo, lo + c0), newHi = std::fmin(hi, lo + c1);
      if (!(newLo <= newHi)) return 0;
      const double inner = R_ - r_ - pad;
      if (inner > 0 && insideCylinder(entry, u, inner * inner, c0, c1)) {
        const double i0 = lo + c0, i1 = lo + c1;
        if (i0 <= newLo && newHi <= i1) return 0;
        if (i0 <= newLo && newLo < i1) newLo = i1;
        if (i0 < newHi && newHi <= i1) newHi = i0;
      }
      lo = newLo;
      hi = newHi;
    }
  }
  const double length = hi - lo;

  int n = 0;
  if (mode == SolverMode::Reference) {
    using DD = DoubleDouble;
    DD dD[3] = {DD(u.x), DD(u.y), DD(u.z)};
    DD oD[3];
    for (int k = 0; k < 3; ++k) oD[k] = DD(o[k]) + dD[k] * DD(lo);
    TorusQuartic<DD> q = torusQuartic<DD>(oD, dD, DD(R_), DD(r_));
    DD s[4];
    n = findRootsInIntervalT<DD>(q.c, 4, DD(0), DD(length), s);
    for (int i = 0; i < n; ++i) out[i] = static_cast<double>((DD(lo) + s[i]) / DD(len));
    return n;
  }
  const Vec3 os = o + u * lo;
  const double oArr[3] = {os.x, os.y, os.z}, uArr[3] = {u.x, u.y, u.z};
  TorusQuartic<double> q = torusQuartic<double>(oArr, uArr, R_, r_);
  double s[4];
  SolverStats *stats = &threadSolverStats();
  if (std::fabs(q.gap) <= q.gapNoise) {
    // The origin is on the surface: s = 0 is a root exactly; divide it out
    // and solve for the others (a ray leaving the surface it starts on).
    double cubic[4];
    deflateRoot(q.c, 4, 0.0, cubic);
    s[0] = 0;
    n = 1 + (firstOnly ? solveFirstInInterval(cubic, 3, 0, length, s + 1, mode, stats)
                       : solveInInterval(cubic, 3, 0, length, s + 1, mode, stats));
  } else {
    n = firstOnly ? solveFirstInInterval(q.c, 4, 0, length, s, mode, stats)
                  : solveInInterval(q.c, 4, 0, length, s, mode, stats);
  }
  for (int i = 0; i < n; ++i) out[i] = (lo + s[i]) / len;
  return n;
}

bool TorusShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  const SolverMode mode = solverModeFor(sturm_);
  double t[4];
  // Only the nearest crossing is needed: the solver refines that root alone
  // (with, for a ray leaving the surface, the exact root at its start).
  int n = crossingsOnRay(ray, tMin, tMax, mode, true, t);
  for (int i = 0; i < n; ++i) {
    if (t[i] >= tMax) return false;   // the others lie further still
    if (t[i] > tMin) {
      hit = {t[i], 0, 0};
      return true;
    }
  }
  // Every root listed lies at tMin (rounded onto the ray's start): the next
  // one is not in that short list, so ask for all of them.
  if (n > 0) {
    n = crossingsOnRay(ray, tMin, tMax, mode, false, t);
    for (int i = 0; i < n; ++i)
      if (t[i] > tMin && t[i] < tMax) {
        hit = {t[i], 0, 0};
        return true;
      }
  }
  return false;
}

void TorusShape::intervals(const Ray &ray, IntervalList &out) const {
  double t[4];
  int n = roots(ray, -kInf, kInf, solverModeFor(sturm_), t);
  // The line starts and ends outside, so the sorted roots pair up; a tangent
  // (a double root) gives an empty pair, which is dropped.
  for (int i = 0; i + 1 < n; i += 2)
    if (t[i] < t[i + 1]) out.push_back({{t[i], 0, 0}, {t[i + 1], 0, 0}});
}

bool TorusShape::inside(Vec3 p) const {
  Vec3 q = frame_.toLocal(p - center_);
  double rho = std::hypot(q.x, q.y);
  double dr = rho - R_;
  return dr * dr + q.z * q.z < r_ * r_;
}

SurfacePoint TorusShape::surfaceNormal(Vec3 p, const Hit &) const {
  Vec3 q = frame_.toLocal(p - center_);
  double rho = std::hypot(q.x, q.y);
  SurfacePoint sp;
  // From the nearest point of the core circle: exact direction, no cancellation.
  Vec3 local = rho > 0 ? Vec3{q.x - R_ * q.x / rho, q.y - R_ * q.y / rho, q.z} : Vec3{0, 0, q.z};
  sp.normal = frame_.toWorld(local);
  return sp;
}

SurfacePoint TorusShape::surface(Vec3 p, const Hit &hit) const {
  SurfacePoint sp = surfaceNormal(p, hit);
  Vec3 q = frame_.toLocal(p - center_);
  double rho = std::hypot(q.x, q.y);
  const double twoPi = 2 * std::numbers::pi;
  double phi = std::atan2(q.y, q.x);
  if (phi < 0) phi += twoPi;
  double psi = std::atan2(q.z, rho - R_);
  if (psi < 0) psi += twoPi;
  sp.u = R_ * phi;   // along the core circle, from the frame's +x towards +y
  sp.v = r_ * psi;   // around the tube, from the outer equator towards +normal
  sp.part = 0;
  return sp;
}

bool TorusShape::tangents(Vec3 p, const Hit &, Vec3 &dPdu, Vec3 &dPdv) const {
  Vec3 q = frame_.toLocal(p - center_);
  double rho = std::hypot(q.x, q.y);
  double tube = std::hypot(rho - R_, q.z);   // the point's distance from the core circle (r on the surface)
  if (!(rho > 0) || !(tube > 0)) return false;
  // P = (R + r cos psi) e_rho + r sin psi z with u = R phi, v = r psi.
  Vec3 around{-q.y / rho, q.x / rho, 0};
  double cosPsi = (rho - R_) / tube, sinPsi = q.z / tube;
  dPdu = frame_.toWorld(around * (rho / R_));
  dPdv = frame_.toWorld(Vec3{-sinPsi * q.x / rho, -sinPsi * q.y / rho, cosPsi});
  return true;
}

std::unique_ptr<Shape> makeTorusShape(const Object &o, std::string &why) {
  if (o.points.size() < 2 || o.scalars.size() < 2) {
    why = "torus: missing geometry arguments";
    return nullptr;
  }
  Vec3 c = o.points[0], n = o.points[1];
  double R = o.scalars[0], r = o.scalars[1];
  if (!isFinite(c) || !isFinite(n) || !std::isfinite(R) || !std::isfinite(r)) {
    why = "torus: a value is not finite";
    return nullptr;
  }
  if (!(length(n) > 0)) {
    why = "torus: the normal is zero";
    return nullptr;
  }
  if (!(r > 0) || !(R > 0)) {
    why = "torus: the radii must be positive";
    return nullptr;
  }
  if (!(r < R)) {
    why = "torus: the internal radius must be less than the radius";
    return nullptr;
  }
  return std::make_unique<TorusShape>(c, n, R, r, o.sturm);
}

} // namespace imagin
