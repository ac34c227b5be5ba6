// Scene construction, rendering and figures of the stress suite.
#include "tests/stress/StressSupport.h"

#include "runtime/render/CameraModel.h"
#include "runtime/render/Integrator.h"
#include "runtime/render/Renderer.h"
#include "runtime/render/SceneGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace imagin::stress {

Object torus(Vec3 centre, Vec3 normal, double R, double r, bool sturm) {
  Object o{};
  o.kind = Object::Kind::Torus;
  o.points = {centre, normal};
  o.scalars = {R, r};
  o.sturm = sturm;
  return o;
}

Object sor(Vec3 base, Vec3 cap, std::vector<std::pair<double, double>> profile, bool sturm) {
  Object o{};
  o.kind = Object::Kind::Sor;
  o.points = {base, cap};
  o.sweep.edit().profile = std::move(profile);
  o.sturm = sturm;
  return o;
}

Object prism(Vec3 base, Vec3 cap, std::vector<Curve2D> curves, double conic, bool sturm) {
  Object o{};
  o.kind = Object::Kind::Prism;
  o.points = {base, cap};
  o.sweep.edit().curves = std::move(curves);
  o.sweep.edit().conicFactor = conic;
  o.sturm = sturm;
  return o;
}

Object text(const std::string &s, Vec3 first, Vec3 second, double dimension, double spacing, uint8_t hAlign,
            uint8_t vAlign, double conic) {
  Object o{};
  o.kind = Object::Kind::Text;
  Sweep &sweep = o.sweep.edit();
  sweep.text = s;
  sweep.font = IMAGIN_TEST_FONT;
  o.points = {first, second};
  o.scalars = {dimension};
  sweep.spacing = spacing;
  sweep.hAlignment = hAlign;
  sweep.vAlignment = vAlign;
  sweep.conicFactor = conic;
  return o;
}

Object plane(Vec3 point, Vec3 normal) {
  Object o{};
  o.kind = Object::Kind::Plane;
  o.points = {point, normal};
  return o;
}

Object csg(Object::Kind kind, Object a, Object b) {
  Object o{};
  o.kind = kind;
  o.children = {std::move(a), std::move(b)};
  return o;
}

Curve2D segment(double x0, double y0, double x1, double y1) {
  Curve2D c{};
  c.kind = Curve2D::Kind::Segment;
  c.x[0] = x0, c.y[0] = y0, c.x[1] = x1, c.y[1] = y1;
  return c;
}

Curve2D quadratic(double x0, double y0, double cx, double cy, double x1, double y1) {
  Curve2D c{};
  c.kind = Curve2D::Kind::Quadratic;
  c.x[0] = x0, c.y[0] = y0, c.x[1] = cx, c.y[1] = cy, c.x[2] = x1, c.y[2] = y1;
  return c;
}

Curve2D bezier(double x0, double y0, double c0x, double c0y, double c1x, double c1y, double x1, double y1) {
  Curve2D c{};
  c.kind = Curve2D::Kind::Bezier;
  c.x[0] = x0, c.y[0] = y0, c.x[1] = c0x, c.y[1] = c0y, c.x[2] = c1x, c.y[2] = c1y, c.x[3] = x1, c.y[3] = y1;
  return c;
}

Curve2D spline(double x[4], double y[4]) {
  Curve2D c{};
  c.kind = Curve2D::Kind::Spline;
  for (int k = 0; k < 4; ++k) c.x[k] = x[k], c.y[k] = y[k];
  return c;
}

std::vector<std::pair<double, double>> referenceSorProfile() {
  return {{-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194}, {1, 0.287}, {1.034, 0.468}};
}

Camera camera(Vec3 location, Vec3 lookAt, double focal) {
  Camera c;
  c.location = location;
  c.lookAt = lookAt;
  c.focal = focal;
  return c;
}

Light pointLight(Vec3 at, double intensity) {
  Light l;
  l.kind = Light::Kind::Punctual;
  l.location = at;
  l.intensity = intensity;
  l.fadePower = 0;   // no fading with distance: the same picture at every scale
  return l;
}

Light ambientLight(double intensity) {
  Light l;
  l.kind = Light::Kind::Ambient;
  l.intensity = intensity;
  return l;
}

Light distantLight(Vec3 direction) {
  Light l;
  l.kind = Light::Kind::Distant;
  l.direction = direction;
  return l;
}

Scene makeScene(Camera cam, std::vector<Light> lights, std::vector<Object> objects) {
  Scene s;
  s.camera = cam;
  s.lights = std::move(lights);
  s.objects = std::move(objects);
  s.background.color = {0.1, 0.1, 0.3};
  computeFeatures(s);
  return s;
}

namespace {

void transformObject(Object &o, double scale, Vec3 offset) {
  auto P = [&](Vec3 p) { return p * scale + offset; };
  switch (o.kind) {
  case Object::Kind::Torus:
    o.points[0] = P(o.points[0]);   // points[1] is a direction
    for (double &s : o.scalars) s *= scale;
    break;
  case Object::Kind::Plane: o.points[0] = P(o.points[0]); break;
  case Object::Kind::Prism:
    for (Vec3 &p : o.points) p = P(p);
    for (Curve2D &c : o.sweep.edit().curves)
      for (int k = 0; k < 4; ++k) c.x[k] *= scale, c.y[k] *= scale;
    break;
  case Object::Kind::Sor:
    for (Vec3 &p : o.points) p = P(p);
    for (auto &pt : o.sweep.edit().profile) pt.second *= scale;   // positions are rescaled to the height anyway
    break;
  case Object::Kind::Text:
    for (Vec3 &p : o.points) p = P(p);
    o.scalars[0] *= scale;
    o.sweep.edit().spacing *= 1;   // in em: scales with the dimension already
    break;
  case Object::Kind::Sphere:
    o.points[0] = P(o.points[0]);
    o.scalars[0] *= scale;
    break;
  default:
    for (Vec3 &p : o.points) p = P(p);
    break;
  }
  for (Object &c : o.children) transformObject(c, scale, offset);
}

} // namespace

Scene transformScene(const Scene &scene, double scale, Vec3 offset) {
  Scene s = scene;
  s.camera->location = s.camera->location * scale + offset;
  s.camera->lookAt = s.camera->lookAt * scale + offset;
  for (Light &l : s.lights) {
    l.location = l.location * scale + offset;
    l.lookAt = l.lookAt * scale + offset;
  }
  for (Object &o : s.objects) transformObject(o, scale, offset);
  return s;
}

Image renderPicture(const Scene &scene, int width, int height, bool reference) {
  ReferenceMode mode(reference);
  static int counter = 0;
  std::string path = (std::filesystem::temp_directory_path() /
                      ("imagin_stress_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".png"))
                         .string();
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.threads = 2;
  options.quiet = true;
  options.pngDepth = 16;
  options.output = path;
  std::string error;
  Image image;
  if (!render(scene, options, error)) {
    report("render failed: " + error);
    return image;
  }
  if (!readPng(path, image, error)) report("cannot read back " + path + ": " + error);
  // IMAGIN_STRESS_KEEP=1 keeps the pictures (their paths are reported) to look at.
  if (std::getenv("IMAGIN_STRESS_KEEP")) report("picture " + path + (reference ? " (reference)" : ""));
  else std::filesystem::remove(path);
  return image;
}

IdMap castIds(const Scene &scene, int width, int height, bool reference) {
  ReferenceMode mode(reference);
  IdMap map;
  map.width = width;
  map.height = height;
  SceneGeometry geometry;
  geometry.build(scene.objects, {});
  CameraModel cam;
  std::string error;
  if (!cam.setup(*scene.camera, width, height, error)) return map;
  SolverStats before = threadSolverStats();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Ray ray;
      int id = -1;
      SceneHit hit;
      if (cam.primaryRay(x + 0.5, y + 0.5, {0.5, 0.5}, ray) &&
          geometry.nearest(ray, 0, std::numeric_limits<double>::infinity(), hit) && hit.leaf)
        id = int(hit.leaf->id);
      map.ids.push_back(id);
    }
  SolverStats after = threadSolverStats();
  map.solverCalls = after.calls - before.calls;
  map.fallbacks = after.fallbacks - before.fallbacks;
  return map;
}

ShadowCount shadowAcne(const Scene &scene, int width, int height, Vec3 toLight) {
  ShadowCount count;
  SceneGeometry geometry;
  geometry.build(scene.objects, {});
  CameraModel cam;
  std::string error;
  if (!cam.setup(*scene.camera, width, height, error)) return count;
  const double inf = std::numeric_limits<double>::infinity();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Ray ray;
      SceneHit hit;
      if (!cam.primaryRay(x + 0.5, y + 0.5, {0.5, 0.5}, ray) || !geometry.nearest(ray, 0, inf, hit) || !hit.leaf)
        continue;
      // As Integrator::shade: the hit, its normal facing the viewer, and the
      // offset point the shadow ray leaves from.
      const Leaf &leaf = *hit.leaf;
      Vec3 p = ray.at(hit.t);
      Vec3 pObject = leaf.identity ? p : leaf.toObject(ray).at(hit.t);
      SurfacePoint sp = leaf.shape->surface(pObject, hit.hit);
      Vec3 n = normalize(leaf.identity ? sp.normal : leaf.worldFromObject().normal(sp.normal));
      if (hit.flip) n = -n;
      Vec3 facing = dot(n, ray.dir) < 0 ? n : -n;
      if (dot(facing, toLight) <= 0) continue;   // not lit
      ++count.lit;
      Vec3 outside = p + facing * surfaceOffset(p, hit.t);
      Color t = geometry.transmittance({outside, toLight}, 0, inf);
      if (std::fmax(t.x, std::fmax(t.y, t.z)) <= 0) ++count.blocked;
    }
  return count;
}

int differingPixels(const Image &a, const Image &b, double tolerance) {
  if (a.width != b.width || a.height != b.height) return a.width * a.height + 1;
  int n = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    Color d = a.pixels[i] - b.pixels[i];
    if (std::fabs(d.x) > tolerance || std::fabs(d.y) > tolerance || std::fabs(d.z) > tolerance) ++n;
  }
  return n;
}

namespace {

bool isSpeckle(const Image &im, int x, int y) {
  if (x == 0 || y == 0 || x + 1 >= im.width || y + 1 >= im.height) return false;
  for (int c = 0; c < 3; ++c) {
    double v[9];
    int k = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) v[k++] = im.at(x + dx, y + dy)[c];
    std::nth_element(v, v + 4, v + 9);
    if (std::fabs(im.at(x, y)[c] - v[4]) > 0.25) return true;
  }
  return false;
}

} // namespace

int speckles(const Image &image, const Image &reference) {
  if (image.width != reference.width || image.height != reference.height) return image.width * image.height + 1;
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (isSpeckle(image, x, y) && !isSpeckle(reference, x, y)) ++n;
  return n;
}

int idMismatches(const IdMap &a, const IdMap &b) {
  if (a.ids.size() != b.ids.size()) return int(std::max(a.ids.size(), b.ids.size()));
  int n = 0;
  for (size_t i = 0; i < a.ids.size(); ++i) n += a.ids[i] != b.ids[i];
  return n;
}

int holes(const IdMap &a, const IdMap &reference) {
  if (a.ids.size() != reference.ids.size()) return int(reference.ids.size());
  int n = 0;
  for (size_t i = 0; i < a.ids.size(); ++i) n += a.ids[i] < 0 && reference.ids[i] >= 0;
  return n;
}

void report(const std::string &line) {
  std::printf("[stress] %s\n", line.c_str());
  std::fflush(stdout);
}

} // namespace imagin::stress
