// Queries of the compact sphere set as a GeoNode.
#include "runtime/render/CompactSphereNode.h"

#include "runtime/render/SpanAlgebra.h"

#include <algorithm>
#include <cmath>

namespace imagin {

bool CompactSphereNode::eligible(const Object &o) {
  if (o.kind != Object::Kind::Sphere || o.points.empty() || o.scalars.empty()) return false;
  if (!isFinite(o.points[0]) || !std::isfinite(o.scalars[0]) || !(o.scalars[0] > 0)) return false;
  if (!o.worldFromObject->isIdentity() || !o.shadows) return false;
  return !o.hasMaterial || !(maxComponent(o.material->transparency) > 0);
}

void CompactSphereNode::reserve(size_t n) {
  if (leafBytes_) return;
  set_.reserve(n);
  leafBytes_.reset(
      n ? static_cast<std::byte *>(::operator new[](n * sizeof(Leaf), std::align_val_t(alignof(Leaf)))) : nullptr);
  leafRoom_ = n;
}

bool CompactSphereNode::add(const Object &o, uint32_t id) {
  if (leafCount_ == leafRoom_) return false;
  Leaf *leaf = new (reinterpret_cast<Leaf *>(leafBytes_.get()) + leafCount_) Leaf(o);
  leaf->id = id;
  leaves_[id] = leaf;
  set_.add(o.points[0], o.scalars[0], uint32_t(leafCount_));
  ++leafCount_;
  return true;
}

bool CompactSphereNode::finish(bool buildTree) {
  if (set_.empty()) return false;
  if (buildTree) set_.build();
  bounds = set_.bounds();
  opaque = true;
  absorbing = false;
  return true;
}

CompactSphereNode::~CompactSphereNode() {
  Leaf *leaves = reinterpret_cast<Leaf *>(leafBytes_.get());
  for (size_t i = 0; i < leafCount_; ++i) leaves[i].~Leaf();
}

// The set as a solid is the union of its spheres (used only if it ever became
// a CSG operand; top-level items need intersect()).
void CompactSphereNode::spans(const Ray &ray, SpanList &out) const {
  SpanList acc, one, merged;
  set_.forCandidates(ray, -INFINITY, INFINITY, [&](uint32_t index) {
    const Leaf *leaf = &leafAt(index);
    IntervalList iv;
    LeafShape(*leaf)->intervals(ray, iv);
    one.clear();
    for (const Interval &i : iv) one.push_back({{i.enter.t, leaf, i.enter, false}, {i.leave.t, leaf, i.leave, false}});
    merged.clear();
    combineSpans(acc, one, SpanOp::Union, merged);
    acc = merged;
  });
  for (const Span &s : acc) out.push_back(s);
}

void CompactSphereNode::crossings(const Ray &ray, CrossingList &out) const {
  CrossingList all;
  set_.forCandidates(ray, -INFINITY, INFINITY, [&](uint32_t index) {
    const Leaf *leaf = &leafAt(index);
    HitList hl;
    LeafShape(*leaf)->crossings(ray, hl);
    for (const Hit &h : hl) all.push_back({h.t, leaf, h, false});
  });
  std::sort(all.begin(), all.end(), [](const SceneHit &a, const SceneHit &b) { return a.t < b.t; });
  for (const SceneHit &h : all) out.push_back(h);
}

bool CompactSphereNode::inside(Vec3 p) const {
  // The boxes containing p are those a zero-length segment at p meets.
  bool in = false;
  set_.forCandidates(Ray{p, {1, 0, 0}}, 0, 0, [&](uint32_t index) {
    if (!in) in = LeafShape(leafAt(index))->inside(p);
  });
  return in;
}

} // namespace imagin
