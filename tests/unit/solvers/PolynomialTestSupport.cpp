// Ground truth and acceptance checks for the solver tests (see the header).
#include "PolynomialTestSupport.h"

#include "runtime/solvers/DoubleDouble.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace imagin::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using DDPoly = std::vector<DoubleDouble>;

DoubleDouble evaluateDD(const DDPoly &c, DoubleDouble x) {
  DoubleDouble y = c.back();
  for (int i = int(c.size()) - 2; i >= 0; --i) y = y * x + c[i];
  return y;
}

DDPoly toDD(const std::vector<double> &coeffs) {
  DDPoly c;
  for (double v : coeffs) c.push_back(DoubleDouble(v));
  return c;
}

// sum |a_i| |x|^i: the size of the terms of p(x), what its rounding scales with.
double termSize(const std::vector<double> &coeffs, double ax) {
  double s = 0;
  for (int i = int(coeffs.size()) - 1; i >= 0; --i) s = s * ax + std::fabs(coeffs[i]);
  return s;
}

int degreeOf(const std::vector<double> &coeffs) {
  int n = int(coeffs.size()) - 1;
  while (n > 0 && coeffs[n] == 0) --n;
  return n;
}

// The floor every tolerance gets from the interval's own scale.
double scaleFloor(double scale) { return 2 * kEps * scale; }

double pseudoZeroLevel(const std::vector<double> &coeffs, double x, double scale) {
  return pseudoZeroFactor(degreeOf(coeffs)) * kEps *
         termSize(coeffs, std::fabs(x) + scaleFloor(scale));
}

bool inSet(const std::vector<double> &coeffs, double x, double scale) {
  double v = std::fabs(static_cast<double>(evaluateDD(toDD(coeffs), DoubleDouble(x))));
  return v <= pseudoZeroLevel(coeffs, x, scale);
}

double radius(const std::vector<double> &coeffs, double r, double scale) {
  // Taylor coefficients of p around r by repeated synthetic division.
  DDPoly work = toDD(coeffs);
  std::vector<double> taylor;   // |c_k|, k >= 1
  DoubleDouble rr(r);
  for (int k = 0; k < int(coeffs.size()); ++k) {
    DoubleDouble carry = work.back();
    DDPoly next(work.size() > 1 ? work.size() - 1 : 0);
    for (int i = int(work.size()) - 2; i >= 0; --i) {
      next[i] = carry;
      carry = work[i] + carry * rr;
    }
    if (k > 0) taylor.push_back(std::fabs(static_cast<double>(carry)));
    work = next;
    if (work.empty()) break;
  }
  auto growth = [&](double d) {
    double s = 0;
    for (int k = int(taylor.size()) - 1; k >= 0; --k) s = s * d + taylor[k];
    return s * d;
  };
  auto target = [&](double d) { return 2 * pseudoZeroLevel(coeffs, std::fabs(r) + d, scale); };
  double lo = 0, hi = std::fmax(std::fabs(r), scale) * kEps + std::numeric_limits<double>::min();
  for (int i = 0; i < 4000 && growth(hi) < target(hi); ++i) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    if (growth(mid) < target(mid)) lo = mid; else hi = mid;
  }
  return std::fmax(hi, std::fmax(4 * kEps * std::fabs(r), scaleFloor(scale)));
}

} // namespace

TestPolynomial randomSeparatedPolynomial(std::mt19937_64 &rng, int degree, int complexPairs, double scale) {
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> real;
  for (int i = 0; i < degree - 2 * complexPairs; ++i) {
    double r;
    bool separated;
    do {
      r = unit(rng) * scale;
      separated = true;
      for (double q : real) separated = separated && std::fabs(q - r) > 0.02 * scale;
    } while (!separated);
    real.push_back(r);
  }
  std::vector<std::pair<double, double>> pairs;
  for (int i = 0; i < complexPairs; ++i) pairs.push_back({unit(rng) * scale, (0.1 + std::fabs(unit(rng))) * scale});
  double leading = std::ldexp(1.0 + std::fabs(unit(rng)), int(std::lround(unit(rng) * 20)));
  if (unit(rng) < 0) leading = -leading;
  return polynomialFromRoots(real, pairs, leading);
}

TestPolynomial polynomialFromRoots(const std::vector<double> &realRoots,
                                   const std::vector<std::pair<double, double>> &complexPairs,
                                   double leading) {
  DDPoly c{DoubleDouble(leading)};
  auto multiply = [&](const DDPoly &factor) {
    DDPoly out(c.size() + factor.size() - 1, DoubleDouble(0));
    for (size_t i = 0; i < c.size(); ++i)
      for (size_t j = 0; j < factor.size(); ++j) out[i + j] += c[i] * factor[j];
    c = out;
  };
  for (double r : realRoots) multiply({-DoubleDouble(r), DoubleDouble(1)});
  for (auto [re, im] : complexPairs) {
    DoubleDouble dre(re), dim(im);
    multiply({dre * dre + dim * dim, DoubleDouble(-2) * dre, DoubleDouble(1)});
  }
  TestPolynomial p;
  for (const DoubleDouble &v : c) p.coeffs.push_back(static_cast<double>(v));
  p.realRoots = realRoots;
  std::sort(p.realRoots.begin(), p.realRoots.end());
  std::ostringstream d;
  d.precision(17);
  d << "roots {";
  for (double r : p.realRoots) d << " " << r;
  d << " } pairs {";
  for (auto [re, im] : complexPairs) d << " " << re << "±" << im << "i";
  d << " } leading " << leading;
  p.description = d.str();
  return p;
}

double evaluateAccurately(const std::vector<double> &coeffs, double x) {
  return static_cast<double>(evaluateDD(toDD(coeffs), DoubleDouble(x)));
}

double pseudoZeroFactor(int degree) { return 32.0 * std::max(degree, 1); }

bool inPseudoZeroSet(const std::vector<double> &coeffs, double x) { return inSet(coeffs, x, 0); }

double pseudoZeroRadius(const std::vector<double> &coeffs, double r) { return radius(coeffs, r, 0); }

int sturmCount(const std::vector<double> &coeffs, double t0, double t1) {
  std::vector<DDPoly> chain;
  DDPoly p = toDD(coeffs);
  while (p.size() > 1 && p.back() == DoubleDouble(0)) p.pop_back();
  chain.push_back(p);
  DDPoly d;
  for (size_t i = 1; i < p.size(); ++i) d.push_back(DoubleDouble(double(i)) * p[i]);
  chain.push_back(d);
  for (int guard = 0; guard < 40 && chain.back().size() > 1; ++guard) {
    DDPoly a = chain[chain.size() - 2], b = chain.back();
    double size = 0;
    for (auto &v : a) size = std::fmax(size, std::fabs(v.hi));
    // a mod b
    while (a.size() >= b.size()) {
      DoubleDouble f = a.back() / b.back();
      size_t shift = a.size() - b.size();
      for (size_t i = 0; i < b.size(); ++i) a[i + shift] -= f * b[i];
      a.pop_back();
    }
    double remSize = 0;
    for (auto &v : a) remSize = std::fmax(remSize, std::fabs(v.hi));
    if (a.empty() || remSize <= 1e-26 * size) break;   // a common factor: stop
    while (a.size() > 1 && std::fabs(a.back().hi) <= 1e-26 * size) a.pop_back();
    for (auto &v : a) v = -v;
    chain.push_back(a);
  }
  auto variations = [&](double t) {
    int changes = 0, last = 0;
    for (auto &q : chain) {
      double v = static_cast<double>(evaluateDD(q, DoubleDouble(t)));
      int s = v > 0 ? 1 : v < 0 ? -1 : 0;
      if (s != 0) {
        if (last != 0 && s != last) ++changes;
        last = s;
      }
    }
    return changes;
  };
  return variations(t0) - variations(t1);
}

::testing::AssertionResult rootsAcceptable(const TestPolynomial &poly, double t0, double t1,
                                           const double *found, int numFound) {
  const auto &c = poly.coeffs;
  const double scale = std::fmax(std::fabs(t0), std::fabs(t1));
  std::ostringstream why;
  why.precision(17);
  auto fail = [&]() {
    why << "\n  polynomial: " << poly.description << "\n  interval [" << t0 << ", " << t1
        << "]\n  found:";
    for (int i = 0; i < numFound; ++i) why << " " << found[i];
    return ::testing::AssertionFailure() << why.str();
  };
  if (numFound < 0 || numFound > degreeOf(c)) {
    why << "count " << numFound << " exceeds the degree";
    return fail();
  }
  for (int i = 0; i < numFound; ++i) {
    if (!(found[i] >= t0 && found[i] <= t1)) {
      why << "root " << found[i] << " outside the interval";
      return fail();
    }
    if (i > 0 && found[i] < found[i - 1]) {
      why << "roots not sorted";
      return fail();
    }
    if (!inSet(c, found[i], scale)) {
      why << "root " << found[i] << " is not a pseudo-zero (|p| = "
          << std::fabs(static_cast<double>(evaluateDD(toDD(c), DoubleDouble(found[i]))))
          << ", level " << pseudoZeroLevel(c, found[i], scale) << ")";
      return fail();
    }
  }
  // Group true roots whose matching radii overlap.
  struct Group { double lo, hi; int multiplicity; };
  std::vector<Group> groups;
  for (double r : poly.realRoots) {
    double d = radius(c, r, scale);
    if (!groups.empty() && r - d <= groups.back().hi) {
      groups.back().hi = std::fmax(groups.back().hi, r + d);
      groups.back().multiplicity++;
    } else {
      groups.push_back({r - d, r + d, 1});
    }
  }
  std::vector<bool> claimed(numFound, false);
  for (const Group &g : groups) {
    int k = 0;
    for (int i = 0; i < numFound; ++i)
      if (found[i] >= g.lo && found[i] <= g.hi) {
        ++k;
        claimed[i] = true;
      }
    if (g.hi < t0 || g.lo > t1) continue;           // outside: nothing to require
    if (g.lo < t0 || g.hi > t1) continue;           // straddles an end: either answer
    if (poly.nearRealComplexPair) continue;
    if (g.multiplicity == 1 && k != 1) {
      why << "simple root in [" << g.lo << ", " << g.hi << "] matched " << k << " times";
      return fail();
    }
    if (g.multiplicity > 1 && (k > g.multiplicity || k % 2 != g.multiplicity % 2)) {
      why << "cluster of " << g.multiplicity << " in [" << g.lo << ", " << g.hi << "] matched "
          << k << " times";
      return fail();
    }
  }
  if (!poly.nearRealComplexPair)
    for (int i = 0; i < numFound; ++i)
      if (!claimed[i]) {
        why << "root " << found[i] << " matches no true root";
        return fail();
      }
  DDPoly cd = toDD(c);
  double p0 = static_cast<double>(evaluateDD(cd, DoubleDouble(t0)));
  double p1 = static_cast<double>(evaluateDD(cd, DoubleDouble(t1)));
  if (std::fabs(p0) > pseudoZeroLevel(c, t0, scale) && std::fabs(p1) > pseudoZeroLevel(c, t1, scale)) {
    bool changes = (p0 > 0) != (p1 > 0);
    if ((numFound % 2 == 1) != changes) {
      why << "count parity disagrees with the sign change of p over the interval";
      return fail();
    }
  }
  return ::testing::AssertionSuccess();
}

} // namespace imagin::test
