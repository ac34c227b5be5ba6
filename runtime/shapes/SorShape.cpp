// Surface of revolution: x^2 + y^2 = P_j(z) per profile segment, one cubic ray
// equation per segment (see SorShape.h and docs/curved.md).
#include "runtime/shapes/SorShape.h"

#include "runtime/solvers/ClosedForm.h"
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
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Relative to the object's size: the box padding, so that a root where the
// surface touches its box lies strictly inside the solving interval, and the
// overlap of neighbouring segments' height ranges, so that a ray crossing the
// circle where two segments meet is found by at least one of them (the spline
// is C1 there: either cubic gives the same crossing to rounding).
constexpr double kBoxPadding = 1e-6;
constexpr double kSegmentOverlap = 1e-9;

// The cubic in s (distance from the moved origin o, unit direction u) of
// x^2 + y^2 - P(z - z0) on one segment, by the Taylor shift of P to w0.
template <class Real> struct SorCubic {
  Real c[4];
  Real noise;   // rounding bound of c[0]: |c[0]| below it means o is on the surface
};

template <class Real> SorCubic<Real> sorCubic(const Real o[3], const Real u[3], const double p[4], Real z0) {
  using std::abs;
  SorCubic<Real> q;
  const Real w = o[2] - z0;
  const Real p0(p[0]), p1(p[1]), p2(p[2]), p3(p[3]);
  const Real P = p0 + w * (p1 + w * (p2 + w * p3));
  const Real dP = p1 + w * (Real(2) * p2 + Real(3) * p3 * w);
  const Real halfD2P = p2 + Real(3) * p3 * w;
  const Real rr = o[0] * o[0] + o[1] * o[1];
  q.c[0] = rr - P;
  q.c[1] = Real(2) * (o[0] * u[0] + o[1] * u[1]) - dP * u[2];
  q.c[2] = u[0] * u[0] + u[1] * u[1] - halfD2P * u[2] * u[2];
  q.c[3] = -p3 * u[2] * u[2] * u[2];
  const Real aw = abs(w);
  const Real terms = rr + abs(p0) + aw * (abs(p1) + aw * (abs(p2) + aw * abs(p3)));
  q.noise = Real(16) * Real(std::numeric_limits<double>::epsilon()) * terms;
  return q;
}

double evalP(const double *p, double w) { return p[0] + w * (p[1] + w * (p[2] + w * p[3])); }
double evalDP(const double *p, double w) { return p[1] + w * (2 * p[2] + 3 * p[3] * w); }

} // namespace

SorShape::SorShape(Vec3 base, Vec3 cap, const std::vector<std::pair<double, double>> &profile, bool closed,
                   bool sturm)
    : base_(base), frame_(frameFromAxis(normalize(cap - base))), height_(length(cap - base)), closed_(closed),
      sturm_(sturm) {
  const size_t n = profile.size();
  const double h1 = profile[1].first, hk = profile[n - 2].first;
  const double scale = height_ / (hk - h1);
  std::vector<double> z(n), r2(n);
  for (size_t i = 0; i < n; ++i) {
    z[i] = (profile[i].first - h1) * scale;
    r2[i] = profile[i].second * profile[i].second;
  }
  z[1] = 0;
  z[n - 2] = height_;   // exact ends: the caps lie at 0 and H
  rho_ = 0;
  for (size_t i = 1; i + 2 < n; ++i) {
    Segment s{};
    s.z0 = z[i];
    s.z1 = z[i + 1];
    const double dz = s.z1 - s.z0;
    const double y0 = r2[i], y1 = r2[i + 1];
    // Catmull-Rom slopes of r^2 (non-uniform: over the neighbours' spacing).
    const double m0 = (r2[i + 1] - r2[i - 1]) / (z[i + 1] - z[i - 1]);
    const double m1 = (r2[i + 2] - r2[i]) / (z[i + 2] - z[i]);
    const double secant = (y1 - y0) / dz;
    s.p[0] = y0;
    s.p[1] = m0;
    s.p[2] = (3 * secant - 2 * m0 - m1) / dz;
    s.p[3] = (m0 + m1 - 2 * secant) / (dz * dz);
    // The maximum of P on the segment: its ends and the roots of P'.
    s.maxP = std::fmax(y0, y1);
    double w[2];
    int k = solveQuadratic(3 * s.p[3], 2 * s.p[2], s.p[1], w);
    for (int j = 0; j < k; ++j)
      if (w[j] > 0 && w[j] < dz) s.maxP = std::fmax(s.maxP, evalP(s.p, w[j]));
    s.rho = std::sqrt(std::fmax(s.maxP, 0.0));
    rho_ = std::fmax(rho_, s.rho);
    segments_.push_back(s);
  }
  size_ = std::fmax(rho_, height_);
  baseR2_ = r2[1];
  capR2_ = r2[n - 2];
}

Bounds3 SorShape::bounds() const {
  Bounds3 b;
  const double pad = kBoxPadding * size_, e = rho_ + pad;
  for (int i = 0; i < 8; ++i)
    b.extend(base_ + frame_.toWorld({(i & 1) ? e : -e, (i & 2) ? e : -e, (i & 4) ? height_ + pad : -pad}));
  return b;
}

bool SorShape::boxInterval(const Vec3 &o, const Vec3 &u, double rho, double z0, double z1, double &lo,
                           double &hi) const {
  const double bmin[3] = {-rho, -rho, z0}, bmax[3] = {rho, rho, z1};
  for (int k = 0; k < 3; ++k) {
    if (u[k] == 0) {
      if (o[k] < bmin[k] || o[k] > bmax[k]) return false;
      continue;
    }
    double a = (bmin[k] - o[k]) / u[k], b = (bmax[k] - o[k]) / u[k];
    if (a > b) std::swap(a, b);
    lo = std::fmax(lo, a);
    hi = std::fmin(hi, b);
  }
  return lo <= hi && std::isfinite(lo) && std::isfinite(hi);
}

void SorShape::roots(const Ray &ray, double tMin, double tMax, SolverMode mode, HitList &out) const {
  crossingsOnRay(ray, tMin, tMax, mode, false, out, nullptr);
}

void SorShape::crossingsOnRay(const Ray &ray, double tMin, double tMax, SolverMode mode, bool firstOnly,
                              HitList &out, bool *incomplete) const {
  const Vec3 o = frame_.toLocal(ray.origin - base_);
  const Vec3 d = frame_.toLocal(ray.dir);
  const double len = length(d);
  if (!(len > 0) || !isFinite(o) || !isFinite(d)) return;
  const Vec3 u = d / len;
  const double pad = kBoxPadding * size_, overlap = kSegmentOverlap * size_;
  double lo = tMin * len, hi = tMax * len;
  if (!boxInterval(o, u, rho_ + pad, -pad, height_ + pad, lo, hi)) return;
  // A root at s = 0 of a segment whose box starts at the ray's own start
  // is reported at tMin exactly (a ray leaving the surface it starts on).
  auto toT = [&](double a, double s) { return (s == 0 && a == tMin * len) ? tMin : (a + s) / len; };
  SolverStats *stats = &threadSolverStats();
  const size_t first = out.size();

  for (size_t j = 0; j < segments_.size(); ++j) {
    const Segment &sg = segments_[j];
    if (!(sg.maxP > 0)) continue;   // the profile lies on the wrong side of the axis here
    double a = lo, b = hi;
    if (!boxInterval(o, u, sg.rho + pad, sg.z0 - overlap, sg.z1 + overlap, a, b)) continue;
    const double span = b - a;
    double s[3];
    int n = 0;
    if (mode == SolverMode::Reference) {
      using DD = DoubleDouble;
      const DD uD[3] = {DD(u.x), DD(u.y), DD(u.z)};
      DD oD[3];
      for (int k = 0; k < 3; ++k) oD[k] = DD(o[k]) + uD[k] * DD(a);
      SorCubic<DD> q = sorCubic<DD>(oD, uD, sg.p, DD(sg.z0));
      int deg = effectiveDegree(q.c, 3);
      DD sD[3];
      n = deg >= 1 ? findRootsInIntervalT<DD>(q.c, deg, DD(0), DD(span), sD) : 0;
      for (int i = 0; i < n; ++i) s[i] = static_cast<double>(sD[i]);
    } else {
      const Vec3 os = o + u * a;
      const double oArr[3] = {os.x, os.y, os.z}, uArr[3] = {u.x, u.y, u.z};
      SorCubic<double> q = sorCubic<double>(oArr, uArr, sg.p, sg.z0);
      if (std::fabs(q.c[0]) <= q.noise) {
        // The moved origin is on the surface: s = 0 is a root exactly; the
        // others come from the deflated polynomial (no offset needed).
        double rest[3];
        deflateRoot(q.c, 3, 0.0, rest);
        int deg = effectiveDegree(rest, 2);
        s[0] = 0;
        // The others lie in [0, span] and come sorted: the list stays sorted.
        n = 1 + (deg < 1 ? 0
                 : firstOnly ? solveFirstInInterval(rest, deg, 0, span, s + 1, mode, stats)
                             : solveInInterval(rest, deg, 0, span, s + 1, mode, stats));
        if (firstOnly && n > 1 && !(toT(a, s[1]) > tMin)) *incomplete = true;
      } else {
        int deg = effectiveDegree(q.c, 3);
        n = deg < 1 ? 0
            : firstOnly ? solveFirstInInterval(q.c, deg, 0, span, s, mode, stats)
                        : solveInInterval(q.c, deg, 0, span, s, mode, stats);
        if (firstOnly && n > 0 && !(toT(a, s[0]) > tMin)) *incomplete = true;
      }
    }
    for (int i = 0; i < n; ++i) out.push_back({toT(a, s[i]), 0, uint32_t(kFirstSide + j)});
  }

  if (closed_ && u.z != 0) {
    const Vec3 os = o + u * lo;   // from the box entry, so that nothing cancels for far rays
    const double span = hi - lo;
    const double caps[2] = {0, height_}, r2[2] = {baseR2_, capR2_};
    for (int c = 0; c < 2; ++c) {
      if (!(r2[c] > 0)) continue;
      double s = (caps[c] - os.z) / u.z;
      if (!(s >= 0 && s <= span)) continue;
      double x = os.x + s * u.x, y = os.y + s * u.y;
      if (x * x + y * y < r2[c]) out.push_back({toT(lo, s), 1, c == 0 ? kBaseCap : kTopCap});
    }
  }
  std::sort(out.begin() + first, out.end(), [](const Hit &x, const Hit &y) { return x.t < y.t; });
}

bool SorShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  const SolverMode mode = solverModeFor(sturm_);
  HitList all;
  // Only the nearest crossing is needed: each segment's solver refines its
  // smallest root alone. When one of those rounded onto the ray's start (so
  // that segment's next root, not listed, could be the answer), list them all.
  bool incomplete = false;
  crossingsOnRay(ray, tMin, tMax, mode, mode != SolverMode::Reference, all, &incomplete);
  if (incomplete) {
    all.clear();
    roots(ray, tMin, tMax, mode, all);
  }
  for (const Hit &h : all)
    if (h.t > tMin && h.t < tMax) {
      hit = h;
      return true;
    }
  return false;
}

void SorShape::intervals(const Ray &ray, IntervalList &out) const {
  if (!closed_) return;
  HitList all;
  roots(ray, -kInf, kInf, solverModeFor(sturm_), all);
  // Neighbouring segments may both report a crossing on the circle where they
  // meet, and a tangent ray gives a double root: instead of pairing crossings
  // blindly, each gap between consecutive crossings is classified by its middle.
  auto insideGap = [&](size_t i) {
    return all[i].t < all[i + 1].t && inside(ray.at(0.5 * (all[i].t + all[i + 1].t)));
  };
  size_t i = 0;
  while (i + 1 < all.size()) {
    if (!insideGap(i)) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j + 1 < all.size() && insideGap(j)) ++j;
    out.push_back({all[i], all[j]});
    i = j + 1;
  }
}

void SorShape::crossings(const Ray &ray, HitList &out) const {
  if (closed_) {
    IntervalList spans;
    intervals(ray, spans);
    for (const Interval &s : spans) {
      out.push_back(s.enter);
      out.push_back(s.leave);
    }
    return;
  }
  roots(ray, -kInf, kInf, solverModeFor(sturm_), out);
}

int SorShape::segmentAt(double z) const {
  auto it = std::lower_bound(segments_.begin(), segments_.end(), z,
                             [](const Segment &s, double v) { return s.z1 < v; });
  if (it == segments_.end()) return int(segments_.size()) - 1;
  return int(it - segments_.begin());
}

double SorShape::squaredRadiusAt(double z) const {
  const Segment &s = segments_[segmentAt(z)];
  return evalP(s.p, z - s.z0);
}

bool SorShape::inside(Vec3 p) const {
  Vec3 q = frame_.toLocal(p - base_);
  if (!(q.z > 0 && q.z < height_)) return false;
  return q.x * q.x + q.y * q.y < squaredRadiusAt(q.z);
}

SurfacePoint SorShape::surfaceNormal(Vec3 p, const Hit &hit) const {
  SurfacePoint sp;
  if (hit.face == kBaseCap || hit.face == kTopCap) {
    sp.normal = hit.face == kBaseCap ? -frame_.z : frame_.z;
    sp.part = 1;
    return sp;
  }
  Vec3 q = frame_.toLocal(p - base_);
  const Segment &s = segments_[std::min<size_t>(hit.face - kFirstSide, segments_.size() - 1)];
  // The gradient of x^2 + y^2 - P(z), halved: exact direction, no cancellation.
  Vec3 local{q.x, q.y, -0.5 * evalDP(s.p, q.z - s.z0)};
  if (!(dot(local, local) > 0)) local = {0, 0, q.z < 0.5 * height_ ? -1.0 : 1.0};
  sp.normal = frame_.toWorld(local);
  return sp;
}

SurfacePoint SorShape::surface(Vec3 p, const Hit &hit) const {
  Vec3 q = frame_.toLocal(p - base_);
  SurfacePoint sp = surfaceNormal(p, hit);
  if (hit.face == kBaseCap || hit.face == kTopCap) {
    sp.u = q.x;
    sp.v = q.y;
    return sp;
  }
  const Segment &s = segments_[std::min<size_t>(hit.face - kFirstSide, segments_.size() - 1)];
  const double w = q.z - s.z0;
  double phi = std::atan2(q.y, q.x);
  if (phi < 0) phi += 2 * std::numbers::pi;
  sp.u = std::sqrt(std::fmax(0.0, evalP(s.p, w))) * phi;   // along the circumference at this height
  sp.v = std::clamp(q.z, 0.0, height_);                     // along the axis, from the base
  sp.part = 0;
  return sp;
}

bool SorShape::tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const {
  if (hit.face == kBaseCap || hit.face == kTopCap) {
    dPdu = frame_.x;
    dPdv = frame_.y;
    return true;
  }
  Vec3 q = frame_.toLocal(p - base_);
  const double rho = std::hypot(q.x, q.y);
  if (!(rho > 0)) return false;
  size_t j = std::min<size_t>(hit.face - kFirstSide, segments_.size() - 1);
  const Segment &s = segments_[j];
  const double w = q.z - s.z0;
  // u uses r(z) from the profile (surface()); the hit lies on it to rounding,
  // so rho stands for r in the directions and r' = P' / 2r.
  const double r = std::sqrt(std::fmax(0.0, evalP(s.p, w)));
  if (!(r > 0)) return false;
  const double slope = 0.5 * evalDP(s.p, w) / r;
  double phi = std::atan2(q.y, q.x);
  if (phi < 0) phi += 2 * std::numbers::pi;
  const Vec3 radial{q.x / rho, q.y / rho, 0}, around{-q.y / rho, q.x / rho, 0};
  dPdu = frame_.toWorld(around);
  dPdv = frame_.toWorld(radial * slope - around * (phi * slope) + Vec3{0, 0, 1});
  return true;
}

std::unique_ptr<Shape> makeSorShape(const Object &o, std::string &why) {
  if (o.points.size() < 2) {
    why = "surface of revolution: missing base or cap";
    return nullptr;
  }
  if (!isFinite(o.points[0]) || !isFinite(o.points[1])) {
    why = "surface of revolution: a value is not finite";
    return nullptr;
  }
  if (!(length(o.points[1] - o.points[0]) > 0)) {
    why = "surface of revolution: the base and the cap are the same point";
    return nullptr;
  }
  const auto &pr = o.sweep->profile;
  if (pr.size() < 4) {
    why = "surface of revolution: at least four points are needed (two of them control points), not " +
          std::to_string(pr.size());
    return nullptr;
  }
  double maxR = 0;
  for (size_t i = 0; i < pr.size(); ++i) {
    if (!std::isfinite(pr[i].first) || !std::isfinite(pr[i].second)) {
      why = "surface of revolution: point " + std::to_string(i + 1) + " is not finite";
      return nullptr;
    }
    if (i > 0 && !(pr[i].first > pr[i - 1].first)) {
      why = "surface of revolution: the positions of the points must increase (point " +
            std::to_string(i + 1) + " is not after point " + std::to_string(i) + ")";
      return nullptr;
    }
    if (pr[i].second < 0) {
      why = "surface of revolution: point " + std::to_string(i + 1) + " has a negative distance to the axis";
      return nullptr;
    }
    maxR = std::fmax(maxR, pr[i].second);
  }
  auto shape = std::make_unique<SorShape>(o.points[0], o.points[1], pr, o.closure == Closure::Closed, o.sturm);
  if (!(maxR > 0) || !(shape->radiusBound() > 0)) {
    why = "surface of revolution: the profile never leaves the axis";
    return nullptr;
  }
  // The scaling of positions to the height must stay finite (positions so
  // close that their difference underflows).
  if (!isFinite(shape->bounds().lo) || !isFinite(shape->bounds().hi)) {
    why = "surface of revolution: the profile's positions are too close to scale to its height";
    return nullptr;
  }
  return shape;
}

} // namespace imagin
