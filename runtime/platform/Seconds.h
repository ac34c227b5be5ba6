// Intervals for the figures runs report (--stats, IMAGINC_TIMING, the
// compiler's stage timings, the benchmarks): seconds on the steady clock, and
// the CPU time of the whole process (all its threads).
#pragma once

#include <time.h>

#include <chrono>

namespace imagin {

inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// CPU seconds the process has used, all threads (POSIX clock).
inline double processCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

} // namespace imagin
