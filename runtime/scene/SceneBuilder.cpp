// The builder's first stage: records the event stream as construct trees
// (SceneTree.h), keeps declarations, and hands each finished top-level
// construct to the converter (SceneConvert.h).
//
// The event protocol, as the lowering emits it (ir/IR.h "Scene construction"):
//   begin(kind, field) … end()   a construct; `field` is the argument of the
//                                enclosing construct it fills (None at the
//                                top level and for a declaration's body)
//   num/vec/color/enumValue/str/fn(field, …)
//                                an argument of the innermost open construct
//   declBegin(name, kind) … declEnd()
//                                a declaration: the construct opened inside
//                                (one begin … end) is stored under `name`;
//                                values sent with no construct open inside the
//                                declaration go to an implicit construct of
//                                `kind`, so either style of lowering works
//   use(name)                    the innermost open Reference construct
//                                (ObjectRef, MaterialRef, TextureRef,
//                                BumpsRef) stands for declaration `name`
//   CallTemplate                 runs a template whose construct arrives as
//                                a nested begin … end inside the open
//                                Reference construct
// Texture and bumps composite elements carry their `add|sub|mul|only` and
// `side|caps` prefixes as Operator and Apply enum values of their own; a
// texture or bumps modifier of an object carries a `side|caps` prefix the
// same way.
#include "runtime/scene/SceneBuilder.h"

#include "runtime/abi/ScriptErrors.h"
#include "runtime/scene/SceneConvert.h"
#include "runtime/scene/SceneTree.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>
#include <unordered_map>
#include <vector>

namespace imagin {

using scenetree::Decl;
using scenetree::Node;
using scenetree::Value;

namespace {
// The features of a scene made of both: every one is a plain "some item uses it".
void includeFeatures(Scene::Features &into, const Scene::Features &more) {
  static_assert(sizeof(Scene::Features) == 10, "a new feature: include it here too");
  into.fog |= more.fog;
  into.groundFog |= more.groundFog;
  into.transparency |= more.transparency;
  into.reflection |= more.reflection;
  into.textures |= more.textures;
  into.bumps |= more.bumps;
  into.softShadows |= more.softShadows;
  into.depthOfField |= more.depthOfField;
  into.csg |= more.csg;
  into.curved |= more.curved;
}

std::string withArticle(std::string_view noun) {
  bool vowel = !noun.empty() && std::string_view("aeiou").find(noun[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + std::string(noun);
}
} // namespace

struct SceneBuilder::Impl {
  ErrorSink given;                 // the caller's sink
  ErrorSink sink;                  // the same, counting errors
  std::vector<std::string> searchPath;
  SceneConverter converter{sink, searchPath};
  Scene scene;
  unsigned errors = 0;

  std::vector<std::shared_ptr<Node>> open;     // the open constructs, innermost last
  struct DeclFrame {
    std::string name;
    NodeKind kind;
    uint32_t loc;
    size_t base;                   // open.size() when the declaration began
    std::shared_ptr<Node> root;
    bool implicitRoot = false;
  };
  std::vector<DeclFrame> decls;
  std::unordered_map<std::string, std::shared_ptr<const Decl>> declared;
  uint64_t events = 0;

  // Animations (recordStatic / replayStatic): the recording, whether this
  // frame records into it, the sites by location, and the site of the
  // top-level construct being built (-1: none, or not a site).
  StaticConstructs *statics = nullptr;
  bool recording = false;
  std::unordered_map<uint32_t, uint32_t> siteOfLoc;
  int64_t openSite = -1;

  explicit Impl(ErrorSink s) : given(std::move(s)) {
    sink.warning = given.warning;
    sink.error = [this](uint32_t loc, std::string_view message) {
      ++errors;
      if (given.error) given.error(loc, message);
    };
  }

  void error(uint32_t loc, std::string_view message) { sink.error(loc, message); }

  // Every scene event runs under this guard: an allocation that fails (a
  // scene too large for the machine) is reported at the event's location
  // and stops the builder, instead of unwinding through generated code.
  uint32_t lastLoc = 0;   // of the last construct opened: end() has none of its own
  template <class F> void guarded(uint32_t loc, F &&f) {
    try {
      f();
    } catch (const std::bad_alloc &) {
      error(loc, scriptErrorMessage(IMG_ERR_OUT_OF_MEMORY, 0, ""));
      errors = std::max(errors, kMaxErrors);
    }
  }
  void internal(uint32_t loc, std::string_view what) {
    error(loc, scriptErrorMessage(IMG_ERR_INTERNAL, 0, what));
  }
  size_t base() const { return decls.empty() ? 0 : decls.back().base; }

  // The construct values go to; null after reporting that none is open.
  Node *target(uint32_t loc) {
    if (open.size() > base()) return open.back().get();
    if (!decls.empty() && !decls.back().root) {
      DeclFrame &d = decls.back();
      auto n = std::make_shared<Node>();
      n->kind = d.kind;
      n->loc = d.loc;
      d.root = n;
      d.implicitRoot = true;
      open.push_back(n);
      return n.get();
    }
    internal(loc, "a scene value outside any construct");
    return nullptr;
  }

  bool finite(const double *v, int count, Field field, uint32_t loc) {
    for (int i = 0; i < count; ++i)
      if (!std::isfinite(v[i])) {
        error(loc, "the value of '" + std::string(fieldName(field)) + "' is not a finite number (" +
                       formatNumber(v[i]) + ")");
        return false;
      }
    return true;
  }

  bool atTopLevel() const { return open.empty() && decls.empty(); }

  // A top-level construct opens: is it a site's occurrence to record?
  void topLevelOpens(uint32_t loc) {
    openSite = -1;
    if (!statics || !recording) return;
    auto it = siteOfLoc.find(loc);
    if (it != siteOfLoc.end()) openSite = it->second;
  }

  // A top-level construct was converted, adding scene.objects[before, …):
  // record them (a site's occurrence) or note where they stand.
  void topLevelConverted(const std::shared_ptr<const Node> &n, size_t before) {
    if (!statics) return;
    const size_t after = scene.objects.size();
    if (recording && openSite >= 0) {
      StaticConstructs::Occurrence occ;
      if (nodeSpec(n->kind).category == Category::Object) {
        occ.kind = StaticConstructs::Occurrence::Kind::Objects;
        occ.firstObject = static_cast<uint32_t>(statics->fixed.objects.size());
        occ.objectCount = static_cast<uint32_t>(after - before);
        for (size_t i = before; i < after; ++i) {
          statics->order.push_back({true, static_cast<uint32_t>(statics->fixed.objects.size())});
          statics->fixed.objects.push_back(std::move(scene.objects[i]));
        }
        scene.objects.resize(before);
      } else {
        occ.kind = StaticConstructs::Occurrence::Kind::Item;
        occ.item = n;
      }
      statics->occurrences[static_cast<size_t>(openSite)].push_back(std::move(occ));
    } else {
      for (size_t i = before; i < after; ++i) statics->order.push_back({false, static_cast<uint32_t>(i)});
    }
    openSite = -1;
  }

  void attach(StaticConstructs *s, bool record) {
    statics = s;
    recording = record;
    siteOfLoc.clear();
    openSite = -1;
    if (!s) return;
    for (size_t i = 0; i < s->siteLocs.size(); ++i) siteOfLoc.emplace(s->siteLocs[i], static_cast<uint32_t>(i));
    if (record) {
      s->occurrences.assign(s->siteLocs.size(), {});
      s->fixed = Scene{};
    }
    s->order.clear();
    s->replayed.assign(s->siteLocs.size(), 0);
    s->events = 0;
    s->replays = 0;
  }

  void add(Value v, int count) {
    if (static_cast<unsigned>(v.field) >= kNumFields) return internal(v.loc, "unknown scene field");
    if (count && !finite(v.v, count, v.field, v.loc)) return;
    if (Node *n = target(v.loc)) n->values.push_back(std::move(v));
  }
};

SceneBuilder::SceneBuilder(ErrorSink sink) : impl_(std::make_unique<Impl>(std::move(sink))) {}
SceneBuilder::~SceneBuilder() = default;

void SceneBuilder::setSearchPath(std::vector<std::string> dirs) { impl_->searchPath = std::move(dirs); }
void SceneBuilder::setObjectLimit(size_t limit) { impl_->converter.setObjectLimit(limit); }

void SceneBuilder::begin(NodeKind kind, Field field, uint32_t locId) {
  impl_->guarded(locId, [&] {
    impl_->lastLoc = locId;
    Impl &m = *impl_;
    ++m.events;
    if (static_cast<unsigned>(kind) >= kNumNodeKinds || static_cast<unsigned>(field) >= kNumFields)
      return m.internal(locId, "unknown scene construct");
    if (m.atTopLevel()) m.topLevelOpens(locId);
    auto n = std::make_shared<Node>();
    n->kind = kind;
    n->field = field;
    n->loc = locId;
    // Most constructs take at most four values (a sphere two, a material
    // four or five, a solid texture one): room for them at once, not grown
    // from one to two to four (7% of evaluating a loop of 10^6 spheres).
    n->values.reserve(4);
    if (m.open.size() > m.base()) {
      m.open.back()->children.push_back(n);
    } else if (!m.decls.empty()) {
      if (m.decls.back().root) return m.internal(locId, "a declaration holding two constructs");
      m.decls.back().root = n;
    }
    m.open.push_back(std::move(n));
  });
}

void SceneBuilder::end() {
  impl_->guarded(impl_->lastLoc, [&] {
    Impl &m = *impl_;
    ++m.events;
    if (m.open.size() <= m.base()) return m.internal(0, "a scene construct closed twice");
    std::shared_ptr<Node> n = std::move(m.open.back());
    m.open.pop_back();
    // A finished top-level construct becomes part of the scene now, so errors
    // come in source order and the script stops at the first one.
    if (m.open.empty() && m.decls.empty()) {
      size_t before = m.scene.objects.size();
      m.converter.addItem(*n, m.scene);
      m.topLevelConverted(n, before);
    }
  });
}

void SceneBuilder::num(Field field, double v, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Value x;
    x.field = field;
    x.type = Value::Type::Num;
    x.v[0] = v;
    x.loc = locId;
    ++impl_->events;
    impl_->add(std::move(x), 1);
  });
}

void SceneBuilder::vec(Field field, double a, double b, double c, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Value x;
    x.field = field;
    x.type = Value::Type::Vec;
    x.v[0] = a, x.v[1] = b, x.v[2] = c;
    x.loc = locId;
    ++impl_->events;
    impl_->add(std::move(x), 3);
  });
}

void SceneBuilder::color(Field field, double r, double g, double b, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Value x;
    x.field = field;
    x.type = Value::Type::Color;
    x.v[0] = r, x.v[1] = g, x.v[2] = b;
    x.loc = locId;
    ++impl_->events;
    impl_->add(std::move(x), 3);
  });
}

void SceneBuilder::enumValue(Field field, uint32_t value, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Value x;
    x.field = field;
    x.type = Value::Type::Enum;
    x.e = value;
    x.loc = locId;
    ++impl_->events;
    impl_->add(std::move(x), 0);
  });
}

void SceneBuilder::str(Field field, std::string_view s, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Value x;
    x.field = field;
    x.type = Value::Type::Str;
    x.extra = std::make_unique<Value::Extra>();
    x.extra->s = std::string(s);
    x.loc = locId;
    ++impl_->events;
    impl_->add(std::move(x), 0);
  });
}

void SceneBuilder::fn(Field field, uint32_t funcId, const double *captures, uint32_t count,
                      uint32_t locId) {
  impl_->guarded(locId, [&] {
    ++impl_->events;
    Value x;
    x.field = field;
    x.type = Value::Type::Fn;
    x.e = funcId;
    x.extra = std::make_unique<Value::Extra>();
    if (captures && count) x.extra->captures.assign(captures, captures + count);
    x.loc = locId;
    if (!impl_->finite(x.extra->captures.data(), static_cast<int>(x.extra->captures.size()), field, locId)) return;
    impl_->add(std::move(x), 0);
  });
}

void SceneBuilder::declBegin(std::string_view name, NodeKind kind, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Impl &m = *impl_;
    ++m.events;
    if (static_cast<unsigned>(kind) >= kNumNodeKinds) return m.internal(locId, "unknown declaration kind");
    if (m.atTopLevel()) m.topLevelOpens(locId);
    m.decls.push_back({std::string(name), kind, locId, m.open.size(), nullptr, false});
  });
}

void SceneBuilder::declEnd() {
  impl_->guarded(impl_->lastLoc, [&] {
    Impl &m = *impl_;
    ++m.events;
    if (m.decls.empty()) return m.internal(0, "a declaration closed twice");
    Impl::DeclFrame d = std::move(m.decls.back());
    m.decls.pop_back();
    if (d.implicitRoot && m.open.size() > d.base) m.open.pop_back();
    if (m.open.size() != d.base) {
      m.open.resize(d.base);
      return m.internal(d.loc, "a declaration with unclosed constructs");
    }
    if (!d.root) return m.internal(d.loc, "a declaration without a construct");
    auto decl = std::make_shared<Decl>();
    decl->name = d.name;
    decl->category = nodeSpec(d.root->kind).category;
    decl->node = d.root;
    decl->loc = d.loc;
    // A later declaration of the same name (a declaration in a loop) replaces
    // it for what follows; uses already made keep the one they saw.
    if (m.statics && m.recording && m.openSite >= 0 && m.atTopLevel()) {
      StaticConstructs::Occurrence occ;
      occ.kind = StaticConstructs::Occurrence::Kind::Declaration;
      occ.declaration = decl;
      m.statics->occurrences[static_cast<size_t>(m.openSite)].push_back(std::move(occ));
      m.openSite = -1;
    }
    m.declared[d.name] = std::move(decl);
  });
}

void SceneBuilder::use(std::string_view name, uint32_t locId) {
  impl_->guarded(locId, [&] {
    Impl &m = *impl_;
    ++m.events;
    if (m.open.size() <= m.base()) return m.internal(locId, "a use outside any construct");
    Node &n = *m.open.back();
    const NodeSpec &spec = nodeSpec(n.kind);
    if (spec.syntax != Syntax::Reference) return m.internal(locId, "a use outside a reference construct");
    std::string key(name);
    auto it = m.declared.find(key);
    if (it == m.declared.end()) {
      n.unresolved = true;
      return m.error(locId, "unknown " + std::string(categoryName(spec.category)) + " '" + key + "'");
    }
    if (it->second->category != spec.category) {
      n.unresolved = true;
      return m.error(locId, "'" + key + "' is " + withArticle(categoryName(it->second->category)) +
                                ", not " + withArticle(categoryName(spec.category)));
    }
    n.ref = it->second;
  });
}

Scene SceneBuilder::finish() {
  Impl &m = *impl_;
  m.open.clear();
  m.decls.clear();
  Scene s = std::move(m.scene);
  m.scene = Scene{};
  computeFeatures(s);
  if (m.statics) {
    if (m.recording) computeFeatures(m.statics->fixed);
    includeFeatures(s.features, m.statics->fixed.features);
    m.statics->events = m.events;
  }
  return s;
}

void SceneBuilder::recordStatic(StaticConstructs *into) { impl_->attach(into, true); }
void SceneBuilder::replayStatic(StaticConstructs *from) { impl_->attach(from, false); }
uint64_t SceneBuilder::eventCount() const { return impl_->events; }

bool SceneBuilder::replay(uint32_t site) {
  Impl &m = *impl_;
  StaticConstructs *st = m.statics;
  uint32_t loc = st && site < st->siteLocs.size() ? st->siteLocs[site] : 0;
  if (!st || m.recording) {
    m.internal(loc, "a replay of a static construct outside a later frame of an animation");
    return false;
  }
  if (!m.atTopLevel()) {
    m.internal(loc, "a replay of a static construct inside another construct");
    return false;
  }
  if (site >= st->occurrences.size() || st->replayed[site] >= st->occurrences[site].size()) {
    m.internal(loc, "the per-frame script replays static construct " + std::to_string(site) +
                        " more often than the first frame built it");
    return false;
  }
  const StaticConstructs::Occurrence &occ = st->occurrences[site][st->replayed[site]++];
  ++st->replays;
  switch (occ.kind) {
  case StaticConstructs::Occurrence::Kind::Objects:
    for (uint32_t k = 0; k < occ.objectCount; ++k) st->order.push_back({true, occ.firstObject + k});
    break;
  case StaticConstructs::Occurrence::Kind::Item: {
    size_t before = m.scene.objects.size();
    m.converter.addItem(*occ.item, m.scene);
    m.topLevelConverted(occ.item, before);
    break;
  }
  case StaticConstructs::Occurrence::Kind::Declaration:
    m.declared[occ.declaration->name] = occ.declaration;
    break;
  }
  return true;
}

bool StaticConstructs::allReplayed() const {
  if (replayed.size() != occurrences.size()) return false;
  for (size_t s = 0; s < occurrences.size(); ++s)
    if (replayed[s] != occurrences[s].size()) return false;
  return true;
}

bool SceneBuilder::failed() const { return impl_->errors > 0; }
unsigned SceneBuilder::errorCount() const { return impl_->errors; }
bool SceneBuilder::stopped() const { return impl_->errors >= kMaxErrors; }

} // namespace imagin
