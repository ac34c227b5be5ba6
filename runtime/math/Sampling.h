// Maps from the unit square onto disks, spheres and cones of directions.
#pragma once

#include "runtime/math/LowDiscrepancy.h"
#include "runtime/math/Vec3.h"

#include <cmath>

namespace imagin {

// Concentric map (Shirley-Chiu): keeps the strata of the square compact on the disk.
inline void squareToDisk(Sample2 s, double &dx, double &dy) {
  constexpr double kPiOver4 = 0.78539816339744830962;
  double a = 2 * s.x - 1, b = 2 * s.y - 1;
  if (a == 0 && b == 0) { dx = dy = 0; return; }
  double r, phi;
  if (std::fabs(a) > std::fabs(b)) { r = a; phi = kPiOver4 * (b / a); }
  else { r = b; phi = 2 * kPiOver4 - kPiOver4 * (a / b); }
  dx = r * std::cos(phi);
  dy = r * std::sin(phi);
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
inline Vec3 squareToCone(Sample2 s, double cosMax) {
  constexpr double kTwoPi = 6.28318530717958647692;
  double z = 1 - s.x * (1 - cosMax);
  double r = std::sqrt(maxNum(0.0, 1 - z * z));
  double phi = kTwoPi * s.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

} // namespace imagin
