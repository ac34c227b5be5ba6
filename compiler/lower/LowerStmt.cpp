// Statements and the program walk; the entry point lowerProgram.
#include "compiler/lower/ConstantFolding.h"
#include "compiler/lower/Lower.h"
#include "compiler/lower/Lowerer.h"

#include <cmath>

namespace imagin {

bool lowerProgram(const ast::Program &program, const SourceManager &sources, Diagnostics &diags,
                  const LowerOptions &, ir::Module &module) {
  lower::Lowerer l(sources, diags, module);
  return l.run(program);
}

namespace lower {

// The largest array `declare v[N]` may make when N is known at compile time;
// larger constant sizes are errors, not allocations.
constexpr double kMaxArraySize = 1e8;

std::string describe(const Symbol &s) {
  switch (s.kind) {
  case SymbolKind::Array: return "an array";
  case SymbolKind::Color: return "a color";
  case SymbolKind::Declaration: return "a declared " + std::string(categoryName(s.category));
  case SymbolKind::Template: return "a template of " + std::string(categoryName(s.category));
  }
  return "?";
}

bool Lowerer::run(const ast::Program &program) {
  unsigned errorsBefore = diags_.errorCount();
  m_.locations.clear();
  m_.locations.push_back(ir::Location{});
  ir::FuncId script = ir::addFunction(m_, "script", ir::FunctionKind::Script);
  m_.entry = script;

  // Scalars are global and exist wherever they are assigned: find them all
  // first, so that a use before the first assignment in the text is a run-time
  // question (LoadGlobal) rather than an error.
  collectScalars(program.statements);

  Context cx(m_, script, Where::Script);
  statements(cx, program.statements);
  if (!cx.b.terminated()) cx.b.ret();
  return diags_.errorCount() == errorsBefore;
}

// ---------------------------------------------------------------- scalars

void Lowerer::noteScalar(const std::string &name, SourceRange range) {
  if (name == "pi" || name == "clock" || symbols_.scalar(name)) return;
  ir::GlobalId g = ir::addGlobal(m_, name, false, loc(range));
  symbols_.addScalar(name, ScalarVar{g, range});
}

void Lowerer::collectScalars(const std::vector<ast::StmtPtr> &stmts) {
  using K = ast::Stmt::Kind;
  for (const auto &sp : stmts) {
    const ast::Stmt &st = *sp;
    switch (st.kind) {
    case K::Import: collectScalars(st.imported); break;
    case K::Assign:
      if (!st.index) noteScalar(st.name, st.nameRange);
      break;
    case K::For:
      noteScalar(st.name, st.nameRange);
      collectScalars(st.body);
      break;
    case K::DoWhile: collectScalars(st.body); break;
    case K::If:
      collectScalars(st.body);
      collectScalars(st.elseBody);
      break;
    case K::Declare:
    case K::Scene:
      if (st.node) collectScalarsInNode(*st.node);
      break;
    default: break;   // templates' loop variables are their own locals
    }
  }
}

void Lowerer::collectScalarsInNode(const ast::SceneNode &n) {
  for (const ast::Arg &a : n.args) {
    if (a.node) collectScalarsInNode(*a.node);
    collectScalarsInItems(a.items);
  }
  for (const auto &e : n.elements) collectScalarsInNode(*e);
}

void Lowerer::collectScalarsInItems(const std::vector<ast::ItemElement> &items) {
  for (const ast::ItemElement &el : items) {
    if (el.node) collectScalarsInNode(*el.node);
    if (el.kind == ast::ItemElement::Kind::For) noteScalar(el.var, el.varRange);
    collectScalarsInItems(el.body);
    collectScalarsInItems(el.elseBody);
  }
}

// ---------------------------------------------------------------- names

bool Lowerer::isReserved(const std::string &name, SourceRange range, const char *what) {
  if (name != "pi" && name != "clock") return false;
  diags_.error(range, "'" + name + "' is reserved and cannot be " + what);
  return true;
}

bool Lowerer::checkNewName(const std::string &name, SourceRange range) {
  if (isReserved(name, range, "declared")) return false;
  if (const Symbol *s = symbols_.find(name)) {
    diags_.error(range, "'" + name + "' is already declared (as " + describe(*s) + ")");
    diags_.note(s->range, "previous declaration of '" + name + "' is here");
    return false;
  }
  return true;
}

// ---------------------------------------------------------------- statements

void Lowerer::statements(Context &cx, const std::vector<ast::StmtPtr> &stmts) {
  // No early stop at the error cap: lowering is linear in the program, and
  // Diagnostics itself drops errors past the cap and says so once.
  for (const auto &st : stmts) statement(cx, *st);
}

// Whether a statement has the parts its kind needs (a partial AST after a
// syntax error may lack some; lowering must not crash on it).
static bool complete(const ast::Stmt &st) {
  using K = ast::Stmt::Kind;
  switch (st.kind) {
  case K::PrintValue:
  case K::Assign:
  case K::DeclareArray:
  case K::DoWhile:
  case K::If: return st.value != nullptr;
  case K::For: return st.begin && st.end && st.step;
  default: return true;
  }
}

void Lowerer::statement(Context &cx, const ast::Stmt &st) {
  using K = ast::Stmt::Kind;
  if (!complete(st)) return;
  switch (st.kind) {
  case K::Import: statements(cx, st.imported); break;
  case K::PrintValue: {
    ir::Reg v = expr(cx, *st.value);
    at(cx, st.range);
    cx.b.print(v);
    break;
  }
  case K::PrintString:
    at(cx, st.range);
    cx.b.printStr(st.text);
    break;
  case K::Assign: assign(cx, st); break;
  case K::DeclareArray: declareArray(cx, st); break;
  case K::DeclareColor: declareColor(cx, st); break;
  case K::Declare: declare(cx, st); break;
  case K::Template: declareTemplate(st); break;
  case K::For:
    forLoop(cx, st.name, st.nameRange, st.range, *st.begin, *st.end, *st.step,
            [&] { statements(cx, st.body); });
    break;
  case K::DoWhile: doWhile(cx, st); break;
  case K::If: ifElse(cx, st); break;
  case K::Scene:
    if (st.node) node(cx, *st.node, Field::None);
    break;
  }
}

void Lowerer::assign(Context &cx, const ast::Stmt &st) {
  if (isReserved(st.name, st.nameRange, "assigned")) return;
  if (st.index) {
    const Symbol *arr = findArray(cx, st.name, st.nameRange);
    std::vector<ir::Reg> ops = operands(cx, {st.index.get(), st.value.get()});
    if (!arr) return;
    at(cx, st.range);
    cx.b.arrayStore(arr->global, ops[0], ops[1]);
    return;
  }
  if (const Symbol *s = symbols_.find(st.name)) {
    diags_.error(st.nameRange, "cannot assign to '" + st.name + "': it is " + describe(*s) +
                                   (s->kind == SymbolKind::Array ? " (assign its elements with " +
                                                                       st.name + "[INDEX] = …)"
                                                                 : ""));
    diags_.note(s->range, "'" + st.name + "' is declared here");
    return;
  }
  ir::Reg v = expr(cx, *st.value);
  const ScalarVar *var = symbols_.scalar(st.name);
  if (!var) return;   // only after an error in collectScalars' view of the program
  at(cx, st.nameRange);
  cx.b.storeGlobal(var->global, v);
}

void Lowerer::declareArray(Context &cx, const ast::Stmt &st) {
  if (!checkNewName(st.name, st.nameRange)) return;
  if (const ScalarVar *v = symbols_.scalar(st.name)) {
    diags_.error(st.nameRange, "'" + st.name + "' is a scalar variable and cannot be declared as an array");
    diags_.note(v->firstAssignment, "'" + st.name + "' is assigned here");
    return;
  }
  if (auto size = foldConstant(*st.value)) {
    double n = std::floor(*size);
    if (!(n >= 1) || n > kMaxArraySize) {
      diags_.error(st.value->range, "array size must be between 1 and 100000000 (it is " +
                                        std::string(n < 1 ? "below 1" : "above the limit") + ")");
      return;
    }
  }
  ir::Reg size = expr(cx, *st.value);
  ir::GlobalId g = ir::addGlobal(m_, st.name, true, loc(st.nameRange));
  at(cx, st.range);
  cx.b.arrayNew(g, size);
  Symbol s;
  s.kind = SymbolKind::Array;
  s.name = st.name;
  s.range = st.nameRange;
  s.global = g;
  symbols_.add(std::move(s));
}

void Lowerer::declareColor(Context &cx, const ast::Stmt &st) {
  if (!checkNewName(st.name, st.nameRange)) return;
  // The right side is evaluated before the name exists: `declare C color C` is unknown.
  auto [r, g, b] = color(cx, st.colorArg);
  ir::LocId l = loc(st.nameRange);
  ir::GlobalId base = ir::addGlobal(m_, st.name + ".r", false, l);
  ir::addGlobal(m_, st.name + ".g", false, l);
  ir::addGlobal(m_, st.name + ".b", false, l);
  cx.b.setLoc(l);
  cx.b.storeGlobal(base, r);
  cx.b.storeGlobal(base + 1, g);
  cx.b.storeGlobal(base + 2, b);
  Symbol s;
  s.kind = SymbolKind::Color;
  s.name = st.name;
  s.range = st.nameRange;
  s.global = base;
  symbols_.add(std::move(s));
}

// Categories a `declare NAME CONSTRUCT` or template may build.
static bool declarable(Category c) {
  return c == Category::Object || c == Category::Material || c == Category::Texture ||
         c == Category::Bumps;
}

void Lowerer::declare(Context &cx, const ast::Stmt &st) {
  if (!st.node) return;
  bool ok = checkNewName(st.name, st.nameRange);
  Category cat = nodeSpec(st.node->kind).category;
  if (!declarable(cat)) {
    diags_.error(st.node->keywordRange, "a " + std::string(categoryName(cat)) + " cannot be declared");
    return;
  }
  std::string saved = std::move(declaring_);
  declaring_ = st.name;
  at(cx, st.nameRange);
  cx.b.declBegin(st.name, st.node->kind);
  node(cx, *st.node, Field::None);
  at(cx, st.nameRange);
  cx.b.declEnd();
  declaring_ = std::move(saved);
  if (!ok) return;
  Symbol s;
  s.kind = SymbolKind::Declaration;
  s.name = st.name;
  s.range = st.nameRange;
  s.category = cat;
  s.isCut = referencesCut(*st.node);
  symbols_.add(std::move(s));
}

void Lowerer::declareTemplate(const ast::Stmt &st) {
  if (!st.node) return;
  bool ok = checkNewName(st.name, st.nameRange);
  Category cat = nodeSpec(st.node->kind).category;
  if (!declarable(cat)) {
    diags_.error(st.node->keywordRange, "a template cannot build a " + std::string(categoryName(cat)));
    return;
  }
  for (size_t i = 0; i < st.params.size(); ++i) {
    SourceRange r = i < st.paramRanges.size() ? st.paramRanges[i] : st.nameRange;
    if (isReserved(st.params[i], r, "a template parameter")) ok = false;
    for (size_t j = 0; j < i; ++j)
      if (st.params[j] == st.params[i]) {
        diags_.error(r, "template parameter '" + st.params[i] + "' is named twice");
        ok = false;
      }
  }
  ir::FuncId f = ir::addFunction(m_, st.name, ir::FunctionKind::Template, st.params);
  m_.functions[f].templateCategory = cat;
  m_.functions[f].loc = loc(st.nameRange);
  Context tx(m_, f, Where::Template);
  tx.templateName = st.name;
  tx.templateRange = st.nameRange;
  for (uint32_t i = 0; i < st.params.size(); ++i) tx.locals.emplace_back(st.params[i], i);
  std::string saved = std::move(declaring_);
  declaring_ = st.name;
  node(tx, *st.node, Field::None);
  declaring_ = std::move(saved);
  at(tx, st.nameRange);
  if (!tx.b.terminated()) tx.b.ret();
  if (!ok) return;
  Symbol s;
  s.kind = SymbolKind::Template;
  s.name = st.name;
  s.range = st.nameRange;
  s.category = cat;
  s.paramCount = static_cast<uint32_t>(st.params.size());
  s.function = f;
  s.isCut = referencesCut(*st.node);
  symbols_.add(std::move(s));
}

// for (x, B, E, S): B, E and S are evaluated once; the pass count is fixed
// then (ForCount); pass k sets x = B + k*S, computed, not accumulated, so
// assigning x in the body changes neither the count nor the next value.
void Lowerer::forLoop(Context &cx, const std::string &var, SourceRange varRange, SourceRange range,
                      const ast::Expr &begin, const ast::Expr &end, const ast::Expr &step,
                      const std::function<void()> &body) {
  isReserved(var, varRange, "a loop variable");
  if (auto s = foldConstant(step); s && *s == 0)
    diags_.error(step.range, "the step of a for loop must not be 0");
  std::vector<ir::Reg> bes = operands(cx, {&begin, &end, &step});

  // Where the variable lives: a global in the script, a local in a template.
  std::optional<ir::GlobalId> global;
  std::optional<ir::LocalId> local;
  if (cx.where == Where::Script) {
    if (const Symbol *s = symbols_.find(var)) {
      diags_.error(varRange, "'" + var + "' is " + describe(*s) + " and cannot be a loop variable");
      diags_.note(s->range, "'" + var + "' is declared here");
    } else if (const ScalarVar *v = symbols_.scalar(var)) {
      global = v->global;
    }
  } else {
    local = cx.b.newLocal(var);
  }

  at(cx, range);
  ir::Reg count = cx.b.forCount(bes[0], bes[1], bes[2]);
  ir::LocalId lb = temp(cx, "for.begin"), ls = temp(cx, "for.step"), ln = temp(cx, "for.count"),
              lk = temp(cx, "for.pass");
  cx.b.storeLocal(lb, bes[0]);
  cx.b.storeLocal(ls, bes[2]);
  cx.b.storeLocal(ln, count);
  cx.b.storeLocal(lk, cx.b.constant(0));
  ir::BlockId head = cx.b.newBlock("for.head"), bodyBlock = cx.b.newBlock("for.body"),
              exit = cx.b.newBlock("for.exit");
  cx.b.br(head);

  cx.b.setBlock(head);
  // (Operands are emitted in separate statements: C++ leaves argument order open.)
  ir::Reg pass = cx.b.loadLocal(lk);
  ir::Reg more = cx.b.binary(ir::Opcode::Lt, pass, cx.b.loadLocal(ln));
  cx.b.condBr(more, bodyBlock, exit);

  cx.b.setBlock(bodyBlock);
  ir::Reg b0 = cx.b.loadLocal(lb);
  ir::Reg k = cx.b.loadLocal(lk);
  ir::Reg x = cx.b.binary(ir::Opcode::Add, b0, cx.b.binary(ir::Opcode::Mul, k, cx.b.loadLocal(ls)));
  at(cx, varRange);
  if (global) cx.b.storeGlobal(*global, x);
  if (local) cx.b.storeLocal(*local, x);
  if (local) cx.locals.emplace_back(var, *local);
  body();
  if (local) cx.locals.pop_back();
  at(cx, range);
  ir::Reg last = cx.b.loadLocal(lk);
  ir::Reg next = cx.b.binary(ir::Opcode::Add, last, cx.b.constant(1));
  cx.b.storeLocal(lk, next);
  cx.b.br(head);

  cx.b.setBlock(exit);
}

// do { body } while (c): at least one pass; LoopGuard counts the passes so a
// runaway loop stops with an error naming its line.
void Lowerer::doWhile(Context &cx, const ast::Stmt &st) {
  at(cx, st.range);
  ir::LocalId passes = temp(cx, "do.passes");
  cx.b.storeLocal(passes, cx.b.constant(0));
  ir::BlockId bodyBlock = cx.b.newBlock("do.body"), exit = cx.b.newBlock("do.exit");
  cx.b.br(bodyBlock);

  cx.b.setBlock(bodyBlock);
  ir::Reg before = cx.b.loadLocal(passes);
  ir::Reg n = cx.b.binary(ir::Opcode::Add, before, cx.b.constant(1));
  cx.b.storeLocal(passes, n);
  cx.b.loopGuard(n);
  statements(cx, st.body);
  ir::Reg c = expr(cx, *st.value);
  at(cx, st.value->range);
  cx.b.condBr(c, bodyBlock, exit);

  cx.b.setBlock(exit);
}

void Lowerer::ifElse(Context &cx, const ast::Stmt &st) {
  ir::Reg c = expr(cx, *st.value);
  at(cx, st.value->range);
  ir::BlockId thenBlock = cx.b.newBlock("if.then");
  ir::BlockId elseBlock = st.elseBody.empty() ? 0 : cx.b.newBlock("if.else");
  ir::BlockId join = cx.b.newBlock("if.end");
  cx.b.condBr(c, thenBlock, st.elseBody.empty() ? join : elseBlock);

  cx.b.setBlock(thenBlock);
  statements(cx, st.body);
  at(cx, st.range);
  cx.b.br(join);
  if (!st.elseBody.empty()) {
    cx.b.setBlock(elseBlock);
    statements(cx, st.elseBody);
    at(cx, st.range);
    cx.b.br(join);
  }
  cx.b.setBlock(join);
}

// ---------------------------------------------------------------- helpers

ir::LocId Lowerer::loc(SourceRange r) {
  if (!r.begin.valid() || r.begin.file >= sources_.fileCount()) return 0;
  auto [it, inserted] = fileIndex_.try_emplace(r.begin.file, static_cast<uint32_t>(m_.files.size()));
  if (inserted) m_.files.push_back(sources_.file(r.begin.file).path);
  uint32_t length = 1;
  if (r.end.file == r.begin.file && r.end.offset > r.begin.offset) {
    if (r.end.line == r.begin.line) {
      length = r.end.offset - r.begin.offset;
    } else {
      // A range over several lines: underline to the end of its first line.
      auto text = sources_.lineText(r.begin.file, r.begin.line);
      if (text.size() + 1 > r.begin.column) length = static_cast<uint32_t>(text.size() + 1 - r.begin.column);
    }
  }
  if (length == 0) length = 1;
  const LocKey key{it->second, r.begin.line, r.begin.column, length};
  auto found = locIndex_.find(key);
  if (found != locIndex_.end()) return found->second;
  ir::LocId id = m_.addLocation(ir::Location{it->second, r.begin.line, r.begin.column, length});
  locIndex_.emplace(key, id);
  return id;
}

ir::LocalId Lowerer::temp(Context &cx, const char *what) {
  return cx.b.newLocal(std::string("$") + what + "." + std::to_string(temps_++));
}

} // namespace lower
} // namespace imagin
