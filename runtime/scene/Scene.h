// The evaluated scene: plain data, every expression already a number.
//
// Produced by the SceneBuilder from the scene-construction events of the
// script (whether the IR evaluator or compiled code runs it), consumed by the
// renderer and by `--emit=scene`. Modifiers are already resolved here:
// every object carries its final world transform and the material, textures
// and bumps it inherits from enclosing composites and CSG, unless it set its
// own (chapter 14.4). Declarations and templates have been instantiated.
#pragma once

#include "runtime/math/Transform.h"
#include "runtime/math/Vec3.h"
#include "runtime/scene/HeapVector.h"
#include "runtime/scene/InlineVector.h"
#include "runtime/scene/SegmentedVector.h"
#include "runtime/scene/SharedValue.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace imagin {

// Where a thing came from in the scene source: for warnings at render time.
struct SceneLoc {
  uint32_t locId = 0;     // ir::LocId; the builder's location table resolves it
};

enum class Interpolation : uint8_t { Linear, Cosine, Cubic };
enum class Projection : uint8_t { Perspective, Fisheye, FullFisheye };
enum class Closure : uint8_t { Closed, Open };
enum class Side : uint8_t { Both, SideOnly, CapsOnly };   // application of textures and bumps
enum class LocalBase : uint8_t { Side, Caps };

// ---------------------------------------------------------------- camera, lights, media

struct Camera {
  Vec3 location, lookAt;
  double focal = 0.05, diameter = 0.036, aperture = 0;
  std::optional<double> focus;           // default: |lookAt - location|
  double roll = 0;                       // degrees
  Projection projection = Projection::Perspective;
  SceneLoc loc;
};

struct Light {
  enum class Kind : uint8_t { Ambient, Punctual, Spot, Distant } kind = Kind::Ambient;
  Color color{1, 1, 1};
  double intensity = 1;
  Vec3 location;                         // punctual, spot
  Vec3 lookAt;                           // spot
  Vec3 direction;                        // distant: direction of illumination
  double opening = 0, falloff = 0;       // spot half-angles, degrees
  double dimension = 0;                  // radius (punctual, spot) or apparent angle in degrees (distant)
  double fadeDistance = 1, fadePower = 0.5;
  Interpolation interpolation = Interpolation::Linear;   // spot falloff: Linear or Cosine
  SceneLoc loc;
};

// ---------------------------------------------------------------- maps and noise

struct ColorMap {
  struct Item { double position; Color color; };
  std::vector<Item> items;               // sorted by position (stable: equal positions keep order)
  Interpolation interpolation = Interpolation::Linear;
};

struct HeightMap {
  struct Item { double position; double height; };
  std::vector<Item> items;               // sorted by position
  Interpolation interpolation = Interpolation::Linear;
};

struct Noise {
  double amplitude = 0, periodicity = 0;
  int octaves = 1;                       // 1 … 20
  bool positive = false;                 // range positive (else center)
  Interpolation interpolation = Interpolation::Linear;   // Linear or Cosine
  bool blur = false;
};

struct Background {
  bool isMap = false;
  Color color{0, 0, 0};
  ColorMap map;                          // indexed by (dz + 1) / 2
};

struct Fog {
  bool ground = false;
  Color color;
  double density = 0;
  double threshold = 0, decrease = 1;    // ground fog
  SceneLoc loc;
};

// ---------------------------------------------------------------- materials, textures, bumps

// A decoded texture_bitmap / bumps_bitmap file (runtime/texture/BitmapImage.h).
struct BitmapImage;

struct Material {
  Color diffusion{0.8, 0.8, 0.8};
  Color specular{0.2, 0.2, 0.2};
  Color reflection{0, 0, 0};
  Color transparency{0, 0, 0};
  double angularReflectivity = 0;
  double brightness = 5;
  double refractionIndex = 1;
  double absorptivity = 0;
  double metallicity = 0, metallicityAngular = 0;
};

// The function F(x, y, z) of a color map texture or height map bumps.
struct TextureFunction {
  enum class Kind : uint8_t {
    Identity,          // F = x (no function given)
    Null, DistanceXAxis, DistanceYAxis, DistanceZAxis, DistanceOrigin, DistanceNearInt,
    User,              // `function "…"`: an ir::Function of kind UserFunction
  } kind = Kind::Identity;
  uint32_t userFunction = 0;             // ir::FuncId
  std::vector<double> captures;          // values of the template parameters it reads
};

// What a texture layer other than a solid colour needs besides its first
// colour: the checker's second colour and width, the color map with its
// function and noise, the bitmap. Out of line (TextureLayer::pattern).
struct TexturePattern {
  Color color2;
  double width = 1;                      // checker tile size
  ColorMap map;
  TextureFunction function;
  std::optional<Noise> noise;
  std::string file;                      // bitmap, resolved path
  double resolution = 100;               // pixels per unit
  bool mosaic = false;
  Interpolation interpolation = Interpolation::Linear;
  // Bitmap: the decoded file, shared by every layer naming it, attached by
  // loadSceneBitmaps (runtime/texture/SceneBitmaps.h) to the pattern that
  // layers copied from one another share; null: looked up when rendering.
  mutable std::shared_ptr<const BitmapImage> bitmap;
};

// 48 bytes: the layers of a loop's 10^6 spheres, each its own solid colour,
// were 240 bytes each before the pattern went out of line.
struct TextureLayer {
  enum class Kind : uint8_t { Solid, Checker, SurfaceChecker, ColorMap, SurfaceColorMap, Bitmap } kind;
  enum class Op : uint8_t { Add, Sub, Mul, Only } op = Op::Add;
  Side side = Side::Both;
  SceneLoc loc;
  Color color1;                          // solid: the colour; checker: the first
  SharedValue<Transform> transform;      // textureFromObject is transform->backward
  OutOfLine<TexturePattern> pattern;     // empty for a solid layer
};

// An object's layers, the first in its record (InlineVector.h): most objects
// of a large scene have one.
using TextureLayers = InlineVector<TextureLayer, 1>;

struct BumpsLayer {
  enum class Kind : uint8_t { HeightMap, SurfaceHeightMap, Bitmap } kind;
  Side side = Side::Both;
  HeightMap map;
  TextureFunction function;
  std::optional<Noise> noise;
  SharedValue<Transform> transform;
  std::string file;
  double amplitude = 0;
  double resolution = 100;
  bool mosaic = false;
  Interpolation interpolation = Interpolation::Linear;
  SceneLoc loc;
  std::shared_ptr<const BitmapImage> bitmap;   // as TextureLayer::bitmap
};

// ---------------------------------------------------------------- objects

struct Curve2D {
  enum class Kind : uint8_t { Segment, Quadratic, Spline, Bezier } kind;
  // Points in the order written: segment p0 p1; quadratic p0 control p1;
  // spline control0 p0 p1 control1; bezier p0 control0 control1 p1.
  double x[4] = {0, 0, 0, 0}, y[4] = {0, 0, 0, 0};
  SceneLoc loc;
};

// What only the swept objects carry: the prism and text (extrusions) and the
// sor (a revolution). Out of line (SharedValue.h): 130 bytes that the other
// objects of a large scene would carry empty.
struct Sweep {
  std::vector<Curve2D> curves;           // prism
  std::vector<std::pair<double, double>> profile;   // sor
  double conicFactor = 1;                // prism, text
  std::string text, font;                // text (font: resolved path)
  double spacing = 0;
  uint8_t hAlignment = 0, vAlignment = 0;   // EnumSet::HAlign / VAlign values
};

struct Object {
  enum class Kind : uint8_t {
    Plane, Triangle, Parallelogram, Sphere, Cylinder, Cone, Prism, Sor, Torus,
    Parallelepiped, Box, Pyramid3, Pyramid4, TriangularPrism, Text,
    Composite, Merge, Intersection, Difference, Extraction, Cut,
  } kind;
  // The one-byte fields share the record's first word with the kind (beside
  // the fields they go with, their padding cost 16 bytes a record):
  Closure closure = Closure::Closed;     // the ends of cylinders, cones and swept objects
  bool hasMaterial = false;              // false: the default material
  LocalBase localBase = LocalBase::Side;
  bool shadows = true;
  bool sturm = false;

  // Geometry, in object space, as written. Meaning by kind:
  //   plane: points[0] position, points[1] normal
  //   triangle, parallelogram: points[0..2]
  //   sphere: points[0] center, scalars[0] radius
  //   cylinder: points[0] base, points[1] cap, scalars[0] radius
  //   cone: points[0] base, points[1] cap, scalars[0] base radius, scalars[1] cap radius
  //   prism: points[0] base, points[1] cap, sweep's curves and conicFactor
  //   sor: points[0] base, points[1] cap, sweep's profile (position, distance) pairs
  //   torus: points[0] position, points[1] normal, scalars[0] radius, scalars[1] internal radius
  //   parallelepiped, pyramid3, pyramid4, triangular_prism: points[0..3]
  //   box: points[0] origin, scalars[0..2] length, width, height
  //   text: points[0] first, points[1] second, scalars[0] dimension, sweep's text, font, …
  InlineVector<Vec3, 1> points;
  InlineVector<double, 2> scalars;
  OutOfLine<Sweep> sweep;                // prism, sor, text

  HeapVector<Object> children;           // composite items; CSG: exactly two

  // Resolved modifiers (with hasMaterial, localBase, shadows and sturm above).
  // Out of line (SharedValue.h): most objects of a large scene carry the
  // identity and share one material.
  SharedValue<Transform> worldFromObject;   // composed with every enclosing transform
  SharedValue<Material> material;
  TextureLayers textures;                // empty: white
  HeapVector<BumpsLayer> bumps;
  // Compiled shading (ShaderABI.h), assigned by the code generator; -1: the
  // runtime's generic evaluation of `textures` / `bumps`.
  int32_t textureShader = -1, bumpsShader = -1;
  SceneLoc loc;
};

// ---------------------------------------------------------------- the scene

// The scene's objects: they never move as a script adds more
// (SegmentedVector.h), so a loop of 10^6 spheres is not copied at each growth.
using ObjectList = SegmentedVector<Object>;

struct Scene {
  std::optional<Camera> camera;
  std::vector<Light> lights;
  ObjectList objects;
  Background background;
  std::vector<Fog> fogs;                 // at most one fog and one ground fog in practice
  // What the scene uses, so the renderer and code generator skip the rest.
  struct Features {
    bool fog = false, groundFog = false, transparency = false, reflection = false,
         textures = false, bumps = false, softShadows = false, depthOfField = false,
         csg = false, curved = false;
  } features;
};

// Computes scene.features from its content.
void computeFeatures(Scene &scene);

} // namespace imagin
