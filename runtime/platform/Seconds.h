// Wall-clock intervals for the figures runs report (--stats, IMAGINC_TIMING,
// the compiler's stage timings): seconds on the steady clock.
#pragma once

#include <chrono>

namespace imagin {

inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace imagin
