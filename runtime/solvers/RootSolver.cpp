// Chooses between the closed forms and the interval isolation (RootSolver.h).
#include "runtime/solvers/RootSolver.h"

#include "runtime/solvers/ClosedForm.h"
#include "runtime/solvers/DoubleDouble.h"
#include "runtime/solvers/FastInterval.h"
#include "runtime/solvers/FirstRoot.h"
#include "runtime/solvers/IntervalRoots.h"
#include "runtime/solvers/Polynomial.h"

#include <atomic>

namespace imagin {

namespace {
std::atomic<bool> gReferenceSolving{false};
}

void setReferenceSolving(bool on) { gReferenceSolving.store(on, std::memory_order_relaxed); }
bool referenceSolving() { return gReferenceSolving.load(std::memory_order_relaxed); }

SolverStats &threadSolverStats() {
  thread_local SolverStats stats;
  return stats;
}

namespace {
thread_local SolverRecorder *tRecorder = nullptr;

void record(const double *coeffs, int degree, double t0, double t1, bool firstOnly) {
  SolverRecorder &r = *tRecorder;
  if (r.count >= r.capacity || degree < 0 || degree > kSolverCallMaxDegree) return;
  SolverCall &c = r.calls[r.count++];
  for (int i = 0; i <= degree; ++i) c.coeffs[i] = coeffs[i];
  c.degree = degree;
  c.t0 = t0;
  c.t1 = t1;
  c.firstOnly = firstOnly;
}
} // namespace

void setThreadSolverRecorder(SolverRecorder *recorder) { tRecorder = recorder; }

SolverMode solverModeFor(bool sturm) {
  if (referenceSolving()) return SolverMode::Reference;
  return sturm ? SolverMode::Robust : SolverMode::Fast;
}

int referenceRootsInInterval(const double *coeffs, int degree, double t0, double t1, double *roots) {
  if (degree < 0 || degree > kMaxPolynomialDegree) return 0;
  DoubleDouble c[kMaxPolynomialDegree + 1], r[kMaxPolynomialDegree];
  for (int i = 0; i <= degree; ++i) c[i] = DoubleDouble(coeffs[i]);
  int n = findRootsInIntervalT<DoubleDouble>(c, degree, DoubleDouble(t0), DoubleDouble(t1), r);
  for (int i = 0; i < n; ++i) roots[i] = static_cast<double>(r[i]);
  return n;
}

int solveInInterval(const double *coeffs, int degree, double t0, double t1, double *roots,
                    SolverMode mode, SolverStats *stats) {
  if (tRecorder) record(coeffs, degree, t0, t1, false);
  if (mode == SolverMode::Reference) return referenceRootsInInterval(coeffs, degree, t0, t1, roots);
  if (mode == SolverMode::Fast && degree == 3 && coeffs[3] != 0) {
    // The prism's walls: the cubic's own entry point, no trimming of the
    // degree or dispatch on it (measured a few ns per call, a tenth of the
    // prism's solve).
    if (stats) ++stats->calls;
    bool trusted = false;
    const int found = solveFastCubicInInterval(coeffs, t0, t1, roots, &trusted);
    if (trusted) return found;
    if (stats) ++stats->fallbacks;
    return findRootsInInterval(coeffs, degree, t0, t1, roots);
  }
  if (mode == SolverMode::Fast && degree >= 0 && degree <= 4) {
    if (stats) ++stats->calls;
    const int n = effectiveDegree(coeffs, degree);
    bool trusted = false;
    int found = 0;
    if (n <= 3) {
      // Degrees 1 to 3 (prism walls, surface-of-revolution segments): the
      // quadratic directly, the cubic through its closed-form critical points
      // (FastInterval.h), which proves a miss as cheaply as the exclusion.
      found = solveFastInInterval(coeffs, n, t0, t1, roots, &trusted);
    } else {
      // Most bound crossings of a thin torus hold no root: proving that costs
      // a few dozen flops, the closed form a cube root or an arccosine and
      // the polish.
      if (certainlyNoRootInInterval(coeffs, degree, t0, t1)) return 0;
      found = solveClosedFormInInterval(coeffs, n, t0, t1, roots, &trusted);
    }
    if (trusted) return found;
    if (stats) ++stats->fallbacks;
  }
  return findRootsInInterval(coeffs, degree, t0, t1, roots);
}

int solveFirstInInterval(const double *coeffs, int degree, double t0, double t1, double *root, SolverMode mode,
                         SolverStats *stats) {
  if (tRecorder) record(coeffs, degree, t0, t1, true);
  if (mode == SolverMode::Fast && (degree == 3 || degree == 4) && coeffs[degree] != 0) {
    // The surface of revolution's cubics and the torus's quartics: their own
    // entry points, as solveInInterval's cubic.
    if (stats) ++stats->calls;
    bool trusted = false;
    const int found = degree == 4 ? solveFirstFastQuarticInInterval(coeffs, t0, t1, root, &trusted)
                                  : solveFirstFastCubicInInterval(coeffs, t0, t1, root, &trusted);
    if (trusted) return found;
    if (stats) ++stats->fallbacks;
  } else if (mode == SolverMode::Fast && degree >= 0 && degree <= 4) {
    if (stats) ++stats->calls;
    bool trusted = false;
    const int found = solveFirstFastInInterval(coeffs, effectiveDegree(coeffs, degree), t0, t1, root, &trusted);
    if (trusted) return found;
    if (stats) ++stats->fallbacks;
  }
  double all[kMaxPolynomialDegree];
  const int n = mode == SolverMode::Reference ? referenceRootsInInterval(coeffs, degree, t0, t1, all)
                                              : findRootsInInterval(coeffs, degree, t0, t1, all);
  if (n == 0) return 0;
  *root = all[0];
  return 1;
}

} // namespace imagin
