// Maps from the unit square onto disks, spheres and cones of directions.
#pragma once

#include "runtime/math/LowDiscrepancy.h"
#include "runtime/math/SinCosSmall.h"
#include "runtime/math/Vec3.h"

#include <cmath>

namespace imagin {

// Concentric map (Shirley-Chiu): keeps the strata of the square compact on the disk.
// Its angle is pi/4 (b / a) or pi/2 - pi/4 (a / b), so every sine and cosine
// it needs is of an angle within [-pi/4, pi/4] (the second case swaps them).
inline void squareToDisk(Sample2 s, double &dx, double &dy) {
  constexpr double kPiOver4 = 0.78539816339744830962;
  double a = 2 * s.x - 1, b = 2 * s.y - 1;
  if (a == 0 && b == 0) { dx = dy = 0; return; }
  double sn, cs;
  if (std::fabs(a) > std::fabs(b)) {
    sinCosSmall(kPiOver4 * (b / a), sn, cs);
    dx = a * cs;
    dy = a * sn;
  } else {
    sinCosSmall(kPiOver4 * (a / b), sn, cs);   // cos(pi/2 - t) = sin t, sin(pi/2 - t) = cos t
    dx = b * sn;
    dy = b * cs;
  }
}

// Uniform point on the unit sphere (Archimedes: z uniform in [-1, 1]).
inline Vec3 squareToSphere(Sample2 s) {
  constexpr double kTwoPi = 6.28318530717958647692;
  double z = 1 - 2 * s.x;
  double r = std::sqrt(maxNum(0.0, 1 - z * z));
  double phi = kTwoPi * s.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform direction in the cone of half-angle with cosine cosMax around +z.
// The angle 2 pi s.y is taken from the nearest quarter turn k / 4 (s.y - k / 4
// is exact), so its sine and cosine come from an angle within [-pi/4, pi/4].
inline Vec3 squareToCone(Sample2 s, double cosMax) {
  constexpr double kTwoPi = 6.28318530717958647692;
  double z = 1 - s.x * (1 - cosMax);
  double r = std::sqrt(maxNum(0.0, 1 - z * z));
  const int quarter = int(s.y * 4 + 0.5);   // 0-4: s.y in [0, 1)
  double sn, cs;
  sinCosSmall(kTwoPi * (s.y - quarter * 0.25), sn, cs);
  double cosPhi, sinPhi;
  switch (quarter & 3) {
  case 0: cosPhi = cs, sinPhi = sn; break;
  case 1: cosPhi = -sn, sinPhi = cs; break;
  case 2: cosPhi = -cs, sinPhi = -sn; break;
  default: cosPhi = sn, sinPhi = -cs; break;
  }
  return {r * cosPhi, r * sinPhi, z};
}

} // namespace imagin
