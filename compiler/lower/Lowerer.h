// The lowering's working state, shared by its parts:
//   LowerStmt.cpp   statements, the program walk, the entry point
//   LowerExpr.cpp   expressions (short-circuit logic, ternaries, spills)
//   LowerScene.cpp  scene constructs, references, templates, user functions
//   SceneChecks.cpp constant bounds and the `cut` operand rule
#pragma once

#include "compiler/frontend/AST.h"
#include "compiler/frontend/Diagnostics.h"
#include "compiler/lower/Symbols.h"
#include "ir/IRBuilder.h"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace imagin::lower {

// Where code is being emitted, which decides what names mean.
enum class Where : uint8_t {
  Script,     // the scene program: scalars are globals
  Template,   // a template body: only its parameters and its own loop variables
  Function,   // a `function "…"` string: x, y, z and captured template values
};

// A value a user function receives from the code around it.
struct Capture {
  std::string name;              // "clock" or a template local's name
  ir::LocalId outerLocal = 0;    // in the enclosing template (unless clock)
  bool isClock = false;
};

struct Context {
  ir::IRBuilder b;
  Where where;
  // Template (or Function inside one): the template's name and declaration.
  std::string templateName;
  SourceRange templateRange;
  // Named locals in scope (template parameters, items loop variables), innermost last.
  std::vector<std::pair<std::string, ir::LocalId>> locals;
  // Function: the context the string sits in, and what it captures (parameters 3…).
  const Context *outer = nullptr;
  std::vector<Capture> captures;

  Context(ir::Module &m, ir::FuncId f, Where w) : b(m, f), where(w) {}

  std::optional<ir::LocalId> local(std::string_view name) const {
    for (auto it = locals.rbegin(); it != locals.rend(); ++it)
      if (it->first == name) return it->second;
    return std::nullopt;
  }
};

class Lowerer {
public:
  Lowerer(const SourceManager &sources, Diagnostics &diags, ir::Module &module)
      : sources_(sources), diags_(diags), m_(module) {}

  bool run(const ast::Program &program);

private:
  // LowerStmt.cpp
  void collectScalars(const std::vector<ast::StmtPtr> &stmts);
  void collectScalarsInNode(const ast::SceneNode &node);
  void collectScalarsInItems(const std::vector<ast::ItemElement> &items);
  void noteScalar(const std::string &name, SourceRange range);
  void statements(Context &cx, const std::vector<ast::StmtPtr> &stmts);
  void statement(Context &cx, const ast::Stmt &st);
  void assign(Context &cx, const ast::Stmt &st);
  void declareArray(Context &cx, const ast::Stmt &st);
  void declareColor(Context &cx, const ast::Stmt &st);
  void declare(Context &cx, const ast::Stmt &st);
  void declareTemplate(const ast::Stmt &st);
  void doWhile(Context &cx, const ast::Stmt &st);
  void ifElse(Context &cx, const ast::Stmt &st);
  // A for loop, statement or items element: `body` emits one pass.
  void forLoop(Context &cx, const std::string &var, SourceRange varRange, SourceRange range,
               const ast::Expr &begin, const ast::Expr &end, const ast::Expr &step,
               const std::function<void()> &body);
  // Checks a name about to be declared; false (after an error) when it cannot be.
  bool checkNewName(const std::string &name, SourceRange range);
  bool isReserved(const std::string &name, SourceRange range, const char *what);

  // LowerExpr.cpp
  ir::Reg expr(Context &cx, const ast::Expr &e);
  // Several operands used by one instruction: keeps them in one block,
  // spilling earlier ones to locals when a later one branches.
  std::vector<ir::Reg> operands(Context &cx, const std::vector<const ast::Expr *> &es);
  ir::Reg variable(Context &cx, const ast::Expr &e);
  ir::Reg index(Context &cx, const ast::Expr &e);
  ir::Reg logical(Context &cx, const ast::Expr &e);
  ir::Reg ternary(Context &cx, const ast::Expr &e);
  ir::Reg call(Context &cx, const ast::Expr &e);
  // Reports a global scalar or array used where globals are not visible.
  void globalNotVisible(const Context &cx, const std::string &name, SourceRange range, bool isArray,
                        SourceRange declared);
  const Symbol *findArray(Context &cx, const std::string &name, SourceRange range);

  // LowerScene.cpp
  void node(Context &cx, const ast::SceneNode &n, Field field);
  void reference(Context &cx, const ast::SceneNode &n, Field field);
  void arg(Context &cx, const ast::SceneNode &owner, const ast::Arg &a);
  void items(Context &cx, const std::vector<ast::ItemElement> &elems, Field field);
  std::tuple<ir::Reg, ir::Reg, ir::Reg> color(Context &cx, const ast::Arg &a);
  const Symbol *findColor(const std::string &name, SourceRange range);
  void userFunction(Context &cx, const ast::Arg &a);
  void collectCaptures(const Context &cx, const ast::Expr &e, std::vector<Capture> &out);
  bool referencesCut(const ast::SceneNode &n) const;

  // SceneChecks.cpp
  void checkBounds(const ast::SceneNode &n);
  void checkCutOperands(const ast::SceneNode &n);

  // Locations
  ir::LocId loc(SourceRange r);
  void at(Context &cx, SourceRange r) { cx.b.setLoc(loc(r)); }
  ir::LocalId temp(Context &cx, const char *what);

  const SourceManager &sources_;
  Diagnostics &diags_;
  ir::Module &m_;
  SymbolTable symbols_;
  std::map<FileId, uint32_t> fileIndex_;
  // The location already added for (file, line, column, length): hashed, as
  // every node lowered asks (an ordered map of tuples was a tenth of lowering
  // a file of 650 declarations).
  struct LocKey {
    uint32_t file, line, column, length;
    bool operator==(const LocKey &) const = default;
  };
  struct LocKeyHash {
    size_t operator()(const LocKey &k) const {
      // splitmix64's finaliser over the four fields.
      uint64_t h = ((uint64_t(k.file) << 32) | k.line) * 0x9e3779b97f4a7c15ull ^ ((uint64_t(k.column) << 32) | k.length);
      h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
      h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
      return size_t(h ^ (h >> 31));
    }
  };
  std::unordered_map<LocKey, ir::LocId, LocKeyHash> locIndex_;
  // What is being declared right now (its name is not visible in its own body).
  std::string declaring_;
  unsigned userFunctions_ = 0;
  unsigned temps_ = 0;
};

} // namespace imagin::lower
