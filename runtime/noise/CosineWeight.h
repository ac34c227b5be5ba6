// The cosine interpolation weight s(t) = (1 - cos(pi t)) / 2 on [0, 1], and its
// derivative, shared by Perlin noise and by the maps.
//
// It is evaluated with a fixed polynomial (only + and *), not with the C
// library's cos, so that every platform, the IR evaluator, the JIT and render
// executables compute the same bits (docs/noise.md, "Cosine weight").
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

// s(t) for t in [0, 1]; t is clamped to [0, 1] first. Result in [0, 1], s(0) = 0,
// s(1) = 1, s(1 - t) = 1 - s(t) exactly up to the rounding of the subtraction.
double img_cosine_weight(double t);
// ds/dt = (pi / 2) sin(pi t), by the derivative of the same polynomial.
double img_cosine_weight_derivative(double t);

#ifdef __cplusplus
}

namespace imagin {
// s(t[i]) for four values at once, and when ds is not null ds/dt: lane for
// lane the very operations of img_cosine_weight and its derivative (same
// clamp, same Horner order, no fused multiply-add), so the same bits. Noise
// takes its three axes' weights from one call: the three Horner chains
// (ten dependent multiply-adds each) then run side by side.
void cosineWeights4(const double t[4], double s[4], double ds[4]);
} // namespace imagin
#endif
