// Sine and cosine of an angle within [-pi/4, pi/4], without a libm call.
//
// The sampling maps (Sampling.h) turn every lens and soft-light sample into
// an angle; the C library's sincos, with its general range reduction and the
// call, was 7-8% of bench/scenes/soft_dof_fog.img. On this small interval
// the Taylor series, summed by Horner's rule in t^2, is within a few units in
// the last place (tests/unit/render/SamplingTest.cpp measures it against
// std::sin and std::cos): the first term left out, t^17/17! for the sine and
// t^18/18! for the cosine, is below 5e-17 there.
#pragma once

namespace imagin {

namespace sincos_detail {
constexpr double inverseFactorial(int n) {
  double f = 1;
  for (int k = 2; k <= n; ++k) f *= k;
  return 1 / f;
}
} // namespace sincos_detail

// |t| <= pi/4 (beyond it the error grows: not for general use).
inline void sinCosSmall(double t, double &s, double &c) {
  using sincos_detail::inverseFactorial;
  const double u = t * t;
  // sin t = t (1 - u/3! + u^2/5! - ... - u^7/15!)
  double ps = -inverseFactorial(15);
  ps = inverseFactorial(13) + u * ps;
  ps = -inverseFactorial(11) + u * ps;
  ps = inverseFactorial(9) + u * ps;
  ps = -inverseFactorial(7) + u * ps;
  ps = inverseFactorial(5) + u * ps;
  ps = -inverseFactorial(3) + u * ps;
  s = t + t * (u * ps);
  // cos t = 1 - u/2! + u^2/4! - ... + u^8/16!
  double pc = inverseFactorial(16);
  pc = -inverseFactorial(14) + u * pc;
  pc = inverseFactorial(12) + u * pc;
  pc = -inverseFactorial(10) + u * pc;
  pc = inverseFactorial(8) + u * pc;
  pc = -inverseFactorial(6) + u * pc;
  pc = inverseFactorial(4) + u * pc;
  pc = -0.5 + u * pc;
  c = 1 + u * pc;
}

} // namespace imagin
