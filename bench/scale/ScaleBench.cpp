// Scale of the tracer (issue 7): for 10^3 … 10^6 random spheres over a floor
//  - the geometry + BVH build time (wall, and CPU of all threads: the BVH
//    build of large sets runs on two),
//  - the heap bytes per sphere of the renderer's structures (shapes, leaves,
//    compact sphere records, trees: the heap growth across SceneGeometry::build,
//    measured with mallinfo2, the Scene itself excluded),
//  - a 640x480 1 spp frame (Whitted shading, primary and shadow rays) on
//    `--threads` threads (default 2): seconds and ns per ray,
//  - the cost of a bare nearest-hit query (no shading) per primary ray, whose
//    growth with n must be at most logarithmic: printed against log2(n),
//  - the work of those queries (nodes visited, spheres tested), which the
//    tree's logarithm governs, and the time a step of it takes, which grows
//    once the tree and records outgrow the caches.
//
//   scale_bench [--min N] [--max N] [--threads T] [--width W --height H] [--quick]
#include "SphereField.h"

#include "runtime/platform/HugePages.h"
#include "runtime/platform/Seconds.h"
#include "runtime/render/CameraModel.h"
#include "runtime/render/CompactSphereNode.h"
#include "runtime/render/RenderImage.h"
#include "runtime/render/SceneGeometry.h"

#include <malloc.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

using namespace imagin;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double threadCpu() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

size_t heapInUse() {
  struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

constexpr int kTile = 16;   // Renderer.cpp's tile size

// Calls f(x, y) for the pixels of worker k of `threads` in the renderer's
// order: 16x16 tiles, row by row inside each (dealt round-robin here, from a
// shared counter in the renderer). A scanline order made the 10^6 query some
// 8% dearer: a row's rays share less of the tree with the row before, which
// is 640 rays back.
template <class F> void forTilePixels(int w, int h, int k, int threads, F &&f) {
  const int tilesX = (w + kTile - 1) / kTile, tilesY = (h + kTile - 1) / kTile;
  for (int tile = k; tile < tilesX * tilesY; tile += threads) {
    const int x0 = tile % tilesX * kTile, y0 = tile / tilesX * kTile;
    for (int y = y0; y < std::min(h, y0 + kTile); ++y)
      for (int x = x0; x < std::min(w, x0 + kTile); ++x) f(x, y);
  }
}

// Nearest-hit queries of every primary ray (pixel centers), on `threads`
// threads: the thread-CPU seconds they took in all (the machine may be shared).
double nearestSeconds(const SceneGeometry &g, const CameraModel &cam, int w, int h, int threads, uint64_t &hits) {
  std::vector<uint64_t> counts(size_t(threads) * 8, 0);
  std::vector<double> cpu(size_t(threads) * 8, 0);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    pool.emplace_back([&, k] {
      double c0 = threadCpu();
      uint64_t c = 0;
      forTilePixels(w, h, k, threads, [&](int x, int y) {
        Ray ray;
        if (!cam.primaryRay(x + 0.5, y + 0.5, {0.5, 0.5}, ray)) return;
        SceneHit hit;
        c += g.nearest(ray, 0, INFINITY, hit);
      });
      counts[size_t(k) * 8] = c;
      cpu[size_t(k) * 8] = threadCpu() - c0;
    });
  }
  for (auto &t : pool) t.join();
  hits = 0;
  double total = 0;
  for (int k = 0; k < threads; ++k) {
    hits += counts[size_t(k) * 8];
    total += cpu[size_t(k) * 8];
  }
  return total;
}

// The work of the same primary rays in the sphere set alone (the floor left
// out): nodes visited and spheres tested, summed over the picture.
TraversalCounts sphereSetWork(const SceneGeometry &g, const CameraModel &cam, int w, int h) {
  TraversalCounts counts;
  const CompactSphereNode *set = nullptr;
  for (size_t i = 0; i < g.topLevelCount() && !set; ++i)
    set = dynamic_cast<const CompactSphereNode *>(&g.topLevelNode(i));
  if (!set) return counts;
  forTilePixels(w, h, 0, 1, [&](int x, int y) {
    Ray ray;
    if (!cam.primaryRay(x + 0.5, y + 0.5, {0.5, 0.5}, ray)) return;
    uint32_t payload;
    double t;
    set->set().nearestCounted(ray, 0, INFINITY, payload, t, counts);
  });
  return counts;
}

} // namespace

int main(int argc, char **argv) {
  // As imaginc and render executables do (runtime/platform/HugePages.h);
  // IMAGIN_HUGEPAGES=0 measures without.
  const bool hugePages = preferHugePages();
  int minN = 1000, maxN = 1000000, width = 640, height = 480, threads = 2;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? std::atoi(argv[++i]) : 0; };
    if (!std::strcmp(argv[i], "--max")) maxN = next();
    else if (!std::strcmp(argv[i], "--min")) minN = std::max(1000, next());
    else if (!std::strcmp(argv[i], "--threads")) threads = next();
    else if (!std::strcmp(argv[i], "--width")) width = next();
    else if (!std::strcmp(argv[i], "--height")) height = next();
    else if (!std::strcmp(argv[i], "--quick")) { maxN = 10000; width = 160; height = 120; }
    else {
      std::fprintf(stderr, "usage: scale_bench [--min N] [--max N] [--threads T] [--width W] [--height H] [--quick]\n");
      return 2;
    }
  }
  if (threads < 1) threads = 1;
  std::printf("scale_bench: %dx%d, 1 spp, %d threads, heap %s\n", width, height, threads,
              hugePages ? "advised for huge pages" : "in 4 KiB pages");
  std::printf("%9s %9s %9s %10s %9s %11s %9s %10s %11s %9s %10s %10s %8s\n", "objects", "build_s", "build_cpu",
              "B/sphere", "frame_s", "frame_cpu/T", "ns/ray", "query_ns", "query/log2n", "ratio", "nodes/ray",
              "tests/ray", "ns/step");
  double firstPerLog = 0;
  int first = 1000;
  while (first < minN) first *= 10;
  for (int n = first; n <= maxN; n *= 10) {
    Scene scene = bench::sphereField(n);
    size_t heap0 = heapInUse();
    double t0 = now(), c0 = processCpuSeconds();
    SceneGeometry g;
    g.build(scene.objects, {});
    double build = now() - t0, buildCpu = processCpuSeconds() - c0;
    size_t heap1 = heapInUse();
    double perSphere = double(heap1 - heap0) / n;

    CameraModel cam;
    std::string error;
    if (!cam.setup(*scene.camera, width, height, error)) {
      std::fprintf(stderr, "scale_bench: %s\n", error.c_str());
      return 1;
    }
    uint64_t hits = 0;
    nearestSeconds(g, cam, width, height, threads, hits);   // warm the caches
    double q = nearestSeconds(g, cam, width, height, threads, hits);
    double queryNs = q * 1e9 / (double(width) * height);
    double perLog = queryNs / std::log2(double(n));
    if (firstPerLog == 0) firstPerLog = perLog;
    const TraversalCounts work = sphereSetWork(g, cam, width, height);
    const double rays = double(width) * height;
    const double nodesPerRay = double(work.nodes) / rays, testsPerRay = double(work.spheres) / rays;

    RenderOptions o;
    o.width = width;
    o.height = height;
    o.threads = threads;
    o.quiet = true;
    Image img;
    RenderStats stats;
    if (!renderImage(scene, o, img, error, &stats)) {
      std::fprintf(stderr, "scale_bench: %s\n", error.c_str());
      return 1;
    }
    // CPU seconds of the render without its own build. (Until session 15 this
    // was the CPU of renderImage less the build above: the render's second
    // build, into fresh pages, made 10^6's ns/ray swing from 570 to 1370.)
    double frameCpu = stats.renderCpuSeconds;
    double nsPerRay = frameCpu * 1e9 / double(stats.rays);
    std::printf("%9d %9.3f %9.3f %10.1f %9.3f %11.3f %9.1f %10.1f %11.2f %9.2f %10.2f %10.2f %8.1f\n", n, build,
                buildCpu, perSphere, stats.renderSeconds, frameCpu / threads, nsPerRay, queryNs, perLog,
                perLog / firstPerLog, nodesPerRay, testsPerRay, queryNs / (nodesPerRay + testsPerRay));
    std::fflush(stdout);
  }
  std::printf("build_s: geometry and BVH (wall; build_cpu: CPU of all threads); B/sphere: heap growth across the build / n;\n"
              "frame_s: wall time of the frame (build excluded); frame_cpu/T: its CPU time over the T threads\n"
              "(the wall time on T cores of its own); ns/ray: CPU ns per ray traced (shading included);\n"
              "query_ns: CPU ns per nearest-hit query of a primary ray (no shading);\n"
              "ratio: query_ns/log2(n) relative to 10^3 (<= 1: growth at most logarithmic);\n"
              "nodes/ray, tests/ray: tree nodes visited and spheres tested by the same queries in the sphere set\n"
              "(the floor left out); ns/step: query_ns over their sum (the time a step of the work takes)\n");
  return 0;
}
