// Adaptive against uniform sampling (issue 7): on the soft-shadow, depth of
// field and ground-fog scene (bench/scenes/soft_dof_fog.img), the time and the
// RMSE against a converged reference of
//  - uniform sampling at 4 … 64 spp (--spp N), and
//  - adaptive sampling (--spp-max N --error E) over a ladder of E,
// then the adaptive run with the fewest samples a pixel whose RMSE is at most that of uniform 64 spp
// (E bisected near the crossing, so the answer is not a ladder step off), and its time as a fraction of uniform 64's (target: at most 0.5);
// then those two runs timed again alternately (best of 5 each), since the
// machine's speed drifts between runs minutes apart.
//
// Time is the process CPU time of the render (all threads; the machine may be
// shared, and CPU time is what a render costs whatever else runs), the best of
// 3 runs; wall time (best of 3) is printed beside it. RMSE is over the clamped channels as written to the
// picture. The reference (uniform, --ref-spp, default 1024, another seed) is
// cached in the working directory by scene text, size, sample count and build.
//
// --first-round instead compares first rounds (--spp-min 2, 4, 8) over a
// ladder of E at --spp-max 64, with what the decision rule missed
// (firstRoundStudy), against uniform 1 … 16 spp.
//
//   adaptive_bench [--scene FILE] [--size WxH] [--ref-spp N] [--threads T] [--quick] [--first-round] [--subdivision] [--spp-min N]
#include "compiler/frontend/Frontend.h"
#include "compiler/lower/Lower.h"
#include "ir/eval/Evaluator.h"
#include "runtime/abi/ScriptContext.h"
#include "runtime/math/Hash.h"
#include "runtime/render/RenderImage.h"

#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

using namespace imagin;

namespace {

double cpuSeconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool loadScene(const std::string &path, Scene &scene) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  SourceManager sources;
  std::ostringstream diagText;
  Diagnostics diags(sources, diagText);
  ParseOptions parse;
  parse.productIncludeDir = IMAGIN_SOURCE_DIR "/include";
  ast::Program program;
  ir::Module module;
  if (!parseText(path, text.str(), parse, sources, diags, program) ||
      !lowerProgram(program, sources, diags, LowerOptions{}, module)) {
    std::cerr << diagText.str();
    return false;
  }
  ContextOptions o;
  std::ostringstream out;
  o.out = &out;
  o.searchPath = {IMAGIN_SOURCE_DIR "/include"};
  ContextPtr ctx = createContext(o);
  if (!runScript(module, *ctx)) return false;
  scene = contextBuilder(*ctx).finish();
  return true;
}

double rmse(const Image &a, const Image &b) {
  double s = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      double d = std::clamp(a.pixels[i][c], 0.0, 1.0) - std::clamp(b.pixels[i][c], 0.0, 1.0);
      s += d * d;
    }
  return std::sqrt(s / (3.0 * a.pixels.size()));
}

struct Run {
  double cpu = 0, wall = 0, rmse = 0, spp = 0;
};

// The best of `repeat` renders (the pictures are identical: deterministic).
bool renderRun(const Scene &scene, RenderOptions o, const Image *reference, Image &image, Run &run, int repeat = 3) {
  std::string error;
  RenderStats stats;
  o.quiet = true;
  run.cpu = run.wall = 1e300;
  for (int k = 0; k < repeat; ++k) {
    double c0 = cpuSeconds(), w0 = now();
    if (!renderImage(scene, o, image, error, &stats)) {
      std::fprintf(stderr, "adaptive_bench: %s\n", error.c_str());
      return false;
    }
    run.cpu = std::min(run.cpu, cpuSeconds() - c0);   // includes the geometry build (the same in every run, small)
    run.wall = std::min(run.wall, now() - w0);
  }
  run.spp = stats.samplesPerPixel;
  if (reference) run.rmse = rmse(image, *reference);
  return true;
}

bool readCache(const std::string &path, Image &img, int w, int h) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  img = Image(w, h);
  in.read(reinterpret_cast<char *>(img.pixels.data()), std::streamsize(img.pixels.size() * sizeof(Color)));
  return bool(in);
}

// One row per uniform sample count, the baseline of the studies below.
bool uniformRows(const Scene &scene, const RenderOptions &base, const Image &reference,
                 std::initializer_list<int> counts, Image &img) {
  for (int spp : counts) {
    RenderOptions o = base;
    o.spp = spp;
    Run run;
    if (!renderRun(scene, o, &reference, img, run, 1)) return false;
    std::printf("uniform --spp %-22d %9.1f %9.3f %9.3f %10.6f\n", spp, run.spp, run.cpu, run.wall, run.rmse);
  }
  return true;
}

// Where the first round's size matters: for each first round (--spp-min) and
// target E, the mean samples, the time, the RMSE and what the decision rule
// missed: the pixels that stopped after round 0, their share of the picture's
// squared error, and how many of them are more than 0.05 off in some channel
// (an edge whose first samples agreed by chance, and no neighbour caught it).
bool firstRoundStudy(const Scene &scene, const RenderOptions &base, const Image &reference, int sppMax) {
  std::printf("%-36s %9s %9s %9s %10s %9s %9s %9s\n", "run", "spp_mean", "cpu_s", "wall_s", "rmse", "stopped",
              "miss_se", "miss_px");
  Image img;
  if (!uniformRows(scene, base, reference, {1, 2, 4, 8, 16}, img)) return false;
  for (int first : {2, 4, 8}) {
    for (double e : {0.04, 0.02, 0.01, 0.005}) {
      RenderOptions o = base;
      o.sppMax = sppMax;
      o.sppMin = first;
      o.adaptiveError = e;
      o.quiet = true;
      std::string error;
      RenderStats stats;
      double c0 = cpuSeconds(), w0 = now();
      if (!renderImage(scene, o, img, error, &stats)) {
        std::fprintf(stderr, "adaptive_bench: %s\n", error.c_str());
        return false;
      }
      double cpu = cpuSeconds() - c0, wall = now() - w0;
      double total = 0, missed = 0;
      size_t stopped = 0, missedPixels = 0;
      for (size_t p = 0; p < img.pixels.size(); ++p) {
        double se = 0, worst = 0;
        for (int c = 0; c < 3; ++c) {
          double d = std::clamp(img.pixels[p][c], 0.0, 1.0) - std::clamp(reference.pixels[p][c], 0.0, 1.0);
          se += d * d;
          worst = std::max(worst, std::fabs(d));
        }
        total += se;
        if (stats.adaptiveSamples[p] == uint32_t(first)) {
          ++stopped;
          missed += se;
          missedPixels += worst > 0.05;
        }
      }
      char name[80];
      std::snprintf(name, sizeof name, "--spp-min %d --spp-max %d --error %g", first, sppMax, e);
      std::printf("%-36s %9.1f %9.3f %9.3f %10.6f %9.3f %9.3f %9zu\n", name, stats.samplesPerPixel, cpu, wall,
                  std::sqrt(total / (3.0 * img.pixels.size())), double(stopped) / img.pixels.size(),
                  total > 0 ? missed / total : 0.0, missedPixels);
    }
  }
  return true;
}

// Antialiasing by subdivision (--aa-depth, --aa-threshold) against uniform
// and adaptive sampling on the same picture: samples a pixel, time, RMSE.
bool subdivisionStudy(const Scene &scene, const RenderOptions &base, const Image &reference) {
  std::printf("%-36s %9s %9s %9s %10s\n", "run", "spp_mean", "cpu_s", "wall_s", "rmse");
  Image img;
  if (!uniformRows(scene, base, reference, {1, 4, 16}, img)) return false;
  for (double e : {0.04, 0.02, 0.01}) {
    RenderOptions o = base;
    o.sppMax = 64;
    o.sppMin = 2;
    o.adaptiveError = e;
    Run run;
    if (!renderRun(scene, o, &reference, img, run, 1)) return false;
    char name[80];
    std::snprintf(name, sizeof name, "--spp-min 2 --spp-max 64 --error %g", e);
    std::printf("%-36s %9.1f %9.3f %9.3f %10.6f\n", name, run.spp, run.cpu, run.wall, run.rmse);
  }
  for (double t : {0.3, 0.2, 0.15, 0.1, 0.05}) {
    for (int d : {1, 2, 3}) {
      RenderOptions o = base;
      o.aaDepth = d;
      o.aaThreshold = t;
      Run run;
      if (!renderRun(scene, o, &reference, img, run, 1)) return false;
      char name[80];
      std::snprintf(name, sizeof name, "--aa-depth %d --aa-threshold %g", d, t);
      std::printf("%-36s %9.2f %9.3f %9.3f %10.6f\n", name, run.spp, run.cpu, run.wall, run.rmse);
    }
  }
  return true;
}

} // namespace

int main(int argc, char **argv) {
  std::string scenePath = IMAGIN_SOURCE_DIR "/bench/scenes/soft_dof_fog.img";
  int width = 160, height = 120, refSpp = 1024, threads = 0, sppMin = RenderOptions().sppMin;   // imaginc's default
  bool quick = false, firstRound = false, subdivision = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--scene" && i + 1 < argc) scenePath = argv[++i];
    else if (a == "--size" && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &width, &height);
    else if (a == "--ref-spp" && i + 1 < argc) refSpp = std::atoi(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--quick") quick = true;
    else if (a == "--first-round") firstRound = true;
    else if (a == "--subdivision") subdivision = true;
    else if (a == "--spp-min" && i + 1 < argc) sppMin = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: adaptive_bench [--scene FILE] [--size WxH] [--ref-spp N] [--threads T] [--quick] [--first-round] [--subdivision] [--spp-min N]\n");
      return 2;
    }
  }
  if (quick) {
    width = 48;
    height = 36;
    refSpp = 256;
  }
  Scene scene;
  if (!loadScene(scenePath, scene)) {
    std::fprintf(stderr, "adaptive_bench: cannot load %s\n", scenePath.c_str());
    return 1;
  }
  RenderOptions base;
  base.width = width;
  base.height = height;
  base.threads = threads;
  base.sppMin = sppMin;   // the adaptive runs' first round (uniform runs ignore it)

  std::ifstream src(scenePath);
  std::stringstream text;
  text << src.rdbuf();
  uint64_t key = 1469598103934665603ull;
  // The renderer changes with the build: the executable's time stamp is part of the key.
  struct stat exe {};
  stat("/proc/self/exe", &exe);
  for (char c : text.str() + std::to_string(width) + "x" + std::to_string(height) + "@" + std::to_string(refSpp) +
                    "/" + std::to_string(exe.st_mtime))
    key = (key ^ uint8_t(c)) * 1099511628211ull;
  char cacheName[64];
  std::snprintf(cacheName, sizeof cacheName, "adaptive_ref_%016llx.bin", (unsigned long long)key);
  Image reference;
  Run refRun;
  if (!readCache(cacheName, reference, width, height)) {
    RenderOptions r = base;
    r.spp = refSpp;
    r.seed = 0x5eed5eedull;   // not the seed of the runs measured: errors must not correlate
    if (!renderRun(scene, r, nullptr, reference, refRun, 1)) return 1;
    std::ofstream out(cacheName, std::ios::binary);
    out.write(reinterpret_cast<const char *>(reference.pixels.data()),
              std::streamsize(reference.pixels.size() * sizeof(Color)));
    std::printf("reference: %d spp, %.1f s CPU, cached in %s\n", refSpp, refRun.cpu, cacheName);
  } else {
    std::printf("reference: %d spp, from %s\n", refSpp, cacheName);
  }
  std::printf("scene %s, %dx%d\n", scenePath.c_str(), width, height);
  if (firstRound) return firstRoundStudy(scene, base, reference, 64) ? 0 : 1;
  if (subdivision) return subdivisionStudy(scene, base, reference) ? 0 : 1;
  std::printf("%-28s %9s %9s %9s %10s\n", "run", "spp_mean", "cpu_s", "wall_s", "rmse");
  Image img;
  Run uniform64;
  for (int spp : {4, 8, 16, 32, 64}) {
    RenderOptions o = base;
    o.spp = spp;
    Run run;
    if (!renderRun(scene, o, &reference, img, run)) return 1;
    std::printf("uniform --spp %-14d %9.1f %9.3f %9.3f %10.6f\n", spp, run.spp, run.cpu, run.wall, run.rmse);
    if (spp == 64) uniform64 = run;
  }
  Run best;
  std::string bestName;
  RenderOptions bestOptions, uniform64Options = base;
  uniform64Options.spp = 64;
  auto adaptiveRun = [&](int sppMax, double e, Run &run) {
    RenderOptions o = base;
    o.sppMax = sppMax;
    o.adaptiveError = e;
    if (!renderRun(scene, o, &reference, img, run)) return false;
    char name[64];
    std::snprintf(name, sizeof name, "adaptive --spp-max %d --error %.5g", sppMax, e);
    std::printf("%-28s %9.1f %9.3f %9.3f %10.6f\n", name, run.spp, run.cpu, run.wall, run.rmse);
    // The run with the fewest samples a pixel (deterministic, unlike its
    // time) is the one timed against uniform 64 below.
    if (run.rmse <= uniform64.rmse && (bestName.empty() || run.spp < best.spp)) {
      best = run;
      bestName = name;
      bestOptions = o;
    }
    return true;
  };
  const std::vector<double> ladder = {0.02, 0.01, 0.007, 0.005, 0.004, 0.0035, 0.003, 0.0025, 0.002};
  for (int sppMax : {64, 128, 256}) {
    // The ladder, then a bisection between the last E that missed the RMSE of
    // uniform 64 spp and the first that reached it: a run that overshoots the
    // target RMSE overstates the time adaptivity needs, by up to a ladder step.
    double missed = 0, reached = 0;
    for (double e : ladder) {
      Run run;
      if (!adaptiveRun(sppMax, e, run)) return 1;
      if (run.rmse > uniform64.rmse) missed = e;
      else if (reached == 0) reached = e;
    }
    if (missed == 0 || reached == 0 || quick) continue;
    for (int step = 0; step < 4; ++step) {
      double e = std::sqrt(missed * reached);   // E spans decades: bisect its logarithm
      Run run;
      if (!adaptiveRun(sppMax, e, run)) return 1;
      (run.rmse > uniform64.rmse ? missed : reached) = e;
    }
  }
  if (bestName.empty()) {
    std::printf("no adaptive run reached the RMSE of uniform 64 spp (%.6f)\n", uniform64.rmse);
    return 0;
  }
  std::printf("uniform 64 spp: RMSE %.6f in %.3f s CPU; the adaptive run at or below it with the fewest samples: %s, RMSE %.6f in "
              "%.3f s CPU: %.2f of the time (target <= 0.5)\n",
              uniform64.rmse, uniform64.cpu, bestName.c_str(), best.rmse, best.cpu, best.cpu / uniform64.cpu);
  // The two runs above were timed minutes apart, and this machine's speed
  // drifts by up to 1.5x over minutes: time them again, alternately, so that
  // both see the same machine, and take each one's best.
  Run u, a;
  double uBest = 1e300, aBest = 1e300;
  for (int k = 0; k < 5; ++k) {
    if (!renderRun(scene, uniform64Options, nullptr, img, u, 1) || !renderRun(scene, bestOptions, nullptr, img, a, 1))
      return 1;
    uBest = std::min(uBest, u.cpu);
    aBest = std::min(aBest, a.cpu);
  }
  std::printf("the same two runs timed alternately, best of 5 each: uniform 64 spp %.3f s CPU, %s %.3f s CPU: "
              "%.2f of the time\n",
              uBest, bestName.c_str(), aBest, aBest / uBest);
  return 0;
}
