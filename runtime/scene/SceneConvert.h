// The builder's second stage: generic construct trees (SceneTree.h) to the
// typed items of Scene.h, with the value checks only values allow.
//
// Resolution rules (chapter 14.4 and NOTES.md):
//   - An object's transform is its own `transform {…}` modifiers composed in
//     the order written, then each enclosing composite / CSG / instance
//     transform after it.
//   - Children of composites and CSG inherit material, textures, bumps,
//     local_base, shadows and sturm from the parent unless they set their own.
//     Inherited texture and bumps layers stay fixed to the parent: their
//     transform is carried into the child's object space (the child's own
//     transform is undone), so a pattern runs across all children unbroken.
//   - An instance (`object N {mods}`, or a template instantiation) takes the
//     declared object; its material, textures and bumps replace the
//     object's own, its transforms are appended, its other modifiers and
//     the text / prism options (conic_factor, spacing, alignments) override.
//   - Texture and bumps composites, references to declared or template
//     textures and nested composites are flattened into one list of layers;
//     an operator or side prefix written before an element that yields
//     several layers applies its side to all of them and its operator to
//     the first.
//   - Color and height map items are sorted by position, stably (two items
//     at one position make a step).
//   - Degenerate geometry (a radius that is not positive, coincident or
//     collinear points, a zero-length axis, a zero normal, flat faceted
//     objects) gives a warning and the object is left out; a CSG object one
//     of whose operands was left out is left out as well, with a warning.
//   - Errors: a scale factor of 0, a zero rotation axis, octaves that are not
//     a whole number in [1, 20], a negative noise amplitude or periodicity,
//     spot angles outside 0 ≤ opening ≤ falloff ≤ 90, an internal radius
//     not below the radius, a conic factor outside [0, 1], a surface (cut,
//     plane, triangle, parallelogram) as a CSG operand, a font or bitmap
//     file that is not found, a second camera, a color map without items,
//     fewer than four points or positions not increasing in a surface of
//     revolution.
#pragma once

#include "runtime/scene/Scene.h"
#include "runtime/scene/SceneBuilder.h"
#include "runtime/scene/SceneTree.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imagin {

class SceneConverter {
public:
  SceneConverter(const ErrorSink &sink, const std::vector<std::string> &searchPath)
      : sink_(sink), searchPath_(searchPath) {}

  // Adds a finished top-level construct (camera, light, background, fog,
  // object) to `scene`.
  void addItem(const scenetree::Node &node, Scene &scene);
  bool failed() const { return failed_; }
  void setObjectLimit(size_t limit) { objectLimit_ = limit; }

  void error(uint32_t loc, std::string_view message);
  void warning(uint32_t loc, std::string_view message);

private:
  // Which modifiers an object set itself (material: Object::hasMaterial),
  // in a tree parallel to its children.
  struct Flags {
    bool hasTextures = false, hasBumps = false, hasLocalBase = false, hasShadows = false,
         hasSturm = false;
    std::vector<Flags> children;
  };
  // An object before inheritance: worldFromObject holds its own transform
  // until finalize composes it with its parents'.
  struct Built {
    Object obj;
    Flags flags;
  };
  // What a composite or CSG object passes down to its children.
  struct Inherited {
    Transform world;                                    // the parent's worldFromObject
    const SharedValue<Material> *material = nullptr;    // null: none set above
    const TextureLayers *textures = nullptr;   // in the parent's object space
    const HeapVector<BumpsLayer> *bumps = nullptr;
    std::optional<LocalBase> localBase;
    std::optional<bool> shadows, sturm;
  };

  // Scene items (SceneItems.cpp)
  void camera(const scenetree::Node &n, Scene &scene);
  void light(const scenetree::Node &n, Scene &scene);
  void background(const scenetree::Node &n, Scene &scene);
  void fog(const scenetree::Node &n, Scene &scene);
  Transform transform(const scenetree::Node &n);       // a Transform or a single operation
  Transform transformOp(const scenetree::Node &n);
  Transform transformsOf(const scenetree::Node &n);    // all TransformField children, in order

  // Materials, textures, bumps, maps, noise (SceneAppearance.cpp)
  Material material(const scenetree::Node &n);
  void textureLayers(const scenetree::Node &n, TextureLayers &out);
  void bumpsLayers(const scenetree::Node &n, std::vector<BumpsLayer> &out);
  ColorMap colorMap(const scenetree::Node &n);
  HeightMap heightMap(const scenetree::Node &n);
  std::optional<Noise> noise(const scenetree::Node *n);
  TextureFunction function(const scenetree::Node &n);
  // The path of a font or bitmap file; nullopt after reporting that it is not found.
  std::optional<std::string> resolveFile(std::string_view name, std::string_view what, uint32_t loc);

  // Objects (SceneObjects.cpp)
  std::optional<Built> object(const scenetree::Node &n);
  std::optional<Built> instance(const scenetree::Node &n);
  std::optional<Built> geometry(const scenetree::Node &n);
  void modifiers(const scenetree::Node &n, Built &b, bool isInstance);
  bool checkCsgOperand(const Object &operand, const scenetree::Node &csg, uint32_t loc);
  void finalize(Object &o, Flags &flags, const Inherited &parent);   // in place

  // The construct a Reference stands for: the declaration it uses or the
  // result of the template it ran; null after reporting an error.
  const scenetree::Node *referenced(const scenetree::Node &n, Category category);

  // Chains of declarations (`declare M material M` in a loop) and trees
  // that grow by doubling (`declare S composite { items { object S {},
  // object S {} } }`) are legal one step at a time: these limits keep their
  // conversion bounded in depth, time and memory.
  static constexpr int kMaxDepth = 1000;
  static constexpr size_t kMaxLayers = 10000;       // texture or bumps layers of one object
  static constexpr size_t kDefaultObjectLimit = 5000000;   // objects of a scene, children included
  bool enter(uint32_t loc);    // one level deeper into a reference; false past kMaxDepth
  void leave() { --depth_; }

  const ErrorSink &sink_;
  const std::vector<std::string> &searchPath_;
  bool failed_ = false;
  bool backgroundSet_ = false;
  int depth_ = 0;
  bool depthReported_ = false, layersReported_ = false, objectsReported_ = false;
  size_t objectCount_ = 0;
  size_t objectLimit_ = kDefaultObjectLimit;
  // One stored copy of a material or transform that object after object repeats.
  SharedValueInterner<Material> materials_;
  SharedValueInterner<Transform> transforms_;
};

} // namespace imagin
