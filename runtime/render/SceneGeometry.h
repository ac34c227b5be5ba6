// The scene's objects as the tracer sees them: leaf primitives carried into
// their object space, CSG trees over them, composites flattened, and a BVH
// over the top-level items.
//
// A composite at the top level (or inside another top-level composite) is
// only a group: its children become separate BVH items. A composite used as a
// CSG operand is the union of its children. CSG nodes need no transform of
// their own: the scene gives every leaf its full world transform.
#pragma once

#include "runtime/accel/Bvh.h"
#include "runtime/render/SceneHit.h"
#include "runtime/scene/Scene.h"
#include "runtime/shapes/SphereShape.h"

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace imagin {

class SpanStack;   // SpanAlgebra.h

// A primitive instance. It refers to its Object's transform and material
// rather than copying them: scenes of 10^6 objects keep a small footprint.
struct Leaf {
  explicit Leaf(const Object &o);
  Leaf(const Leaf &) = delete;
  Leaf &operator=(const Leaf &) = delete;

  std::unique_ptr<Shape> shape;     // null for a sphere of the compact set: see LeafShape
  const Object *object = nullptr;   // geometry, transform, material and, unless `shading`
                                    // says otherwise, its surface
  const Leaf *shading = this;       // whose material, textures and bumps apply: itself, or
                                    // for the second operand of an extraction, the first
                                    // leaf of the first operand
  uint32_t id = 0;                  // render order, ImgHit::object_id
  bool identity = true;
  bool castsShadows = true;
  // Whether shading this leaf's surface reads the surface coordinates (u, v)
  // or the tangents: a surface texture, a bitmap, or any bumps. Without them
  // a hit skips the trigonometry of (u, v) (Shape::surfaceNormal).
  bool readsSurfaceCoords = true;

  // Read through the object rather than kept here: a leaf is 32 bytes, not
  // 48 (one per sphere of a 10^6-sphere field).
  const Transform &worldFromObject() const { return object->worldFromObject.get(); }
  // Resolved: the default material when the object names none.
  const Material &material() const {
    return object->hasMaterial ? object->material.get() : SharedValue<Material>::defaultValue();
  }

  Ray toObject(const Ray &world) const {
    if (identity) return world;
    const Transform &t = worldFromObject();
    return {t.backward.point(world.origin), t.backward.vector(world.dir)};
  }
};

static_assert(sizeof(Leaf) <= 32, "a leaf per sphere of the compact set: keep it small");

// The shape of a leaf, for whatever reads a hit's geometry (shading, CSG
// queries of the set). A sphere of the compact sphere set keeps no Shape of its
// own (64 heap bytes each, for 10^6 spheres): its SphereShape is made here, on
// the stack, from its object's centre and radius, the very shape makeShape()
// gives such an object (CompactSphereNode::eligible checked those).
class LeafShape {
public:
  explicit LeafShape(const Leaf &leaf) : shape_(leaf.shape.get()) {
    if (!shape_) shape_ = &sphere_.emplace(leaf.object->points[0], leaf.object->scalars[0]);
  }
  LeafShape(const LeafShape &) = delete;
  LeafShape &operator=(const LeafShape &) = delete;
  const Shape *operator->() const { return shape_; }
  const Shape &operator*() const { return *shape_; }

private:
  std::optional<SphereShape> sphere_;
  const Shape *shape_;
};

// A node of the object tree: a leaf, a group (composite operand) or a CSG operation.
class GeoNode {
public:
  virtual ~GeoNode() = default;
  // Nearest crossing with tMin < t < tMax.
  virtual bool intersect(const Ray &ray, double tMin, double tMax, SceneHit &hit) const = 0;
  // Solids: the intervals of the whole line inside (SpanAlgebra.h).
  virtual void spans(const Ray &ray, SpanList &out) const = 0;
  // Every crossing of the surface, sorted by t.
  virtual void crossings(const Ray &ray, CrossingList &out) const = 0;
  // Solids: the intervals of spans() that touch [lo, hi], pushed on `out`
  // (whose spans below its size on entry are left alone). Every boundary with
  // lo <= t <= hi is the one spans() lists, in the same order; boundaries
  // outside may differ or be missing (SpanAlgebra.h, clipped lists). The
  // default filters spans().
  virtual void spansIn(const Ray &ray, double lo, double hi, SpanStack &out) const;
  // The crossings that crossings() lists with lo <= t <= hi, in its order,
  // and maybe others outside (the default: all of crossings()).
  virtual void crossingsIn(const Ray &ray, double lo, double hi, CrossingList &out) const { crossings(ray, out); }
  virtual bool inside(Vec3 p) const = 0;

  Bounds3 bounds;                   // world space
  bool absorbing = false;           // some leaf below has a transparent, absorbing material
  bool opaque = true;               // every leaf below is opaque and casts shadows: any
                                    // crossing blocks the light
};

class CompactSphereNode;
class SceneGeometry;

// One frame of an animation whose objects that do not move were built once,
// into `fixed`, for every frame (FrameRunner): only the frame's moving
// objects are built for it, with an acceleration structure of their own, and
// queries look into both. `order` lists all the frame's objects in render
// order, so leaf ids (render order, ImgHit::object_id) are those a single
// build over all of them would give.
struct FrameObjects {
  struct Item {
    const Object *moving = nullptr;   // built for this frame; null: fixed's object fixedIndex
    uint32_t fixedIndex = 0;          // index in the list `fixed` was built from
  };
  SceneGeometry *fixed = nullptr;     // its leaves' ids are rewritten for each frame
  std::vector<Item> order;
};

// Every leaf a query can meet, by index and in order: a geometry's own
// leaves, then those of the fixed part it was built over (buildFrame).
class LeafList {
public:
  using Leaves = std::vector<Leaf *>;
  LeafList(const Leaves &own, const Leaves *more) : own_(&own), more_(more) {}

  size_t size() const { return own_->size() + (more_ ? more_->size() : 0); }
  bool empty() const { return size() == 0; }
  Leaf *operator[](size_t i) const {
    return i < own_->size() ? (*own_)[i] : (*more_)[i - own_->size()];
  }

  class iterator {
  public:
    using value_type = Leaf *;
    using reference = Leaf *;
    using difference_type = std::ptrdiff_t;
    iterator(const LeafList *list, size_t i) : list_(list), i_(i) {}
    reference operator*() const { return (*list_)[i_]; }
    iterator &operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const iterator &o) const { return i_ == o.i_; }
    bool operator!=(const iterator &o) const { return i_ != o.i_; }

  private:
    const LeafList *list_;
    size_t i_;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, size()}; }

private:
  const Leaves *own_;
  const Leaves *more_;
};

class SceneGeometry {
public:
  using Warn = std::function<void(uint32_t locId, const std::string &)>;

  // Builds from the scene's objects (which must outlive this). Degenerate or
  // unsupported objects are reported through `warn` and skipped.
  void build(const ObjectList &objects, const Warn &warn);
  void build(const std::vector<Object> &objects, const Warn &warn);   // the same, from a vector
  // The same, keeping which leaves each object gave (objectLeaves): the
  // fixed part of an animation's frames.
  void buildFixed(const ObjectList &objects, const Warn &warn);
  // Builds frame.order's moving objects; nearest() and transmittance() also
  // see *frame.fixed (built by buildFixed), which must outlive this and not
  // be rebuilt meanwhile.
  void buildFrame(const FrameObjects &frame, const Warn &warn);
  // Only the leaves (shapes, materials, which leaf shades which), without the
  // sphere set's tree or the top-level BVH: enough for leaves() (the tracer
  // features of a scene, chosen at compile time), not for queries.
  void buildLeaves(const ObjectList &objects);

  // After buildFixed or buildFrame, the leaves of the i-th object built
  // from: ownLeaves()[first, first + count).
  struct LeafRange {
    uint32_t first = 0, count = 0;
  };
  LeafRange objectLeaves(size_t i) const { return i < objectLeaves_.size() ? objectLeaves_[i] : LeafRange{}; }
  const SceneGeometry *fixedPart() const { return fixed_; }

  bool nearest(const Ray &ray, double tMin, double tMax, SceneHit &hit) const;
  // Fraction of light passing from ray.at(tMin) to ray.at(tMax): 0 behind an
  // opaque shadow-casting surface, the product of the transparency
  // coefficients of transparent ones (and Beer absorption inside them).
  Color transmittance(const Ray &ray, double tMin, double tMax) const;

  // Every leaf (a frame's: its moving objects', then its fixed part's), and
  // only those this geometry built.
  LeafList leaves() const { return {leaves_, fixed_ ? &fixed_->leaves_ : nullptr}; }
  const std::vector<Leaf *> &ownLeaves() const { return leaves_; }
  const Bvh &bvh() const { return bvh_; }
  size_t topLevelCount() const { return bounded_.size() + unbounded_.size(); }
  // The i-th top-level node (i < topLevelCount()): the bounded ones, then the
  // unbounded ones. For tests of the node queries.
  const GeoNode &topLevelNode(size_t i) const {
    return i < bounded_.size() ? *bounded_[i] : *unbounded_[i - bounded_.size()];
  }

private:
  // keepRanges: fill objectLeaves_ (8 bytes an object, so only when asked).
  template <class ObjectAt>
  void buildObjects(size_t count, ObjectAt objectAt, bool keepRanges, const Warn &warn, bool accelerate = true);
  GeoNode *buildNode(const Object &o, const Warn &warn);
  void addTopLevel(const Object &o, const Warn &warn);
  bool nearestHere(const Ray &ray, double tMin, double tMax, SceneHit &hit) const;
  Color transmittanceHere(const Ray &ray, double tMin, double tMax) const;
  Color nodeTransmittance(const GeoNode &node, const Ray &ray, double tMin, double tMax) const;

  // Up to this many bounded nodes are box-tested one by one, in order,
  // without the tree: its walk costs more per ray than it saves on so few
  // (--aa-depth 1, one thread: glass_mirrors, 7 nodes, -9.5%; whitted -4%).
  static constexpr size_t kDirectItems = 8;

  // The leaves outside the compact sphere set (which keeps its own), in a
  // deque that never moves them (hits and CSG nodes point at them), without
  // a heap block each.
  std::deque<Leaf> leafStore_;
  std::vector<Leaf *> leaves_;   // by id: leafStore_'s, and the compact set's (CompactSphereNode)
  std::vector<std::unique_ptr<GeoNode>> nodes_;
  std::vector<const GeoNode *> bounded_, unbounded_;
  Bvh bvh_;
  // The top-level untransformed opaque spheres, one item of bvh_ (owned by nodes_).
  CompactSphereNode *compactSpheres_ = nullptr;
  // The sphere set is bvh_'s only item (a field of spheres over unbounded
  // planes): queries go to it directly, without the one-item tree and the
  // virtual call; unboundedOpaque_: every unbounded node is opaque, so a
  // shadow ray's transmittance is 0 or 1 whatever the order of the tests.
  bool spheresOnly_ = false;
  bool unboundedOpaque_ = true;
  // By unbounded_ index: its Leaf where the node is a plain leaf, whose shape
  // nearestHere() asks directly, as the leaf's node would; for a plane in
  // world space (the floor of most scenes), its point and normal, tested
  // inline (planeCrossing) without the shape's virtual call: 13% of a primary
  // ray's time over 10^4 spheres (bench/embree) went to that call.
  struct UnboundedLeaf {
    const Leaf *leaf = nullptr;
    bool worldPlane = false;
    Vec3 point, normal;
  };
  std::vector<UnboundedLeaf> unboundedLeaf_;
  std::vector<LeafRange> objectLeaves_;   // by object built from
  const SceneGeometry *fixed_ = nullptr;  // an animation's unmoving objects (buildFrame)
};

} // namespace imagin
