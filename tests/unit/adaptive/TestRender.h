// Rendering a test scene into memory for the sampling tests: quiet, on a
// given number of threads, failing the test when the renderer refuses; and
// comparing pictures.
#pragma once

#include "runtime/render/RenderImage.h"

#include <gtest/gtest.h>

#include <string>

namespace imagin::adaptive_test {

inline Image renderScene(const Scene &s, RenderOptions o, RenderStats &stats, int threads = 2) {
  o.quiet = true;
  o.threads = threads;
  Image img;
  std::string error;
  EXPECT_TRUE(renderImage(s, o, img, error, &stats)) << error;
  return img;
}

// Sum over pixels and channels of the squared difference between what two
// pictures of one size display (displayedValue: clamped to [0, 1]).
inline double squaredDisplayedError(const Image &a, const Image &b) {
  double se = 0;
  for (size_t p = 0; p < a.pixels.size(); ++p)
    for (int c = 0; c < 3; ++c) {
      double d = displayedValue(a.pixels[p][c]) - displayedValue(b.pixels[p][c]);
      se += d * d;
    }
  return se;
}

} // namespace imagin::adaptive_test
