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

void CompactSphereNode::add(const Leaf &leaf) {
  set_.add(leaf.object->points[0], leaf.object->scalars[0], leaf.id);
}

bool CompactSphereNode::finish() {
  if (set_.empty()) return false;
  set_.build();
  bounds = set_.bounds();
  opaque = true;
  absorbing = false;
  return true;
}

// The set as a solid is the union of its spheres (used only if it ever became
// a CSG operand; top-level items need intersect()).
void CompactSphereNode::spans(const Ray &ray, SpanList &out) const {
  SpanList acc, one, merged;
  set_.forCandidates(ray, -INFINITY, INFINITY, [&](uint32_t id) {
    const Leaf *leaf = leaves_[id];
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
  set_.forCandidates(ray, -INFINITY, INFINITY, [&](uint32_t id) {
    const Leaf *leaf = leaves_[id];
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
  set_.forCandidates(Ray{p, {1, 0, 0}}, 0, 0, [&](uint32_t id) {
    if (!in) in = LeafShape(*leaves_[id])->inside(p);
  });
  return in;
}

} // namespace imagin
