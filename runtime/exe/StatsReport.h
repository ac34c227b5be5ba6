// The --stats report of a run (imaginc --jit, imaginc compiling an
// executable, a render executable): one figure a line,
//
//   imaginc: stats: NAME: VALUE [UNIT]
//
// on the diagnostics stream, in the order the run reaches them. People read
// it; so does bench/run_bench.py, which takes every such line as a figure of
// the run (compile stages, BVH build, render time, rays per second, peak
// memory). The names are fixed (docs/guide.md lists them); a line whose value
// is not a number ("compiled code: from the scene cache") is for people only.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string_view>

namespace imagin {

struct RenderStats;

// "NAME: 12.345 ms"
void printStatTime(std::ostream &out, std::string_view name, double seconds);
// "NAME: 123456"
void printStatCount(std::ostream &out, std::string_view name, uint64_t n);
// "NAME: TEXT", for people (no number)
void printStatNote(std::ostream &out, std::string_view name, std::string_view text);

// "rays: N" and, when seconds > 0, "rays per second: R Mrays/s".
void printRayStats(std::ostream &out, uint64_t rays, double seconds);

// The figures of one traced picture: BVH build, render (tracing; with
// subdivision also its corner and split passes, with adaptive sampling its
// rounds), output (writing the picture), samples per pixel, rays (camera,
// reflected, refracted and shadow rays), rays per second of the render, in
// Mrays/s.
void printRenderStats(std::ostream &out, const RenderStats &stats);

// The process's peak resident memory so far, "peak memory: 23.4 MB" (MB of
// 2^20 bytes, as getrusage counts it in KiB); nothing where it is unknown.
void printPeakMemory(std::ostream &out);

} // namespace imagin
