// Prism walls by the homogeneous line formula, caps by the nonzero winding
// rule (see PrismShape.h).
#include "runtime/shapes/PrismShape.h"

#include "runtime/solvers/ClosedForm.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imagin {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Relative to the prism's size: the box padding (so roots where the prism
// touches its box are strictly inside the solving interval) and the step to
// either side of a wall when asking whether it separates solid from empty.
constexpr double kBoxPadding = 1e-6;
constexpr double kSideStep = 1e-7;
// Wall roots are searched slightly beyond u in [0, 1] and clamped, so that a
// ray through a vertex is found by at least one of the two curves meeting
// there (a dimensionless parameter margin, not a distance).
constexpr double kParameterMargin = 1e-9;

double evalCubic(const double *a, double u) { return ((a[3] * u + a[2]) * u + a[1]) * u + a[0]; }
double evalCubicDerivative(const double *a, double u) { return (3 * a[3] * u + 2 * a[2]) * u + a[1]; }

// The root of Y(u) - y on [a, b], where Y is monotonic (rising or not).
double solveMonotone(const double *ay, double y, double a, double b, bool rising) {
  double u = 0.5 * (a + b);
  for (int i = 0; i < 80 && b - a > 4 * kEps; ++i) {
    double f = evalCubic(ay, u) - y;
    if (f == 0) return u;
    if ((f < 0) == rising) a = u; else b = u;
    double df = evalCubicDerivative(ay, u);
    double next = df != 0 ? u - f / df : a - 1;
    u = (next > a && next < b) ? next : 0.5 * (a + b);
  }
  return u;
}

bool samePoint(double x0, double y0, double x1, double y1) { return x0 == x1 && y0 == y1; }

void endPoints(const Curve2D &c, double &x0, double &y0, double &x1, double &y1) {
  switch (c.kind) {
  case Curve2D::Kind::Segment: x0 = c.x[0]; y0 = c.y[0]; x1 = c.x[1]; y1 = c.y[1]; break;
  case Curve2D::Kind::Quadratic: x0 = c.x[0]; y0 = c.y[0]; x1 = c.x[2]; y1 = c.y[2]; break;
  case Curve2D::Kind::Spline: x0 = c.x[1]; y0 = c.y[1]; x1 = c.x[2]; y1 = c.y[2]; break;
  case Curve2D::Kind::Bezier: x0 = c.x[0]; y0 = c.y[0]; x1 = c.x[3]; y1 = c.y[3]; break;
  }
}

} // namespace

double PrismShape::arcLength(const PowerCurve &c, double u) {
  // The speed |(X', Y')| is the square root of a polynomial: not integrable in
  // closed form. Four pieces of 5-point Gauss-Legendre are exact to rounding
  // for segments and within ~1e-9 relative for the curves of fonts and
  // scenes (the speed is smooth unless a control polygon folds back).
  static const double node[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                 0.9061798459386640};
  static const double weight[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                   0.2369268850561891, 0.2369268850561891};
  const int pieces = 4;
  const double h = u / pieces;
  double sum = 0;
  for (int k = 0; k < pieces; ++k) {
    const double mid = (k + 0.5) * h;
    for (int i = 0; i < 5; ++i) {
      double w = mid + 0.5 * h * node[i];
      sum += weight[i] * std::hypot(evalCubicDerivative(c.ax, w), evalCubicDerivative(c.ay, w));
    }
  }
  return 0.5 * h * sum;
}

PrismShape::PowerCurve powerForm(const Curve2D &c) {
  PrismShape::PowerCurve p;
  auto fill = [&](const double *v, double *a) {
    switch (c.kind) {
    case Curve2D::Kind::Segment:
      a[0] = v[0];
      a[1] = v[1] - v[0];
      break;
    case Curve2D::Kind::Quadratic:   // Bezier p0, control, p1
      a[0] = v[0];
      a[1] = 2 * (v[1] - v[0]);
      a[2] = v[0] - 2 * v[1] + v[2];
      break;
    case Curve2D::Kind::Spline:      // Catmull-Rom through v1, v2 with v0, v3 as controls
      a[0] = v[1];
      a[1] = 0.5 * (v[2] - v[0]);
      a[2] = 0.5 * (2 * v[0] - 5 * v[1] + 4 * v[2] - v[3]);
      a[3] = 0.5 * (-v[0] + 3 * v[1] - 3 * v[2] + v[3]);
      break;
    case Curve2D::Kind::Bezier:
      a[0] = v[0];
      a[1] = 3 * (v[1] - v[0]);
      a[2] = 3 * (v[0] - 2 * v[1] + v[2]);
      a[3] = -v[0] + 3 * v[1] - 3 * v[2] + v[3];
      break;
    }
  };
  fill(c.x, p.ax);
  fill(c.y, p.ay);
  endPoints(c, p.x0, p.y0, p.x1, p.y1);
  return p;
}

std::string checkPrismPaths(const std::vector<Curve2D> &curves, size_t &badCurve) {
  badCurve = 0;
  if (curves.empty()) return "a prism needs at least one closed path of curves";
  bool open = false;
  double sx = 0, sy = 0, px = 0, py = 0;
  for (size_t i = 0; i < curves.size(); ++i) {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    endPoints(curves[i], x0, y0, x1, y1);
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(curves[i].x[k]) || !std::isfinite(curves[i].y[k])) {
        badCurve = i;
        return "a curve point is not finite";
      }
    if (!open) {
      sx = x0, sy = y0;
      open = true;
    } else if (!samePoint(x0, y0, px, py)) {
      badCurve = i;
      return "the curve does not start where the previous curve ends";
    }
    px = x1, py = y1;
    if (samePoint(x1, y1, sx, sy)) open = false;   // the path is closed
  }
  if (open) {
    badCurve = curves.size() - 1;
    return "the path is not closed (its last point is not its first)";
  }
  return {};
}

PrismShape::PrismShape(Vec3 base, Vec3 cap, const std::vector<Curve2D> &curves, double conicFactor,
                       bool closed, bool sturm)
    : base_(base), frame_(frameFromAxis(normalize(cap - base))), height_(length(cap - base)),
      conic_(conicFactor), kappa_((1 - conicFactor) / length(cap - base)), closed_(closed), sturm_(sturm) {
  minX_ = minY_ = kInf;
  maxX_ = maxY_ = -kInf;
  std::vector<int> pathOf;
  int path = 0;
  double sx = 0, sy = 0;
  bool open = false;
  double arc = 0;
  for (const Curve2D &c2 : curves) {
    Curve cv{};
    cv.c = powerForm(c2);
    const double *ax = cv.c.ax, *ay = cv.c.ay;
    // Bounding box from the Bezier control points of the power form (the
    // curve lies in their convex hull).
    double bx[4] = {ax[0], ax[0] + ax[1] / 3, ax[0] + 2 * ax[1] / 3 + ax[2] / 3, cv.c.x1};
    double by[4] = {ay[0], ay[0] + ay[1] / 3, ay[0] + 2 * ay[1] / 3 + ay[2] / 3, cv.c.y1};
    cv.minX = *std::min_element(bx, bx + 4);
    cv.maxX = *std::max_element(bx, bx + 4);
    cv.minY = *std::min_element(by, by + 4);
    cv.maxY = *std::max_element(by, by + 4);
    // Y-monotonic pieces: split at the roots of Y'(u) inside (0, 1).
    cv.breaks[0] = 0;
    cv.yAt[0] = cv.c.y0;
    cv.numBreaks = 1;
    double r[2];
    int n = solveQuadratic(3 * ay[3], 2 * ay[2], ay[1], r);
    for (int i = 0; i < n; ++i)
      if (r[i] > 0 && r[i] < 1 && r[i] > cv.breaks[cv.numBreaks - 1]) {
        cv.breaks[cv.numBreaks] = r[i];
        cv.yAt[cv.numBreaks++] = evalCubic(ay, r[i]);
      }
    cv.breaks[cv.numBreaks] = 1;
    cv.yAt[cv.numBreaks++] = cv.c.y1;
    cv.length = arcLength(cv.c, 1);
    cv.arcStart = arc;
    arc += cv.length;
    if (!open) {
      sx = cv.c.x0, sy = cv.c.y0;
      open = true;
    }
    pathOf.push_back(path);
    if (samePoint(cv.c.x1, cv.c.y1, sx, sy)) {
      open = false;
      ++path;
      arc = 0;
    }
    minX_ = std::fmin(minX_, cv.minX);
    maxX_ = std::fmax(maxX_, cv.maxX);
    minY_ = std::fmin(minY_, cv.minY);
    maxY_ = std::fmax(maxY_, cv.maxY);
    curves_.push_back(cv);
  }
  size_ = std::fmax(std::fmax(maxX_ - minX_, maxY_ - minY_), height_);
  if (conic_ < 1) {
    // The section at height z is s(z) times the base section, s from 1 down
    // to k: the union of those boxes is the base box joined with k times it
    // (it reaches the axis only when k = 0). Tight boxes keep a conic text's
    // glyph clusters from all swelling to the convergence point (speed).
    minX_ = std::fmin(minX_, conic_ * minX_);
    minY_ = std::fmin(minY_, conic_ * minY_);
    maxX_ = std::fmax(maxX_, conic_ * maxX_);
    maxY_ = std::fmax(maxY_, conic_ * maxY_);
  }
  // A curve is clean when its box meets no other path's box: then no other
  // region can cover it, and every point of it separates solid from empty.
  const double near = 10 * kSideStep * size_;
  std::vector<double> pMinX(path + 1, kInf), pMaxX(path + 1, -kInf), pMinY(path + 1, kInf), pMaxY(path + 1, -kInf);
  for (size_t i = 0; i < curves_.size(); ++i) {
    int p = pathOf[i];
    pMinX[p] = std::fmin(pMinX[p], curves_[i].minX);
    pMaxX[p] = std::fmax(pMaxX[p], curves_[i].maxX);
    pMinY[p] = std::fmin(pMinY[p], curves_[i].minY);
    pMaxY[p] = std::fmax(pMaxY[p], curves_[i].maxY);
  }
  for (size_t i = 0; i < curves_.size(); ++i) {
    bool clean = true;
    const Curve &a = curves_[i];
    for (int p = 0; p <= path && clean; ++p) {
      if (p == pathOf[i] || !(pMinX[p] <= pMaxX[p])) continue;
      if (a.minX - near <= pMaxX[p] && pMinX[p] - near <= a.maxX && a.minY - near <= pMaxY[p] &&
          pMinY[p] - near <= a.maxY)
        clean = false;
    }
    curves_[i].clean = clean;
  }
}

int PrismShape::winding(double x, double y) const {
  int w = 0;
  for (const Curve &cv : curves_) {
    if (y < cv.minY || y > cv.maxY || x > cv.maxX) continue;
    for (int i = 0; i + 1 < cv.numBreaks; ++i) {
      double ya = cv.yAt[i], yb = cv.yAt[i + 1];
      if ((ya > y) == (yb > y)) continue;   // half-open: exact and shared at vertices
      double u = solveMonotone(cv.c.ay, y, cv.breaks[i], cv.breaks[i + 1], yb > ya);
      if (evalCubic(cv.c.ax, u) > x) w += yb > ya ? 1 : -1;
    }
  }
  return w;
}

bool PrismShape::isBoundary(const Curve &cv, double u, double qx, double qy) const {
  if (cv.clean) return true;
  double tx = evalCubicDerivative(cv.c.ax, u), ty = evalCubicDerivative(cv.c.ay, u);
  double tl = std::hypot(tx, ty);
  if (!(tl > 0)) {
    tx = cv.c.x1 - cv.c.x0, ty = cv.c.y1 - cv.c.y0;
    tl = std::hypot(tx, ty);
    if (!(tl > 0)) return false;
  }
  double step = kSideStep * size_ / tl;
  int right = winding(qx + ty * step, qy - tx * step);
  int left = winding(qx - ty * step, qy + tx * step);
  return (right == 0) != (left == 0);
}

bool PrismShape::localBoxInterval(const Vec3 &o, const Vec3 &d, double &lo, double &hi) const {
  const double pad = kBoxPadding * size_;
  const double bmin[3] = {minX_ - pad, minY_ - pad, -pad}, bmax[3] = {maxX_ + pad, maxY_ + pad, height_ + pad};
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (o[k] < bmin[k] || o[k] > bmax[k]) return false;
      continue;
    }
    double a = (bmin[k] - o[k]) / d[k], b = (bmax[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    lo = std::fmax(lo, a);
    hi = std::fmin(hi, b);
  }
  return lo <= hi && std::isfinite(lo) && std::isfinite(hi);
}

void PrismShape::allCrossings(const Vec3 &o, const Vec3 &d, double lo, double hi, SolverMode mode,
                              HitList &out) const {
  // Move the origin to the box entry so that nothing below cancels for a far ray.
  const Vec3 os = o + d * lo;
  const double span = hi - lo;
  const double s0 = 1 - kappa_ * os.z, s1 = -kappa_ * d.z;
  // The ray's homogeneous 2D line: (os.x, os.y, s0) x (d.x, d.y, s1).
  const double L0 = os.y * s1 - s0 * d.y, L1 = s0 * d.x - os.x * s1, L2 = os.x * d.y - os.y * d.x;
  SolverStats *stats = &threadSolverStats();
  // L0 = L1 = 0: the ray runs along the walls' direction (down a straight
  // prism), every wall equation is the constant L2 and no wall is crossed;
  // asking the solver would only count a zero polynomial as a fall-back.
  const bool alongWalls = L0 == 0 && L1 == 0;
  for (size_t i = 0; i < curves_.size() && !alongWalls; ++i) {
    const Curve &cv = curves_[i];
    // The curve's box entirely on one side of the line: no crossing.
    double e00 = L0 * cv.minX + L1 * cv.minY + L2, e01 = L0 * cv.minX + L1 * cv.maxY + L2;
    double e10 = L0 * cv.maxX + L1 * cv.minY + L2, e11 = L0 * cv.maxX + L1 * cv.maxY + L2;
    if ((e00 > 0 && e01 > 0 && e10 > 0 && e11 > 0) || (e00 < 0 && e01 < 0 && e10 < 0 && e11 < 0)) continue;
    double c[4];
    for (int k = 0; k < 4; ++k) c[k] = L0 * cv.c.ax[k] + L1 * cv.c.ay[k];
    c[0] += L2;
    double us[3];
    int n = solveInInterval(c, 3, -kParameterMargin, 1 + kParameterMargin, us, mode, stats);
    for (int j = 0; j < n; ++j) {
      double u = std::clamp(us[j], 0.0, 1.0);
      double X = evalCubic(cv.c.ax, u), Y = evalCubic(cv.c.ay, u);
      double denX = d.x - s1 * X, denY = d.y - s1 * Y;
      double t;
      if (std::fabs(denX) >= std::fabs(denY)) {
        if (denX == 0) continue;   // the ray runs along the wall
        t = (s0 * X - os.x) / denX;
      } else {
        t = (s0 * Y - os.y) / denY;
      }
      if (!(t >= 0 && t <= span)) continue;
      double z = os.z + t * d.z;
      if (z < 0 || z > height_ || !(s0 + t * s1 > 0)) continue;
      if (!isBoundary(cv, u, X, Y)) continue;
      out.push_back({lo + t, 0, uint32_t(kFirstWall + i)});
    }
  }
  if (!closed_ || d.z == 0) return;
  double tb = -os.z / d.z;
  if (tb >= 0 && tb <= span && winding(os.x + tb * d.x, os.y + tb * d.y) != 0)
    out.push_back({lo + tb, 1, kBaseCap});
  if (conic_ > 0) {
    double tt = (height_ - os.z) / d.z;
    if (tt >= 0 && tt <= span &&
        winding((os.x + tt * d.x) / conic_, (os.y + tt * d.y) / conic_) != 0)
      out.push_back({lo + tt, 1, kTopCap});
  }
}

Bounds3 PrismShape::bounds() const {
  Bounds3 b;
  const double pad = kBoxPadding * size_;
  for (int i = 0; i < 8; ++i) {
    Vec3 corner{(i & 1) ? maxX_ + pad : minX_ - pad, (i & 2) ? maxY_ + pad : minY_ - pad,
                (i & 4) ? height_ + pad : -pad};
    b.extend(base_ + frame_.toWorld(corner));
  }
  return b;
}

bool PrismShape::intersect(const Ray &ray, double tMin, double tMax, Hit &hit) const {
  Vec3 o = frame_.toLocal(ray.origin - base_), d = frame_.toLocal(ray.dir);
  double lo = tMin, hi = tMax;
  if (!localBoxInterval(o, d, lo, hi)) return false;
  HitList all;
  allCrossings(o, d, lo, hi, solverModeFor(sturm_), all);
  bool found = false;
  for (const Hit &h : all)
    if (h.t > tMin && h.t < tMax && (!found || h.t < hit.t)) {
      hit = h;
      found = true;
    }
  return found;
}

void PrismShape::crossings(const Ray &ray, HitList &out) const {
  Vec3 o = frame_.toLocal(ray.origin - base_), d = frame_.toLocal(ray.dir);
  double lo = -kInf, hi = kInf;
  if (!localBoxInterval(o, d, lo, hi)) return;
  HitList all;
  allCrossings(o, d, lo, hi, solverModeFor(sturm_), all);
  std::sort(all.begin(), all.end(), [](const Hit &a, const Hit &b) { return a.t < b.t; });
  for (const Hit &h : all) out.push_back(h);
}

void PrismShape::intervals(const Ray &ray, IntervalList &out) const {
  if (!closed_) return;
  HitList all;
  crossings(ray, all);
  // Two curves meeting at a vertex may both report the crossing there, so
  // instead of pairing crossings blindly, each gap between consecutive
  // crossings is classified by the point in its middle.
  size_t i = 0;
  while (i + 1 < all.size()) {
    if (!(all[i].t < all[i + 1].t) || !inside(ray.at(0.5 * (all[i].t + all[i + 1].t)))) {
      ++i;
      continue;
    }
    size_t j = i + 1;
    while (j + 1 < all.size() && (!(all[j].t < all[j + 1].t) || inside(ray.at(0.5 * (all[j].t + all[j + 1].t)))))
      ++j;
    out.push_back({all[i], all[j]});
    i = j + 1;
  }
}

bool PrismShape::inside(Vec3 p) const {
  Vec3 q = frame_.toLocal(p - base_);
  if (!(q.z > 0 && q.z < height_)) return false;
  double s = 1 - kappa_ * q.z;
  if (!(s > 0)) return false;
  return winding(q.x / s, q.y / s) != 0;
}

double PrismShape::closestU(const Curve &cv, double qx, double qy) const {
  double best = 0, bestD = kInf;
  for (int i = 0; i <= 16; ++i) {
    double u = i / 16.0;
    double d = std::hypot(evalCubic(cv.c.ax, u) - qx, evalCubic(cv.c.ay, u) - qy);
    if (d < bestD) bestD = d, best = u;
  }
  // Newton on (Q(u) - q) . Q'(u) = 0.
  for (int k = 0; k < 8; ++k) {
    double ex = evalCubic(cv.c.ax, best) - qx, ey = evalCubic(cv.c.ay, best) - qy;
    double tx = evalCubicDerivative(cv.c.ax, best), ty = evalCubicDerivative(cv.c.ay, best);
    double sx = 6 * cv.c.ax[3] * best + 2 * cv.c.ax[2], sy = 6 * cv.c.ay[3] * best + 2 * cv.c.ay[2];
    double f = ex * tx + ey * ty, df = tx * tx + ty * ty + ex * sx + ey * sy;
    if (!(df > 0)) break;
    best = std::clamp(best - f / df, 0.0, 1.0);
  }
  return best;
}

const PrismShape::Curve &PrismShape::wallCurve(const Hit &hit) const {
  return curves_[std::min<size_t>(hit.face - kFirstWall, curves_.size() - 1)];
}

SurfacePoint PrismShape::surface(Vec3 p, const Hit &hit) const {
  Vec3 q = frame_.toLocal(p - base_);
  SurfacePoint sp;
  sp.u = q.x;
  sp.v = q.y;
  if (hit.face == kBaseCap || hit.face == kTopCap) {
    sp.normal = frame_.toWorld({0, 0, hit.face == kBaseCap ? -1.0 : 1.0});
    sp.part = 1;
    return sp;
  }
  const Curve &cv = wallCurve(hit);
  double s = 1 - kappa_ * q.z;
  sp.part = 0;
  sp.v = q.z;
  if (!(s > 0)) {   // the apex of a sharp conic prism
    sp.normal = frame_.z;
    return sp;
  }
  double qx = q.x / s, qy = q.y / s;
  double u = closestU(cv, qx, qy);
  double X = evalCubic(cv.c.ax, u), Y = evalCubic(cv.c.ay, u);
  double tx = evalCubicDerivative(cv.c.ax, u), ty = evalCubicDerivative(cv.c.ay, u);
  if (!(std::hypot(tx, ty) > 0)) tx = cv.c.x1 - cv.c.x0, ty = cv.c.y1 - cv.c.y0;
  // (Y', -X') points out of a counter-clockwise region; the side test says
  // which side of this wall is empty, whatever the orientation.
  double tl = std::hypot(tx, ty);
  double step = kSideStep * size_ / (tl > 0 ? tl : 1);
  double sign = winding(qx + ty * step, qy - tx * step) == 0 ? 1 : -1;
  Vec3 n{ty, -tx, kappa_ * (X * ty - tx * Y)};
  sp.normal = frame_.toWorld(n * sign);
  // Along the path in distance units: the arc length of the base section up
  // to this point, so the walls' generators are the lines of constant u.
  sp.u = cv.arcStart + arcLength(cv.c, u);
  return sp;
}

bool PrismShape::tangents(Vec3 p, const Hit &hit, Vec3 &dPdu, Vec3 &dPdv) const {
  if (hit.face == kBaseCap || hit.face == kTopCap) {
    dPdu = frame_.x;
    dPdv = frame_.y;
    return true;
  }
  Vec3 q = frame_.toLocal(p - base_);
  const double s = 1 - kappa_ * q.z;
  if (!(s > 0)) return false;   // the apex: every wall meets there
  const Curve &cv = wallCurve(hit);
  const double u = closestU(cv, q.x / s, q.y / s);
  const double tx = evalCubicDerivative(cv.c.ax, u), ty = evalCubicDerivative(cv.c.ay, u);
  const double tl = std::hypot(tx, ty);
  if (!(tl > 0)) return false;   // a cusp of the curve: no tangent direction
  const double X = evalCubic(cv.c.ax, u), Y = evalCubic(cv.c.ay, u);
  // P(u, v) = (s(v) C(l^-1(u)), v): d/du moves along the section at unit
  // base-arc speed, scaled by s; d/dv follows the generator s(v) C + v z.
  dPdu = frame_.toWorld(Vec3{tx / tl, ty / tl, 0} * s);
  dPdv = frame_.toWorld(Vec3{-kappa_ * X, -kappa_ * Y, 1});
  return true;
}

std::unique_ptr<Shape> makePrismShape(const Object &o, std::string &why) {
  if (o.points.size() < 2) {
    why = "prism: missing base or cap";
    return nullptr;
  }
  if (!isFinite(o.points[0]) || !isFinite(o.points[1]) || !std::isfinite(o.sweep->conicFactor)) {
    why = "prism: a value is not finite";
    return nullptr;
  }
  if (!(length(o.points[1] - o.points[0]) > 0)) {
    why = "prism: the base and the cap are the same point";
    return nullptr;
  }
  if (!(o.sweep->conicFactor >= 0 && o.sweep->conicFactor <= 1)) {
    why = "prism: conic_factor must be between 0 and 1";
    return nullptr;
  }
  size_t bad = 0;
  std::string pathError = checkPrismPaths(o.sweep->curves, bad);
  if (!pathError.empty()) {
    why = "prism: " + pathError;
    return nullptr;
  }
  return std::make_unique<PrismShape>(o.points[0], o.points[1], o.sweep->curves, o.sweep->conicFactor,
                                      o.closure == Closure::Closed, o.sturm);
}

} // namespace imagin
