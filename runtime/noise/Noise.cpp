// Perlin noise (value noise summed over octaves), exactly as docs/noise.md
// defines it. The order of every floating-point operation here is part of the
// definition: the regression values of tests/unit/noise pin it.
#include "runtime/noise/Noise.h"

#include "runtime/noise/CosineWeight.h"
#include "runtime/noise/NoiseOctavesAvx2.h"
#include "runtime/noise/NoiseOctavesAvx512.h"
#include "runtime/scene/Scene.h"

#include <cmath>

namespace {

constexpr int kMaxOctaves = 20;
constexpr double kTwo32 = 0x1p32, kTwoMinus32 = 0x1p-32;

// A 32-bit integer finaliser (the xor-shift-multiply "lowbias32" constants,
// published by C. Wellons): a bijection on 32 bits with good avalanche.
uint32_t mix32(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}

// One lattice coordinate: the cell index, reduced modulo 2^32, and the
// position inside the cell. X - floor(X) can round up to exactly 1 for tiny
// negative X; t = 1 at the lower cell equals t = 0 at the upper one, so that
// keeps the noise continuous.
struct Axis {
  uint32_t cell;
  double t;
};

bool splitAxis(double X, Axis &axis) {
  if (!std::isfinite(X)) return false;
  double f = std::floor(X);
  axis.t = X - f;
  // f mod 2^32 without leaving the doubles: every step is exact for an
  // integer-valued f (and gives 0 once |f| >= 2^84, all multiples of 2^32).
  double m = f - kTwo32 * std::floor(f * kTwoMinus32);
  axis.cell = static_cast<uint32_t>(m);
  return true;
}

// Blur: the binomial (1/4, 1/2, 1/4) average of three neighbours, written so
// that only the two additions round.
double blur3(double a, double b, double c) { return ((a + c) + 2 * b) * 0.25; }

double lerp(double a, double b, double s) { return a + s * (b - a); }

// The hash of lattice point (i, j, k) of an octave is built coordinate by
// coordinate, h = mix(mix(mix(seed ^ i) ^ j) ^ k); the octave code shares the
// partial hashes of neighbouring points, with the same result.
uint32_t octaveSeed(uint32_t octave) { return (octave + 1U) * 0x9e3779b9U; }
uint32_t hashStep(uint32_t h, uint32_t coordinate) { return mix32(h ^ coordinate); }

// The top 24 bits of the hash, mapped onto the odd numerators
// -(2^24 - 1) … 2^24 - 1 over 2^24: exact (no rounding anywhere), symmetric
// about 0, 2^24 equally likely values in (-1, 1).
double hashToValue(uint32_t h) {
  double top = static_cast<double>(h >> 8);
  return (2 * top - 16777215.0) * 0x1p-24;
}

} // namespace

extern "C" double img_noise_lattice_value(uint32_t i, uint32_t j, uint32_t k, uint32_t octave) {
  return hashToValue(hashStep(hashStep(hashStep(octaveSeed(octave), i), j), k));
}

namespace {

// The lattice values of the SIDE^3 points (cell + offset + a, …, …),
// a, b, c in [0, SIDE), into g[c][b][a].
template <int SIDE>
void gatherLattice(uint32_t cx, uint32_t cy, uint32_t cz, uint32_t offset, uint32_t octave,
                   double (&g)[SIDE][SIDE][SIDE]) {
  uint32_t seed = octaveSeed(octave);
  uint32_t hx[SIDE], hxy[SIDE][SIDE];
  for (int a = 0; a < SIDE; ++a) hx[a] = hashStep(seed, cx + uint32_t(a) - offset);
  for (int b = 0; b < SIDE; ++b)
    for (int a = 0; a < SIDE; ++a) hxy[b][a] = hashStep(hx[a], cy + uint32_t(b) - offset);
  for (int c = 0; c < SIDE; ++c)
    for (int b = 0; b < SIDE; ++b)
      for (int a = 0; a < SIDE; ++a) g[c][b][a] = hashToValue(hashStep(hxy[b][a], cz + uint32_t(c) - offset));
}

} // namespace

extern "C" double img_noise_octave(double X, double Y, double Z, uint32_t octave,
                                   int32_t interpolation, int32_t blur, double grad[3]) {
  if (grad) grad[0] = grad[1] = grad[2] = 0;
  Axis ax, ay, az;
  if (!splitAxis(X, ax) || !splitAxis(Y, ay) || !splitAxis(Z, az)) return 0;

  // v[c][b][a]: the lattice value at corner (cell + a, cell + b, cell + c).
  double v[2][2][2];
  if (!blur) {
    gatherLattice<2>(ax.cell, ay.cell, az.cell, 0, octave, v);
  } else {
    // The 4x4x4 neighbourhood (offsets -1 … 2), then the separable average
    // along x, then y, then z, at the 8 corners.
    double g[4][4][4];
    gatherLattice<4>(ax.cell, ay.cell, az.cell, 1, octave, g);
    double sx[4][4][2];
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 2; ++a) sx[c][b][a] = blur3(g[c][b][a], g[c][b][a + 1], g[c][b][a + 2]);
    double sxy[4][2][2];
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a)
          sxy[c][b][a] = blur3(sx[c][b][a], sx[c][b + 1][a], sx[c][b + 2][a]);
    for (int c = 0; c < 2; ++c)
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) v[c][b][a] = blur3(sxy[c][b][a], sxy[c + 1][b][a], sxy[c + 2][b][a]);
  }

  // The weights s(t) of the upper lattice values along each axis and ds/dt.
  double sX, dsX, sY, dsY, sZ, dsZ;
  if (interpolation == IMG_NOISE_COSINE) {
    // The three axes in one call: their polynomials evaluated side by side.
    const double t[4] = {ax.t, ay.t, az.t, az.t};
    double s[4], ds[4];
    imagin::cosineWeights4(t, s, grad ? ds : nullptr);
    sX = s[0], sY = s[1], sZ = s[2];
    dsX = grad ? ds[0] : 0, dsY = grad ? ds[1] : 0, dsZ = grad ? ds[2] : 0;
  } else {
    sX = ax.t, sY = ay.t, sZ = az.t;   // linear: s(t) = t, ds/dt = 1
    dsX = dsY = dsZ = 1;
  }

  // Along x, then y, then z.
  double dx00 = v[0][0][1] - v[0][0][0], x00 = v[0][0][0] + sX * dx00;
  double dx10 = v[0][1][1] - v[0][1][0], x10 = v[0][1][0] + sX * dx10;
  double dx01 = v[1][0][1] - v[1][0][0], x01 = v[1][0][0] + sX * dx01;
  double dx11 = v[1][1][1] - v[1][1][0], x11 = v[1][1][0] + sX * dx11;
  double dy0 = x10 - x00, y0 = x00 + sY * dy0;
  double dy1 = x11 - x01, y1 = x01 + sY * dy1;
  double dz = y1 - y0;
  double e = y0 + sZ * dz;

  if (grad) {
    double deX = lerp(lerp(dx00, dx10, sY), lerp(dx01, dx11, sY), sZ);
    double deY = lerp(dy0, dy1, sZ);
    grad[0] = deX * dsX;
    grad[1] = deY * dsY;
    grad[2] = dz * dsZ;
  }
  return e;
}

extern "C" void img_noise_octaves(double x, double y, double z, double f0, uint32_t count, int32_t interpolation,
                                  int32_t blur, double *e, double *grad) {
  if (count > uint32_t(kMaxOctaves)) count = kMaxOctaves;
  double freq = f0;
  uint32_t k = 0;
  if (!blur && imagin::noise_avx2::available()) {
    // Groups of eight octaves where the CPU has AVX-512 and more than four
    // are left, else of four.
    const bool wide = imagin::noise_avx512::available();
    while (k < count) {
      const uint32_t left = count - k;
      const uint32_t lanes = wide && left > 4 ? 8 : 4;
      // A last group of fewer than `lanes` octaves repeats its first
      // octave's point in the spare lanes, whose results are dropped.
      const uint32_t n = left < lanes ? left : lanes;
      double X[8], Y[8], Z[8], eg[8], gg[24];
      for (uint32_t i = 0; i < lanes; ++i) {
        if (i < n) {
          X[i] = x * freq;
          Y[i] = y * freq;
          Z[i] = z * freq;
          freq = freq * 2;
        } else {
          X[i] = X[0], Y[i] = Y[0], Z[i] = Z[0];
        }
      }
      const bool cosine = interpolation == IMG_NOISE_COSINE;
      const bool done = lanes == 8 ? imagin::noise_avx512::octaves8(X, Y, Z, k, cosine, eg, grad ? gg : nullptr)
                                   : imagin::noise_avx2::octaves4(X, Y, Z, k, cosine, eg, grad ? gg : nullptr);
      if (done) {
        for (uint32_t i = 0; i < n; ++i) {
          e[k + i] = eg[i];
          if (grad)
            for (int a = 0; a < 3; ++a) grad[3 * (k + i) + a] = gg[3 * i + a];
        }
      } else {
        for (uint32_t i = 0; i < n; ++i)
          e[k + i] = img_noise_octave(X[i], Y[i], Z[i], k + i, interpolation, blur, grad ? grad + 3 * (k + i) : nullptr);
      }
      k += n;
    }
    return;
  }
  for (; k < count; ++k, freq = freq * 2)
    e[k] = img_noise_octave(x * freq, y * freq, z * freq, k, interpolation, blur, grad ? grad + 3 * k : nullptr);
}

namespace {

double evaluate(double x, double y, double z, const ImgNoiseParams *p, double grad[3]) {
  if (grad) grad[0] = grad[1] = grad[2] = 0;
  if (!p) return 0;
  double A = p->amplitude, P = p->periodicity;
  if (!(A > 0) || !(P > 0) || !std::isfinite(A) || !std::isfinite(P)) return 0;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0;
  double f0 = 1 / P;
  if (!std::isfinite(f0)) return 0;
  int octaves = p->octaves < 1 ? 1 : p->octaves > kMaxOctaves ? kMaxOctaves : p->octaves;
  int32_t interpolation = p->interpolation == IMG_NOISE_COSINE ? IMG_NOISE_COSINE : IMG_NOISE_LINEAR;
  int32_t blur = p->blur ? 1 : 0;

  // S = sum_k w_k e_k(f_k p), w_k = 2^-k, f_k = 2^k f0; W = sum_k w_k (exact).
  double S = 0, W = 0, w = 1;
  double G[3] = {0, 0, 0};   // sum_k grad e_k: w_k f_k = f0 for every octave
  double e[kMaxOctaves], g[3 * kMaxOctaves];
  img_noise_octaves(x, y, z, f0, static_cast<uint32_t>(octaves), interpolation, blur, e, grad ? g : nullptr);
  for (int k = 0; k < octaves; ++k) {
    S = S + w * e[k];
    W = W + w;
    if (grad) {
      G[0] = G[0] + g[3 * k];
      G[1] = G[1] + g[3 * k + 1];
      G[2] = G[2] + g[3 * k + 2];
    }
    w = w * 0.5;
  }

  // |S| <= W in exact arithmetic; the clamp only removes rounding (a few ulps),
  // so the stated range holds exactly.
  double n = S / W;
  if (n > 1) n = 1;
  if (n < -1) n = -1;
  if (n != n) n = 0;

  bool positive = p->range == IMG_NOISE_RANGE_POSITIVE;
  if (grad) {
    double c = (A / W) * f0;
    if (positive) c = c * 0.5;
    for (int i = 0; i < 3; ++i) {
      double gi = c * G[i];
      grad[i] = std::isfinite(gi) ? gi : 0;
    }
  }
  return positive ? A * ((n + 1) * 0.5) : A * n;
}

} // namespace

extern "C" double img_noise(double x, double y, double z, const ImgNoiseParams *params) {
  return evaluate(x, y, z, params, nullptr);
}

extern "C" void img_noise_gradient(double x, double y, double z, const ImgNoiseParams *params,
                                   double grad[3]) {
  evaluate(x, y, z, params, grad);
}

extern "C" double img_noise_value_gradient(double x, double y, double z,
                                           const ImgNoiseParams *params, double grad[3]) {
  return evaluate(x, y, z, params, grad);
}

namespace imagin {

ImgNoiseParams toNoiseParams(const Noise &params) {
  ImgNoiseParams p;
  p.amplitude = params.amplitude;
  p.periodicity = params.periodicity;
  p.octaves = params.octaves;
  p.range = params.positive ? IMG_NOISE_RANGE_POSITIVE : IMG_NOISE_RANGE_CENTER;
  p.interpolation = params.interpolation == Interpolation::Cosine ? IMG_NOISE_COSINE : IMG_NOISE_LINEAR;
  p.blur = params.blur ? 1 : 0;
  return p;
}

double noise(const Noise &params, Vec3 p) {
  ImgNoiseParams c = toNoiseParams(params);
  return img_noise(p.x, p.y, p.z, &c);
}

double noise(const Noise &params, Vec3 p, Vec3 &gradient) {
  ImgNoiseParams c = toNoiseParams(params);
  double g[3];
  double v = img_noise_value_gradient(p.x, p.y, p.z, &c, g);
  gradient = {g[0], g[1], g[2]};
  return v;
}

} // namespace imagin
