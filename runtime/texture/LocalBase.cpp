// The surface coordinate base of objects with caps (LocalBase.h).
#include "runtime/texture/LocalBase.h"

#include "runtime/math/Frame.h"

#include <cmath>
#include <numbers>

namespace imagin {

namespace {

// The revolution or prism geometry local_base needs: the axis frame at the
// base, the height, and (revolution objects) the radius at each end and the
// side's v at the top rim.
struct CapGeometry {
  Vec3 base;
  Frame frame;
  double height = 0;
  bool revolution = false;
  double baseRadius = 0, topRadius = 0, topV = 0;
};

bool capGeometry(const Object &o, CapGeometry &g) {
  bool revolution;
  switch (o.kind) {
  case Object::Kind::Cylinder:
  case Object::Kind::Cone:
  case Object::Kind::Sor: revolution = true; break;
  case Object::Kind::Prism: revolution = false; break;
  default: return false;
  }
  if (o.points.size() < 2) return false;
  Vec3 axis = o.points[1] - o.points[0];
  double h = length(axis);
  if (!(h > 0) || !std::isfinite(h)) return false;
  g.base = o.points[0];
  g.frame = frameFromAxis(axis / h);
  g.height = h;
  g.revolution = revolution;
  if (o.kind == Object::Kind::Sor) {
    // The drawn profile runs from the second point to the one before last;
    // the r^2 spline passes through them, so they are the rims' radii. The
    // side's v is the height.
    if (o.sweep->profile.size() < 4) return false;
    g.baseRadius = o.sweep->profile[1].second;
    g.topRadius = o.sweep->profile[o.sweep->profile.size() - 2].second;
    g.topV = h;
  } else if (revolution) {
    if (o.scalars.empty()) return false;
    g.baseRadius = o.scalars[0];
    g.topRadius = o.kind == Object::Kind::Cone && o.scalars.size() > 1 ? o.scalars[1] : o.scalars[0];
    g.topV = std::hypot(h, g.topRadius - g.baseRadius);   // the side's v runs along the slant
  }
  return true;
}

} // namespace

bool applyLocalBase(const Object &object, ImgHit &hit, Vec3 &dPdu, Vec3 &dPdv, bool &tangentsValid) {
  bool onCap = hit.part == 1;
  if (object.localBase == LocalBase::Caps ? onCap : !onCap) return false;   // the part's own base
  CapGeometry g;
  if (!capGeometry(object, g)) return false;
  Vec3 q = g.frame.toLocal(Vec3{hit.object[0], hit.object[1], hit.object[2]} - g.base);

  if (object.localBase == LocalBase::Caps) {
    // The side in the caps' plane coordinates.
    hit.surface[0] = q.x;
    hit.surface[1] = q.y;
    dPdu = g.frame.x;
    dPdv = g.frame.y;
    tangentsValid = true;
    return true;
  }

  // A cap in the side's coordinates, continued across its rim.
  if (!g.revolution) return false;
  bool top = q.z > 0.5 * g.height;
  double R = top ? g.topRadius : g.baseRadius;
  double rho = std::hypot(q.x, q.y);
  double phi = std::atan2(q.y, q.x);
  if (phi < 0) phi += 2 * std::numbers::pi;
  hit.surface[0] = R * phi;
  hit.surface[1] = top ? g.topV + (R - rho) : -(R - rho);
  tangentsValid = rho > 0 && R > 0;
  if (tangentsValid) {
    Vec3 radial = g.frame.toWorld({q.x / rho, q.y / rho, 0});
    Vec3 around = g.frame.toWorld({-q.y / rho, q.x / rho, 0});
    dPdu = around * (rho / R);               // u = R φ: a step du turns by du / R at radius ρ
    dPdv = top ? -radial : radial;           // v grows inwards on the top cap, outwards on the base
  }
  return true;
}

} // namespace imagin
