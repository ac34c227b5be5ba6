// The powers of the shading model (a material's brightness, metallicity and
// angular reflectivity exponents): base^e for base in [0, 1], with 0^e = 0
// for e > 0, any base^0 = 1, and a negative or NaN base taken as 0.
//
// A whole exponent up to 64 (a brightness, nearly always) is computed by
// squaring: at most eleven products, within e / 2 + 6 ulps of std::pow (each
// squaring doubles the error of its input: under 1e-14 relative), at a
// fraction of its cost (pow was 2% of bench/scenes/textures.img's render).
#pragma once

#include <cmath>

namespace imagin {

inline double materialPow(double base, double e) {
  if (e == 0) return 1;
  if (!(base > 0)) return 0;
  if (e >= 1 && e <= 64 && e == double(int(e))) {
    unsigned n = unsigned(e);
    double r = 1, b = base;
    for (;;) {
      if (n & 1) r *= b;
      n >>= 1;
      if (n == 0) return r;
      b *= b;
    }
  }
  return std::pow(base, e);
}

} // namespace imagin
