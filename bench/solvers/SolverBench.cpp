// ns per polynomial solve: random polynomials with real roots (quadratic,
// cubic, quartic, a sextic for the robust path only) and torus quartics of
// random rays entering a torus's box (the closed form alone, the fast path
// with its exclusion and fall-back, the robust path, the double-double
// reference); then, per curved shape (torus r/R 0.3, 0.01, 0.001, a conic
// Bezier prism, two surfaces of revolution), the whole intersection test
// sturm off / on, and the polynomials that shape hands to the solver on the
// same rays, recorded and replayed through the fast and the robust path.
//
// Usage: solvers_bench [repetitions [shapes]]   (default 200 passes over 4096
// inputs, a quarter of that over the shapes' rays; `shapes`: only the
// per-shape figures)
#include "BezierBlob.h"
#include "runtime/solvers/ClosedForm.h"
#include "runtime/solvers/IntervalRoots.h"
#include "runtime/solvers/RootSolver.h"
#include "runtime/shapes/PrismShape.h"
#include "runtime/shapes/SorShape.h"
#include "runtime/shapes/TorusShape.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <time.h>

using namespace imagin;

namespace {

struct Input {
  double c[7];
  int degree;
  double t0, t1;
};

volatile double gSink;

// This thread's CPU time in ns: on the shared, loaded build machine the wall
// clock also counts the time the bench is descheduled, which made the two
// sides of a ratio differ by up to 2x from run to run. Used for the per-shape
// figures (shape tests and replays).
double threadCpuNs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

// The quartic of the ray o + t d (|d| = 1) against the torus of radii R, r
// around the y axis, with o already moved to the entry of the torus's box.
Input torusInput(std::mt19937_64 &rng, double R, double r) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double bx = R + r, by = r;
  for (;;) {
    double ox = u(rng) * 3, oy = u(rng) * 3, oz = u(rng) * 3;
    double tx = u(rng) * bx, ty = u(rng) * by, tz = u(rng) * bx;
    double dx = tx - ox, dy = ty - oy, dz = tz - oz;
    double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    dx /= len, dy /= len, dz /= len;
    // Slab entry and exit of the box [-bx, bx] x [-by, by] x [-bx, bx].
    double t0 = 0, t1 = 1e30;
    const double o[3] = {ox, oy, oz}, d[3] = {dx, dy, dz}, b[3] = {bx, by, bx};
    for (int k = 0; k < 3; ++k) {
      double a = (-b[k] - o[k]) / d[k], c = (b[k] - o[k]) / d[k];
      if (a > c) std::swap(a, c);
      t0 = std::fmax(t0, a);
      t1 = std::fmin(t1, c);
    }
    if (!(t0 < t1)) continue;
    ox += t0 * dx, oy += t0 * dy, oz += t0 * dz;
    double g = ox * ox + oy * oy + oz * oz + R * R - r * r;
    double h = ox * dx + oy * dy + oz * dz;
    Input in{};
    in.degree = 4;
    in.c[4] = 1;
    in.c[3] = 4 * h;
    in.c[2] = 4 * h * h + 2 * g - 4 * R * R * (dx * dx + dz * dz);
    in.c[1] = 4 * h * g - 8 * R * R * (ox * dx + oz * dz);
    in.c[0] = g * g - 4 * R * R * (ox * ox + oz * oz);
    in.t0 = 0;
    in.t1 = t1 - t0;
    return in;
  }
}

Input rootsInput(std::mt19937_64 &rng, int degree) {
  std::uniform_real_distribution<double> u(-1, 1);
  Input in{};
  in.degree = degree;
  in.c[0] = 1;
  int n = 0;
  for (int i = 0; i < degree; ++i) {   // multiply by (t - root)
    double root = u(rng) * 2;
    for (int k = n + 1; k > 0; --k) in.c[k] = in.c[k - 1] - root * in.c[k];
    in.c[0] = -root * in.c[0];
    ++n;
  }
  in.t0 = -1;
  in.t1 = 1;
  return in;
}

template <class F> double nsPerCall(const std::vector<Input> &inputs, int reps, F &&f) {
  auto start = std::chrono::steady_clock::now();
  double acc = 0;
  for (int rep = 0; rep < reps; ++rep)
    for (const Input &in : inputs) acc += f(in);
  auto end = std::chrono::steady_clock::now();
  gSink = acc;
  return std::chrono::duration<double, std::nano>(end - start).count() / (double(reps) * inputs.size());
}

void benchTorus(const char *name, double R, double r, int reps) {
  std::mt19937_64 rng(42);
  std::vector<Input> inputs;
  for (int i = 0; i < 4096; ++i) inputs.push_back(torusInput(rng, R, r));
  double roots[16];
  double closedForm = nsPerCall(inputs, reps, [&](const Input &in) {
    bool trusted;
    int n = solveClosedFormInInterval(in.c, 4, in.t0, in.t1, roots, &trusted);
    return n > 0 ? roots[0] : 0.0;
  });
  double robust = nsPerCall(inputs, reps, [&](const Input &in) {
    int n = findRootsInInterval(in.c, 4, in.t0, in.t1, roots);
    return n > 0 ? roots[0] : 0.0;
  });
  SolverStats stats;
  double withFallback = nsPerCall(inputs, reps, [&](const Input &in) {
    int n = solveInInterval(in.c, 4, in.t0, in.t1, roots, SolverMode::Fast, &stats);
    return n > 0 ? roots[0] : 0.0;
  });
  double reference = nsPerCall(inputs, std::max(1, reps / 20), [&](const Input &in) {
    int n = referenceRootsInInterval(in.c, 4, in.t0, in.t1, roots);
    return n > 0 ? roots[0] : 0.0;
  });
  std::printf("%-22s closed form alone %7.1f ns  fast path %7.1f ns  robust %7.1f ns  (robust/fast %4.1fx)  "
              "fallback %5.2f%%  reference %8.1f ns\n",
              name, closedForm, withFallback, robust, robust / withFallback,
              100.0 * double(stats.fallbacks) / double(std::max<uint64_t>(1, stats.calls)), reference);
}

void benchRoots(const char *name, int degree, int reps) {
  std::mt19937_64 rng(7 + degree);
  std::vector<Input> inputs;
  for (int i = 0; i < 4096; ++i) inputs.push_back(rootsInput(rng, degree));
  double roots[16];
  double fast = 0;
  if (degree <= 4)
    fast = nsPerCall(inputs, reps, [&](const Input &in) {
      bool trusted;
      int n = solveClosedForm(in.c, in.degree, roots, &trusted);
      return n > 0 ? roots[0] : 0.0;
    });
  double robust = nsPerCall(inputs, reps, [&](const Input &in) {
    int n = findRootsInInterval(in.c, in.degree, in.t0, in.t1, roots);
    return n > 0 ? roots[0] : 0.0;
  });
  // What the shapes call on an interval: all roots (solveInInterval, Fast)
  // and the nearest only (solveFirstInInterval, Fast), both with fall-back.
  double interval = 0, first = 0;
  if (degree <= 4) {
    interval = nsPerCall(inputs, reps, [&](const Input &in) {
      int n = solveInInterval(in.c, in.degree, in.t0, in.t1, roots, SolverMode::Fast);
      return n > 0 ? roots[0] : 0.0;
    });
    first = nsPerCall(inputs, reps, [&](const Input &in) {
      int n = solveFirstInInterval(in.c, in.degree, in.t0, in.t1, roots, SolverMode::Fast);
      return n > 0 ? roots[0] : 0.0;
    });
  }
  if (degree <= 4)
    std::printf("%-22s closed form %7.1f ns  robust %7.1f ns  (robust/closed %4.1fx) | on [-1, 1]: fast all "
                "roots %7.1f ns (robust/fast %4.1fx), fast nearest root %7.1f ns (robust/fast %4.1fx)\n",
                name, fast, robust, robust / fast, interval, robust / interval, first, robust / first);
  else
    std::printf("%-22s robust %7.1f ns\n", name, robust);
}

// Best of several interleaved rounds: the machine is shared, so the two
// sides of a ratio are measured alternately and each keeps its quickest
// round (the one least disturbed by other work).
constexpr int kRounds = 5;

struct Pair {
  double a = 1e300, b = 1e300;
};
template <class FA, class FB> Pair bestOf(FA &&fa, FB &&fb) {
  Pair p;
  for (int round = 0; round < kRounds; ++round) {
    p.a = std::min(p.a, fa());
    p.b = std::min(p.b, fb());
  }
  return p;
}

std::vector<Ray> benchRays(double spread, double height, int count = 4096) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    Ray r{{u(rng) * 4, u(rng) * 4, u(rng) * 4}, {}};
    r.dir = normalize(Vec3{u(rng) * spread, u(rng) * spread, u(rng) * height} - r.origin);
    rays.push_back(r);
  }
  return rays;
}

double nsPerTest(const Shape &shape, const std::vector<Ray> &rays, int reps) {
  const double start = threadCpuNs();
  double acc = 0;
  for (int rep = 0; rep < reps; ++rep)
    for (const Ray &r : rays) {
      Hit h;
      if (shape.intersect(r, 0, 100, h)) acc += h.t;
    }
  gSink = acc;
  return (threadCpuNs() - start) / (double(reps) * rays.size());
}

// One curved shape, sturm off and on: the whole intersection test per ray
// (bound, culling, coefficients, solve), then the polynomials this shape
// really hands to the solver on these rays (recorded from the sturm-off
// shape), replayed through the fast path (exclusion, closed form, fall-back:
// what `sturm off` runs) and through the robust path (what `sturm on` runs).
void benchShape(const char *name, const Shape &off, const Shape &on, const std::vector<Ray> &rays, int reps,
                const std::vector<Ray> *recordRays = nullptr) {
  Pair shape = bestOf([&] { return nsPerTest(off, rays, reps); }, [&] { return nsPerTest(on, rays, reps); });

  std::vector<SolverCall> storage((recordRays ? recordRays->size() : rays.size()) * 8);   // the shapes make 0.01-1.6 solves per ray
  SolverRecorder recorder{storage.data(), storage.size(), 0};
  setThreadSolverRecorder(&recorder);
  nsPerTest(off, recordRays ? *recordRays : rays, 1);
  setThreadSolverRecorder(nullptr);
  std::vector<SolverCall> calls(storage.begin(), storage.begin() + recorder.count);

  SolverStats stats;
  uint64_t excluded = 0, withRoots = 0, firstOnly = 0;
  double roots[16];
  for (const SolverCall &c : calls) {
    excluded += certainlyNoRootInInterval(c.coeffs, c.degree, c.t0, c.t1);
    withRoots += findRootsInInterval(c.coeffs, c.degree, c.t0, c.t1, roots) > 0;
    if (c.firstOnly) {
      solveFirstInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast, &stats);
      ++firstOnly;
    } else {
      solveInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast, &stats);
    }
  }
  auto replay = [&](auto &&solve) {
    const double start = threadCpuNs();
    double acc = 0;
    for (int rep = 0; rep < reps; ++rep)
      for (const SolverCall &c : calls) {
        int n = solve(c);
        acc += n > 0 ? roots[0] : 0.0;
      }
    gSink = acc;
    return (threadCpuNs() - start) / (double(reps) * std::max<size_t>(1, calls.size()));
  };
  Pair solve = bestOf(
      [&] {
        return replay([&](const SolverCall &c) {
          return c.firstOnly ? solveFirstInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast)
                             : solveInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast);
        });
      },
      [&] { return replay([&](const SolverCall &c) { return findRootsInInterval(c.coeffs, c.degree, c.t0, c.t1, roots); }); });
  // The same two replays on the calls split by how many roots the robust
  // path lists (0, 1, 2 or more): where the fast path's time goes.
  std::vector<SolverCall> byRoots[3];
  for (const SolverCall &c : calls)
    byRoots[std::min(2, findRootsInInterval(c.coeffs, c.degree, c.t0, c.t1, roots))].push_back(c);
  double split[3][2] = {};
  for (int k = 0; k < 3; ++k) {
    if (byRoots[k].empty()) continue;
    std::swap(calls, byRoots[k]);
    Pair p = bestOf(
        [&] {
          return replay([&](const SolverCall &c) {
            return c.firstOnly ? solveFirstInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast)
                               : solveInInterval(c.coeffs, c.degree, c.t0, c.t1, roots, SolverMode::Fast);
          });
        },
        [&] { return replay([&](const SolverCall &c) { return findRootsInInterval(c.coeffs, c.degree, c.t0, c.t1, roots); }); });
    std::swap(calls, byRoots[k]);
    split[k][0] = p.a;
    split[k][1] = p.b;
  }
  const double perRay = double(calls.size()) / double(recordRays ? recordRays->size() : rays.size());
  std::printf("%-26s shape test: sturm off %7.1f ns  on %7.1f ns  (on/off %4.2fx) | per solve (%.2f/ray, %4.1f%% with "
              "roots, %4.1f%% excluded, %3.0f%% nearest only): fast %6.1f ns  robust %6.1f ns  (robust/fast %4.2fx)  fallback %5.2f%%\n",
              name, shape.a, shape.b, shape.b / shape.a, perRay, 100.0 * double(withRoots) / std::max<size_t>(1, calls.size()),
              100.0 * double(excluded) / std::max<size_t>(1, calls.size()),
              100.0 * double(firstOnly) / std::max<size_t>(1, calls.size()), solve.a, solve.b, solve.b / solve.a,
              100.0 * double(stats.fallbacks) / double(std::max<uint64_t>(1, stats.calls)));
  std::printf("%-26s   by roots (share: fast / robust ns): 0 (%4.1f%%: %5.1f / %6.1f)  1 (%4.1f%%: %5.1f / %6.1f)  "
              "2+ (%4.1f%%: %5.1f / %6.1f)\n",
              "", 100.0 * double(byRoots[0].size()) / std::max<size_t>(1, calls.size()), split[0][0], split[0][1],
              100.0 * double(byRoots[1].size()) / std::max<size_t>(1, calls.size()), split[1][0], split[1][1],
              100.0 * double(byRoots[2].size()) / std::max<size_t>(1, calls.size()), split[2][0], split[2][1]);
}

// Whole intersection tests of the shapes (torus, prism, surface of revolution).
void benchShapes(int reps) {
  const std::vector<Ray> rays = benchRays(1.3, 0.4);
  // Thin tori see 0.01-0.04 solves per ray: their solver workload is recorded
  // on 16 times the rays (the same distribution) so that the solve figures
  // rest on ~650-2300 calls rather than ~40-150; the shape test keeps the
  // 4096 rays of the others.
  const std::vector<Ray> manyRays = benchRays(1.3, 0.4, 16 * 4096);
  for (double ratio : {0.3, 0.01, 0.001}) {
    TorusShape off({0, 0, 0}, {0.2, 0.3, 1}, 1, ratio, false), on({0, 0, 0}, {0.2, 0.3, 1}, 1, ratio, true);
    char name[64];
    std::snprintf(name, sizeof name, "torus r/R=%g", ratio);
    benchShape(name, off, on, rays, reps, ratio < 0.1 ? &manyRays : nullptr);
  }
  const std::vector<Curve2D> blob = bezierBlob();
  PrismShape pOff({0, 0, -0.5}, {0, 0, 0.5}, blob, 0.5, true, false), pOn({0, 0, -0.5}, {0, 0, 0.5}, blob, 0.5, true, true);
  benchShape("prism (bezier, conic 0.5)", pOff, pOn, rays, reps);
  // Surface of revolution: the reference's example profile, and one whose
  // points come within 1e-3 of the axis (the stress suite's S8).
  const std::vector<std::pair<double, double>> profiles[2] = {
      {{-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194}, {1, 0.287}, {1.034, 0.468}},
      {{0, 0.5}, {0.1, 0.001}, {0.3, 0.4}, {0.5, 0.0005}, {0.7, 0.3}, {0.9, 1e-4}, {1.0, 0.25}, {1.1, 0.3}}};
  const char *names[2] = {"sor (reference example)", "sor (near the axis)"};
  for (int k = 0; k < 2; ++k) {
    SorShape sOff({0, 0, -0.6}, {0, 0, 0.6}, profiles[k], true, false), sOn({0, 0, -0.6}, {0, 0, 0.6}, profiles[k], true, true);
    benchShape(names[k], sOff, sOn, rays, reps);
  }
}

} // namespace

int main(int argc, char **argv) {
  int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  if (argc > 2 && std::string(argv[2]) == "shapes") {   // the per-shape figures alone
    benchShapes(std::max(1, reps / 4));
    return 0;
  }
  benchRoots("quadratic", 2, reps);
  benchRoots("cubic (prism, sor)", 3, reps);
  benchRoots("quartic, 4 real", 4, reps);
  benchTorus("box quartic r/R=0.3", 1, 0.3, reps);
  benchTorus("box quartic r/R=0.01", 1, 0.01, reps);
  benchTorus("box quartic r/R=0.001", 1, 0.001, reps);
  benchRoots("sextic (robust only)", 6, reps);
  benchShapes(std::max(1, reps / 4));
  return 0;
}
