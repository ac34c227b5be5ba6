// What `sturm on` costs a whole scene, the issue's own measure ("a torus
// scene with sturm on must cost at most 2x the same scene with sturm off"):
// small scenes with a curved object on a plane under a point light (camera
// rays, shadow rays, shading, the BVH: everything a render does), rendered
// by the tracer with sturm off and on, interleaved, best of several rounds,
// on one thread; the time is the renderer's own render phase (RenderStats).
// The per-intersection figures are solvers_bench's; this is the scene view.
//
// Usage: curved_scene_bench [rounds] [width]   (default 5 rounds, 320 x 240)
#include "BezierBlob.h"
#include "runtime/render/Renderer.h"
#include "runtime/scene/Scene.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace imagin;

namespace {

Object plane() {
  Object o{};
  o.kind = Object::Kind::Plane;
  o.points = {{0, 0, 0}, {0, 0, 1}};
  return o;
}

Object torus(double R, double r, bool sturm) {
  Object o{};
  o.kind = Object::Kind::Torus;
  o.points = {{0, 0, r + 0.05}, {0.2, -0.3, 1}};
  o.scalars = {R, r};
  o.sturm = sturm;
  return o;
}

Object sor(bool sturm) {
  Object o{};
  o.kind = Object::Kind::Sor;
  o.points = {{0, 0, 0}, {0, 0, 1.4}};
  o.sweep.edit().profile = {{-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194}, {1, 0.287}, {1.034, 0.468}};
  o.sturm = sturm;
  return o;
}

Object prism(bool sturm) {
  Object o{};
  o.kind = Object::Kind::Prism;
  o.points = {{0, 0, 0}, {0, 0, 0.8}};
  o.sweep.edit().curves = bezierBlob();
  o.sweep.edit().conicFactor = 0.5;
  o.sturm = sturm;
  return o;
}

Scene scene(Object object) {
  Scene s;
  Camera cam;
  cam.location = {0.3, -3.2, 1.6};
  cam.lookAt = {0, 0, 0.3};
  cam.focal = 0.05;
  s.camera = cam;
  Light l;
  l.kind = Light::Kind::Punctual;
  l.location = {2, -2, 4};
  l.intensity = 1;
  s.lights = {l};
  s.objects = {plane(), std::move(object)};
  s.background.color = {0.1, 0.1, 0.3};
  computeFeatures(s);
  return s;
}

double renderSeconds(const Scene &s, int width, const std::string &path) {
  RenderOptions options;
  options.width = width;
  options.height = width * 3 / 4;
  options.threads = 1;
  options.quiet = true;
  options.output = path;
  std::string error;
  RenderStats stats;
  if (!render(s, options, error, &stats)) {
    std::fprintf(stderr, "render failed: %s\n", error.c_str());
    std::exit(1);
  }
  return stats.renderSeconds;
}

} // namespace

int main(int argc, char **argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int width = argc > 2 ? std::max(16, std::atoi(argv[2])) : 320;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("imagin_scene_bench_" + std::to_string(getpid()) + ".png")).string();
  struct Case {
    const char *name;
    Scene off, on;
  };
  std::vector<Case> cases;
  cases.push_back({"torus r/R=0.3", scene(torus(1, 0.3, false)), scene(torus(1, 0.3, true))});
  cases.push_back({"torus r/R=0.01", scene(torus(1, 0.01, false)), scene(torus(1, 0.01, true))});
  cases.push_back({"sor (reference example)", scene(sor(false)), scene(sor(true))});
  cases.push_back({"prism (bezier, conic 0.5)", scene(prism(false)), scene(prism(true))});
  for (const Case &c : cases) {
    double off = 1e300, on = 1e300;
    for (int round = 0; round < rounds; ++round) {
      off = std::min(off, renderSeconds(c.off, width, path));
      on = std::min(on, renderSeconds(c.on, width, path));
    }
    std::printf("%-26s scene %dx%d, 1 thread: sturm off %8.2f ms  on %8.2f ms  (on/off %4.2fx)\n", c.name, width,
                width * 3 / 4, off * 1e3, on * 1e3, on / off);
  }
  std::filesystem::remove(path);
  return 0;
}
