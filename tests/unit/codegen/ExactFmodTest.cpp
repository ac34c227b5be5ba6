// The inline fmod of compiled code (compiler/codegen/ExactFmod.cpp) against
// the C library's fmod, bit for bit (signed zeros included), on the inputs
// that break naive versions: quotients one ulp either side of an integer,
// quotients around 2^52 and 2^53 (the guard), subnormal operands and results,
// mixed signs, infinities, NaNs and zero divisors; then a million random bit
// patterns. Both the % operator and mod() are compiled through it.
#include "compiler/codegen/JitCompiler.h"
#include "ir/IRBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace imagin::test {
namespace {

uint64_t bitsOf(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

double fromBits(uint64_t u) {
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

struct CompiledMod {
  ir::Module m;
  ir::FuncId op = 0, fn = 0;
  std::unique_ptr<JitCompiledScene> jit;

  CompiledMod() {
    ir::FuncId main = ir::addFunction(m, "main", ir::FunctionKind::Script);
    ir::IRBuilder(m, main).ret();
    m.entry = main;
    op = ir::addFunction(m, "percent", ir::FunctionKind::UserFunction, {"x", "y", "z"});
    {
      ir::IRBuilder b(m, op);
      b.ret(b.binary(ir::Opcode::Mod, b.loadLocal(0), b.loadLocal(1)));
    }
    fn = ir::addFunction(m, "modfn", ir::FunctionKind::UserFunction, {"x", "y", "z"});
    {
      ir::IRBuilder b(m, fn);
      b.ret(b.math(ir::MathFn::Mod, {b.loadLocal(0), b.loadLocal(1)}));
    }
    CompileInput in;
    in.module = &m;
    in.clockDependent = true;
    std::string error;
    jit = jitCompile(in, CodegenOptions{}, error);
    EXPECT_TRUE(jit) << error;
  }
};

// Per-hit functions return 0 for a non-finite result (NOTES.md).
double expected(double x, double y) {
  double r = std::fmod(x, y);
  return std::isfinite(r) ? r : 0;
}

void expectAllMatch(const std::vector<std::pair<double, double>> &pairs) {
  CompiledMod c;
  ASSERT_TRUE(c.jit);
  const ShaderTable &t = *c.jit->descriptor().shaders;
  ImgUserFn percent = t.user_functions[c.op], modfn = t.user_functions[c.fn];
  size_t failures = 0;
  for (auto [x, y] : pairs) {
    double want = expected(x, y);
    double a = percent(x, y, 0, nullptr), b = modfn(x, y, 0, nullptr);
    if (bitsOf(a) != bitsOf(want) || bitsOf(b) != bitsOf(want)) {
      if (++failures <= 10)
        ADD_FAILURE() << std::hexfloat << "fmod(" << x << ", " << y << ") = " << want << ", compiled % " << a
                      << ", compiled mod() " << b;
    }
  }
  EXPECT_EQ(failures, 0u) << "of " << pairs.size();
}

TEST(ExactFmod, AdversarialOperands) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double minNormal = std::numeric_limits<double>::min();
  const double max = std::numeric_limits<double>::max();
  std::vector<double> divisors = {1,    3,          0.1,   -0.7,       M_PI, 1e-300, tiny, 3 * tiny,
                                  minNormal, 1.5 * minNormal, 1e300, max,  0.3, 7.25, -2, 1e-10};
  std::vector<double> quotients = {0, 1, 2, 3, 10, 1e6, 0x1p51, 0x1p52 - 1, 0x1p52, 0x1p52 + 1,
                                   0x1p53 - 1, 0x1p53, 0x1p53 + 2, 1e17, 1e300};
  std::vector<std::pair<double, double>> pairs;
  for (double y : divisors)
    for (double k : quotients)
      for (double sx : {1.0, -1.0})
        for (double sy : {1.0, -1.0}) {
          double x = sx * k * std::fabs(y);
          if (!std::isfinite(x)) continue;
          // x exactly k y (rounded), and a few ulps either side: quotients
          // just below an integer are where fl(x / y) rounds up.
          double lo = x, hi = x;
          for (int i = 0; i < 4; ++i) {
            pairs.push_back({lo, sy * y});
            pairs.push_back({hi, sy * y});
            lo = std::nextafter(lo, -inf);
            hi = std::nextafter(hi, inf);
          }
          pairs.push_back({x + sx * 0.5 * std::fabs(y), sy * y});
        }
  for (double x : {0.0, -0.0, 1.0, -1.0, tiny, -tiny, max, -max, inf, -inf, nan, 5.5, -5.5, 1e-310})
    for (double y : {0.0, -0.0, 1.0, -1.0, tiny, -tiny, max, inf, -inf, nan, 2.0, 1e-310, 0.1})
      pairs.push_back({x, y});
  // Exact zero results of both signs: fmod(-6, 3) is -0.
  pairs.push_back({-6, 3});
  pairs.push_back({6, -3});
  pairs.push_back({-0.30000000000000004, 0.1});
  expectAllMatch(pairs);
}

TEST(ExactFmod, RandomBitPatterns) {
  std::mt19937_64 rng(20240613);
  std::vector<std::pair<double, double>> pairs;
  // Arbitrary doubles (every exponent, NaNs and infinities included), and
  // operands of nearby magnitudes (small quotients, the common case).
  for (int i = 0; i < 500000; ++i) pairs.push_back({fromBits(rng()), fromBits(rng())});
  std::uniform_real_distribution<double> mag(-60, 60), unit(-1, 1);
  for (int i = 0; i < 500000; ++i) {
    double y = unit(rng) * std::exp2(mag(rng));
    double x = unit(rng) * std::exp2(mag(rng) / 4) * y * 1e3;
    pairs.push_back({x, y});
  }
  expectAllMatch(pairs);
}

// A constant power-of-two divisor compiles without the overshoot correction
// (ExactFmod.cpp, step 5): `x % d` and mod(x, d) with d folded into the code,
// against fmod on adversarial and random x; 3 and 0.1 as controls that keep
// the general path.
TEST(ExactFmod, ConstantDivisors) {
  const double divisors[] = {2, -2, 0.5, 1, 8, -0.25, 0x1p-1000, 0x1p1000, 0x1p-1022, 0x1p1023, 3, 0.1};
  ir::Module m;
  ir::FuncId main = ir::addFunction(m, "main", ir::FunctionKind::Script);
  ir::IRBuilder(m, main).ret();
  m.entry = main;
  std::vector<std::pair<ir::FuncId, ir::FuncId>> fns;
  for (double d : divisors) {
    ir::FuncId op = ir::addFunction(m, "percent", ir::FunctionKind::UserFunction, {"x", "y", "z"});
    {
      ir::IRBuilder b(m, op);
      b.ret(b.binary(ir::Opcode::Mod, b.loadLocal(0), b.constant(d)));
    }
    ir::FuncId fn = ir::addFunction(m, "modfn", ir::FunctionKind::UserFunction, {"x", "y", "z"});
    {
      ir::IRBuilder b(m, fn);
      b.ret(b.math(ir::MathFn::Mod, {b.loadLocal(0), b.constant(d)}));
    }
    fns.push_back({op, fn});
  }
  CompileInput in;
  in.module = &m;
  in.clockDependent = true;
  std::string error;
  auto jit = jitCompile(in, CodegenOptions{}, error);
  ASSERT_TRUE(jit) << error;
  const ShaderTable &t = *jit->descriptor().shaders;

  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> mag(-80, 80), unit(-1, 1);
  for (size_t k = 0; k < fns.size(); ++k) {
    const double d = divisors[k];
    std::vector<double> xs = {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
                              std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
    for (double q : {0.0, 1.0, 2.0, 3.0, 1e6, 0x1p51, 0x1p52, 0x1p53, 0x1p60, 1e300})
      for (double sx : {1.0, -1.0}) {
        double x = sx * q * std::fabs(d);
        if (!std::isfinite(x)) continue;
        double lo = x, hi = x;
        for (int i = 0; i < 4; ++i) {
          xs.push_back(lo);
          xs.push_back(hi);
          lo = std::nextafter(lo, -inf);
          hi = std::nextafter(hi, inf);
        }
      }
    for (int i = 0; i < 200000; ++i)
      xs.push_back(i % 2 ? fromBits(rng()) : unit(rng) * std::exp2(mag(rng)) * std::fabs(d));
    ImgUserFn percent = t.user_functions[fns[k].first], modfn = t.user_functions[fns[k].second];
    size_t failures = 0;
    for (double x : xs) {
      double want = expected(x, d), a = percent(x, 0, 0, nullptr), b = modfn(x, 0, 0, nullptr);
      if ((bitsOf(a) != bitsOf(want) || bitsOf(b) != bitsOf(want)) && ++failures <= 10)
        ADD_FAILURE() << std::hexfloat << "fmod(" << x << ", " << d << ") = " << want << ", compiled % " << a
                      << ", compiled mod() " << b;
    }
    EXPECT_EQ(failures, 0u) << "divisor " << d << " of " << xs.size();
  }
}

} // namespace
} // namespace imagin::test
