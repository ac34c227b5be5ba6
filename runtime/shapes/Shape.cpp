// Shared parts of the shape interface.
#include "runtime/shapes/Shape.h"

#include <cmath>
#include <utility>

namespace imagin {

void Shape::crossings(const Ray &ray, HitList &out) const {
  IntervalList spans;
  intervals(ray, spans);
  for (const Interval &s : spans) {
    if (std::isfinite(s.enter.t)) out.push_back(s.enter);
    if (std::isfinite(s.leave.t)) out.push_back(s.leave);
  }
}

Vec3 projectOntoPlane(Vec3 p, Vec3 n, double offset) {
  // An axis-aligned plane (n = +-e_axis) gets its coordinate set exactly:
  // n[axis] = +-1, so offset * n[axis] is offset / n[axis]. The three cases
  // written out (a loop over the axes with % 3 and Vec3's operator[] was 1.5%
  // of a textures render, called for every floor hit).
  if (n.x == 0 && n.y == 0 && std::fabs(n.z) == 1) return {p.x, p.y, offset * n.z};
  if (n.y == 0 && n.z == 0 && std::fabs(n.x) == 1) return {offset * n.x, p.y, p.z};
  if (n.z == 0 && n.x == 0 && std::fabs(n.y) == 1) return {p.x, offset * n.y, p.z};
  Vec3 q = p - n * (dot(n, p) - offset);
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) ? q : p;
}

int solveQuadraticHalfB(double a, double b, double c, double &t0, double &t1) {
  if (a == 0) {
    if (b == 0) return 0;
    t0 = t1 = -c / (2 * b);
    return 2;
  }
  double disc = b * b - a * c;
  if (!(disc >= 0)) return 0;
  double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0) {   // b == 0 and c == 0: double root at 0
    t0 = t1 = 0;
    return 2;
  }
  double r0 = q / a, r1 = c / q;
  if (r0 > r1) std::swap(r0, r1);
  t0 = r0;
  t1 = r1;
  return 2;
}

} // namespace imagin
