// Perlin noise of chapter 12: the sum of `octaves` value-noise octaves, each
// of twice the frequency and half the amplitude of the previous.
//
// One definition, written out with its formula and the proof of its range in
// docs/noise.md. C functions, so that generated shader code calls exactly the
// same code as the runtime's generic texture evaluation: the result is the
// same bits on every platform (only +, -, *, /, floor, comparisons and 32-bit
// integer hashing; no transcendental function, no std::rand, no unordered
// container). Build with -ffp-contract=off (the project does).
#pragma once

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  IMG_NOISE_RANGE_CENTER = 0,     // values in [-amplitude, amplitude]
  IMG_NOISE_RANGE_POSITIVE = 1,   // values in [0, amplitude]
};
enum {
  IMG_NOISE_LINEAR = 0,           // same codes as imagin::Interpolation
  IMG_NOISE_COSINE = 1,
};

typedef struct ImgNoiseParams {
  double amplitude;      // >= 0
  double periodicity;    // > 0: the lattice spacing of the first octave
  int32_t octaves;       // 1 … 20 (clamped to that range)
  int32_t range;         // IMG_NOISE_RANGE_*
  int32_t interpolation; // IMG_NOISE_LINEAR or IMG_NOISE_COSINE
  int32_t blur;          // 0 or 1: lattice values averaged with their neighbours
} ImgNoiseParams;

// The noise at (x, y, z). A non-finite input or parameter, an amplitude <= 0
// or a periodicity <= 0 gives 0.
double img_noise(double x, double y, double z, const ImgNoiseParams *params);

// The analytic gradient of img_noise at (x, y, z), in grad[0..2] (0 where
// img_noise is 0 for one of the reasons above). At a lattice plane with linear
// interpolation, where the noise has a kink, it is the one-sided derivative
// from the cell the point falls in (floor decides).
void img_noise_gradient(double x, double y, double z, const ImgNoiseParams *params,
                        double grad[3]);

// Both at once (one pass over the octaves): returns img_noise, writes the gradient.
double img_noise_value_gradient(double x, double y, double z, const ImgNoiseParams *params,
                                double grad[3]);

// ---- The building blocks, exposed for tests and for documentation.

// The pseudo-random value in (-1, 1) at lattice point (i, j, k) of octave
// `octave` (0-based), before any blur.
double img_noise_lattice_value(uint32_t i, uint32_t j, uint32_t k, uint32_t octave);

// Octave `octave` alone, e_octave(X, Y, Z), in [-1, 1], at coordinates
// already scaled by the octave's frequency (lattice spacing 1). If grad is not
// null, it receives the gradient with respect to X, Y, Z. Non-finite
// coordinates give 0.
double img_noise_octave(double X, double Y, double Z, uint32_t octave, int32_t interpolation,
                        int32_t blur, double grad[3]);

// Octaves 0 … count-1 (count <= 20) at once: e[k] = img_noise_octave(x * f_k,
// y * f_k, z * f_k, k, interpolation, blur, grad ? grad + 3 k : null) with
// f_0 = f0 and f_{k+1} = f_k * 2, to the same bits. On a CPU with AVX2 four
// octaves run side by side, one per lane, in the same IEEE operations
// (NoiseOctavesAvx2.cpp); elsewhere, and for blurred noise, one at a time.
void img_noise_octaves(double x, double y, double z, double f0, uint32_t count, int32_t interpolation,
                       int32_t blur, double *e, double *grad);

#ifdef __cplusplus
}

#include "runtime/math/Vec3.h"

namespace imagin {

struct Noise;   // runtime/scene/Scene.h

ImgNoiseParams toNoiseParams(const Noise &params);
double noise(const Noise &params, Vec3 p);
// The noise at p, with its gradient in `gradient`.
double noise(const Noise &params, Vec3 p, Vec3 &gradient);

} // namespace imagin
#endif
