// Adaptive sampling: `--spp-max N --error E` spends samples where a pixel's
// estimated error is above E and stops where it is below.
//
// The estimate. A pixel's samples are taken in rounds: round 0 takes samples
// 0 … n0-1 (n0 = min(--spp-min, N), a power of two >= 2, 2 by default); a
// later round adds the block count … count+b-1 with b = adaptiveBlock(count),
// the largest power of two dividing count, at most count/4 from 8 on and
// count itself below 8 (counts run 8, 10, 12, 14, 16, 20, 24, 28, 32, 40, …,
// 64, 80, …; from --spp-min 2: 2, 4, 8, 10, …; from 4: 4, 8, 10, …). Sample i of a pixel
// is sample i of its Owen-scrambled Sobol' streams (PixelSampler), and any 2^k
// consecutive indices from a multiple of 2^k are a complete (0,k,2)-net of
// every 2D pair. Round 0 is [0, n0) and its halves [0, n0/2) and [n0/2, n0),
// each such a block (n0 a power of two >= 2); every later block starts at a
// multiple of its size, which is a power of two, because b divides count.
// So each block is an estimate of the pixel of its own, B = the mean of its
// nb samples, independent in its stratification of A = the mean of the na
// samples before it (round 0: its two halves). The pixel's error is
// estimated from them as
//
//     e = d(A, B) * 2 / sqrt((1/na + 1/nb) (na + nb)),
//     d(A, B) = mean over channels |c(A) - c(B)| / 2  /  max(eps, mean over channels c((A + B) / 2))
//
// with c() the clamp to [0, 1] of the written picture (what is not displayed
// need not converge). The factor is 1 for halves of equal size: |A - B| / 2 is
// the standard deviation of the mean of two independent estimates, and in
// general the second form is the standard deviation of the mean of all
// na + nb samples were A and B independent means. For these nets it is
// conservative (the union is a finer net). eps = kErrorFloor = 1 makes e the
// absolute error in units of the displayable range: measured on the bench
// scene (bench/scale/adaptive_bench), a relative error (eps = 0.1 or 0.3)
// chased the darker pixels and took 20% more time for the same RMSE.
//
// The edge estimate (round 0 only, and only for a first round below 8: from
// 8 samples the halves see an edge themselves, and on the
// soft-shadow/depth-of-field/fog bench scene the term made adaptive sampling
// from 8 reach uniform 64's RMSE in 0.55 of its time instead of 0.43-0.49). A small first round often misses an
// edge: with 2 samples, one in each half of the pixel, an edge cutting off a
// quarter of it is missed half the time, and e is then 0. The neighbours see
// it: an edge between two pixels lies in one of them. After round 0 a pixel
// also gets
//
//     e_edge = max over the 4 side neighbours q of d(p, q) / (2 sqrt(n0)),
//     d(p, q) = mean over channels |c(mean of p) - c(mean of q)|,
//
// the standard deviation of the mean of n0 independent samples of a pixel
// that an edge of contrast d(p, q) splits in two equal parts. It holds for
// round 0 only: later the pixel's own halves (which by then straddle what is
// there) decide, so that a real, converged edge does not force N samples.
// Measured on whitted at 640x480 (adaptive_bench --first-round, --spp-max 64):
// from --spp-min 2 without it, pixels stopped after round 0 held 38-75% of the
// squared error (7133 of them more than 0.05 off at E = 0.04); with it 1-35%
// (53 at E = 0.01), and RMSE 0.01 took 2.3 samples a pixel instead of 2.9
// (uniform: 4.3).
//
// The first round. The default is 2 samples (it was 8). Measured with
// adaptive_bench --first-round (--spp-max 64, E from 0.04 to 0.005; samples a
// pixel for the same RMSE, interpolated between E's): textures (320x240)
// 5.1 against 9.3 at RMSE 0.0042; glass_mirrors (320x240) 8.8 against 11.6 at
// 0.0058; whitted (640x480) reaches 0.01 with 2.3 from 2, where 8 cannot take
// fewer than 8; csg_100 (320x240) 13.4 against
// 13.6 at 0.0073 and 24 against 23 at 0.0044, the one scene where 8 is as
// good. On soft_dof_fog (160x120, --spp-max 128) uniform 64's RMSE takes 22.5
// samples a pixel from 2, 23.1 from 4 and 24.6 from 8. Pixels stopped while
// more than 0.05 off were fewer from 2 at every E: the edge estimate sees
// what the two samples missed. A scene whose error is in rare bright samples
// a small first round can miss (sparks of light through a small opening)
// wants a larger --spp-min.
//
// The decision. After each round the estimates are pooled over the 3x3
// window around each pixel (their mean): a pixel takes another round while
// max(e, e_edge, pooled e) > E and its count is below N; the last round stops
// at exactly N. The mean guards against a pixel whose two halves agree by
// chance next to noisy neighbours; the max keeps an isolated noisy pixel
// going. (e_edge is not pooled: that would spread an edge over 3 pixels.)
//
// Determinism. Rounds are global: every pixel's round is computed by one
// thread from (seed, pixel, sample index) only, and the decisions are taken
// between rounds from the whole picture, in a fixed order; so the picture, the
// counts and the rays traced are the same whatever the thread count.
#pragma once

#include "runtime/image/Image.h"
#include "runtime/render/Exposure.h"
#include "runtime/render/Renderer.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace imagin {

struct AdaptiveResult {
  std::vector<uint32_t> samples;   // per pixel, row-major
  double meanSamples = 0;          // per pixel
  int rounds = 0;
};

// From this count on a round adds at most a quarter of the samples so far;
// below, a pixel doubles (adaptiveBlock), and a first round below it gets the
// edge estimate.
constexpr int kAdaptiveQuarterFrom = 8;
constexpr double kErrorFloor = 1.0;

// The error estimate of one pixel from the means of its two halves.
double adaptivePixelError(const Color &a, const Color &b);

// Whether `sppMin` can be a first round: a power of two in [2, 2^20].
bool adaptiveFirstRoundValid(int sppMin);

// The samples of round 0: min(options.sppMin, options.sppMax).
uint32_t adaptiveFirstRound(const RenderOptions &options);

// The samples the next round adds to a pixel that has `count` (> 0).
uint32_t adaptiveBlock(uint32_t count);

// Whether pixels take another round: max(own, edge, 3x3 mean of own) >
// threshold. `error` and `edge` (empty: none) are width x height row-major;
// the result has the same layout.
std::vector<uint8_t> adaptiveDecide(const std::vector<float> &error, const std::vector<float> &edge, int width,
                                    int height, double threshold);
std::vector<uint8_t> adaptiveDecide(const std::vector<float> &error, int width, int height, double threshold);

// e_edge of every pixel (the header's comment) from the pixels' means after
// a first round of `samples` each; width x height row-major.
std::vector<float> adaptiveEdgeError(const std::vector<Color> &mean, int width, int height, uint32_t samples);

// Renders `image` (already sized) adaptively with options.sppMax and
// options.adaptiveError. rays[rayCounterSlot(worker)] counts the rays of each worker.
// `tick` (may be empty) gets the fraction done.
void renderAdaptive(const Exposure &exposure, const RenderOptions &options,
                    int threads, Image &image, std::vector<uint64_t> &rays,
                    const std::function<void(double)> &tick, AdaptiveResult *result = nullptr);

} // namespace imagin
