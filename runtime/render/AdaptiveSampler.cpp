// Rounds of doubling sample counts on the pixels still above the error target.
#include "runtime/render/AdaptiveSampler.h"

#include "runtime/render/PixelSample.h"
#include "runtime/render/TileScheduler.h"

#include <algorithm>
#include <cmath>

namespace imagin {

double adaptivePixelError(const Color &a, const Color &b) {
  double diff = 0, mean = 0;
  for (int c = 0; c < 3; ++c) {
    double ca = displayedValue(a[c]), cb = displayedValue(b[c]);
    diff += std::fabs(ca - cb);
    mean += displayedValue(0.5 * (a[c] + b[c]));
  }
  return (diff / 3) / 2 / std::max(kErrorFloor, mean / 3);
}

bool adaptiveFirstRoundValid(int sppMin) {
  return sppMin >= 2 && sppMin <= (1 << 20) && (sppMin & (sppMin - 1)) == 0;
}

uint32_t adaptiveFirstRound(const RenderOptions &options) {
  return uint32_t(std::max(1, std::min(options.sppMin, options.sppMax)));
}

uint32_t adaptiveBlock(uint32_t count) {
  // The largest power of two dividing count, so that the block [count, count
  // + block) is aligned on its size; at most count / 4 from 8 samples on, so
  // that a pixel overshoots what it needs by at most a quarter. (Measured on
  // bench/scenes/soft_dof_fog.img: uniform 64's RMSE at 24.6 samples a pixel
  // with quarters, 26.7 with halves; eighths took 23.4 but cost more time,
  // each round of a pixel paying its sampler's seeds again.)
  // Below 8 (a small first round) a pixel doubles: its second estimate B is
  // then as good as A, and it catches up with the default schedule at 8.
  uint32_t low = count & (~count + 1);
  if (count < uint32_t(kAdaptiveQuarterFrom)) return low;
  uint32_t quarter = 1;
  while (quarter * 2 <= count / 4) quarter *= 2;   // the largest power of two <= count / 4
  return std::max<uint32_t>(1, std::min(low, quarter));
}

std::vector<float> adaptiveEdgeError(const std::vector<Color> &mean, int width, int height, uint32_t samples) {
  std::vector<float> edge(mean.size(), 0.0f);
  // An edge of contrast d splitting the pixel in two equal parts gives its
  // samples a standard deviation of d / 2, and the mean of n of them (were
  // they independent) d / (2 sqrt(n)).
  const double scale = 0.5 / std::sqrt(double(std::max<uint32_t>(1, samples)));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Color &m = mean[size_t(y) * width + x];
      double widest = 0;
      auto against = [&](int xx, int yy) {
        if (xx < 0 || yy < 0 || xx >= width || yy >= height) return;
        const Color &q = mean[size_t(yy) * width + xx];
        double d = 0;
        for (int c = 0; c < 3; ++c) d += std::fabs(displayedValue(m[c]) - displayedValue(q[c]));
        widest = std::max(widest, d / 3);
      };
      // The four neighbours sharing a side: an edge between two pixels lies
      // in one of them (or on their border), so both are candidates.
      against(x - 1, y);
      against(x + 1, y);
      against(x, y - 1);
      against(x, y + 1);
      edge[size_t(y) * width + x] = float(widest * scale);
    }
  }
  return edge;
}

std::vector<uint8_t> adaptiveDecide(const std::vector<float> &error, int width, int height, double threshold) {
  return adaptiveDecide(error, {}, width, height, threshold);
}

std::vector<uint8_t> adaptiveDecide(const std::vector<float> &error, const std::vector<float> &edge, int width,
                                    int height, double threshold) {
  std::vector<uint8_t> more(error.size(), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0;
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        int yy = y + dy;
        if (yy < 0 || yy >= height) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          int xx = x + dx;
          if (xx < 0 || xx >= width) continue;
          sum += error[size_t(yy) * width + xx];
          ++n;
        }
      }
      double own = error[size_t(y) * width + x];
      if (!edge.empty()) own = std::max(own, double(edge[size_t(y) * width + x]));
      more[size_t(y) * width + x] = std::max(own, sum / n) > threshold;
    }
  }
  return more;
}

void renderAdaptive(const Exposure &exposure, const RenderOptions &options, int threads, Image &image,
                    std::vector<uint64_t> &rays, const std::function<void(double)> &tick,
                    AdaptiveResult *result) {
  const int width = image.width, height = image.height;
  const size_t pixels = size_t(width) * height;
  const uint32_t sppMax = uint32_t(std::max(1, options.sppMax));
  std::vector<Color> sum(pixels, Color{0, 0, 0});
  std::vector<uint32_t> count(pixels, 0);
  std::vector<float> error(pixels, 0.0f);
  std::vector<uint8_t> active(pixels, 1);

  // Rounds expected at most, for the progress fraction.
  int maxRounds = 1;
  const uint32_t firstRound = adaptiveFirstRound(options);
  for (uint32_t n = firstRound; n < sppMax; n += adaptiveBlock(n)) ++maxRounds;

  int round = 0;
  for (;; ++round) {
    runTiles(
        width, height, 16, threads,
        [&](const TileRect &r, int worker) {
          uint64_t &counter = rays[rayCounterSlot(worker)];
          PixelSampler sampler;
          sampler.seed = options.seed;
          for (int y = r.y0; y < r.y1; ++y) {
            for (int x = r.x0; x < r.x1; ++x) {
              const size_t p = size_t(y) * width + x;
              if (!active[p]) continue;
              sampler.px = uint32_t(x);
              sampler.py = uint32_t(y);
              const uint32_t have = count[p];
              // The next aligned block: up to a quarter of the count so far
              // (a net of its own), round 0 the first block split in two.
              const uint32_t first = have;
              const uint32_t add = have == 0 ? firstRound
                                             : std::min(adaptiveBlock(have), sppMax - have);
              const uint32_t split = have == 0 ? add / 2 : 0;
              Color head{0, 0, 0}, tail{0, 0, 0};
              for (uint32_t s = first; s < first + add; ++s) {
                Color c = pixelSample(exposure, sampler, x, y, s, false, counter);
                for (int k = 0; k < 3; ++k)
                  if (!std::isfinite(c[k])) c[k] = 0;
                (s - first < split ? head : tail) += c;
              }
              Color a, b;
              uint32_t na, nb;
              if (have == 0) {
                na = split > 0 ? split : add;
                nb = add - split;
                a = split > 0 ? head / double(na) : tail / double(add);
                b = tail / double(nb);
              } else {
                na = have;
                nb = add;
                a = sum[p] / double(have);
                b = tail / double(add);
              }
              sum[p] += head + tail;
              count[p] = have + add;
              // |A - B| / 2 for halves of equal size; in general the standard
              // deviation of the mean of na + nb samples if A and B were
              // independent means of na and nb: |A - B| / sqrt((1/na + 1/nb)(na + nb)).
              const double scale = 2 / std::sqrt((1.0 / na + 1.0 / nb) * double(na + nb));
              error[p] = float(adaptivePixelError(a, b) * scale);
            }
          }
        },
        tick ? std::function<void(double)>([&](double f) { tick(std::min(1.0, (round + f) / maxRounds)); })
             : std::function<void(double)>());

    // Decide the next round from the whole picture (the same for every thread count).
    // After round 0 only, the contrast with the neighbours stands in for
    // the samples a pixel has not yet taken (adaptiveEdgeError); later its
    // own halves decide, so a real edge does not force sppMax.
    // A first round of 8 or more samples has halves of 4 that
    // straddle an edge well enough on their own; there the contrast term
    // only chased noise between neighbours: on soft_dof_fog it raised the
    // time to uniform 64's RMSE from 0.43-0.49 to 0.55 of uniform's.
    std::vector<float> edge;
    if (round == 0 && firstRound < kAdaptiveQuarterFrom) {
      std::vector<Color> mean(pixels);
      for (size_t p = 0; p < pixels; ++p) mean[p] = sum[p] / double(count[p]);
      edge = adaptiveEdgeError(mean, width, height, firstRound);
    }
    std::vector<uint8_t> more = adaptiveDecide(error, edge, width, height, options.adaptiveError);
    bool any = false;
    for (size_t p = 0; p < pixels; ++p) {
      active[p] = more[p] && count[p] < sppMax;
      any = any || active[p];
    }
    if (!any) break;
  }

  double total = 0;
  for (size_t p = 0; p < pixels; ++p) {
    image.pixels[p] = sum[p] / double(std::max<uint32_t>(1, count[p]));
    total += count[p];
  }
  if (result) {
    result->samples = std::move(count);
    result->meanSamples = total / double(pixels);
    result->rounds = round + 1;
  }
}

} // namespace imagin
