// Antialiasing by recursive subdivision of the pixel (`--aa-depth D
// --aa-threshold T`): Whitted's adaptive supersampling (1980), the scheme of
// POV-Ray's `+AM2`.
//
// Every pixel corner is sampled once and shared by the four pixels around it,
// so a picture of W x H pixels starts with (W + 1)(H + 1) samples, about one
// a pixel. A square whose four corners differ by more than T (the largest
// difference, over the corners and channels, of the displayed values clamped
// to [0, 1]) is split in four: its four edge midpoints and its center are
// sampled, and each quarter is judged the same way, down to D levels (squares
// of 2^-D pixel). A square that is not split is worth the mean of its
// corners; a split one the mean of its quarters.
//
// Where it pays: pictures whose error is in edges (of objects, shadows,
// checkers) rather than in noise. A hard edge costs samples only along
// itself, down to 2^-D pixel, while flat regions take one sample a pixel. It
// does not estimate noise: soft shadows, depth of field and glossy effects
// want --spp or --spp-max/--error (AdaptiveSampler.h). A feature that falls
// between the corners of a square (a line thinner than the square) is seen
// only if a corner lands on it: the threshold decides on what was sampled.
//
// Positions. A sample is identified by its point of the finest grid (2^D
// points a pixel along each axis, counted from the picture's corner), and
// drawn from that identity only: a point shared by two squares or two pixels
// has one value, whichever computes it, so the picture is the same for every
// thread count and a crop (`--tile`) equals that region of the whole picture.
// Its lens and light samples are the first sample of an Owen-scrambled Sobol'
// stream keyed by the point (PixelSampler), hence decorrelated between points.
// Each point is jittered, by a hash of the point (one sample a point needs no
// stratification, and the stream's seeds cost four times the hashing: 7-8% of
// a textures render), inside the cell of the coarsest level it belongs to,
// over a span of kSubdivisionJitter of that cell's side, so that regular
// patterns finer than the grid turn into noise instead of moire. On
// bench/scenes/csg_100.img (640x480, depth 2, threshold 0.2) a jitter of 0.25
// gave RMSE 0.0084, none 0.0086, 0.5 0.0089 and 1 0.0121.
#pragma once

#include "runtime/image/Image.h"
#include "runtime/render/CameraModel.h"
#include "runtime/render/Exposure.h"
#include "runtime/render/Renderer.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace imagin {

constexpr int kSubdivisionMaxDepth = 6;
constexpr double kSubdivisionJitter = 0.25;

struct SubdivisionResult {
  std::vector<uint32_t> samples;   // per pixel of the region, row-major: samples it traced (+1 for its corner)
  double meanSamples = 0;          // rays from the camera per pixel
  double cornerSeconds = 0, splitSeconds = 0;   // the two passes' wall times
};

// The contrast of four corner values: the largest difference of a channel's
// displayed value (clamped to [0, 1]; non-finite as 0) between two of them.
double subdivisionContrast(const Color &a, const Color &b, const Color &c, const Color &d);

// Renders the region [x0, x0 + image.width) x [y0, y0 + image.height) of the
// picture (image already sized) with options.aaDepth and options.aaThreshold.
void renderSubdivided(const Exposure &exposure, const RenderOptions &options, int x0, int y0, int threads,
                      Image &image, std::vector<uint64_t> &rays, const std::function<void(double)> &tick,
                      SubdivisionResult *result = nullptr);

} // namespace imagin
