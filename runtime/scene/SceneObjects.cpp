// Objects from construct trees: geometry with its checks, modifiers,
// instances of declared objects and templates, composites and CSG, and the
// final pass that composes transforms and hands modifiers down to children
// (the rules are listed in SceneConvert.h).
#include "runtime/abi/ScriptErrors.h"
#include "runtime/scene/SceneConvert.h"

#include <algorithm>

#include <cmath>
#include <string>

namespace imagin {

using namespace scenetree;

namespace {

std::string keywordOf(NodeKind k) { return std::string(nodeSpec(k).keyword); }

bool collinear(Vec3 a, Vec3 b, Vec3 c) {
  Vec3 u = b - a, v = c - a;
  double lu = length(u), lv = length(v);
  return lu == 0 || lv == 0 || length(cross(u, v)) <= 1e-12 * lu * lv;
}

// Four points whose three edges from the first span no volume.
bool flat(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  Vec3 u = b - a, v = c - a, w = d - a;
  double scale = length(u) * length(v) * length(w);
  return scale == 0 || std::fabs(dot(cross(u, v), w)) <= 1e-12 * scale;
}

// Text strings keep `\ddd` escapes as written; the text object decodes them
// here: a backslash and three decimal digits of a value up to 255 stand for
// that character, anything else is kept as it is.
std::string decodeText(std::string_view s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    auto digit = [&](size_t j) { return j < s.size() && s[j] >= '0' && s[j] <= '9'; };
    if (s[i] == '\\' && digit(i + 1) && digit(i + 2) && digit(i + 3)) {
      int code = (s[i + 1] - '0') * 100 + (s[i + 2] - '0') * 10 + (s[i + 3] - '0');
      if (code <= 255) {
        out.push_back(static_cast<char>(code));
        i += 3;
        continue;
      }
    }
    out.push_back(s[i]);
  }
  return out;
}

Object::Kind objectKind(NodeKind k) {
  switch (k) {
  case NodeKind::Plane: return Object::Kind::Plane;
  case NodeKind::Triangle: return Object::Kind::Triangle;
  case NodeKind::Parallelogram: return Object::Kind::Parallelogram;
  case NodeKind::Sphere: return Object::Kind::Sphere;
  case NodeKind::Cylinder: return Object::Kind::Cylinder;
  case NodeKind::Cone: return Object::Kind::Cone;
  case NodeKind::Prism: return Object::Kind::Prism;
  case NodeKind::Sor: return Object::Kind::Sor;
  case NodeKind::Torus: return Object::Kind::Torus;
  case NodeKind::Parallelepiped: return Object::Kind::Parallelepiped;
  case NodeKind::Box: return Object::Kind::Box;
  case NodeKind::Pyramid3: return Object::Kind::Pyramid3;
  case NodeKind::Pyramid4: return Object::Kind::Pyramid4;
  case NodeKind::TriangularPrism: return Object::Kind::TriangularPrism;
  case NodeKind::Text: return Object::Kind::Text;
  case NodeKind::Composite: return Object::Kind::Composite;
  case NodeKind::Merge: return Object::Kind::Merge;
  case NodeKind::Intersection: return Object::Kind::Intersection;
  case NodeKind::Difference: return Object::Kind::Difference;
  case NodeKind::Extraction: return Object::Kind::Extraction;
  default: return Object::Kind::Cut;
  }
}

const char *surfaceName(Object::Kind k) {
  switch (k) {
  case Object::Kind::Plane: return "a plane";
  case Object::Kind::Triangle: return "a triangle";
  case Object::Kind::Parallelogram: return "a parallelogram";
  case Object::Kind::Cut: return "the result of 'cut'";
  default: return nullptr;
  }
}

} // namespace

// ---------------------------------------------------------------- objects

std::optional<SceneConverter::Built> SceneConverter::object(const Node &n) {
  if (objectsReported_) return std::nullopt;
  if (++objectCount_ > objectLimit_) {
    error(n.loc, "the scene has more than " + std::to_string(objectLimit_) + " objects");
    objectsReported_ = true;
    return std::nullopt;
  }
  if (nodeSpec(n.kind).syntax == Syntax::Reference) return instance(n);
  std::optional<Built> b = geometry(n);
  if (b) modifiers(n, *b, false);
  return b;
}

std::optional<SceneConverter::Built> SceneConverter::instance(const Node &n) {
  const Node *base = referenced(n, Category::Object);
  if (!base || !enter(n.loc)) return std::nullopt;
  std::optional<Built> b = object(*base);
  leave();
  if (!b) return std::nullopt;
  modifiers(n, *b, true);
  Object &o = b->obj;
  bool prismLike = o.kind == Object::Kind::Prism || o.kind == Object::Kind::Text;
  if (has(n, Field::ConicFactor)) {
    if (prismLike) {
      o.sweep.edit().conicFactor = numOr(n, Field::ConicFactor, 1);
      if (o.sweep->conicFactor < 0 || o.sweep->conicFactor > 1)
        error(locOf(n, Field::ConicFactor),
              "the conic factor must lie in [0, 1], not " + formatNumber(o.sweep->conicFactor));
    } else {
      warning(locOf(n, Field::ConicFactor), "conic_factor has no effect on a " + keywordOf(base->kind));
    }
  }
  for (Field f : {Field::Spacing, Field::HAlignment, Field::VAlignment}) {
    if (!has(n, f)) continue;
    if (o.kind != Object::Kind::Text) {
      warning(locOf(n, f), std::string(fieldName(f)) + " has no effect on a " + keywordOf(base->kind));
      continue;
    }
    if (f == Field::Spacing) o.sweep.edit().spacing = numOr(n, f, 0);
    else if (f == Field::HAlignment) o.sweep.edit().hAlignment = static_cast<uint8_t>(enumOr(n, f, 0));
    else o.sweep.edit().vAlignment = static_cast<uint8_t>(enumOr(n, f, 0));
  }
  return b;
}

void SceneConverter::modifiers(const Node &n, Built &b, bool isInstance) {
  Object &o = b.obj;
  // Own transforms in the order written; an instance's come after the
  // declared object's own.
  // (Skipped for an identity without transforms of its own, most of a loop's
  // objects: the identity composed with the identity is the identity bit for
  // bit, and composing and storing it were about 5% of evaluating
  // bench/scenes/spheres_1e5.img.)
  const bool ownTransforms = std::any_of(n.children.begin(), n.children.end(),
                                         [](const auto &c) { return c->field == Field::TransformField; });
  if (ownTransforms || o.worldFromObject.shared())
    o.worldFromObject = transforms_(o.worldFromObject->then(transformsOf(n)));
  const Node *mat = nullptr;
  for (const Node *c : n.childrenOf(Field::MaterialField)) mat = c;   // the last one wins
  if (mat) {
    o.material = materials_(material(*mat));
    o.hasMaterial = true;
  }
  std::vector<const Node *> tex = n.childrenOf(Field::TextureField);
  if (!tex.empty()) {
    TextureLayers layers;
    for (const Node *c : tex) textureLayers(*c, layers);
    o.textures = std::move(layers);
    b.flags.hasTextures = true;
  }
  std::vector<const Node *> bumps = n.childrenOf(Field::BumpsField);
  if (!bumps.empty()) {
    std::vector<BumpsLayer> layers;
    for (const Node *c : bumps) bumpsLayers(*c, layers);
    o.bumps = std::move(layers);
    b.flags.hasBumps = true;
  }
  if (has(n, Field::LocalBase)) {
    o.localBase = enumOr(n, Field::LocalBase, 0) == 1 ? LocalBase::Caps : LocalBase::Side;
    b.flags.hasLocalBase = true;
  }
  if (has(n, Field::Shadows)) {
    o.shadows = enumOr(n, Field::Shadows, 1) != 0;
    b.flags.hasShadows = true;
  }
  if (has(n, Field::Sturm)) {
    o.sturm = enumOr(n, Field::Sturm, 0) != 0;
    b.flags.hasSturm = true;
  }
  if (isInstance) o.loc.locId = n.loc;
}

bool SceneConverter::checkCsgOperand(const Object &operand, const Node &csg, uint32_t loc) {
  if (const char *surface = surfaceName(operand.kind)) {
    error(loc, std::string(surface) + " is a surface, not a solid: it cannot be an operand of '" +
                   keywordOf(csg.kind) + "'");
    return false;
  }
  if (operand.kind == Object::Kind::Composite)
    for (const Object &c : operand.children)
      if (!checkCsgOperand(c, csg, c.loc.locId ? c.loc.locId : loc)) return false;
  return true;
}

std::optional<SceneConverter::Built> SceneConverter::geometry(const Node &n) {
  Built b;
  Object &o = b.obj;
  o.kind = objectKind(n.kind);
  o.loc.locId = n.loc;
  const std::string kw = keywordOf(n.kind);
  auto leftOut = [&](const std::string &why) -> std::optional<Built> {
    warning(n.loc, kw + " left out: " + why);
    return std::nullopt;
  };
  auto closure = [&] {
    o.closure = enumOr(n, Field::Closure, 0) == 1 ? Closure::Open : Closure::Closed;
  };
  auto axis = [&](Field from, Field to) {
    o.points = {vecOr(n, from), vecOr(n, to)};
    return o.points[0] == o.points[1];
  };
  auto conic = [&] {
    o.sweep.edit().conicFactor = numOr(n, Field::ConicFactor, 1);
    if (o.sweep->conicFactor < 0 || o.sweep->conicFactor > 1) {
      error(locOf(n, Field::ConicFactor), "the conic factor must lie in [0, 1], not " + formatNumber(o.sweep->conicFactor));
      return false;
    }
    return true;
  };

  switch (n.kind) {
  case NodeKind::Plane:
    o.points = {vecOr(n, Field::Position), vecOr(n, Field::Normal)};
    if (o.points[1] == Vec3{}) return leftOut("its normal is the zero vector");
    break;

  case NodeKind::Triangle:
  case NodeKind::Parallelogram:
    o.points = {vecOr(n, Field::Point1), vecOr(n, Field::Point2), vecOr(n, Field::Point3)};
    if (collinear(o.points[0], o.points[1], o.points[2]))
      return leftOut("its points are coincident or collinear");
    break;

  case NodeKind::Sphere: {
    o.points = {vecOr(n, Field::Center)};
    double r = numOr(n, Field::Radius, 0);
    o.scalars = {r};
    if (!(r > 0)) return leftOut("its radius is not positive (" + formatNumber(r) + ")");
    break;
  }

  case NodeKind::Cylinder: {
    bool zero = axis(Field::Base, Field::Cap);
    double r = numOr(n, Field::Radius, 0);
    o.scalars = {r};
    closure();
    if (!(r > 0)) return leftOut("its radius is not positive (" + formatNumber(r) + ")");
    if (zero) return leftOut("its base and cap are the same point");
    break;
  }

  case NodeKind::Cone: {
    bool zero = axis(Field::Base, Field::Cap);
    double rb = numOr(n, Field::BaseRadius, 0), rc = numOr(n, Field::CapRadius, 0);
    o.scalars = {rb, rc};
    closure();
    if (rb < 0 || rc < 0 || (rb == 0 && rc == 0))
      return leftOut("its radii (" + formatNumber(rb) + ", " + formatNumber(rc) +
                     ") are negative or both 0");
    if (zero) return leftOut("its base and cap are the same point");
    break;
  }

  case NodeKind::Prism: {
    bool zero = axis(Field::Base, Field::Cap);
    closure();
    for (const auto &c : n.children) {
      if (nodeSpec(c->kind).category != Category::Curve) continue;
      Curve2D curve;
      curve.loc.locId = c->loc;
      Field order[4] = {Field::First, Field::Second, Field::None, Field::None};
      int count = 2;
      switch (c->kind) {
      case NodeKind::Segment: curve.kind = Curve2D::Kind::Segment; break;
      case NodeKind::Quadratic:
        curve.kind = Curve2D::Kind::Quadratic;
        order[1] = Field::Control1, order[2] = Field::Second, count = 3;
        break;
      case NodeKind::Spline:
        curve.kind = Curve2D::Kind::Spline;
        order[0] = Field::Control1, order[1] = Field::First, order[2] = Field::Second;
        order[3] = Field::Control2, count = 4;
        break;
      default:
        curve.kind = Curve2D::Kind::Bezier;
        order[1] = Field::Control1, order[2] = Field::Control2, order[3] = Field::Second, count = 4;
        break;
      }
      for (int i = 0; i < count; ++i) {
        Vec3 p = vecOr(*c, order[i]);
        curve.x[i] = p.x;
        curve.y[i] = p.y;
      }
      o.sweep.edit().curves.push_back(curve);
    }
    if (!conic()) return std::nullopt;
    if (zero) return leftOut("its base and cap are the same point");
    if (o.sweep->curves.empty()) return leftOut("it has no curves");
    break;
  }

  case NodeKind::Sor: {
    bool zero = axis(Field::Base, Field::Cap);
    closure();
    auto &profile = o.sweep.edit().profile;
    for (const auto &c : n.children)
      if (c->kind == NodeKind::SorPoint)
        profile.push_back({numOr(*c, Field::Position, 0), numOr(*c, Field::Distance, 0)});
    if (profile.size() < 4) {
      error(n.loc, "a surface of revolution needs at least four points, not " +
                       std::to_string(profile.size()));
      return std::nullopt;
    }
    for (size_t i = 0; i < profile.size(); ++i) {
      if (i > 0 && !(profile[i].first > profile[i - 1].first)) {
        error(n.loc, "the positions of a surface of revolution's points must increase: point " +
                         std::to_string(i + 1) + " is at " + formatNumber(profile[i].first) +
                         ", after " + formatNumber(profile[i - 1].first));
        return std::nullopt;
      }
      if (profile[i].second < 0) {
        error(n.loc, "point " + std::to_string(i + 1) +
                         " of a surface of revolution has a negative distance to the axis (" +
                         formatNumber(profile[i].second) + ")");
        return std::nullopt;
      }
    }
    if (zero) return leftOut("its base and cap are the same point");
    break;
  }

  case NodeKind::Torus: {
    o.points = {vecOr(n, Field::Position), vecOr(n, Field::Normal)};
    double r = numOr(n, Field::Radius, 0), ri = numOr(n, Field::InternalRadius, 0);
    o.scalars = {r, ri};
    if (o.points[1] == Vec3{}) return leftOut("its normal is the zero vector");
    if (!(r > 0) || !(ri > 0))
      return leftOut("its radii (" + formatNumber(r) + ", " + formatNumber(ri) + ") are not positive");
    if (!(ri < r)) {
      error(locOf(n, Field::InternalRadius), "the torus's internal radius (" + formatNumber(ri) +
                                                 ") must be smaller than its radius (" + formatNumber(r) + ")");
      return std::nullopt;
    }
    break;
  }

  case NodeKind::Parallelepiped:
  case NodeKind::Pyramid3:
  case NodeKind::Pyramid4:
  case NodeKind::TriangularPrism:
    o.points = {vecOr(n, Field::Point1), vecOr(n, Field::Point2), vecOr(n, Field::Point3),
                vecOr(n, Field::Point4)};
    if (flat(o.points[0], o.points[1], o.points[2], o.points[3]))
      return leftOut("its points lie in one plane");
    break;

  case NodeKind::Box: {
    o.points = {vecOr(n, Field::Origin)};
    o.scalars = {numOr(n, Field::Length, 0), numOr(n, Field::Width, 0), numOr(n, Field::Height, 0)};
    if (!(o.scalars[0] > 0 && o.scalars[1] > 0 && o.scalars[2] > 0))
      return leftOut("its length, width and height (" + formatNumber(o.scalars[0]) + ", " +
                     formatNumber(o.scalars[1]) + ", " + formatNumber(o.scalars[2]) +
                     ") are not all positive");
    break;
  }

  case NodeKind::Text: {
    const Value *text = n.find(Field::String);
    const Value *font = n.find(Field::Font);
    Sweep &sweep = o.sweep.edit();
    sweep.text = decodeText(text ? text->text() : std::string());
    std::optional<std::string> path = resolveFile(font ? font->text() : std::string(), "font", locOf(n, Field::Font));
    if (!path) return std::nullopt;
    sweep.font = *path;
    bool zero = axis(Field::First, Field::Second);
    double d = numOr(n, Field::Dimension, 1);
    o.scalars = {d};
    closure();
    sweep.spacing = numOr(n, Field::Spacing, 0);
    sweep.hAlignment = static_cast<uint8_t>(enumOr(n, Field::HAlignment, 0));
    sweep.vAlignment = static_cast<uint8_t>(enumOr(n, Field::VAlignment, 0));
    if (!conic()) return std::nullopt;
    if (zero) return leftOut("its first and second points are the same");
    if (!(d > 0)) return leftOut("its dimension is not positive (" + formatNumber(d) + ")");
    break;
  }

  case NodeKind::Composite:
    // Reserved up front: a composite of a loop's worth of objects would
    // otherwise move them all at every doubling.
    o.children.reserve(n.children.size());
    b.flags.children.reserve(n.children.size());
    for (const auto &c : n.children)
      if (nodeSpec(c->kind).category == Category::Object)
        if (std::optional<Built> child = object(*c)) {
          o.children.push_back(std::move(child->obj));
          b.flags.children.push_back(std::move(child->flags));
        }
    break;

  case NodeKind::Merge:
  case NodeKind::Intersection:
  case NodeKind::Difference:
  case NodeKind::Extraction:
  case NodeKind::Cut: {
    const Node *first = n.firstChild(Field::First), *second = n.firstChild(Field::Second);
    if (!first || !second) {
      error(n.loc, "internal error: " + kw + " without its two operands");
      return std::nullopt;
    }
    std::optional<Built> a = object(*first), c = object(*second);
    if (a && !checkCsgOperand(a->obj, n, first->loc)) return std::nullopt;
    if (c && !checkCsgOperand(c->obj, n, second->loc)) return std::nullopt;
    if (!a || !c) return leftOut("one of its operands was left out");
    for (Built *operand : {&*a, &*c}) {
      o.children.push_back(std::move(operand->obj));
      b.flags.children.push_back(std::move(operand->flags));
    }
    break;
  }

  default:
    error(n.loc, "internal error: " + kw + " is not an object");
    return std::nullopt;
  }
  return b;
}

// ---------------------------------------------------------------- inheritance

void SceneConverter::finalize(Object &o, Flags &f, const Inherited &parent) {
  Transform own = o.worldFromObject;
  // (As in modifiers: an identity under an identity stays the default.)
  if (o.worldFromObject.shared() || !SharedValue<Transform>::isDefaultValue(parent.world))
    o.worldFromObject = transforms_(own.then(parent.world));
  if (!o.hasMaterial && parent.material) {
    o.material = *parent.material;
    o.hasMaterial = true;
  }
  // Inherited layers are fixed to the parent: undo this object's own
  // transform so they keep mapping the parent's space.
  if (!f.hasTextures && parent.textures) {
    o.textures = *parent.textures;
    for (TextureLayer &L : o.textures) L.transform = transforms_(L.transform->then(own.inverted()));
  }
  if (!f.hasBumps && parent.bumps) {
    o.bumps = *parent.bumps;
    for (BumpsLayer &L : o.bumps) L.transform = transforms_(L.transform->then(own.inverted()));
  }
  if (!f.hasLocalBase && parent.localBase) o.localBase = *parent.localBase;
  if (!f.hasShadows && parent.shadows) o.shadows = *parent.shadows;
  if (!f.hasSturm && parent.sturm) o.sturm = *parent.sturm;

  Inherited next;
  next.world = o.worldFromObject;
  next.material = o.hasMaterial ? &o.material : nullptr;
  next.textures = (f.hasTextures || parent.textures) ? &o.textures : nullptr;
  next.bumps = (f.hasBumps || parent.bumps) ? &o.bumps : nullptr;
  if (f.hasLocalBase || parent.localBase) next.localBase = o.localBase;
  if (f.hasShadows || parent.shadows) next.shadows = o.shadows;
  if (f.hasSturm || parent.sturm) next.sturm = o.sturm;
  for (size_t i = 0; i < o.children.size() && i < f.children.size(); ++i)
    finalize(o.children[i], f.children[i], next);
  f.children.clear();   // not needed any more: free it as the walk goes
  f.children.shrink_to_fit();
}

} // namespace imagin
