// Hit points put back onto planar faces (Shape::onSurface), and the speckles
// they prevent: a volume checker on a face that lies on a cell boundary (the
// floor z = 0 of the showcase) used to flip cells at random pixels, because
// o + t d lands a few ulps above or below the face.
#include "SceneFixtures.h"

#include "runtime/render/RenderImage.h"
#include "runtime/shapes/ConeShape.h"
#include "runtime/shapes/ConvexPolyhedronShape.h"
#include "runtime/shapes/PlanarPatchShape.h"
#include "runtime/shapes/PlaneShape.h"
#include "runtime/render/SceneGeometry.h"
#include "runtime/shapes/ShapeFactory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace imagin;
using namespace imagin::testing;

namespace {

// Rays from random points above towards random points of the square |x|,|y| < 3
// at height `z`: many of them land off the plane by rounding when computed as o + t d.
Ray rayTowards(std::mt19937_64 &rng, double z, Vec3 &target) {
  std::uniform_real_distribution<double> u(-3, 3);
  Vec3 o{u(rng) * 1.7, u(rng) * 1.3 - 7, z + 0.1 + std::fabs(u(rng))};
  target = {u(rng), u(rng), z};
  return {o, normalize(target - o)};
}

} // namespace

TEST(SurfacePoint, RawHitPointsOfAFloorLieOffItThisIsWhatSpeckled) {
  // The premise of the fix: o + t d is not on z = 0 for many rays.
  PlaneShape floor({0, 0, 0}, {0, 0, 1});
  std::mt19937_64 rng(7);
  int off = 0, below = 0;
  for (int i = 0; i < 2000; ++i) {
    Vec3 target;
    Ray r = rayTowards(rng, 0, target);
    Hit h;
    ASSERT_TRUE(floor.intersect(r, 0, 1e30, h));
    double z = r.at(h.t).z;
    off += z != 0;
    below += z < 0;
    Vec3 q = floor.onSurface(r.at(h.t), h);
    EXPECT_EQ(q.z, 0.0);
    EXPECT_NEAR(q.x, target.x, 1e-12);
    EXPECT_NEAR(q.y, target.y, 1e-12);
  }
  EXPECT_GT(off, 50);      // without the projection a checker flips here
  EXPECT_GT(below, 20);    // (floor(z) = -1 below the face)
}

TEST(SurfacePoint, AxisAlignedFacesAreHitExactly) {
  std::mt19937_64 rng(11);
  ConvexPolyhedronShape box = ConvexPolyhedronShape::box({-1, -1, 0}, 2, 2, 1);
  ConeShape cylinder({0, 0, 0}, {0, 0, 1.5}, 2.5, 2.5, true);
  PlanarPatchShape square({-3, -3, 1}, {3, -3, 1}, {-3, 3, 1}, true);
  std::uniform_real_distribution<double> u(-0.95, 0.95);
  for (int i = 0; i < 2000; ++i) {
    // Box top z = 1, from random directions above it.
    Vec3 target{u(rng), u(rng), 1};
    Vec3 o{u(rng) * 9, u(rng) * 9 - 5, 3 + u(rng)};
    Ray r{o, normalize(target - o)};
    Hit h;
    ASSERT_TRUE(box.intersect(r, 0, 1e30, h));
    EXPECT_EQ(box.onSurface(r.at(h.t), h).z, 1.0);
    ASSERT_TRUE(square.intersect(r, 0, 1e30, h));
    EXPECT_EQ(square.onSurface(r.at(h.t), h).z, 1.0);
    // The box's side x = 1, from the +x side.
    Vec3 side{1, u(rng), 0.5 + 0.5 * u(rng)};
    Vec3 o2{6 + u(rng), u(rng) * 7, u(rng) * 5};
    Ray r2{o2, normalize(side - o2)};
    ASSERT_TRUE(box.intersect(r2, 0, 1e30, h));
    EXPECT_EQ(box.onSurface(r2.at(h.t), h).x, 1.0);
    // The cylinder's top cap z = 1.5; its side is left alone.
    Vec3 cap{2 * u(rng), 2 * u(rng) * 0.7, 1.5};
    Ray r3{o, normalize(cap - o)};
    ASSERT_TRUE(cylinder.intersect(r3, 0, 1e30, h));
    if (h.part == 1) {
      EXPECT_EQ(cylinder.onSurface(r3.at(h.t), h).z, 1.5);
    }
  }
}

TEST(SurfacePoint, TiltedFacesProjectOntoTheirPlane) {
  Vec3 n = normalize(Vec3{1, 2, 3});
  PlaneShape tilted(n * 0.7, n);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 1000; ++i) {
    Ray r{{u(rng), u(rng), 20 + u(rng)}, normalize(Vec3{u(rng), u(rng), -10})};
    Hit h;
    if (!tilted.intersect(r, 0, 1e30, h)) continue;
    Vec3 p = r.at(h.t), q = tilted.onSurface(p, h);
    EXPECT_LE(std::fabs(dot(q, n) - 0.7), 4e-16 * 30);
    EXPECT_LE(length(q - p), 1e-13);   // a correction of rounding size only
  }
}

TEST(SurfacePoint, CheckerOnCellBoundaryFacesHasNoSpeckles) {
  // Floor z = 0 and a box whose visible faces (z = 1, x = 1, y = -1) all lie on
  // cell boundaries of a unit checker: every pixel inside a cell must take the
  // cell's colour. A speckle is a pixel unlike all four neighbours while they
  // agree with each other.
  Scene s;
  s.camera = camera({5, -6, 4}, {0, 0, 0.5});
  s.lights = {punctual({-4, -5, 7}, 1), ambient(0.2)};
  s.lights[0].fadePower = 0;
  TextureLayer checker;
  checker.kind = TextureLayer::Kind::Checker;
  checker.color1 = {1, 1, 1};
  checker.pattern.edit().color2 = {0.1, 0.1, 0.1};
  checker.pattern.edit().width = 1;
  Object floor = plane({0, 0, 0}, {0, 0, 1});
  Object block = box({-1, -1, 0}, 2, 2, 1);
  floor.textures = block.textures = {checker};
  s.objects = {floor, block};
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.quiet = true;
  o.threads = 2;
  Image img;
  std::string error;
  ASSERT_TRUE(renderImage(s, o, img, error)) << error;
  auto lum = [&](int x, int y) {
    Color c = img.at(x, y);
    return (c.x + c.y + c.z) / 3;
  };
  int speckles = 0;
  // The lower two thirds: cells there span many pixels (no aliasing).
  for (int y = o.height / 3; y < o.height - 1; ++y) {
    for (int x = 1; x < o.width - 1; ++x) {
      double c = lum(x, y);
      double nb[4] = {lum(x - 1, y), lum(x + 1, y), lum(x, y - 1), lum(x, y + 1)};
      double lo = std::fmin(std::fmin(nb[0], nb[1]), std::fmin(nb[2], nb[3]));
      double hi = std::fmax(std::fmax(nb[0], nb[1]), std::fmax(nb[2], nb[3]));
      if (hi - lo < 0.05 && std::fabs(c - (lo + hi) / 2) > 0.25) ++speckles;
    }
  }
  EXPECT_EQ(speckles, 0);
}

// Shape::surfaceNormal is what a hit without surface textures or bumps asks
// for: the same normal and part as surface(), only (u, v) may be left out.
TEST(SurfacePoint, SurfaceNormalIsSurfaceWithoutCoordinates) {
  auto object = [](Object::Kind kind, std::vector<Vec3> points, std::vector<double> scalars) {
    Object o{};
    o.kind = kind;
    o.points.assign(points.data(), points.data() + points.size());
    o.scalars.assign(scalars.data(), scalars.data() + scalars.size());
    return o;
  };
  std::vector<Object> objects = {
      object(Object::Kind::Sphere, {{0.2, -0.1, 0.3}}, {1.1}),
      object(Object::Kind::Cylinder, {{0, 0, -1}, {0.3, 0.2, 1}}, {0.8}),
      object(Object::Kind::Cone, {{0, 0, -1}, {0, 0.1, 1.2}}, {1.0, 0.4}),
      object(Object::Kind::Torus, {{0, 0, 0}, {0.2, 0.1, 1}}, {1.0, 0.35}),
  };
  Object sor = object(Object::Kind::Sor, {{0, 0, -1}, {0, 0, 1}}, {});
  sor.sweep.edit().profile = {{0, 0.5}, {0.3, 0.9}, {0.7, 0.6}, {1, 0.8}};
  objects.push_back(sor);

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const Object &o : objects) {
    std::string why;
    std::unique_ptr<Shape> shape = makeShape(o, why);
    ASSERT_TRUE(shape) << why;
    int hits = 0, caps = 0;
    for (int i = 0; i < 3000; ++i) {
      Vec3 from{u(rng) * 4, u(rng) * 4, u(rng) * 4};
      Vec3 to{u(rng) * 0.9, u(rng) * 0.9, u(rng) * 1.2};
      Ray ray{from, normalize(to - from)};
      Hit hit;
      if (!shape->intersect(ray, 0, 1e9, hit)) continue;
      ++hits;
      Vec3 p = shape->onSurface(ray.at(hit.t), hit);
      SurfacePoint full = shape->surface(p, hit), bare = shape->surfaceNormal(p, hit);
      EXPECT_EQ(bare.normal, full.normal) << "kind " << int(o.kind) << " ray " << i;
      EXPECT_EQ(bare.part, full.part) << "kind " << int(o.kind) << " ray " << i;
      caps += full.part == 1;
    }
    EXPECT_GT(hits, 500) << "kind " << int(o.kind);
    if (o.kind == Object::Kind::Cylinder || o.kind == Object::Kind::Cone || o.kind == Object::Kind::Sor) {
      EXPECT_GT(caps, 20) << "kind " << int(o.kind) << ": the caps were not reached";
    }
  }
}

// Which leaves pay for (u, v): those whose textures or bumps read them.
TEST(SurfacePoint, LeavesReadSurfaceCoordinatesOnlyForSurfaceTexturesAndBumps) {
  Object plain = withColor(sphere({0, 0, 0}, 1), {1, 0, 0});
  EXPECT_FALSE(Leaf(plain).readsSurfaceCoords);
  Object checker = sphere({0, 0, 0}, 1);
  TextureLayer volume{};
  volume.kind = TextureLayer::Kind::Checker;
  checker.textures.push_back(volume);
  EXPECT_FALSE(Leaf(checker).readsSurfaceCoords);
  for (TextureLayer::Kind kind : {TextureLayer::Kind::SurfaceChecker, TextureLayer::Kind::SurfaceColorMap,
                                  TextureLayer::Kind::Bitmap}) {
    Object o = checker;
    TextureLayer l{};
    l.kind = kind;
    o.textures.push_back(l);
    EXPECT_TRUE(Leaf(o).readsSurfaceCoords) << int(kind);
  }
  Object bumpy = sphere({0, 0, 0}, 1);
  BumpsLayer b{};
  b.kind = BumpsLayer::Kind::HeightMap;
  bumpy.bumps.push_back(b);
  EXPECT_TRUE(Leaf(bumpy).readsSurfaceCoords);
}
