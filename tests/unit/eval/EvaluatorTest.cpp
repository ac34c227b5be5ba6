// The IR evaluator on modules built by hand with IRBuilder: arithmetic and
// its checked errors, globals, for-loop pass counts, templates, scene events
// and user functions.
#include "TestSupport.h"
#include "ir/IRBuilder.h"
#include "ir/eval/Evaluator.h"
#include "runtime/scene/SceneBuilder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using namespace imagin;
using imagin::ir::IRBuilder;
using imagin::ir::Opcode;
using imagin::test::Captured;

// A module whose script is written by `body`, run against a fresh context.
struct ScriptRun {
  ir::Module m;
  Captured cap;
  bool ok = false;
  Scene scene;
  explicit ScriptRun(const std::function<void(ir::Module &, IRBuilder &)> &body, ContextOptions o = {}) {
    m.entry = ir::addFunction(m, "script", ir::FunctionKind::Script);
    IRBuilder b(m, m.entry);
    body(m, b);
    if (!b.terminated()) b.ret();
    auto ctx = cap.context(o);
    ok = runScript(m, *ctx);
    scene = contextBuilder(*ctx).finish();
  }
};

TEST(Evaluator, ArithmeticAndPrint) {
  ScriptRun r([](ir::Module &, IRBuilder &b) {
    ir::Reg two = b.constant(2), three = b.constant(3);
    b.print(b.binary(Opcode::Add, two, three));
    b.print(b.binary(Opcode::Sub, two, three));
    b.print(b.binary(Opcode::Mul, two, three));
    b.print(b.binary(Opcode::Div, two, three));
    b.print(b.binary(Opcode::Pow, two, b.unary(Opcode::Neg, b.constant(1))));
    b.print(b.binary(Opcode::Mod, b.constant(-7), three));
    b.print(b.binary(Opcode::Lt, two, three));
    b.print(b.binary(Opcode::Eq, two, three));
    b.print(b.unary(Opcode::Not, b.constant(0)));
    b.print(b.math(ir::MathFn::Atan2, {b.constant(1), b.constant(0)}));
    b.printStr("done");
  });
  EXPECT_TRUE(r.ok) << r.cap.firstError();
  EXPECT_EQ(r.cap.out.str(), "5\n-1\n6\n0.6666666666666666\n0.5\n-1\n1\n0\n1\n0\ndone\n");
}

TEST(Evaluator, DivisionByZeroStopsWithItsLocation) {
  uint32_t loc = 0;
  ScriptRun r([&](ir::Module &m, IRBuilder &b) {
    loc = m.addLocation({0, 4, 9, 1});
    b.printStr("before");
    b.setLoc(loc);
    b.print(b.binary(Opcode::Div, b.constant(1), b.constant(0)));
    b.setLoc(0);
    b.printStr("after");
  });
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.cap.errors.size(), 1u);
  EXPECT_EQ(r.cap.errors[0].message, "division by zero");
  EXPECT_EQ(r.cap.errors[0].loc, loc);
  EXPECT_EQ(r.cap.out.str(), "before\n");
}

TEST(Evaluator, CheckedMathAndModuloInScripts) {
  ScriptRun sq([](ir::Module &, IRBuilder &b) { b.print(b.math(ir::MathFn::Sqrt, {b.constant(-2)})); });
  EXPECT_FALSE(sq.ok);
  EXPECT_EQ(sq.cap.firstError(), "square root of a negative number (-2)");
  ScriptRun md([](ir::Module &, IRBuilder &b) { b.print(b.binary(Opcode::Mod, b.constant(1), b.constant(0))); });
  EXPECT_EQ(md.cap.firstError(), "modulo by zero");
}

TEST(Evaluator, GlobalUsedBeforeAssignment) {
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    ir::GlobalId x = ir::addGlobal(m, "x", false);
    ir::GlobalId y = ir::addGlobal(m, "y", false);
    b.storeGlobal(x, b.constant(1));
    b.print(b.loadGlobal(x));
    b.print(b.loadGlobal(y));
  });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.cap.out.str(), "1\n");
  EXPECT_EQ(r.cap.firstError(), "variable 'y' is used before it is assigned");
}

// for (x, B, E, S) { print x } the way the lowering emits it.
void forLoop(ir::Module &m, IRBuilder &b, double B, double E, double S) {
  ir::GlobalId x = ir::addGlobal(m, "x", false);
  ir::Reg count = b.forCount(b.constant(B), b.constant(E), b.constant(S));
  ir::LocalId n = b.newLocal("n"), k = b.newLocal("k");
  b.storeLocal(n, count);
  b.storeLocal(k, b.constant(0));
  ir::BlockId head = b.newBlock("head"), body = b.newBlock("body"), exit = b.newBlock("exit");
  b.br(head);
  b.setBlock(head);
  ir::Reg pass = b.loadLocal(k);
  b.condBr(b.binary(Opcode::Lt, pass, b.loadLocal(n)), body, exit);
  b.setBlock(body);
  ir::Reg kk = b.loadLocal(k);
  b.storeGlobal(x, b.binary(Opcode::Add, b.constant(B), b.binary(Opcode::Mul, kk, b.constant(S))));
  b.print(b.loadGlobal(x));
  b.storeLocal(k, b.binary(Opcode::Add, b.loadLocal(k), b.constant(1)));
  b.br(head);
  b.setBlock(exit);
  b.print(b.loadGlobal(x));
}

int lines(const std::string &s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(Evaluator, ForLoopPassCounts) {
  ScriptRun up([](ir::Module &m, IRBuilder &b) { forLoop(m, b, -10, 10, 1); });
  EXPECT_TRUE(up.ok);
  EXPECT_EQ(lines(up.cap.out.str()), 21 + 1);
  EXPECT_NE(up.cap.out.str().find("\n10\n10\n"), std::string::npos);   // last pass, then x after the loop

  ScriptRun down([](ir::Module &m, IRBuilder &b) { forLoop(m, b, 10, -10, -1.5); });
  EXPECT_EQ(lines(down.cap.out.str()), 14 + 1);
  EXPECT_NE(down.cap.out.str().find("\n-9.5\n-9.5\n"), std::string::npos);

  ScriptRun once([](ir::Module &m, IRBuilder &b) { forLoop(m, b, 5, 0, 1); });
  EXPECT_EQ(once.cap.out.str(), "5\n5\n");

  ScriptRun zero([](ir::Module &m, IRBuilder &b) { forLoop(m, b, 0, 1, 0); });
  EXPECT_FALSE(zero.ok);
  EXPECT_EQ(zero.cap.firstError(), "for loop step is 0");
  EXPECT_EQ(zero.cap.out.str(), "");
}

TEST(Evaluator, LoopGuardStopsARunawayLoop) {
  ContextOptions o;
  o.loopLimit = 1000;
  ScriptRun r(
      [](ir::Module &, IRBuilder &b) {
        ir::LocalId passes = b.newLocal("passes");
        b.storeLocal(passes, b.constant(0));
        ir::BlockId body = b.newBlock("body"), exit = b.newBlock("exit");
        b.br(body);
        b.setBlock(body);
        ir::Reg n = b.binary(Opcode::Add, b.loadLocal(passes), b.constant(1));
        b.storeLocal(passes, n);
        b.loopGuard(n);
        b.condBr(b.constant(1), body, exit);   // do { } while (1)
        b.setBlock(exit);
      },
      o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.cap.firstError(), "loop ran past 1000 passes");
}

TEST(Evaluator, ArraysThroughTheABI) {
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    ir::GlobalId v = ir::addGlobal(m, "v", true);
    b.arrayNew(v, b.constant(3));
    b.arrayStore(v, b.constant(1.9), b.constant(7));
    b.print(b.arrayLoad(v, b.constant(1)));
    b.print(b.arrayLoad(v, b.constant(5)));
  });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.cap.out.str(), "7\n");
  EXPECT_EQ(r.cap.firstError(), "index 5 is outside array 'v' of 3 elements");
}

TEST(Evaluator, RandomNumbersFollowTheSeed) {
  auto draws = [](uint64_t seed) {
    ContextOptions o;
    o.seed = seed;
    ScriptRun r([](ir::Module &, IRBuilder &b) {
      b.print(b.op(Opcode::Rnd, {b.constant(1)}));
      b.print(b.op(Opcode::Irnd, {b.constant(10)}));
    }, o);
    return r.cap.out.str();
  };
  EXPECT_EQ(draws(0), "0.8833108082136426\n4\n");   // irnd(10) = floor(0.43152799704850997 * 11)
  EXPECT_EQ(draws(0), draws(0));
  EXPECT_NE(draws(0), draws(5));
}

TEST(Evaluator, ClockComesFromTheContext) {
  ContextOptions o;
  o.clock = 2.5;
  ScriptRun r([](ir::Module &, IRBuilder &b) { b.print(b.clock()); }, o);
  EXPECT_EQ(r.cap.out.str(), "2.5\n");
}

TEST(Evaluator, TemplatesBuildInsideTheReference) {
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    // template Ball(r) sphere { [0, 0, 0], r }
    ir::FuncId t = ir::addFunction(m, "Ball", ir::FunctionKind::Template, {"r"});
    {
      IRBuilder tb(m, t);
      tb.sceneBegin(NodeKind::Sphere, Field::None);
      ir::Reg z = tb.constant(0);
      tb.sceneVec(Field::Center, z, z, z);
      tb.sceneNum(Field::Radius, tb.loadLocal(0));
      tb.sceneEnd();
      tb.ret();
    }
    // object Ball(2) { transform { translate [1, 0, 0] } }
    b.sceneBegin(NodeKind::ObjectRef, Field::None);
    b.callTemplate(t, {b.constant(2)});
    b.sceneBegin(NodeKind::Transform, Field::TransformField);
    b.sceneBegin(NodeKind::Translate, Field::Ops);
    b.sceneVec(Field::Vector, b.constant(1), b.constant(0), b.constant(0));
    b.sceneEnd();
    b.sceneEnd();
    b.sceneEnd();
  });
  ASSERT_TRUE(r.ok) << r.cap.firstError();
  ASSERT_EQ(r.scene.objects.size(), 1u);
  const Object &o = r.scene.objects[0];
  EXPECT_EQ(o.kind, Object::Kind::Sphere);
  EXPECT_EQ(o.scalars[0], 2);
  EXPECT_EQ(o.worldFromObject->point({0, 0, 0}), Vec3(1, 0, 0));
}

TEST(Evaluator, TemplateNestingIsLimited) {
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    ir::FuncId t = ir::addFunction(m, "Loop", ir::FunctionKind::Template, {});
    IRBuilder tb(m, t);
    tb.sceneBegin(NodeKind::ObjectRef, Field::None);
    tb.callTemplate(t, {});
    tb.sceneEnd();
    tb.ret();
    b.sceneBegin(NodeKind::ObjectRef, Field::None);
    b.callTemplate(t, {});
    b.sceneEnd();
  });
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.cap.firstError(), "templates are nested more than 256 deep");
}

TEST(Evaluator, MalformedIRIsReportedNotRun) {
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    ir::Instr bad{Opcode::Add};
    bad.ops = {0, 999};   // a register that does not exist
    bad.result = 0;
    m.functions[m.entry].numRegs = 1;
    m.functions[m.entry].blocks[0].instrs.push_back(bad);
    b.ret();
  });
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.cap.firstError().find("malformed IR"), std::string::npos) << r.cap.firstError();

  ScriptRun noRet([](ir::Module &m, IRBuilder &b) { b.print(b.constant(1)); b.br(7); });
  EXPECT_FALSE(noRet.ok);
  EXPECT_EQ(noRet.cap.out.str(), "");
}

TEST(Evaluator, UserFunctionsAreUncheckedAndNonFiniteGivesZero) {
  ir::Module m;
  // "x / y + c" with one captured value c.
  ir::FuncId f = ir::addFunction(m, "fn", ir::FunctionKind::UserFunction, {"x", "y", "z", "c"});
  {
    IRBuilder b(m, f);
    ir::Reg q = b.binary(Opcode::Div, b.loadLocal(0), b.loadLocal(1));
    b.ret(b.binary(Opcode::Add, q, b.loadLocal(3)));
  }
  double a1[] = {6, 3, 0, 0.5};
  EXPECT_EQ(evalUserFunction(m, f, a1), 2.5);
  double a2[] = {1, 0, 0, 0};   // 1/0 = inf in a user function: counts as 0
  EXPECT_EQ(evalUserFunction(m, f, a2), 0.0);
  double a3[] = {0, 0, 0, 0};   // NaN
  EXPECT_EQ(evalUserFunction(m, f, a3), 0.0);

  // "x > 0 ? sqrt(x) : -1" through branches and a local.
  ir::FuncId g = ir::addFunction(m, "g", ir::FunctionKind::UserFunction, {"x", "y", "z"});
  {
    IRBuilder b(m, g);
    ir::LocalId t = b.newLocal("t");
    ir::BlockId yes = b.newBlock("yes"), no = b.newBlock("no"), join = b.newBlock("join");
    b.condBr(b.binary(Opcode::Gt, b.loadLocal(0), b.constant(0)), yes, no);
    b.setBlock(yes);
    b.storeLocal(t, b.math(ir::MathFn::Sqrt, {b.loadLocal(0)}));
    b.br(join);
    b.setBlock(no);
    b.storeLocal(t, b.constant(-1));
    b.br(join);
    b.setBlock(join);
    b.ret(b.loadLocal(t));
  }
  double p[] = {9, 0, 0}, n[] = {-4, 0, 0};
  EXPECT_EQ(evalUserFunction(m, g, p), 3.0);
  EXPECT_EQ(evalUserFunction(m, g, n), -1.0);
  EXPECT_EQ(evalUserFunction(m, 99, p), 0.0);
}

TEST(Evaluator, ALongLoopRunsQuickly) {
  // 10^6 passes of a few instructions each; the guard is generous.
  ScriptRun r([](ir::Module &m, IRBuilder &b) {
    ir::GlobalId s = ir::addGlobal(m, "s", false);
    b.storeGlobal(s, b.constant(0));
    ir::Reg count = b.forCount(b.constant(1), b.constant(1000000), b.constant(1));
    ir::LocalId n = b.newLocal("n"), k = b.newLocal("k");
    b.storeLocal(n, count);
    b.storeLocal(k, b.constant(0));
    ir::BlockId head = b.newBlock("head"), body = b.newBlock("body"), exit = b.newBlock("exit");
    b.br(head);
    b.setBlock(head);
    b.condBr(b.binary(Opcode::Lt, b.loadLocal(k), b.loadLocal(n)), body, exit);
    b.setBlock(body);
    ir::Reg x = b.binary(Opcode::Add, b.constant(1), b.loadLocal(k));
    b.storeGlobal(s, b.binary(Opcode::Add, b.loadGlobal(s), x));
    b.storeLocal(k, b.binary(Opcode::Add, b.loadLocal(k), b.constant(1)));
    b.br(head);
    b.setBlock(exit);
    b.print(b.loadGlobal(s));
  });
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.cap.out.str(), "500000500000\n");
}

} // namespace
