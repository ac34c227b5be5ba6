// Fresnel equations for dielectrics.
#include "runtime/render/Optics.h"

#include <algorithm>

namespace imagin {

double fresnelDielectric(double cosI, double n1, double n2) {
  cosI = std::clamp(cosI, 0.0, 1.0);
  if (!(n1 > 0) || !(n2 > 0)) return 1;
  double eta = n1 / n2;
  double sin2T = eta * eta * (1 - cosI * cosI);
  if (sin2T >= 1) return 1;   // total internal reflection
  double cosT = std::sqrt(1 - sin2T);
  double rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
  double rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
  double r = 0.5 * (rs * rs + rp * rp);
  return std::isfinite(r) ? std::clamp(r, 0.0, 1.0) : 1.0;
}

bool refract(Vec3 d, Vec3 n, double eta, Vec3 &out) {
  double cosI = -dot(d, n);
  double sin2T = eta * eta * maxNum(0.0, 1 - cosI * cosI);
  if (sin2T >= 1) return false;
  double cosT = std::sqrt(1 - sin2T);
  out = normalize(d * eta + n * (eta * cosI - cosT));
  return true;
}

} // namespace imagin
