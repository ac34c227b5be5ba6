// What shapes call: the real roots of a polynomial inside [t0, t1], by the
// fast path with a fall-back to the robust one, or by the reference.
//
//   Fast       degrees 1 to 3: FastInterval.h (the cancellation-free
//              quadratic; the cubic by its closed-form critical points and
//              Newton on the monotone pieces); degree 4: the Bernstein
//              exclusion (IntervalRoots.h: no root proven, no solve), then
//              Ferrari (ClosedForm.h); solveFirstInInterval (the smallest
//              root only): FirstRoot.h for degrees 1 to 4. Each when it says it is trustworthy,
//              else the robust path (counted in SolverStats::fallbacks);
//              degree > 4 always goes robust.
//   Robust     recursive-derivative isolation in double (`sturm on`).
//   Reference  the same isolation in double-double (~106 bits): the
//              high-precision reference of the tests and of the stress suite.
//
// Conventions as IntervalRoots.h: coeffs[i] multiplies t^i, roots sorted,
// inside [t0, t1], a touching root listed twice; roots needs room for
// `degree` values.
#pragma once

#include <cstddef>
#include <cstdint>

namespace imagin {

// The largest degree a recorded call keeps (the shapes' polynomials are of
// degree 4 at most).
constexpr int kSolverCallMaxDegree = 6;

enum class SolverMode : uint8_t { Fast, Robust, Reference };

// Counters a caller may pass in (one per thread: no atomics here).
struct SolverStats {
  uint64_t calls = 0;        // solveInInterval calls in Fast mode
  uint64_t fallbacks = 0;    // of those, how many went to the robust path
};

// This thread's counters, for shapes to pass in: bench/ and the stress suite
// read them to report the share of rays that fell back to the robust path.
SolverStats &threadSolverStats();

// What a shape asks the solver: bench/ records the calls the shapes make on
// its rays (setThreadSolverRecorder) and replays them through each path, so
// that "ns per solve" is measured on the real workload of a shape after its
// own culling. Recording is off (null) unless a caller turns it on.
struct SolverCall {
  double coeffs[kSolverCallMaxDegree + 1];
  int degree;
  double t0, t1;
  bool firstOnly = false;   // asked through solveFirstInInterval
};
struct SolverRecorder {
  SolverCall *calls = nullptr;
  size_t capacity = 0, count = 0;   // calls beyond capacity are not kept
};
void setThreadSolverRecorder(SolverRecorder *recorder);

int solveInInterval(const double *coeffs, int degree, double t0, double t1, double *roots,
                    SolverMode mode, SolverStats *stats = nullptr);

// Only the smallest root in [t0, t1] (what an intersection test needs):
// returns 1 with *root set, or 0. Fast: FirstRoot.h, which walks the
// monotone pieces from t0 and refines only that root (degrees 1 to 4),
// falling back to the robust path when not trusted; Robust and Reference:
// the first of the full list, exactly as solveInInterval gives it.
int solveFirstInInterval(const double *coeffs, int degree, double t0, double t1, double *root, SolverMode mode,
                         SolverStats *stats = nullptr);

// The process-wide choice of the tracer's high-precision reference mode (the
// stress suite renders each scene once normally and once with this on). Set
// it before rendering starts; shapes read it through solverModeFor().
void setReferenceSolving(bool on);
bool referenceSolving();

// The mode a curved shape uses: Reference when the reference mode is on,
// else Robust with `sturm on`, else Fast.
SolverMode solverModeFor(bool sturm);

// The reference alone (double-double evaluation, roots rounded to double).
int referenceRootsInInterval(const double *coeffs, int degree, double t0, double t1, double *roots);

} // namespace imagin
