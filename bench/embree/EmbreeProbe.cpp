// The runtime's BVH against Embree 3 on the same rays (issue 7).
//
// Scene: the suite's 10^4-sphere field (bench/scenes/spheres_1e4.img, rebuilt
// here as Scene data) or, with --cloud N, N random spheres (bench/scale).
// Rays: one primary ray per pixel center of a 640x480 picture, then one
// shadow ray towards the sun from every primary hit (the same origins and
// directions for both). Shading is excluded: the runtime answers
// SceneGeometry::nearest() and SceneGeometry::transmittance() (what the tracer
// calls), Embree rtcIntersect1() and rtcOccluded1(), single rays, on
// `--threads` threads (default 2) taking chunks of 256 rays. Rates are rays
// per second of thread CPU time per thread (the machine is shared: wall time
// would measure the load).
//
// The sphere set also runs alone (no floor), with the traversal this CPU gets
// and with the SSE2 one. Embree runs twice: built-in sphere points (RTC_GEOMETRY_TYPE_SPHERE_POINT,
// float) and user-geometry spheres (the runtime's double-precision test in a
// callback); the floor is two triangles. The best of `--repeat` runs is kept.
//
//   embree_probe [--cloud N] [--threads T] [--width W --height H] [--repeat R]
#include "SphereField.h"

#include "runtime/render/CameraModel.h"
#include "runtime/accel/SphereSet.h"
#include "runtime/render/SceneGeometry.h"

#include <embree3/rtcore.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>
#include <vector>

using namespace imagin;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// bench/scenes/spheres_1e4.img: a 100 x 100 field of small spheres over a floor.
Scene suiteField() {
  Scene s;
  Camera c;
  c.location = {0, -28, 7};
  c.lookAt = {0, 5, 0};
  c.focal = 0.045;
  s.camera = c;
  Light sun;
  sun.kind = Light::Kind::Distant;
  sun.direction = {-0.6, 0.8, -1};
  s.lights = {sun};
  const int n = 100;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double x = (i - (n - 1) / 2.0) * 0.5, y = (j - (n - 1) / 2.0) * 0.5;
      double r = 0.12 + 0.1 * (0.5 + 0.5 * std::sin(i * 0.37 + j * 0.23));
      Object o;
      o.kind = Object::Kind::Sphere;
      o.points = {{x, y, r}};
      o.scalars = {r};
      s.objects.push_back(std::move(o));
    }
  }
  Object floor;
  floor.kind = Object::Kind::Plane;
  floor.points = {{0, 0, 0}, {0, 0, 1}};
  s.objects.push_back(floor);
  return s;
}

struct Spheres {
  std::vector<double> data;   // x y z r
};

double threadCpu() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// Runs f(i) for i in [0, n) on `threads` threads, chunks of 256. Returns the
// threads' CPU seconds divided by their number: the wall time they would take
// on cores of their own (the machine is shared, so wall time measures the
// neighbours as much as the code). Embree's intersection calls run on the
// calling thread, so both sides are measured alike.
template <class F> double parallelFor(size_t n, int threads, F f) {
  std::atomic<size_t> next{0};
  std::vector<double> cpu(size_t(threads), 0);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) {
    pool.emplace_back([&, k] {
      double c0 = threadCpu();
      for (;;) {
        size_t b = next.fetch_add(256);
        if (b >= n) break;
        size_t e = std::min(n, b + 256);
        for (size_t i = b; i < e; ++i) f(i);
      }
      cpu[size_t(k)] = threadCpu() - c0;
    });
  }
  for (auto &t : pool) t.join();
  double total = 0;
  for (double c : cpu) total += c;
  return total / threads;
}

// User-geometry spheres: the runtime's arithmetic in double precision.
void sphereBounds(const RTCBoundsFunctionArguments *args) {
  const Spheres &s = *static_cast<const Spheres *>(args->geometryUserPtr);
  const double *d = &s.data[4 * args->primID];
  RTCBounds *b = args->bounds_o;
  b->lower_x = std::nextafter(float(d[0] - d[3]), -INFINITY);
  b->lower_y = std::nextafter(float(d[1] - d[3]), -INFINITY);
  b->lower_z = std::nextafter(float(d[2] - d[3]), -INFINITY);
  b->upper_x = std::nextafter(float(d[0] + d[3]), INFINITY);
  b->upper_y = std::nextafter(float(d[1] + d[3]), INFINITY);
  b->upper_z = std::nextafter(float(d[2] + d[3]), INFINITY);
}

bool sphereRoot(const double *d, const float *org, const float *dir, double tnear, double tfar, double &t) {
  double ox = org[0] - d[0], oy = org[1] - d[1], oz = org[2] - d[2];
  double a = double(dir[0]) * dir[0] + double(dir[1]) * dir[1] + double(dir[2]) * dir[2];
  double b = ox * dir[0] + oy * dir[1] + oz * dir[2];
  double lx = ox - dir[0] * (b / a), ly = oy - dir[1] * (b / a), lz = oz - dir[2] * (b / a);
  double disc = a * (d[3] * d[3] - (lx * lx + ly * ly + lz * lz));
  if (!(disc > 0)) return false;
  double q = -(b + std::copysign(std::sqrt(disc), b));
  double c = ox * ox + oy * oy + oz * oz - d[3] * d[3];
  if (q == 0) return false;
  double t0 = q / a, t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  double th = t0 > tnear ? t0 : t1;
  if (!(th > tnear && th < tfar)) return false;
  t = th;
  return true;
}

void sphereIntersect(const RTCIntersectFunctionNArguments *args) {
  if (!args->valid[0]) return;
  const Spheres &s = *static_cast<const Spheres *>(args->geometryUserPtr);
  RTCRayHit *rh = reinterpret_cast<RTCRayHit *>(args->rayhit);   // N == 1: rtcIntersect1
  const double *d = &s.data[4 * args->primID];
  float org[3] = {rh->ray.org_x, rh->ray.org_y, rh->ray.org_z}, dir[3] = {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z};
  double t;
  if (!sphereRoot(d, org, dir, rh->ray.tnear, rh->ray.tfar, t)) return;
  rh->ray.tfar = float(t);
  rh->hit.primID = args->primID;
  rh->hit.geomID = args->geomID;
  rh->hit.instID[0] = args->context->instID[0];
  rh->hit.u = rh->hit.v = 0;
  rh->hit.Ng_x = float(org[0] + t * dir[0] - d[0]);
  rh->hit.Ng_y = float(org[1] + t * dir[1] - d[1]);
  rh->hit.Ng_z = float(org[2] + t * dir[2] - d[2]);
}

void sphereOccluded(const RTCOccludedFunctionNArguments *args) {
  if (!args->valid[0]) return;
  const Spheres &s = *static_cast<const Spheres *>(args->geometryUserPtr);
  RTCRay *r = reinterpret_cast<RTCRay *>(args->ray);
  float org[3] = {r->org_x, r->org_y, r->org_z}, dir[3] = {r->dir_x, r->dir_y, r->dir_z};
  double t;
  if (sphereRoot(&s.data[4 * args->primID], org, dir, r->tnear, r->tfar, t)) r->tfar = -INFINITY;
}

RTCScene embreeScene(RTCDevice device, const Spheres &s, bool userGeometry) {
  RTCScene scene = rtcNewScene(device);
  const size_t n = s.data.size() / 4;
  if (userGeometry) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(n));
    rtcSetGeometryUserData(g, const_cast<Spheres *>(&s));
    rtcSetGeometryBoundsFunction(g, sphereBounds, nullptr);
    rtcSetGeometryIntersectFunction(g, sphereIntersect);
    rtcSetGeometryOccludedFunction(g, sphereOccluded);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  } else {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    float *v = static_cast<float *>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), n));
    for (size_t i = 0; i < 4 * n; ++i) v[i] = float(s.data[i]);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  // The floor z = 0 as two large triangles.
  RTCGeometry f = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  float *fv = static_cast<float *>(rtcSetNewGeometryBuffer(f, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), 4));
  const float L = 1e5f;
  float corners[12] = {-L, -L, 0, L, -L, 0, L, L, 0, -L, L, 0};
  std::memcpy(fv, corners, sizeof corners);
  unsigned *fi = static_cast<unsigned *>(rtcSetNewGeometryBuffer(f, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(unsigned), 2));
  unsigned tris[6] = {0, 1, 2, 0, 2, 3};
  std::memcpy(fi, tris, sizeof tris);
  rtcCommitGeometry(f);
  rtcAttachGeometry(scene, f);
  rtcReleaseGeometry(f);
  rtcCommitScene(scene);
  return scene;
}

} // namespace

int main(int argc, char **argv) {
  int cloud = 0, threads = 2, width = 640, height = 480, repeat = 5;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? std::atoi(argv[++i]) : 0; };
    if (!std::strcmp(argv[i], "--cloud")) cloud = next();
    else if (!std::strcmp(argv[i], "--threads")) threads = next();
    else if (!std::strcmp(argv[i], "--width")) width = next();
    else if (!std::strcmp(argv[i], "--height")) height = next();
    else if (!std::strcmp(argv[i], "--repeat")) repeat = next();
    else {
      std::fprintf(stderr, "usage: embree_probe [--cloud N] [--threads T] [--width W] [--height H] [--repeat R]\n");
      return 2;
    }
  }
  threads = std::max(1, threads);
  repeat = std::max(1, repeat);
  Scene scene = cloud > 0 ? bench::sphereField(cloud) : suiteField();
  const Vec3 toSun = normalize(-scene.lights[0].direction);

  SceneGeometry geometry;
  double b0 = now();
  geometry.build(scene.objects, {});
  double runtimeBuild = now() - b0;
  Spheres spheres;
  for (const Object &o : scene.objects) {
    if (o.kind != Object::Kind::Sphere) continue;
    spheres.data.insert(spheres.data.end(), {o.points[0].x, o.points[0].y, o.points[0].z, o.scalars[0]});
  }
  const size_t nSpheres = spheres.data.size() / 4;

  CameraModel camera;
  std::string error;
  if (!camera.setup(*scene.camera, width, height, error)) {
    std::fprintf(stderr, "embree_probe: %s\n", error.c_str());
    return 1;
  }
  std::vector<Ray> primary;
  primary.reserve(size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      Ray r;
      if (camera.primaryRay(x + 0.5, y + 0.5, {0.5, 0.5}, r)) primary.push_back(r);
    }

  // The runtime: nearest hits, then the shadow rays from them.
  std::vector<double> tRuntime(primary.size());
  double bestPrimary = 1e300;
  for (int k = 0; k < repeat; ++k) {
    bestPrimary = std::min(bestPrimary, parallelFor(primary.size(), threads, [&](size_t i) {
      SceneHit h;
      tRuntime[i] = geometry.nearest(primary[i], 0, INFINITY, h) ? h.t : INFINITY;
    }));
  }
  std::vector<Ray> shadow;
  for (size_t i = 0; i < primary.size(); ++i) {
    if (!std::isfinite(tRuntime[i])) continue;
    Vec3 p = primary[i].at(tRuntime[i]);
    // Back off towards the viewer by a relative offset, as the tracer does.
    p = p - primary[i].dir * (1e-9 * (maxAbsComponent(p) + tRuntime[i]) + 1e-7);
    shadow.push_back({p, toSun});
  }
  std::vector<uint8_t> litRuntime(shadow.size());
  double bestShadow = 1e300;
  for (int k = 0; k < repeat; ++k) {
    bestShadow = std::min(bestShadow, parallelFor(shadow.size(), threads, [&](size_t i) {
      litRuntime[i] = maxComponent(geometry.transmittance(shadow[i], 0, INFINITY)) > 0;
    }));
  }

  // The sphere set alone (no floor, no SceneGeometry around it): what the
  // wide BVH and the sphere test cost by themselves, with the traversal the
  // CPU gets (AVX2 8-wide where it has AVX2) and with the SSE2 4-wide one.
  auto setRates = [&](SphereSet::Traversal traversal, double &setPrimary, double &setShadow) {
    SphereSet set;
    for (size_t i = 0; i < nSpheres; ++i)
      set.add({spheres.data[4 * i], spheres.data[4 * i + 1], spheres.data[4 * i + 2]}, spheres.data[4 * i + 3],
              uint32_t(i));
    set.build(traversal);
    setPrimary = setShadow = 1e300;
    std::vector<double> tSet(primary.size());
    std::vector<uint8_t> litSet(shadow.size());
    for (int k = 0; k < repeat; ++k) {
      setPrimary = std::min(setPrimary, parallelFor(primary.size(), threads, [&](size_t i) {
        uint32_t id;
        double t;
        tSet[i] = set.nearest(primary[i], 0, INFINITY, id, t) ? t : INFINITY;
      }));
      setShadow = std::min(setShadow, parallelFor(shadow.size(), threads, [&](size_t i) {
        litSet[i] = !set.any(shadow[i], 0, INFINITY);
      }));
    }
    return set.usesAvx2();
  };
  double setPrimary, setShadow, ssePrimary, sseShadow;
  const bool avx2 = setRates(SphereSet::Traversal::Auto, setPrimary, setShadow);
  setRates(SphereSet::Traversal::Sse2, ssePrimary, sseShadow);

  RTCDevice device = rtcNewDevice(("threads=" + std::to_string(threads)).c_str());
  std::printf("embree_probe: %zu spheres + floor, %dx%d primary rays (%zu), %zu shadow rays, %d threads, best of %d\n",
              nSpheres, width, height, primary.size(), shadow.size(), threads, repeat);
  std::printf("%-26s %10s %14s %14s %10s %10s\n", "", "build_s", "primary_Mray/s", "shadow_Mray/s", "agree_hit",
              "agree_sh");
  std::printf("%-26s %10.3f %14.2f %14.2f %10s %10s\n", "runtime (SceneGeometry)", runtimeBuild,
              primary.size() / bestPrimary * 1e-6, shadow.size() / bestShadow * 1e-6, "-", "-");
  std::printf("%-26s %10s %14.2f %14.2f %10s %10s\n", avx2 ? "  SphereSet alone, AVX2" : "  SphereSet alone, SSE2", "",
              primary.size() / setPrimary * 1e-6, shadow.size() / setShadow * 1e-6, "-", "-");
  std::printf("%-26s %10s %14.2f %14.2f %10s %10s\n", "  SphereSet alone, SSE2", "", primary.size() / ssePrimary * 1e-6,
              shadow.size() / sseShadow * 1e-6, "-", "-");
  double runtimePrimary = primary.size() / bestPrimary * 1e-6, runtimeShadow = shadow.size() / bestShadow * 1e-6;
  for (int variant = 0; variant < 2; ++variant) {
    bool user = variant == 1;
    double e0 = now();
    RTCScene es = embreeScene(device, spheres, user);
    double eBuild = now() - e0;
    std::vector<float> tEmbree(primary.size());
    double ep = 1e300;
    for (int k = 0; k < repeat; ++k) {
      ep = std::min(ep, parallelFor(primary.size(), threads, [&](size_t i) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh;
        const Ray &r = primary[i];
        rh.ray.org_x = float(r.origin.x); rh.ray.org_y = float(r.origin.y); rh.ray.org_z = float(r.origin.z);
        rh.ray.dir_x = float(r.dir.x); rh.ray.dir_y = float(r.dir.y); rh.ray.dir_z = float(r.dir.z);
        rh.ray.tnear = 0;
        rh.ray.tfar = INFINITY;
        rh.ray.mask = 0xffffffffu;
        rh.ray.time = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(es, &ctx, &rh);
        tEmbree[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? INFINITY : rh.ray.tfar;
      }));
    }
    std::vector<uint8_t> litEmbree(shadow.size());
    double esh = 1e300;
    for (int k = 0; k < repeat; ++k) {
      esh = std::min(esh, parallelFor(shadow.size(), threads, [&](size_t i) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRay ray;
        const Ray &r = shadow[i];
        ray.org_x = float(r.origin.x); ray.org_y = float(r.origin.y); ray.org_z = float(r.origin.z);
        ray.dir_x = float(r.dir.x); ray.dir_y = float(r.dir.y); ray.dir_z = float(r.dir.z);
        // Float origins: start a little further out so a float-rounded origin
        // inside its own sphere does not count as shadow.
        ray.tnear = 1e-4f;
        ray.tfar = INFINITY;
        ray.mask = 0xffffffffu;
        ray.time = 0;
        ray.flags = 0;
        rtcOccluded1(es, &ctx, &ray);
        litEmbree[i] = ray.tfar >= 0;
      }));
    }
    size_t agreeHit = 0, agreeLit = 0;
    for (size_t i = 0; i < primary.size(); ++i) {
      bool a = std::isfinite(tRuntime[i]), b = std::isfinite(tEmbree[i]);
      agreeHit += a == b && (!a || std::fabs(tRuntime[i] - tEmbree[i]) <= 1e-3 * tRuntime[i]);
    }
    for (size_t i = 0; i < shadow.size(); ++i) agreeLit += litRuntime[i] == litEmbree[i];
    double pm = primary.size() / ep * 1e-6, sm = shadow.size() / esh * 1e-6;
    std::printf("%-26s %10.3f %14.2f %14.2f %9.3f%% %9.3f%%\n", user ? "embree user spheres" : "embree sphere points",
                eBuild, pm, sm, 100.0 * agreeHit / primary.size(), 100.0 * agreeLit / std::max<size_t>(1, shadow.size()));
    std::printf("%-26s %10s %13.0f%% %13.0f%%\n", "  runtime / this", "", 100 * runtimePrimary / pm,
                100 * runtimeShadow / sm);
    rtcReleaseScene(es);
  }
  rtcReleaseDevice(device);
  return 0;
}
