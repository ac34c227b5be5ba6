// Leaves, groups and CSG nodes; the top-level BVH.
#include "runtime/render/SceneGeometry.h"

#include "runtime/render/CompactSphereNode.h"
#include "runtime/render/SpanAlgebra.h"
#include "runtime/shapes/PlaneShape.h"
#include "runtime/shapes/ShapeFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace imagin {

namespace {
bool readsSurfaceCoordinates(const Object &o) {
  if (!o.bumps.empty()) return true;
  for (const TextureLayer &l : o.textures)
    if (l.kind == TextureLayer::Kind::SurfaceChecker || l.kind == TextureLayer::Kind::SurfaceColorMap ||
        l.kind == TextureLayer::Kind::Bitmap)
      return true;
  return false;
}
} // namespace

Leaf::Leaf(const Object &o)
    : object(&o), identity(o.worldFromObject->isIdentity()), castsShadows(o.shadows),
      readsSurfaceCoords(readsSurfaceCoordinates(o)) {}

// The default clipped query: the full list, filtered.
void GeoNode::spansIn(const Ray &ray, double lo, double hi, SpanStack &out) const {
  SpanList all;
  spans(ray, all);
  for (const Span &s : all)
    if (spanTouches(s, lo, hi)) out.push(s);
}

namespace {

// Per thread: the scratch every CSG query of the thread builds its span lists in.
SpanStack &scratchSpans() {
  thread_local SpanStack stack;
  return stack;
}

void sortCrossings(CrossingList &list) {
  std::sort(list.begin(), list.end(), [](const SceneHit &a, const SceneHit &b) { return a.t < b.t; });
}

// An operand of a CSG node or group with the box a ray must meet to reach
// it. The box is the operand's world bounds widened far beyond the rounding
// error of any crossing computed inside it (1e-7 of its size and position,
// where a grazing root is off by about 1e-8 of the radius), so a segment that
// misses it has no crossing there, exactly as the full computation would find.
struct Operand {
  const GeoNode *node = nullptr;
  Bounds3 reach = Bounds3::infinite();
  bool test = false;   // false: the box would seldom reject more than the parent's own

  Operand() = default;
  Operand(const GeoNode *n, const Bounds3 *parentBounds) : node(n) {
    const Bounds3 &b = n->bounds;
    if (!b.bounded()) return;
    Vec3 e = b.extent();
    double size = maxComponent(e);
    for (int i = 0; i < 3; ++i) size += std::fmax(std::fabs(b.lo[i]), std::fabs(b.hi[i]));
    double pad = 1e-7 * size;
    reach = {b.lo - Vec3{pad, pad, pad}, b.hi + Vec3{pad, pad, pad}};
    // The test costs about what a simple leaf's own intervals cost: worth it
    // only where it rejects clearly more often than the parent's box (which
    // the ray met to get here), a box of at most half the parent's area.
    test = !parentBounds || !parentBounds->bounded() || b.surfaceArea() <= 0.5 * parentBounds->surfaceArea();
  }
};

// The reciprocal direction of a ray, computed on first use.
class LazyInvDir {
public:
  explicit LazyInvDir(const Ray &ray) : ray_(ray) {}
  Vec3 get() {
    if (!have_) {
      inv_ = {1 / ray_.dir.x, 1 / ray_.dir.y, 1 / ray_.dir.z};
      have_ = true;
    }
    return inv_;
  }

private:
  const Ray &ray_;
  Vec3 inv_;
  bool have_ = false;
};

// Whether the segment [lo, hi] of the ray can reach the operand.
bool reaches(const Operand &op, const Ray &ray, LazyInvDir &inv, double lo, double hi) {
  if (!op.test) return true;
  double t0, t1;
  return rayBoxInterval(op.reach, ray, inv.get(), lo, hi, t0, t1);
}

constexpr double kWholeLine = std::numeric_limits<double>::infinity();

class LeafNode final : public GeoNode {
public:
  explicit LeafNode(const Leaf *leaf) : leaf_(leaf) {}
  bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const override {
    Hit h;
    if (!leaf_->shape->intersect(leaf_->toObject(ray), tMin, tMax, h)) return false;
    hit = {h.t, leaf_, h, false};
    return true;
  }
  void spans(const Ray &ray, SpanList &out) const override {
    IntervalList iv;
    leaf_->shape->intervals(leaf_->toObject(ray), iv);
    for (const Interval &i : iv) out.push_back(span(i));
  }
  void spansIn(const Ray &ray, double lo, double hi, SpanStack &out) const override {
    Ray r = leaf_->toObject(ray);
    Interval one;
    int n = leaf_->shape->convexInterval(r, one);
    if (n == 1) {
      Span s = span(one);
      if (spanTouches(s, lo, hi)) out.push(s);
      return;
    }
    if (n == 0) return;
    IntervalList iv;
    leaf_->shape->intervals(r, iv);
    for (const Interval &i : iv) {
      Span s = span(i);
      if (spanTouches(s, lo, hi)) out.push(s);
    }
  }
  void crossings(const Ray &ray, CrossingList &out) const override {
    HitList hl;
    leaf_->shape->crossings(leaf_->toObject(ray), hl);
    for (const Hit &h : hl) out.push_back({h.t, leaf_, h, false});
  }
  bool inside(Vec3 p) const override {
    return leaf_->shape->inside(leaf_->identity ? p : leaf_->worldFromObject().backward.point(p));
  }
  const Leaf *leaf() const { return leaf_; }

private:
  Span span(const Interval &i) const { return {{i.enter.t, leaf_, i.enter, false}, {i.leave.t, leaf_, i.leave, false}}; }
  const Leaf *leaf_;
};

// Pushes a node's spans of the whole line, then moves them into a list.
void wholeLineSpans(const GeoNode &node, const Ray &ray, SpanList &out) {
  SpanStack &stack = scratchSpans();
  size_t base = stack.size();
  node.spansIn(ray, -kWholeLine, kWholeLine, stack);
  for (size_t i = base; i < stack.size(); ++i) out.push_back(stack[i]);
  stack.truncate(base);
}

// A composite used as a CSG operand: the union of its children.
class GroupNode final : public GeoNode {
public:
  GroupNode(const std::vector<const GeoNode *> &children, const Bounds3 &bounds) {
    for (const GeoNode *c : children) children_.emplace_back(c, &bounds);
  }
  bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const override {
    bool found = false;
    for (const Operand &c : children_) {
      if (c.node->intersect(ray, tMin, tMax, hit)) {
        tMax = hit.t;
        found = true;
      }
    }
    return found;
  }
  void spans(const Ray &ray, SpanList &out) const override { wholeLineSpans(*this, ray, out); }
  void spansIn(const Ray &ray, double lo, double hi, SpanStack &out) const override {
    // The union so far at [base, ...), each child's list pushed above and merged in.
    const size_t base = out.size();
    LazyInvDir inv(ray);
    for (const Operand &c : children_) {
      if (!reaches(c, ray, inv, lo, hi)) continue;
      size_t child = out.size();
      c.node->spansIn(ray, lo, hi, out);
      combineOnStack(out, base, child, SpanOp::Union, lo, hi);
    }
  }
  void crossings(const Ray &ray, CrossingList &out) const override {
    CrossingList all;
    for (const Operand &c : children_) c.node->crossings(ray, all);
    sortCrossings(all);
    for (const SceneHit &h : all) out.push_back(h);
  }
  bool inside(Vec3 p) const override {
    for (const Operand &c : children_)
      if (c.node->inside(p)) return true;
    return false;
  }

private:
  std::vector<Operand> children_;
};

class CsgNode final : public GeoNode {
public:
  CsgNode(Object::Kind kind, const GeoNode *a, const GeoNode *b, const Bounds3 &bounds)
      : kind_(kind), a_(a, &bounds), b_(b, &bounds) {}

  bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const override {
    if (kind_ == Object::Kind::Cut) {
      CrossingList list;
      crossings(ray, list);
      for (const SceneHit &h : list) {
        if (h.t > tMin && h.t < tMax) {
          hit = h;
          return true;
        }
      }
      return false;
    }
    // The first boundary in range of the clipped list is the full list's.
    SpanStack &stack = scratchSpans();
    const size_t base = stack.size();
    spansIn(ray, tMin, tMax, stack);
    bool found = false;
    for (size_t i = base; i < stack.size() && !found; ++i) {
      const Span &sp = stack[i];
      for (const SceneHit *h : {&sp.enter, &sp.leave}) {
        if (h->leaf && h->t > tMin && h->t < tMax) {
          hit = *h;
          found = true;
          break;
        }
      }
      if (sp.enter.t >= tMax) break;
    }
    stack.truncate(base);
    return found;
  }

  void spans(const Ray &ray, SpanList &out) const override { wholeLineSpans(*this, ray, out); }

  void spansIn(const Ray &ray, double lo, double hi, SpanStack &out) const override {
    if (kind_ == Object::Kind::Cut) return;   // a surface, not a solid (NOTES.md)
    LazyInvDir inv(ray);
    const size_t aBegin = out.size();
    if (reaches(a_, ray, inv, lo, hi)) a_.node->spansIn(ray, lo, hi, out);
    const size_t bBegin = out.size();
    // Nothing of A in range: an intersection or difference has nothing there either.
    if (bBegin == aBegin && kind_ != Object::Kind::Merge) return;
    if (reaches(b_, ray, inv, lo, hi)) b_.node->spansIn(ray, lo, hi, out);
    combineOnStack(out, aBegin, bBegin, op(), lo, hi);
  }

  void crossings(const Ray &ray, CrossingList &out) const override {
    if (kind_ == Object::Kind::Cut) {
      // The first operand's surface where it is not inside the second.
      CrossingList ca;
      a_.node->crossings(ray, ca);
      if (ca.empty()) return;
      SpanList sb;
      b_.node->spans(ray, sb);
      for (const SceneHit &h : ca)
        if (!insideSpans(sb, h.t)) out.push_back(h);
      return;
    }
    crossingsIn(ray, -kWholeLine, kWholeLine, out);
  }

  void crossingsIn(const Ray &ray, double lo, double hi, CrossingList &out) const override {
    if (kind_ == Object::Kind::Cut) return crossings(ray, out);
    // The boundaries of the clipped spans: those in [lo, hi] are the full list's.
    SpanStack &stack = scratchSpans();
    const size_t base = stack.size();
    spansIn(ray, lo, hi, stack);
    for (size_t i = base; i < stack.size(); ++i) {
      const Span &sp = stack[i];
      if (sp.enter.leaf) out.push_back(sp.enter);
      if (sp.leave.leaf) out.push_back(sp.leave);
    }
    stack.truncate(base);
  }

  bool inside(Vec3 p) const override {
    switch (kind_) {
    case Object::Kind::Merge: return a_.node->inside(p) || b_.node->inside(p);
    case Object::Kind::Intersection: return a_.node->inside(p) && b_.node->inside(p);
    case Object::Kind::Difference:
    case Object::Kind::Extraction: return a_.node->inside(p) && !b_.node->inside(p);
    default: return false;
    }
  }

private:
  SpanOp op() const {
    switch (kind_) {
    case Object::Kind::Merge: return SpanOp::Union;
    case Object::Kind::Intersection: return SpanOp::Intersection;
    default: return SpanOp::Difference;
    }
  }
  Object::Kind kind_;
  Operand a_, b_;
};

bool isCsg(Object::Kind k) {
  return k == Object::Kind::Merge || k == Object::Kind::Intersection || k == Object::Kind::Difference ||
         k == Object::Kind::Extraction || k == Object::Kind::Cut;
}

// Every leaf created after index `from`.
template <class F> void forLeavesSince(std::vector<Leaf *> &leaves, size_t from, F f) {
  for (size_t i = from; i < leaves.size(); ++i) f(*leaves[i]);
}

} // namespace

GeoNode *SceneGeometry::buildNode(const Object &o, const Warn &warn) {
  auto report = [&](const std::string &msg) {
    if (warn) warn(o.loc.locId, msg);
  };
  if (o.kind == Object::Kind::Composite) {
    std::vector<const GeoNode *> children;
    Bounds3 b;
    bool absorbing = false, opaque = true;
    for (const Object &c : o.children) {
      if (GeoNode *n = buildNode(c, warn)) {
        children.push_back(n);
        b.extend(n->bounds);
        absorbing = absorbing || n->absorbing;
        opaque = opaque && n->opaque;
      }
    }
    if (children.empty()) return nullptr;
    if (children.size() == 1) return const_cast<GeoNode *>(children[0]);
    auto node = std::make_unique<GroupNode>(children, b);
    node->bounds = b;
    node->absorbing = absorbing;
    node->opaque = opaque;
    nodes_.push_back(std::move(node));
    return nodes_.back().get();
  }
  if (isCsg(o.kind)) {
    if (o.children.size() != 2) {
      report("a CSG operation needs exactly two objects; skipped");
      return nullptr;
    }
    size_t firstLeaf = leaves_.size();
    GeoNode *a = buildNode(o.children[0], warn);
    size_t secondLeaf = leaves_.size();
    GeoNode *b = buildNode(o.children[1], warn);
    if (o.kind == Object::Kind::Extraction && a && secondLeaf > firstLeaf) {
      const Leaf *owner = leaves_[firstLeaf]->shading;
      forLeavesSince(leaves_, secondLeaf, [&](Leaf &l) { l.shading = owner; });
    }
    // An operand that could not be built is treated as empty.
    if (!a) return o.kind == Object::Kind::Merge ? b : nullptr;
    if (!b) return o.kind == Object::Kind::Intersection ? nullptr : a;
    Bounds3 bounds;
    switch (o.kind) {
    case Object::Kind::Merge: bounds = a->bounds; bounds.extend(b->bounds); break;
    case Object::Kind::Intersection: bounds = intersectBounds(a->bounds, b->bounds); break;
    default: bounds = a->bounds; break;
    }
    if (bounds.empty()) return nullptr;   // an intersection of disjoint solids
    auto node = std::make_unique<CsgNode>(o.kind, a, b, bounds);
    node->bounds = bounds;
    node->absorbing = a->absorbing || b->absorbing;
    node->opaque = a->opaque && b->opaque;
    nodes_.push_back(std::move(node));
    return nodes_.back().get();
  }
  std::string why;
  std::unique_ptr<Shape> shape = makeShape(o, why);
  if (!shape) {
    report(why + "; the object is skipped");
    return nullptr;
  }
  double det = determinant(o.worldFromObject->forward);
  if (!(std::fabs(det) > 0) || !std::isfinite(det)) {
    report("the object's transformation is singular; the object is skipped");
    return nullptr;
  }
  Leaf *leaf = &leafStore_.emplace_back(o);
  leaf->id = uint32_t(leaves_.size());
  Bounds3 objectBounds = shape->bounds();
  leaf->shape = std::move(shape);
  auto node = std::make_unique<LeafNode>(leaf);
  node->bounds = leaf->identity ? objectBounds : transformBounds(leaf->worldFromObject().forward, objectBounds);
  node->absorbing = maxComponent(leaf->material().transparency) > 0 && leaf->material().absorptivity > 0;
  node->opaque = leaf->castsShadows && !(maxComponent(leaf->material().transparency) > 0);
  leaves_.push_back(leaf);
  nodes_.push_back(std::move(node));
  return nodes_.back().get();
}

void SceneGeometry::addTopLevel(const Object &o, const Warn &warn) {
  if (o.kind == Object::Kind::Composite) {
    for (const Object &c : o.children) addTopLevel(c, warn);
    return;
  }
  if (compactSpheres_ && CompactSphereNode::eligible(o)) {
    // Into the compact set: no tree node of its own, and a Leaf without a
    // Shape (LeafShape makes it when a hit is shaded), which the set keeps.
    leaves_.push_back(nullptr);
    if (compactSpheres_->add(o, uint32_t(leaves_.size() - 1))) return;
    leaves_.pop_back();   // (the set is full: counted wrong; a leaf of its own below)
  }
  GeoNode *n = buildNode(o, warn);
  if (!n) return;
  if (n->bounds.bounded()) bounded_.push_back(n);
  else if (!n->bounds.empty()) unbounded_.push_back(n);
}

template <class ObjectAt>
void SceneGeometry::buildObjects(size_t count, ObjectAt objectAt, bool keepRanges, const Warn &warn, bool accelerate) {
  leaves_.clear();
  leafStore_.clear();
  nodes_.clear();
  bounded_.clear();
  unbounded_.clear();
  objectLeaves_.clear();
  fixed_ = nullptr;
  auto spheres = std::make_unique<CompactSphereNode>(leaves_);
  compactSpheres_ = spheres.get();
  nodes_.push_back(std::move(spheres));
  // The spheres addTopLevel will put in the compact set (its leaves are
  // allocated once, for exactly these).
  size_t compact = 0;
  auto countCompact = [&](const Object &o, auto &self) -> void {
    if (o.kind == Object::Kind::Composite) {
      for (const Object &c : o.children) self(c, self);
    } else {
      compact += CompactSphereNode::eligible(o);
    }
  };
  for (size_t i = 0; i < count; ++i) countCompact(objectAt(i), countCompact);
  compactSpheres_->reserve(compact);
  leaves_.reserve(compact);
  if (keepRanges) objectLeaves_.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    // An object's leaves are made one after another, so they are a range.
    uint32_t first = uint32_t(leaves_.size());
    addTopLevel(objectAt(i), warn);
    if (keepRanges) objectLeaves_.push_back({first, uint32_t(leaves_.size()) - first});
  }
  if (!accelerate) {
    compactSpheres_->finish(false);
    return;
  }
  if (compactSpheres_->finish()) bounded_.push_back(compactSpheres_);
  spheresOnly_ = bounded_.size() == 1 && bounded_[0] == compactSpheres_;
  unboundedOpaque_ = std::all_of(unbounded_.begin(), unbounded_.end(), [](const GeoNode *n) { return n->opaque; });
  unboundedLeaf_.clear();
  for (const GeoNode *n : unbounded_) {
    const auto *leafNode = dynamic_cast<const LeafNode *>(n);
    UnboundedLeaf u;
    u.leaf = leafNode ? leafNode->leaf() : nullptr;
    const auto *plane = u.leaf ? dynamic_cast<const PlaneShape *>(u.leaf->shape.get()) : nullptr;
    if (plane && u.leaf->identity) {
      u.worldPlane = true;
      u.point = plane->point();
      u.normal = plane->normal();
    }
    unboundedLeaf_.push_back(u);
  }
  std::vector<Bounds3> boxes;
  boxes.reserve(bounded_.size());
  for (const GeoNode *n : bounded_) boxes.push_back(n->bounds);
  bvh_.build(boxes);
}

void SceneGeometry::build(const ObjectList &objects, const Warn &warn) {
  buildObjects(objects.size(), [&](size_t i) -> const Object & { return objects[i]; }, false, warn);
}

void SceneGeometry::build(const std::vector<Object> &objects, const Warn &warn) {
  buildObjects(objects.size(), [&](size_t i) -> const Object & { return objects[i]; }, false, warn);
}

void SceneGeometry::buildLeaves(const ObjectList &objects) {
  buildObjects(objects.size(), [&](size_t i) -> const Object & { return objects[i]; }, false, {}, false);
}

void SceneGeometry::buildFixed(const ObjectList &objects, const Warn &warn) {
  buildObjects(objects.size(), [&](size_t i) -> const Object & { return objects[i]; }, true, warn);
}

void SceneGeometry::buildFrame(const FrameObjects &frame, const Warn &warn) {
  std::vector<const Object *> moving;
  for (const FrameObjects::Item &item : frame.order)
    if (item.moving) moving.push_back(item.moving);
  buildObjects(moving.size(), [&](size_t i) -> const Object & { return *moving[i]; }, true, warn);
  fixed_ = frame.fixed;
  // Leaf ids in render order over both parts. The compact sphere sets keep
  // the index each leaf had when added: ids are free to change afterwards.
  uint32_t next = 0;
  size_t movingIndex = 0;
  for (const FrameObjects::Item &item : frame.order) {
    SceneGeometry *part = item.moving ? this : frame.fixed;
    if (!part) continue;
    LeafRange r = part->objectLeaves(item.moving ? movingIndex++ : item.fixedIndex);
    for (uint32_t k = 0; k < r.count; ++k) part->leaves_[r.first + k]->id = next++;
  }
}

bool SceneGeometry::nearest(const Ray &ray, double tMin, double tMax, SceneHit &hit) const {
  bool found = nearestHere(ray, tMin, tMax, hit);
  if (fixed_) {
    // Only a crossing strictly nearer than the moving objects' replaces theirs.
    SceneHit h;
    if (fixed_->nearest(ray, tMin, found ? hit.t : tMax, h)) {
      hit = h;
      found = true;
    }
  }
  return found;
}

bool SceneGeometry::nearestHere(const Ray &ray, double tMin, double tMax, SceneHit &hit) const {
  bool found = false;
  for (size_t i = 0; i < unbounded_.size(); ++i) {
    const UnboundedLeaf &u = unboundedLeaf_[i];
    if (u.worldPlane) {
      // PlaneShape::intersect, inline.
      double t;
      if (planeCrossing(u.normal, u.point, ray, tMin, tMax, t)) {
        hit = {t, u.leaf, Hit{t, 0, 0}, false};
        tMax = t;
        found = true;
      }
    } else if (const Leaf *leaf = u.leaf) {
      // LeafNode::intersect without its virtual call.
      Hit h;
      if (leaf->shape->intersect(leaf->toObject(ray), tMin, tMax, h)) {
        hit = {h.t, leaf, h, false};
        tMax = hit.t;
        found = true;
      }
    } else if (unbounded_[i]->intersect(ray, tMin, tMax, hit)) {
      tMax = hit.t;
      found = true;
    }
  }
  // The same query as the one-item tree's below, whose box test only filters.
  if (spheresOnly_) return compactSpheres_->CompactSphereNode::intersect(ray, tMin, tMax, hit) || found;
  if (bounded_.size() <= kDirectItems) {
    // Each box in the scene's order: of coincident crossings the first item's
    // stays (strict t < tMax), the rule the tree's walk below keeps too.
    const Bvh::RaySlabs slabs(ray);
    for (const GeoNode *n : bounded_)
      if (slabs.hits(n->bounds, tMin, tMax) && n->intersect(ray, tMin, tMax, hit)) {
        tMax = hit.t;
        found = true;
      }
    return found;
  }
  // Coincident surfaces: of crossings at exactly the same t, the unbounded
  // nodes' come first, then the bounded ones' in their order (the scene's),
  // whatever order the tree visits them in. An item before the one found so
  // far is asked for t up to and including it (t < the next double up), and
  // the walk's bound is kept a few ulps beyond the nearest crossing: a box
  // holding a tied crossing may compute its entry an ulp above it.
  // tieBelow: the items that win a tie are those below it; none until an
  // item is found (tMax is then the query's bound or an unbounded crossing).
  uint32_t tieBelow = 0;
  double nearestT = tMax;
  bvh_.traverse(ray, tMin, tMax, [&](uint32_t prim, double &tFar) {
    double limit = prim < tieBelow ? std::nextafter(nearestT, HUGE_VAL) : nearestT;
    if (bounded_[prim]->intersect(ray, tMin, limit, hit)) {
      nearestT = hit.t;
      tFar = nearestT + std::fabs(nearestT) * 0x1p-48;
      tieBelow = prim;
      found = true;
    }
    return false;
  });
  return found;
}

Color SceneGeometry::nodeTransmittance(const GeoNode &node, const Ray &ray, double tMin,
                                       double tMax) const {
  if (node.opaque) {
    if (&node == compactSpheres_)   // any sphere blocks: no need of the nearest
      return compactSpheres_->occluded(ray, tMin, tMax) ? Color{0, 0, 0} : Color{1, 1, 1};
    SceneHit h;
    return node.intersect(ray, tMin, tMax, h) ? Color{0, 0, 0} : Color{1, 1, 1};
  }
  CrossingList list;
  node.crossingsIn(ray, tMin, tMax, list);   // only those in range count
  Color t{1, 1, 1};
  for (const SceneHit &h : list) {
    if (!(h.t > tMin && h.t < tMax) || !h.leaf->castsShadows) continue;
    const Color &kt = h.leaf->shading->material().transparency;
    if (maxComponent(kt) <= 0) return {0, 0, 0};
    t *= kt;
  }
  if (node.absorbing) {
    // Beer's law over the parts of the segment inside absorbing solids.
    SpanList spans;
    node.spans(ray, spans);
    double dirLength = length(ray.dir);
    for (const Span &s : spans) {
      const Leaf *l = s.enter.leaf ? s.enter.leaf : s.leave.leaf;
      if (!l || !l->castsShadows) continue;
      double a = maxNum(s.enter.t, tMin), b = minNum(s.leave.t, tMax);
      double k = l->shading->material().absorptivity;
      if (b > a && k > 0) t *= std::exp(-k * (b - a) * dirLength);
    }
  }
  return t;
}

Color SceneGeometry::transmittance(const Ray &ray, double tMin, double tMax) const {
  Color t = transmittanceHere(ray, tMin, tMax);
  if (fixed_ && maxComponent(t) > 0) t *= fixed_->transmittance(ray, tMin, tMax);
  return t;
}

Color SceneGeometry::transmittanceHere(const Ray &ray, double tMin, double tMax) const {
  Color t{1, 1, 1};
  auto visit = [&](const GeoNode &n) {
    t *= nodeTransmittance(n, ray, tMin, tMax);
    return maxComponent(t) <= 0;
  };
  for (size_t i = 0; i < unbounded_.size(); ++i) {
    const UnboundedLeaf &u = unboundedLeaf_[i];
    if (u.worldPlane && unbounded_[i]->opaque) {
      // An opaque plane blocks the segment or leaves it whole (nodeTransmittance, inline).
      double tc;
      if (planeCrossing(u.normal, u.point, ray, tMin, tMax, tc)) return {0, 0, 0};
    } else if (visit(*unbounded_[i])) {
      return {0, 0, 0};
    }
  }
  // Only opaque nodes so far: t is exactly 1 (a product of ones), and the
  // spheres leave it 1 or make it 0.
  if (spheresOnly_ && unboundedOpaque_)
    return compactSpheres_->occluded(ray, tMin, tMax) ? Color{0, 0, 0} : Color{1, 1, 1};
  if (bounded_.size() <= kDirectItems) {
    const Bvh::RaySlabs slabs(ray);
    for (const GeoNode *n : bounded_)
      if (slabs.hits(n->bounds, tMin, tMax) && visit(*n)) return {0, 0, 0};
    return t;
  }
  double far = tMax;
  bool blocked = false;
  bvh_.traverse(ray, tMin, far, [&](uint32_t prim, double &) {
    blocked = visit(*bounded_[prim]);
    return blocked;
  });
  return blocked ? Color{0, 0, 0} : t;
}

} // namespace imagin
