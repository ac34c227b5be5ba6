// --emit=scene: the evaluated scene as stable text. lit tests check it, so
// the format below is a contract; change it only together with the tests.
//
// One line per item, in this order: the camera, the lights, the background,
// the fogs, the objects (children of composites and CSG follow their parent,
// indented two more spaces), and a closing `features` line. Numbers are in
// shortest round-trip form (-0 as 0), vectors `[x, y, z]`, 2D points
// `[x, y]`, colors `(r, g, b)`, strings in double quotes with `"`, `\` and
// bytes outside printable ASCII written as `\ddd` (three decimal digits).
//
//   camera location V look_at V focal N diameter N aperture N focus N roll N projection P
//       (focus: the one given, else the distance from location to look_at)
//   light ambient color C intensity N
//   light punctual color C intensity N location V dimension N fade_dist N fade_pow N
//   light spot color C intensity N location V look_at V opening N falloff N dimension N
//       fade_dist N fade_pow N interpolation I                        (one line)
//   light distant color C intensity N direction V dimension N
//   background color C            |  background colormap interpolation I   + item lines
//   fog color C density N
//   ground_fog color C density N threshold N decrease N
//   object KIND GEOMETRY [transform M] material default|custom texture white|layers N
//       [bumps layers N] [local_base caps] [shadows off] [sturm on]     (one line)
//   features WORD… | features none
//
// GEOMETRY by kind:
//   plane           position V normal V
//   triangle, parallelogram                          point1 V point2 V point3 V
//   sphere          center V radius N
//   cylinder        base V cap V radius N closure close|open
//   cone            base V cap V base_radius N cap_radius N closure W
//   prism           base V cap V closure W conic_factor N curves N
//   sor             base V cap V closure W points N
//   torus           position V normal V radius N internal_radius N
//   parallelepiped, pyramid3, pyramid4, triangular_prism
//                   point1 V point2 V point3 V point4 V
//   box             origin V length N width N height N
//   text            string S font S first V second V dimension N closure W
//                   conic_factor N spacing N h_alignment W v_alignment W
//   composite, merge, intersection, difference, extraction, cut   (nothing)
// M, a transform that is not the identity: `[m00, m01, m02, m03; m10, …, m13; m20, …, m23]`,
// the rows of the 3x4 matrix of worldFromObject (for layers: objectFromTexture),
// separated by semicolons (not nested brackets: `[[` starts a FileCheck variable).
//
// Continuation lines of an object, indented two spaces more than the object,
// before its children:
//   material diffusion C specular C reflection C transparency C angular_reflectivity N
//       brightness N refraction_index N absorptivity N metallicity N metallicity_angular N
//                                                          (only for `material custom`)
//   texture OP SIDE solid color C [transform M]
//   texture OP SIDE checker|surface_checker color1 C color2 C width N [transform M]
//   texture OP SIDE colormap|surface_colormap interpolation I function F [NOISE] [transform M]
//   texture OP SIDE bitmap file S resolution N mosaic on|off interpolation I [transform M]
//   bumps SIDE heightmap|surface_heightmap interpolation I function F [NOISE] [transform M]
//   bumps SIDE bitmap file S amplitude N resolution N mosaic on|off interpolation I [transform M]
//   curve segment|quadratic|spline|bezier P P [P P]   (prism; points in the order written)
//   point N N                                          (sor: position, distance)
// and, two more spaces in, the items of a color map (`item N C`) or height map
// (`item N N`) under their layer or background.
//   OP: add|sub|mul|only   SIDE: both|side|caps   I: linear|cosine|cubic
//   F: x (no function) | null | distance_x_axis | … | distance_near_int | user N [captures (a, b, …)]
//   NOISE: noise amplitude N periodicity N octaves N range center|positive
//          interpolation I blur on|off
#include "runtime/scene/SceneDump.h"

#include "runtime/abi/ScriptErrors.h"

#include <string>

namespace imagin {
namespace {

const char *interpName(Interpolation i) {
  switch (i) {
  case Interpolation::Linear: return "linear";
  case Interpolation::Cosine: return "cosine";
  case Interpolation::Cubic: return "cubic";
  }
  return "linear";
}

const char *sideName(Side s) {
  switch (s) {
  case Side::Both: return "both";
  case Side::SideOnly: return "side";
  case Side::CapsOnly: return "caps";
  }
  return "both";
}

const char *opName(TextureLayer::Op op) {
  switch (op) {
  case TextureLayer::Op::Add: return "add";
  case TextureLayer::Op::Sub: return "sub";
  case TextureLayer::Op::Mul: return "mul";
  case TextureLayer::Op::Only: return "only";
  }
  return "add";
}

const char *kindName(Object::Kind k) {
  switch (k) {
  case Object::Kind::Plane: return "plane";
  case Object::Kind::Triangle: return "triangle";
  case Object::Kind::Parallelogram: return "parallelogram";
  case Object::Kind::Sphere: return "sphere";
  case Object::Kind::Cylinder: return "cylinder";
  case Object::Kind::Cone: return "cone";
  case Object::Kind::Prism: return "prism";
  case Object::Kind::Sor: return "sor";
  case Object::Kind::Torus: return "torus";
  case Object::Kind::Parallelepiped: return "parallelepiped";
  case Object::Kind::Box: return "box";
  case Object::Kind::Pyramid3: return "pyramid3";
  case Object::Kind::Pyramid4: return "pyramid4";
  case Object::Kind::TriangularPrism: return "triangular_prism";
  case Object::Kind::Text: return "text";
  case Object::Kind::Composite: return "composite";
  case Object::Kind::Merge: return "merge";
  case Object::Kind::Intersection: return "intersection";
  case Object::Kind::Difference: return "difference";
  case Object::Kind::Extraction: return "extraction";
  case Object::Kind::Cut: return "cut";
  }
  return "?";
}

const char *functionName(TextureFunction::Kind k) {
  switch (k) {
  case TextureFunction::Kind::Identity: return "x";
  case TextureFunction::Kind::Null: return "null";
  case TextureFunction::Kind::DistanceXAxis: return "distance_x_axis";
  case TextureFunction::Kind::DistanceYAxis: return "distance_y_axis";
  case TextureFunction::Kind::DistanceZAxis: return "distance_z_axis";
  case TextureFunction::Kind::DistanceOrigin: return "distance_origin";
  case TextureFunction::Kind::DistanceNearInt: return "distance_near_int";
  case TextureFunction::Kind::User: return "user";
  }
  return "x";
}

class Printer {
public:
  explicit Printer(std::ostream &out) : out_(out) {}

  std::string num(double v) { return formatNumber(v); }
  std::string vec(Vec3 v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }
  std::string col(Color c) { return "(" + num(c.x) + ", " + num(c.y) + ", " + num(c.z) + ")"; }
  std::string point2(double x, double y) { return "[" + num(x) + ", " + num(y) + "]"; }
  std::string onOff(bool b) { return b ? "on" : "off"; }
  std::string quoted(const std::string &s) {
    std::string q = "\"";
    for (unsigned char c : s) {
      if (c == '"' || c == '\\' || c < 32 || c > 126) {
        char buf[5] = {'\\', char('0' + c / 100), char('0' + c / 10 % 10), char('0' + c % 10), 0};
        q += buf;
      } else {
        q += static_cast<char>(c);
      }
    }
    return q + "\"";
  }
  // Rows separated by semicolons inside one pair of brackets: `[[` would
  // read as a variable in FileCheck patterns.
  std::string matrix(const Affine &a) {
    std::string s = "[";
    for (int r = 0; r < 3; ++r) {
      if (r) s += "; ";
      for (int c = 0; c < 4; ++c) s += (c ? ", " : "") + num(a.m[r][c]);
    }
    return s + "]";
  }
  std::string transformSuffix(const Transform &t) {
    return t.isIdentity() ? "" : " transform " + matrix(t.forward);
  }

  void line(int indent, const std::string &text) { out_ << std::string(indent, ' ') << text << '\n'; }

  void camera(const Camera &c) {
    double focus = c.focus ? *c.focus : length(c.lookAt - c.location);
    const char *proj = c.projection == Projection::Perspective ? "perspective"
                       : c.projection == Projection::Fisheye   ? "fisheye"
                                                               : "fullfisheye";
    line(0, "camera location " + vec(c.location) + " look_at " + vec(c.lookAt) + " focal " + num(c.focal) +
                " diameter " + num(c.diameter) + " aperture " + num(c.aperture) + " focus " + num(focus) +
                " roll " + num(c.roll) + " projection " + proj);
  }

  void light(const Light &l) {
    std::string s = "light ";
    std::string common = " color " + col(l.color) + " intensity " + num(l.intensity);
    std::string fade = " fade_dist " + num(l.fadeDistance) + " fade_pow " + num(l.fadePower);
    switch (l.kind) {
    case Light::Kind::Ambient: s += "ambient" + common; break;
    case Light::Kind::Punctual:
      s += "punctual" + common + " location " + vec(l.location) + " dimension " + num(l.dimension) + fade;
      break;
    case Light::Kind::Spot:
      s += "spot" + common + " location " + vec(l.location) + " look_at " + vec(l.lookAt) + " opening " +
           num(l.opening) + " falloff " + num(l.falloff) + " dimension " + num(l.dimension) + fade +
           " interpolation " + interpName(l.interpolation);
      break;
    case Light::Kind::Distant:
      s += "distant" + common + " direction " + vec(l.direction) + " dimension " + num(l.dimension);
      break;
    }
    line(0, s);
  }

  void colorItems(int indent, const ColorMap &m) {
    for (const auto &it : m.items) line(indent, "item " + num(it.position) + " " + col(it.color));
  }
  void heightItems(int indent, const HeightMap &m) {
    for (const auto &it : m.items) line(indent, "item " + num(it.position) + " " + num(it.height));
  }

  void background(const Background &b) {
    if (!b.isMap) return line(0, "background color " + col(b.color));
    line(0, std::string("background colormap interpolation ") + interpName(b.map.interpolation));
    colorItems(2, b.map);
  }

  void fog(const Fog &f) {
    if (f.ground)
      line(0, "ground_fog color " + col(f.color) + " density " + num(f.density) + " threshold " +
                  num(f.threshold) + " decrease " + num(f.decrease));
    else
      line(0, "fog color " + col(f.color) + " density " + num(f.density));
  }

  std::string function(const TextureFunction &f) {
    std::string s = std::string(" function ") + functionName(f.kind);
    if (f.kind == TextureFunction::Kind::User) {
      s += " " + std::to_string(f.userFunction);
      if (!f.captures.empty()) {
        s += " captures (";
        for (size_t i = 0; i < f.captures.size(); ++i) s += (i ? ", " : "") + num(f.captures[i]);
        s += ")";
      }
    }
    return s;
  }
  std::string noise(const std::optional<Noise> &n) {
    if (!n) return "";
    return " noise amplitude " + num(n->amplitude) + " periodicity " + num(n->periodicity) + " octaves " +
           std::to_string(n->octaves) + " range " + (n->positive ? "positive" : "center") +
           " interpolation " + interpName(n->interpolation) + " blur " + onOff(n->blur);
  }

  void texture(int indent, const TextureLayer &L) {
    std::string s = std::string("texture ") + opName(L.op) + " " + sideName(L.side) + " ";
    const TexturePattern &p = *L.pattern;
    switch (L.kind) {
    case TextureLayer::Kind::Solid: s += "solid color " + col(L.color1); break;
    case TextureLayer::Kind::Checker:
    case TextureLayer::Kind::SurfaceChecker:
      s += std::string(L.kind == TextureLayer::Kind::Checker ? "checker" : "surface_checker") + " color1 " +
           col(L.color1) + " color2 " + col(p.color2) + " width " + num(p.width);
      break;
    case TextureLayer::Kind::ColorMap:
    case TextureLayer::Kind::SurfaceColorMap:
      s += std::string(L.kind == TextureLayer::Kind::ColorMap ? "colormap" : "surface_colormap") +
           " interpolation " + interpName(p.map.interpolation) + function(p.function) + noise(p.noise);
      break;
    case TextureLayer::Kind::Bitmap:
      s += "bitmap file " + quoted(p.file) + " resolution " + num(p.resolution) + " mosaic " + onOff(p.mosaic) +
           " interpolation " + interpName(p.interpolation);
      break;
    }
    line(indent, s + transformSuffix(L.transform));
    if (L.kind == TextureLayer::Kind::ColorMap || L.kind == TextureLayer::Kind::SurfaceColorMap)
      colorItems(indent + 2, p.map);
  }

  void bumps(int indent, const BumpsLayer &L) {
    std::string s = std::string("bumps ") + sideName(L.side) + " ";
    if (L.kind == BumpsLayer::Kind::Bitmap)
      s += "bitmap file " + quoted(L.file) + " amplitude " + num(L.amplitude) + " resolution " +
           num(L.resolution) + " mosaic " + onOff(L.mosaic) + " interpolation " + interpName(L.interpolation);
    else
      s += std::string(L.kind == BumpsLayer::Kind::HeightMap ? "heightmap" : "surface_heightmap") +
           " interpolation " + interpName(L.map.interpolation) + function(L.function) + noise(L.noise);
    line(indent, s + transformSuffix(L.transform));
    if (L.kind != BumpsLayer::Kind::Bitmap) heightItems(indent + 2, L.map);
  }

  std::string closure(const Object &o) { return o.closure == Closure::Open ? " closure open" : " closure close"; }
  std::string pt(const Object &o, size_t i) { return i < o.points.size() ? vec(o.points[i]) : vec({}); }
  std::string sc(const Object &o, size_t i) { return i < o.scalars.size() ? num(o.scalars[i]) : num(0); }

  std::string geometry(const Object &o) {
    using K = Object::Kind;
    switch (o.kind) {
    case K::Plane:
    case K::Torus: {
      std::string s = " position " + pt(o, 0) + " normal " + pt(o, 1);
      if (o.kind == K::Torus) s += " radius " + sc(o, 0) + " internal_radius " + sc(o, 1);
      return s;
    }
    case K::Triangle:
    case K::Parallelogram: return " point1 " + pt(o, 0) + " point2 " + pt(o, 1) + " point3 " + pt(o, 2);
    case K::Sphere: return " center " + pt(o, 0) + " radius " + sc(o, 0);
    case K::Cylinder: return " base " + pt(o, 0) + " cap " + pt(o, 1) + " radius " + sc(o, 0) + closure(o);
    case K::Cone:
      return " base " + pt(o, 0) + " cap " + pt(o, 1) + " base_radius " + sc(o, 0) + " cap_radius " + sc(o, 1) +
             closure(o);
    case K::Prism:
      return " base " + pt(o, 0) + " cap " + pt(o, 1) + closure(o) + " conic_factor " + num(o.sweep->conicFactor) +
             " curves " + std::to_string(o.sweep->curves.size());
    case K::Sor:
      return " base " + pt(o, 0) + " cap " + pt(o, 1) + closure(o) + " points " + std::to_string(o.sweep->profile.size());
    case K::Parallelepiped:
    case K::Pyramid3:
    case K::Pyramid4:
    case K::TriangularPrism:
      return " point1 " + pt(o, 0) + " point2 " + pt(o, 1) + " point3 " + pt(o, 2) + " point4 " + pt(o, 3);
    case K::Box:
      return " origin " + pt(o, 0) + " length " + sc(o, 0) + " width " + sc(o, 1) + " height " + sc(o, 2);
    case K::Text: {
      static const char *h[] = {"none", "left", "right", "center"};
      static const char *v[] = {"none", "top", "bottom", "center"};
      return " string " + quoted(o.sweep->text) + " font " + quoted(o.sweep->font) + " first " + pt(o, 0) + " second " +
             pt(o, 1) + " dimension " + sc(o, 0) + closure(o) + " conic_factor " + num(o.sweep->conicFactor) +
             " spacing " + num(o.sweep->spacing) + " h_alignment " + h[o.sweep->hAlignment % 4] + " v_alignment " +
             v[o.sweep->vAlignment % 4];
    }
    default: return "";
    }
  }

  void object(int indent, const Object &o) {
    std::string s = std::string("object ") + kindName(o.kind) + geometry(o) + transformSuffix(o.worldFromObject);
    s += o.hasMaterial ? " material custom" : " material default";
    s += o.textures.empty() ? " texture white" : " texture layers " + std::to_string(o.textures.size());
    if (!o.bumps.empty()) s += " bumps layers " + std::to_string(o.bumps.size());
    if (o.localBase == LocalBase::Caps) s += " local_base caps";
    if (!o.shadows) s += " shadows off";
    if (o.sturm) s += " sturm on";
    line(indent, s);
    int in = indent + 2;
    if (o.hasMaterial) {
      const Material &m = o.material;
      line(in, "material diffusion " + col(m.diffusion) + " specular " + col(m.specular) + " reflection " +
                   col(m.reflection) + " transparency " + col(m.transparency) + " angular_reflectivity " +
                   num(m.angularReflectivity) + " brightness " + num(m.brightness) + " refraction_index " +
                   num(m.refractionIndex) + " absorptivity " + num(m.absorptivity) + " metallicity " +
                   num(m.metallicity) + " metallicity_angular " + num(m.metallicityAngular));
    }
    for (const TextureLayer &L : o.textures) texture(in, L);
    for (const BumpsLayer &L : o.bumps) bumps(in, L);
    for (const Curve2D &c : o.sweep->curves) {
      static const char *names[] = {"segment", "quadratic", "spline", "bezier"};
      int count = c.kind == Curve2D::Kind::Segment ? 2 : c.kind == Curve2D::Kind::Quadratic ? 3 : 4;
      std::string t = std::string("curve ") + names[static_cast<int>(c.kind) % 4];
      for (int i = 0; i < count; ++i) t += " " + point2(c.x[i], c.y[i]);
      line(in, t);
    }
    for (const auto &p : o.sweep->profile) line(in, "point " + num(p.first) + " " + num(p.second));
    for (const Object &c : o.children) object(in, c);
  }

  void features(const Scene::Features &f) {
    std::string s;
    auto add = [&](bool on, const char *name) {
      if (on) s += std::string(" ") + name;
    };
    add(f.fog, "fog");
    add(f.groundFog, "ground_fog");
    add(f.transparency, "transparency");
    add(f.reflection, "reflection");
    add(f.textures, "textures");
    add(f.bumps, "bumps");
    add(f.softShadows, "soft_shadows");
    add(f.depthOfField, "depth_of_field");
    add(f.csg, "csg");
    add(f.curved, "curved");
    line(0, "features" + (s.empty() ? std::string(" none") : s));
  }

private:
  std::ostream &out_;
};

} // namespace

void dumpScene(const Scene &scene, std::ostream &out) {
  Printer p(out);
  if (scene.camera) p.camera(*scene.camera);
  for (const Light &l : scene.lights) p.light(l);
  p.background(scene.background);
  for (const Fog &f : scene.fogs) p.fog(f);
  for (const Object &o : scene.objects) p.object(0, o);
  p.features(scene.features);
}

} // namespace imagin
