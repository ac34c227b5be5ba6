// Rendering a test scene into memory for the sampling tests: quiet, on a
// given number of threads, failing the test when the renderer refuses.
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

} // namespace imagin::adaptive_test
