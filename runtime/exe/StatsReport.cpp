// The --stats lines (StatsReport.h).
#include "runtime/exe/StatsReport.h"

#include "runtime/render/Renderer.h"

#include <cstdio>
#include <ostream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#define IMAGIN_HAVE_GETRUSAGE 1
#endif

namespace imagin {

namespace {

// One line, written whole (stderr is unbuffered: a line in pieces could be
// cut by another thread's message).
void printLine(std::ostream &out, std::string_view name, const std::string &value) {
  std::string line = "imaginc: stats: ";
  line.append(name);
  line += ": ";
  line += value;
  line += '\n';
  out << line << std::flush;
}

std::string formatted(const char *format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

} // namespace

void printStatTime(std::ostream &out, std::string_view name, double seconds) {
  printLine(out, name, formatted("%.3f ms", seconds * 1e3));
}

void printStatCount(std::ostream &out, std::string_view name, uint64_t n) {
  printLine(out, name, std::to_string(n));
}

void printStatNote(std::ostream &out, std::string_view name, std::string_view text) {
  printLine(out, name, std::string(text));
}

void printRenderStats(std::ostream &out, const RenderStats &stats) {
  printStatTime(out, "bvh build", stats.buildSeconds);
  printStatTime(out, "render", stats.renderSeconds);
  if (stats.cornerPassSeconds > 0 || stats.splitPassSeconds > 0) {
    printStatTime(out, "corner pass", stats.cornerPassSeconds);
    printStatTime(out, "split pass", stats.splitPassSeconds);
  }
  if (stats.adaptiveRounds > 0) printStatCount(out, "adaptive rounds", uint64_t(stats.adaptiveRounds));
  printStatTime(out, "output", stats.outputSeconds);
  printLine(out, "samples per pixel", formatted("%.4g", stats.samplesPerPixel));
  printRayStats(out, stats.rays, stats.renderSeconds);
}

void printRayStats(std::ostream &out, uint64_t rays, double seconds) {
  // "rays" before "rays per second": a reader that looks names up by prefix
  // finds the count first.
  printStatCount(out, "rays", rays);
  if (seconds > 0) printLine(out, "rays per second", formatted("%.4g Mrays/s", double(rays) / seconds * 1e-6));
}

void printPeakMemory(std::ostream &out) {
#ifdef IMAGIN_HAVE_GETRUSAGE
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return;
#ifdef __APPLE__
  const double mb = double(usage.ru_maxrss) / (1024.0 * 1024.0);   // bytes there
#else
  const double mb = double(usage.ru_maxrss) / 1024.0;              // KiB on Linux
#endif
  printLine(out, "peak memory", formatted("%.1f MB", mb));
#else
  (void)out;
#endif
}

} // namespace imagin
