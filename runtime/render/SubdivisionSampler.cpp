// Recursive subdivision of pixels whose corners disagree (SubdivisionSampler.h).
#include "runtime/render/SubdivisionSampler.h"

#include "runtime/platform/Seconds.h"
#include "runtime/render/PixelSampler.h"
#include "runtime/render/TileScheduler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace imagin {

namespace {

// Keeps the points' streams apart from the pixels' streams of --spp for the
// same seed (they are never mixed in one picture, but a user comparing the
// two modes should not see the same noise).
constexpr uint64_t kSubdivisionStream = 0x5ab0d1f1de5a3b1eull;
// The jitter's tag (PointSampler).
constexpr uint64_t kJitterTag = 0x71773e5b0c6a9d2full;

int trailingZeros(uint32_t v, int cap) {
  if (v == 0) return cap;
  return std::min(cap, __builtin_ctz(v));
}

// 2^-level, exactly: a table, neither a division nor a call (ldexp is one)
// on every point.
constexpr double kCellSize[kSubdivisionMaxDepth + 1] = {1, 0x1p-1, 0x1p-2, 0x1p-3, 0x1p-4, 0x1p-5, 0x1p-6};
static_assert(kSubdivisionMaxDepth == 6, "one cell size a level");

// Samples the points of the finest grid: (X, Y) counts 2^depth points a pixel.
struct PointSampler {
  const Exposure &exposure;
  uint64_t seed;
  int depth;
  double scale;   // 2^-depth: the finest grid's step in pixels
  uint64_t seedHash = mix64(seed);   // the jitter hash's first step, the same for every point

  Color operator()(uint32_t X, uint32_t Y, uint64_t &rays) const {
    // The coarsest level the point belongs to sets the cell it may move in.
    const int level = depth - std::min(trailingZeros(X, depth), trailingZeros(Y, depth));
    const double cell = kCellSize[level];
    PixelSampler ps;
    ps.seed = seed;
    ps.px = X;
    ps.py = Y;
    // One sample a point: its jitter is a uniform random offset, two 32-bit
    // halves of one hash of the point (the first sample of a scrambled
    // Sobol' stream is that too, at four times the hashing). Its own tag
    // keeps it apart from the chain that seeds the point's lens and light
    // streams, whose first step is the same (seed, point) hash.
    const uint64_t h = hashCombine(hashCombine(seedHash, (uint64_t(Y) << 32) | X), kJitterTag);
    const Sample2 j{double(uint32_t(h >> 32)) * 0x1p-32, double(uint32_t(h)) * 0x1p-32};
    const double fx = X * scale + (j.x - 0.5) * cell * kSubdivisionJitter;
    const double fy = Y * scale + (j.y - 0.5) * cell * kSubdivisionJitter;
    // Motion blur: the point's instant is its own time sample (Exposure.h).
    const uint32_t instant = exposure.instantOf(ps, 0);
    const CameraModel &camera = exposure.camera(instant);
    Sample2 lens = camera.hasDepthOfField() ? ps.get(PixelSampler::kLensPair, 0) : Sample2{0.5, 0.5};
    Ray ray;
    if (!camera.primaryRay(fx, fy, lens, ray)) return Color{0, 0, 0};
    Color c = exposure.integrator(instant).radiance(ray, ps, 0, rays);
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(c[k])) c[k] = 0;
    return c;
  }
};

// The first pass's values at the pixel corners, (W + 1) x (H + 1) of them,
// in storage that is not cleared first: every corner is written once by the
// first pass before the second reads it. (A vector of Color would set all
// 7 MB of a 640x480 picture's corners to zero on one thread before the
// parallel pass wrote them again; the first touch of those pages was then
// serial too.)
class CornerGrid {
public:
  CornerGrid(int width, int height) : width_(size_t(width)), values_(new double[3 * size_t(width) * size_t(height)]) {}
  void set(size_t x, size_t y, const Color &c) {
    double *v = &values_[3 * (y * width_ + x)];
    v[0] = c.x, v[1] = c.y, v[2] = c.z;
  }
  Color at(size_t x, size_t y) const {
    const double *v = &values_[3 * (y * width_ + x)];
    return {v[0], v[1], v[2]};
  }

private:
  size_t width_;
  std::unique_ptr<double[]> values_;   // new double[]: left uninitialised
};

// The squares of one tile's pixels. The points of the finest grid are
// remembered for the whole tile while it is computed: a midpoint on the side
// shared by two pixels (or two squares) is traced once. Pixel corners come
// from the first pass.
class TileSquares {
public:
  TileSquares(const PointSampler &sample, double threshold, int tileSize, const CornerGrid &corner)
      : sample_(sample), threshold_(threshold), f_(1 << sample.depth), side_(tileSize * f_ + 1),
        value_(size_t(side_) * side_), known_(size_t(side_) * side_, 0), corner_(corner) {}

  // Starts a tile whose top-left pixel is (x, y) of the region, at the
  // finest-grid point (X, Y) of the picture.
  void startTile(int x, int y, uint32_t X, uint32_t Y) {
    for (size_t k : touched_) known_[k] = 0;
    touched_.clear();
    tileX_ = x;
    tileY_ = y;
    X0_ = X;
    Y0_ = Y;
  }

  // Pixel (x, y) of the region; counts the points it traced first.
  Color pixel(int x, int y, uint32_t &traced, uint64_t &rays) {
    traced_ = 0;
    rays_ = &rays;
    Color c = square((x - tileX_) * f_, (y - tileY_) * f_, f_, 0);
    traced = traced_;
    return c;
  }

private:
  // The value at finest-grid point (i, j) of the tile. Pixel corners come
  // from the first pass as they are; other points are traced once for the
  // tile and remembered. (f_ is 2^depth: masks and shifts, not the divisions
  // of % and / by a variable, four of them on every point 4% of a render.)
  Color at(int i, int j) {
    const int mask = f_ - 1, shift = sample_.depth;
    if (((i | j) & mask) == 0) return corner_.at(size_t(tileX_ + (i >> shift)), size_t(tileY_ + (j >> shift)));
    const size_t k = size_t(j) * side_ + i;
    if (!known_[k]) {
      value_[k] = sample_(X0_ + uint32_t(i), Y0_ + uint32_t(j), *rays_);
      ++traced_;
      known_[k] = 1;
      touched_.push_back(k);
    }
    return value_[k];
  }
  Color square(int i, int j, int size, int level) {
    const Color a = at(i, j), b = at(i + size, j), c = at(i, j + size), d = at(i + size, j + size);
    if (level == sample_.depth || !(subdivisionContrast(a, b, c, d) > threshold_)) return (a + b + c + d) / 4.0;
    const int h = size / 2;
    Color q0 = square(i, j, h, level + 1);
    Color q1 = square(i + h, j, h, level + 1);
    Color q2 = square(i, j + h, h, level + 1);
    Color q3 = square(i + h, j + h, h, level + 1);
    return (q0 + q1 + q2 + q3) / 4.0;
  }

  const PointSampler &sample_;
  double threshold_;
  int f_, side_;
  std::vector<Color> value_;
  std::vector<uint8_t> known_;
  std::vector<size_t> touched_;
  const CornerGrid &corner_;
  int tileX_ = 0, tileY_ = 0;
  uint32_t X0_ = 0, Y0_ = 0, traced_ = 0;
  uint64_t *rays_ = nullptr;
};

} // namespace

double subdivisionContrast(const Color &a, const Color &b, const Color &c, const Color &d) {
#if defined(__SSE2__)
  // displayedValue() two channels at a time (x and y in one register, z in
  // another's low lane): |v| < inf is false for NaN and the infinities, which
  // show as 0; maxpd(v, 0) then minpd(., 1) clamps. The values are finite from
  // there on, so the max and min of SSE2 are std::max and std::min: the
  // result is the scalar definition's, bit for bit (it is called for every
  // pixel of the second pass).
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), inf = _mm_set1_pd(INFINITY);
  const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
  auto shown = [&](__m128d v) {
    __m128d finite = _mm_cmplt_pd(_mm_and_pd(v, magnitude), inf);
    return _mm_and_pd(finite, _mm_min_pd(_mm_max_pd(v, zero), one));
  };
  const __m128d axy = shown(_mm_loadu_pd(&a.x)), bxy = shown(_mm_loadu_pd(&b.x)), cxy = shown(_mm_loadu_pd(&c.x)),
                dxy = shown(_mm_loadu_pd(&d.x));
  const __m128d az = shown(_mm_load_sd(&a.z)), bz = shown(_mm_load_sd(&b.z)), cz = shown(_mm_load_sd(&c.z)),
                dz = shown(_mm_load_sd(&d.z));
  const __m128d wxy = _mm_sub_pd(_mm_max_pd(_mm_max_pd(axy, bxy), _mm_max_pd(cxy, dxy)),
                                 _mm_min_pd(_mm_min_pd(axy, bxy), _mm_min_pd(cxy, dxy)));
  const __m128d wz = _mm_sub_sd(_mm_max_sd(_mm_max_sd(az, bz), _mm_max_sd(cz, dz)),
                                _mm_min_sd(_mm_min_sd(az, bz), _mm_min_sd(cz, dz)));
  const __m128d widest = _mm_max_sd(_mm_max_sd(wxy, _mm_unpackhi_pd(wxy, wxy)), wz);
  return _mm_cvtsd_f64(widest);
#else
  double widest = 0;
  for (int k = 0; k < 3; ++k) {
    double va = displayedValue(a[k]), vb = displayedValue(b[k]), vc = displayedValue(c[k]), vd = displayedValue(d[k]);
    double hi = std::max(std::max(va, vb), std::max(vc, vd));
    double lo = std::min(std::min(va, vb), std::min(vc, vd));
    widest = std::max(widest, hi - lo);
  }
  return widest;
#endif
}

void renderSubdivided(const Exposure &exposure, const RenderOptions &options, int x0, int y0, int threads,
                      Image &image, std::vector<uint64_t> &rays, const std::function<void(double)> &tick,
                      SubdivisionResult *result) {
  const int depth = std::clamp(options.aaDepth, 1, kSubdivisionMaxDepth);
  const uint32_t f = 1u << depth;
  const PointSampler sample{exposure, options.seed ^ kSubdivisionStream, depth, std::ldexp(1.0, -depth)};
  const int width = image.width, height = image.height;
  const int cw = width + 1, ch = height + 1;

  // Pass 1: the pixel corners, each shared by up to four pixels.
  const auto cornerStart = std::chrono::steady_clock::now();
  CornerGrid corner(cw, ch);
  runTiles(
      cw, ch, 16, threads,
      [&](const TileRect &r, int worker) {
        uint64_t &counter = rays[rayCounterSlot(worker)];
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x)
            corner.set(size_t(x), size_t(y), sample(uint32_t(x0 + x) * f, uint32_t(y0 + y) * f, counter));
      },
      tick ? std::function<void(double)>([&](double t) { tick(0.5 * t); }) : std::function<void(double)>());

  // Pass 2: the pixels, split where their corners disagree. A point on the
  // border of two tiles is traced by each: tiles are as large as a finest
  // grid of 257 x 257 points allows, and at most 32 pixels (enough tiles to
  // balance the threads).
  const auto splitStart = std::chrono::steady_clock::now();
  const int tileSize = std::clamp(256 >> depth, 4, 32);
  std::vector<uint32_t> traced(size_t(width) * height, 0);
  std::vector<std::unique_ptr<TileSquares>> workers(size_t(resolveThreadCount(threads)));
  TileBands bands(width, height, tileSize, options.rowsFinal);
  runTiles(
      width, height, tileSize, threads,
      [&](const TileRect &r, int worker) {
        uint64_t &counter = rays[rayCounterSlot(worker)];
        std::unique_ptr<TileSquares> &squares = workers[size_t(worker)];
        if (!squares) squares = std::make_unique<TileSquares>(sample, options.aaThreshold, tileSize, corner);
        squares->startTile(r.x0, r.y0, uint32_t(x0 + r.x0) * f, uint32_t(y0 + r.y0) * f);
        for (int y = r.y0; y < r.y1; ++y) {
          for (int x = r.x0; x < r.x1; ++x) {
            uint32_t n = 0;
            image.at(x, y) = squares->pixel(x, y, n, counter);
            traced[size_t(y) * width + x] = n;
          }
        }
        bands.tileDone(r);
      },
      tick ? std::function<void(double)>([&](double t) { tick(0.5 + 0.5 * t); }) : std::function<void(double)>());

  if (result) {
    result->cornerSeconds = std::chrono::duration<double>(splitStart - cornerStart).count();
    result->splitSeconds = secondsSince(splitStart);
    double total = double(cw) * ch;
    for (uint32_t &n : traced) {
      total += n;
      n += 1;
    }
    result->samples = std::move(traced);
    result->meanSamples = total / (double(width) * height);
  }
}

} // namespace imagin
