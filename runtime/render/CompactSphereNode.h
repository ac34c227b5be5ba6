// The top-level untransformed, opaque spheres of a scene gathered into one
// item of the top-level BVH (a SphereSet with its own wide tree), so a scene
// of 10^6 spheres costs per sphere its Leaf plus about 60 bytes of records and
// tree, and rays go through SIMD nodes.
//
// Only spheres whose hits need nothing but the nearest crossing qualify: no
// transform, opaque, casting shadows, outside any CSG. Each keeps its own Leaf
// (in SceneGeometry::leaves(), with its id), so shading and every consumer of
// SceneHit see them as they see any other leaf; the Leaf has no Shape, which
// LeafShape makes from the object when a hit needs it.
#pragma once

#include "runtime/accel/SphereSet.h"
#include "runtime/render/SceneGeometry.h"

#include <memory>
#include <vector>

namespace imagin {

class CompactSphereNode final : public GeoNode {
public:
  // `leaves` is the geometry's leaf list: payloads index it.
  explicit CompactSphereNode(const std::vector<Leaf *> &leaves) : leaves_(leaves) {}

  // Whether a top-level object can join the set.
  static bool eligible(const Object &o);
  // Adds the leaf of an eligible object; it must already be in `leaves` at index leaf.id.
  void add(const Leaf &leaf);
  // Room for n spheres (build() gives back what is not used).
  void reserve(size_t n) { set_.reserve(n); }
  // Builds the tree; false when the set is empty.
  bool finish();

  const SphereSet &set() const { return set_; }

  // Inline: SceneGeometry calls it directly when the set is its only bounded item.
  bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const override {
    uint32_t id;
    double t;
    if (!set_.nearest(ray, tMin, tMax, id, t)) return false;
    hit = {t, leaves_[id], Hit{t, 0, 0}, false};
    return true;
  }
  void spans(const Ray &ray, SpanList &out) const override;
  void crossings(const Ray &ray, CrossingList &out) const override;
  bool inside(Vec3 p) const override;
  // Whether any sphere blocks the segment (shadow rays of opaque nodes).
  bool occluded(const Ray &ray, double tMin, double tMax) const { return set_.any(ray, tMin, tMax); }

private:
  const std::vector<Leaf *> &leaves_;
  SphereSet set_;
};

} // namespace imagin
