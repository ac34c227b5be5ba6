// The generic texture and bumps functions: predefined functions and their
// gradients, the map input with noise, color map layers, and normals bumped
// by height maps, against hand-derived geometry and finite differences.
#include "runtime/noise/TextureEval.h"

#include "runtime/abi/ShaderABI.h"
#include "runtime/noise/MapEval.h"
#include "runtime/noise/Noise.h"
#include "runtime/scene/Scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace imagin;

namespace {

// Transforms built by hand (the tests do not link runtime/math).
Transform scaling(double sx, double sy, double sz) {
  Transform t;
  t.forward.m[0][0] = sx;
  t.forward.m[1][1] = sy;
  t.forward.m[2][2] = sz;
  t.backward.m[0][0] = 1 / sx;
  t.backward.m[1][1] = 1 / sy;
  t.backward.m[2][2] = 1 / sz;
  return t;
}

ImgHit hitAt(Vec3 object, Vec3 normal, double u = 0, double v = 0, uint32_t part = 0) {
  ImgHit h{};
  for (int i = 0; i < 3; ++i) {
    h.object[i] = object[i];
    h.world[i] = object[i];
    h.normal[i] = normal[i];
  }
  h.surface[0] = u;
  h.surface[1] = v;
  h.part = part;
  return h;
}

void expectVecNear(Vec3 a, Vec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// ---------------------------------------------------------------- predefined functions

TEST(TextureFunctions, PredefinedValuesByHand) {
  double g[3];
  EXPECT_EQ(img_texture_predefined(IMG_FN_IDENTITY, 0.7, 2, 3, g), 0.7);
  EXPECT_EQ(g[0], 1.0);
  EXPECT_EQ(img_texture_predefined(IMG_FN_NULL, 0.7, 2, 3, g), 0.0);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_X_AXIS, 9, 3, 4, nullptr), 5.0);
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_Y_AXIS, 3, 9, 4, nullptr), 5.0);
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_Z_AXIS, 3, 4, 9, nullptr), 5.0);
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_ORIGIN, 2, 3, 6, nullptr), 7.0);
  // round() half away from zero: 2.5 -> 3 (offset -0.5), -2.5 -> -3 (offset 0.5).
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_NEAR_INT, 2.5, 1.2, -0.7, g), std::sqrt(0.25 + 0.04 + 0.09));
  EXPECT_NEAR(g[0], -0.5 / std::sqrt(0.38), 1e-15);
  EXPECT_DOUBLE_EQ(img_texture_predefined(IMG_FN_DISTANCE_NEAR_INT, -2.5, 0, 0, g), 0.5);
  EXPECT_EQ(g[0], 1.0);
}

TEST(TextureFunctions, GradientsMatchCentralDifferences) {
  const double points[][3] = {{0.3, -0.8, 1.7}, {2.2, 0.45, -0.3}, {-1.1, 3.3, 0.6}};
  for (int kind = IMG_FN_IDENTITY; kind <= IMG_FN_DISTANCE_NEAR_INT; ++kind)
    for (auto &p : points) {
      double g[3];
      img_texture_predefined(kind, p[0], p[1], p[2], g);
      for (int a = 0; a < 3; ++a) {
        double plus[3] = {p[0], p[1], p[2]}, minus[3] = {p[0], p[1], p[2]};
        plus[a] += 1e-6;
        minus[a] -= 1e-6;
        double fd = (img_texture_predefined(kind, plus[0], plus[1], plus[2], nullptr) -
                     img_texture_predefined(kind, minus[0], minus[1], minus[2], nullptr)) / 2e-6;
        EXPECT_NEAR(g[a], fd, 1e-8) << "kind " << kind << " axis " << a;
      }
    }
}

TEST(TextureFunctions, SingularAndBadInputsGiveZeroGradientsAndValues) {
  double g[3] = {9, 9, 9};
  EXPECT_EQ(img_texture_predefined(IMG_FN_DISTANCE_Z_AXIS, 0, 0, 5, g), 0.0);   // on the axis
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[1], 0.0);
  EXPECT_EQ(img_texture_predefined(IMG_FN_DISTANCE_ORIGIN, INFINITY, 0, 0, g), 0.0);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(img_texture_predefined(IMG_FN_DISTANCE_ORIGIN, std::nan(""), 0, 0, nullptr), 0.0);
  EXPECT_EQ(img_texture_predefined(42, 1, 2, 3, g), 0.0);
}

// A user function as the code generator would compile it: sin(x+y)+cos(y+z)
// (the reference's example), times a captured template parameter.
double userFunction(double x, double y, double z, const double *captures) {
  return captures[0] * (std::sin(x + y) + std::cos(y + z));
}
double nanFunction(double, double, double, const double *) { return std::nan(""); }

ShaderTable userTable() {
  static const ImgUserFn fns[] = {userFunction, nanFunction};
  ShaderTable t{};
  t.user_count = 2;
  t.user_functions = fns;
  return t;
}

TEST(TextureFunctions, UserFunctionsAndTheirDifferenceGradient) {
  ShaderTable table = userTable();
  TextureFunction f;
  f.kind = TextureFunction::Kind::User;
  f.userFunction = 0;
  f.captures = {2};
  Vec3 q{0.4, -1.1, 0.25}, g;
  double v = textureFunctionValue(f, q, &table, &g);
  EXPECT_DOUBLE_EQ(v, 2 * (std::sin(q.x + q.y) + std::cos(q.y + q.z)));
  expectVecNear(g, Vec3{2 * std::cos(q.x + q.y), 2 * (std::cos(q.x + q.y) - std::sin(q.y + q.z)), -2 * std::sin(q.y + q.z)},
                1e-8);
  // A non-finite result counts as 0; a missing table or index gives 0.
  f.userFunction = 1;
  EXPECT_EQ(textureFunctionValue(f, q, &table, &g), 0.0);
  f.userFunction = 7;
  EXPECT_EQ(textureFunctionValue(f, q, &table), 0.0);
  EXPECT_EQ(textureFunctionValue(f, q, nullptr), 0.0);
}

// ---------------------------------------------------------------- normals

TEST(NormalPerturbation, TangentialGradientTiltsTheNormal) {
  double n[3] = {0, 0, 1}, out[3];
  double none[3] = {0, 0, 0};
  img_perturb_normal(n, none, out);
  EXPECT_EQ(out[2], 1.0);
  double along[3] = {0, 0, 5};   // the normal part of the gradient does not tilt
  img_perturb_normal(n, along, out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[2], 1.0);
  double tangential[3] = {0.1, -0.2, 0.3};
  img_perturb_normal(n, tangential, n);   // may alias
  double len = std::sqrt(0.01 + 0.04 + 1);
  EXPECT_NEAR(n[0], -0.1 / len, 1e-15);
  EXPECT_NEAR(n[1], 0.2 / len, 1e-15);
  EXPECT_NEAR(n[2], 1 / len, 1e-15);
}

TEST(NormalPerturbation, SurfaceGradientInvertsTheMetric) {
  double dPdu[3] = {2, 0, 0}, dPdv[3] = {1, 3, 0}, g[3];
  img_surface_gradient(0.7, -0.4, dPdu, dPdv, g);
  // g . dP/du = dE/du and g . dP/dv = dE/dv, g in the tangent plane.
  EXPECT_NEAR(g[0] * dPdu[0] + g[1] * dPdu[1] + g[2] * dPdu[2], 0.7, 1e-15);
  EXPECT_NEAR(g[0] * dPdv[0] + g[1] * dPdv[1] + g[2] * dPdv[2], -0.4, 1e-15);
  EXPECT_EQ(g[2], 0.0);
  double parallel[3] = {4, 0, 0};
  img_surface_gradient(1, 1, dPdu, parallel, g);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[1], 0.0);
}

// ---------------------------------------------------------------- color map layers

ColorMap woodMap() {
  ColorMap m;
  m.items = {{0.6, Color(0.5, 0.28, 0.09)}, {0.7, Color(0.25, 0.15, 0.08)}, {0.8, Color(0.2, 0.1, 0.05)}};
  m.interpolation = Interpolation::Cosine;
  return m;
}

TEST(ColorMapLayer, WoodIsTheMapOfDistancePlusNoiseInTextureSpace) {
  TextureLayer layer{};
  layer.kind = TextureLayer::Kind::ColorMap;
  layer.pattern.edit().map = woodMap();
  layer.pattern.edit().function.kind = TextureFunction::Kind::DistanceZAxis;
  Noise n;
  n.amplitude = 4;
  n.periodicity = 1;
  n.octaves = 7;
  n.interpolation = Interpolation::Cosine;
  layer.pattern.edit().noise = n;
  layer.transform = scaling(2, 1, 1);
  Vec3 p{0.6, -0.3, 0.5};
  Color c = colorMapLayerColor(layer, hitAt(p, {0, 0, 1}), nullptr);
  Vec3 q{0.3, -0.3, 0.5};   // backward of the scale
  ImgNoiseParams np = toNoiseParams(n);
  double v = std::sqrt(q.x * q.x + q.y * q.y) + img_noise(q.x, q.y, q.z, &np);
  EXPECT_EQ(c, evalColorMap(layer.pattern->map, v));
}

TEST(ColorMapLayer, SurfaceKindUsesTheSurfaceCoordinates) {
  TextureLayer layer{};
  layer.kind = TextureLayer::Kind::SurfaceColorMap;
  layer.pattern.edit().map.items = {{0, Color(0, 0, 0)}, {1, Color(1, 1, 1)}};
  layer.pattern.edit().function.kind = TextureFunction::Kind::DistanceOrigin;
  // The object point is irrelevant; (u, v) = (0.3, 0.4) is at distance 0.5.
  Color c = colorMapLayerColor(layer, hitAt({5, 6, 7}, {0, 0, 1}, 0.3, 0.4), nullptr);
  EXPECT_NEAR(c.x, 0.5, 1e-15);
}

// ---------------------------------------------------------------- bumps

BumpsLayer rampBumps(double slope) {
  // E = slope * x on [0, 1) (identity function, linear height map).
  BumpsLayer b{};
  b.kind = BumpsLayer::Kind::HeightMap;
  b.map.items = {{0, 0}, {1, slope}};
  return b;
}

TEST(Bumps, RampOnAPlaneTiltsTheNormalLikeTheDisplacedSurface) {
  // Surface z = E(x) = 0.1 x has the normal (-0.1, 0, 1) / |.|.
  std::vector<BumpsLayer> layers = {rampBumps(0.1)};
  Vec3 n = bumpedNormal(layers, hitAt({0.4, 0.2, 0}, {0, 0, 1}), Transform{}, nullptr, nullptr);
  expectVecNear(n, normalize(Vec3{-0.1, 0, 1}), 1e-14);
}

TEST(Bumps, ObjectTransformScalesTheBumpsWithTheObject) {
  // Object scaled by 2 along x: the object surface z = 0.1 x becomes
  // Z = 0.05 X in the world, normal (-0.05, 0, 1) / |.|.
  std::vector<BumpsLayer> layers = {rampBumps(0.1)};
  Vec3 n = bumpedNormal(layers, hitAt({0.4, 0.2, 0}, {0, 0, 1}), scaling(2, 1, 1), nullptr, nullptr);
  expectVecNear(n, normalize(Vec3{-0.05, 0, 1}), 1e-14);
  // Uniform scaling leaves the direction alone.
  n = bumpedNormal(layers, hitAt({0.4, 0.2, 0}, {0, 0, 1}), scaling(3, 3, 3), nullptr, nullptr);
  expectVecNear(n, normalize(Vec3{-0.1, 0, 1}), 1e-14);
}

TEST(Bumps, LayerTransformAndSeveralLayersAdd) {
  // The layer scaled by 0.5 along x: E = 0.1 frac(2x), slope 0.2. Adding an
  // unscaled ramp of slope 0.1 gives the slope 0.3: elevations add.
  BumpsLayer scaled = rampBumps(0.1);
  scaled.transform = scaling(0.5, 1, 1);
  std::vector<BumpsLayer> one = {scaled}, two = {scaled, rampBumps(0.1)};
  expectVecNear(bumpedNormal(one, hitAt({0.2, 0, 0}, {0, 0, 1}), Transform{}, nullptr, nullptr),
                normalize(Vec3{-0.2, 0, 1}), 1e-14);
  expectVecNear(bumpedNormal(two, hitAt({0.2, 0, 0}, {0, 0, 1}), Transform{}, nullptr, nullptr),
                normalize(Vec3{-0.3, 0, 1}), 1e-14);
}

TEST(Bumps, SideAndCapsApplication) {
  BumpsLayer caps = rampBumps(0.1);
  caps.side = Side::CapsOnly;
  std::vector<BumpsLayer> layers = {caps};
  Vec3 sideN = bumpedNormal(layers, hitAt({0.4, 0, 0}, {0, 0, 1}, 0, 0, 0), Transform{}, nullptr, nullptr);
  Vec3 capsN = bumpedNormal(layers, hitAt({0.4, 0, 0}, {0, 0, 1}, 0, 0, 1), Transform{}, nullptr, nullptr);
  EXPECT_EQ(sideN, Vec3(0, 0, 1));
  expectVecNear(capsN, normalize(Vec3{-0.1, 0, 1}), 1e-14);
}

TEST(Bumps, NoiseElevationGradientMatchesFiniteDifferences) {
  // The reference's box hollows: function null, a cosine height map and
  // positive-range noise (here with a coarser periodicity to keep the
  // finite differences meaningful).
  BumpsLayer b{};
  b.kind = BumpsLayer::Kind::HeightMap;
  b.map.items = {{0.4, 0}, {0.5, -0.0005}, {1, 0}};
  b.map.interpolation = Interpolation::Cosine;
  b.function.kind = TextureFunction::Kind::Null;
  Noise n;
  n.amplitude = 0.8;
  n.periodicity = 0.3;
  n.octaves = 4;
  n.positive = true;
  n.interpolation = Interpolation::Cosine;
  b.noise = n;
  b.transform = scaling(1.5, 0.7, 1);
  const Vec3 points[] = {{0.11, 0.52, 0.33}, {0.71, 0.25, 0.9}, {0.42, 0.87, 0.05}};
  for (Vec3 p : points) {
    Vec3 g;
    double e = bumpsLayerElevation(b, hitAt(p, {0, 0, 1}), nullptr, nullptr, &g);
    EXPECT_TRUE(std::isfinite(e));
    for (int a = 0; a < 3; ++a) {
      Vec3 plus = p, minus = p;
      plus[a] += 1e-7;
      minus[a] -= 1e-7;
      double fd = (bumpsLayerElevation(b, hitAt(plus, {0, 0, 1}), nullptr, nullptr, nullptr) -
                   bumpsLayerElevation(b, hitAt(minus, {0, 0, 1}), nullptr, nullptr, nullptr)) / 2e-7;
      EXPECT_NEAR(g[a], fd, 1e-6 + 1e-5 * std::fabs(fd)) << "axis " << a;
    }
  }
}

TEST(Bumps, SurfaceHeightMapUsesTheTangents) {
  BumpsLayer b = rampBumps(0.1);
  b.kind = BumpsLayer::Kind::SurfaceHeightMap;   // E = 0.1 u
  std::vector<BumpsLayer> layers = {b};
  // A plane whose u runs along +y at twice the distance per unit of u.
  SurfaceTangents t{{0, 2, 0}, {1, 0, 0}};
  Vec3 n = bumpedNormal(layers, hitAt({9, 9, 0}, {0, 0, 1}, 0.5, 0.3), Transform{}, &t, nullptr);
  // dE/du = 0.1 and dP/du = 2 e_y: the world slope along y is 0.05.
  expectVecNear(n, normalize(Vec3{0, -0.05, 1}), 1e-14);
  // Without tangents, surface bumps leave the normal alone.
  EXPECT_EQ(bumpedNormal(layers, hitAt({9, 9, 0}, {0, 0, 1}, 0.5, 0.3), Transform{}, nullptr, nullptr),
            Vec3(0, 0, 1));
}

} // namespace
