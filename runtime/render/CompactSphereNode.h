// The top-level untransformed, opaque spheres of a scene gathered into one
// item of the top-level BVH (a SphereSet with its own wide tree), so a scene
// of 10^6 spheres costs per sphere its 32-byte Leaf, the geometry's pointer to
// it and about 60 bytes of records and tree, and rays go through SIMD nodes.
//
// Only spheres whose hits need nothing but the nearest crossing qualify: no
// transform, opaque, casting shadows, outside any CSG. Each has its own Leaf
// (in SceneGeometry::leaves(), with its id), so shading and every consumer of
// SceneHit see them as they see any other leaf; the Leaf has no Shape, which
// LeafShape makes from the object when a hit needs it.
//
// The node keeps those leaves itself, in one array in the order they were
// added (their ids' order), indexed by the sphere set's payload: a hit's leaf
// is found without loading a pointer (at 10^6 spheres the load of a leaf
// pointer by id was 16% of a primary ray's query), and passes over every
// leaf or object read memory in order.
#pragma once

#include "runtime/accel/SphereSet.h"
#include "runtime/render/SceneGeometry.h"

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace imagin {

class CompactSphereNode final : public GeoNode {
public:
  // `leaves` is the geometry's leaf list, by id: add() enters the set's
  // leaves in it.
  explicit CompactSphereNode(std::vector<Leaf *> &leaves) : leaves_(leaves) {}
  CompactSphereNode(const CompactSphereNode &) = delete;
  CompactSphereNode &operator=(const CompactSphereNode &) = delete;

  // Whether a top-level object can join the set.
  static bool eligible(const Object &o);
  // Room for n leaves, allocated once, before any add(): the number of
  // objects that will be added (the leaves never move, so the array cannot
  // grow; a second call is ignored).
  void reserve(size_t n);
  // Adds an eligible object, its leaf with id `id` (entered at that index of
  // `leaves`). False when the room reserve() made is full: the caller gives
  // the object a leaf of its own elsewhere.
  bool add(const Object &o, uint32_t id);
  // Builds the tree; false when the set is empty. Without `buildTree`
  // (leaves only, no queries) nothing is built.
  bool finish(bool buildTree = true);

  const SphereSet &set() const { return set_; }

  // Inline: SceneGeometry calls it directly when the set is its only bounded item.
  bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const override {
    uint32_t index;
    double t;
    if (!set_.nearest(ray, tMin, tMax, index, t)) return false;
    hit = {t, &leafAt(index), Hit{t, 0, 0}, false};
    return true;
  }
  void spans(const Ray &ray, SpanList &out) const override;
  void crossings(const Ray &ray, CrossingList &out) const override;
  bool inside(Vec3 p) const override;
  // Whether any sphere blocks the segment (shadow rays of opaque nodes).
  bool occluded(const Ray &ray, double tMin, double tMax) const { return set_.any(ray, tMin, tMax); }

  ~CompactSphereNode() override;

private:
  const Leaf &leafAt(uint32_t index) const { return reinterpret_cast<const Leaf *>(leafBytes_.get())[index]; }

  std::vector<Leaf *> &leaves_;
  SphereSet set_;
  // Leaf is neither copyable nor movable (Leaf::shading points at itself):
  // the array is raw storage, each leaf constructed in place.
  struct FreeBytes {
    void operator()(std::byte *p) const { ::operator delete[](p, std::align_val_t(alignof(Leaf))); }
  };
  std::unique_ptr<std::byte[], FreeBytes> leafBytes_;
  size_t leafCount_ = 0, leafRoom_ = 0;
};

} // namespace imagin
