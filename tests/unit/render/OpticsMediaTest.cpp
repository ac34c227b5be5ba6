// Fresnel reflectance, refraction, fog laws and the closed-form ground fog.
#include "runtime/render/LightModel.h"
#include "runtime/render/Media.h"
#include "runtime/render/Optics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace imagin;

TEST(Optics, FresnelAtNormalIncidence) {
  for (double n : {1.0, 1.33, 1.5, 2.4, 10.0}) {
    double expected = std::pow((n - 1) / (n + 1), 2);
    EXPECT_NEAR(fresnelDielectric(1, 1, n), expected, 1e-15);
    EXPECT_NEAR(fresnelDielectric(1, n, 1), expected, 1e-15);
  }
}

TEST(Optics, TotalInternalReflectionAndGrazing) {
  double n = 1.5, critical = std::asin(1 / n);
  EXPECT_EQ(fresnelDielectric(std::cos(critical + 0.01), n, 1), 1);
  EXPECT_LT(fresnelDielectric(std::cos(critical - 0.01), n, 1), 1);
  EXPECT_NEAR(fresnelDielectric(0, 1, n), 1, 1e-12);   // grazing: all reflected
  Vec3 out;
  Vec3 d = normalize(Vec3{std::sin(critical + 0.01), 0, -std::cos(critical + 0.01)});
  EXPECT_FALSE(refract(d, {0, 0, 1}, n, out));
}

TEST(Optics, RefractionFollowsSnell) {
  double n = 1.33, a = 0.6;
  Vec3 d{std::sin(a), 0, -std::cos(a)}, out;
  ASSERT_TRUE(refract(d, {0, 0, 1}, 1 / n, out));
  EXPECT_NEAR(std::sin(a), n * out.x, 1e-14);
  EXPECT_NEAR(length(out), 1, 1e-14);
  EXPECT_LT(out.z, 0);
}

TEST(Media, FogFollowsExpLaw) {
  Fog f;
  f.color = {1, 1, 1};
  f.density = 0.5;
  Color c = applyFogs({f}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}, 2);
  EXPECT_NEAR(c.x, 1 - std::exp(-1.0), 1e-15);
  Color sky = applyFogs({f}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}, INFINITY);
  EXPECT_NEAR(sky.z, 1, 1e-15);   // the background is fully fogged
}

TEST(Media, GroundFogClosedFormMatchesQuadrature) {
  double d0 = 0.8, z0 = 1.5, k = 0.5;
  auto density = [&](double z) { return z <= z0 ? d0 : d0 / (1 + (z - z0) / k); };
  struct Case { double z, dz, L; };
  for (Case c : {Case{0, 0.3, 10}, Case{3, -0.7, 6}, Case{2, 0.001, 50}, Case{0.5, 0, 7}, Case{1, 1, 2},
                 Case{4, -1, 2}, Case{1.5, 1e-9, 3}}) {
    double norm = std::sqrt(1 - c.dz * c.dz);
    (void)norm;
    // Simpson's rule with many panels as the reference.
    const int n = 200000;
    double h = c.L / n, sum = 0;
    for (int i = 0; i <= n; ++i) {
      double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * density(c.z + c.dz * i * h);
    }
    double ref = sum * h / 3;
    double got = groundFogOpticalDepth(d0, z0, k, c.z, c.dz, c.L);
    EXPECT_NEAR(got, ref, 1e-6 * (1 + ref)) << c.z << " " << c.dz << " " << c.L;
  }
  EXPECT_TRUE(std::isinf(groundFogOpticalDepth(d0, z0, k, 0, 0.5, INFINITY)));
  EXPECT_TRUE(std::isinf(groundFogOpticalDepth(d0, z0, k, 0, -0.5, INFINITY)));
}

TEST(Media, BackgroundMapIndexedByDirection) {
  Background bg;
  bg.isMap = true;
  bg.map.items = {{0, {0, 0, 0}}, {1, {1, 1, 1}}};
  EXPECT_NEAR(backgroundColor(bg, {0, 0, 1}).x, 1, 1e-15);
  EXPECT_NEAR(backgroundColor(bg, {0, 0, -1}).x, 0, 1e-15);
  EXPECT_NEAR(backgroundColor(bg, {1, 0, 0}).x, 0.5, 1e-15);
}

TEST(Lights, FadeLawAndSpotFalloff) {
  // At the fade distance the intensity is the nominal one.
  EXPECT_NEAR(LightModel::fade(3, 2, 2, 0.5), 3, 1e-15);
  EXPECT_NEAR(LightModel::fade(1, 4, 1, 2), 2.0 / 17, 1e-15);
  Light spot;
  spot.kind = Light::Kind::Spot;
  spot.location = {0, 0, 0};
  spot.lookAt = {0, 0, -1};
  spot.opening = 10;
  spot.falloff = 20;
  LightModel m(spot);
  auto dirAt = [](double deg) { double a = deg * 3.14159265358979323846 / 180; return Vec3{std::sin(a), 0, -std::cos(a)}; };
  EXPECT_EQ(m.spotFactor(dirAt(5)), 1);
  EXPECT_NEAR(m.spotFactor(dirAt(15)), 0.5, 1e-12);
  EXPECT_EQ(m.spotFactor(dirAt(25)), 0);
  spot.interpolation = Interpolation::Cosine;
  LightModel c(spot);
  EXPECT_NEAR(c.spotFactor(dirAt(12.5)), (1 + std::cos(3.14159265358979323846 / 4)) / 2, 1e-12);
}

// What a shadow ray is aimed at: a hard point light's centre (the unit
// direction and distance to it, the faded radiance); a soft one's disk of
// radius `dimension` facing the lit point; a soft distant light's cone of
// half-angle dimension / 2 around the direction towards it.
TEST(Lights, SamplesAimAtTheLightsExtent) {
  Light point;
  point.kind = Light::Kind::Punctual;
  point.location = {1, 2, 5};
  point.color = {1, 0.5, 0.25};
  point.intensity = 2;
  point.fadeDistance = 3;
  point.fadePower = 1;
  const Vec3 p{0.5, -1, 0.25};
  LightSample s;
  ASSERT_TRUE(LightModel(point).sample(p, {0.3, 0.7}, s));
  const Vec3 toCenter = point.location - p;
  EXPECT_NEAR(length(s.toLight), 1, 1e-15);
  EXPECT_NEAR(s.distance, length(toCenter), 1e-15);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.toLight[k], toCenter[k] / length(toCenter), 1e-15);
  const double faded = LightModel::fade(2, length(toCenter), 3, 1);
  EXPECT_NEAR(s.radiance.y, 0.5 * faded, 1e-15);

  point.dimension = 0.4;
  LightModel soft(point);
  ASSERT_TRUE(soft.isSoft());
  std::mt19937 rng(9);
  for (int i = 0; i < 1000; ++i) {
    Sample2 u{(rng() >> 8) * 0x1p-24, (rng() >> 8) * 0x1p-24};
    ASSERT_TRUE(soft.sample(p, u, s));
    const Vec3 target = p + s.toLight * s.distance;
    const Vec3 off = target - point.location;
    EXPECT_LE(length(off), 0.4 + 1e-12);                                     // on the disk
    EXPECT_NEAR(dot(off, toCenter / length(toCenter)), 0, 1e-12);            // facing p
  }

  Light sun;
  sun.kind = Light::Kind::Distant;
  sun.direction = {0.3, -0.2, -1};
  sun.dimension = 10;   // degrees across
  LightModel cone(sun);
  const Vec3 axis = -normalize(sun.direction);
  const double cosHalf = std::cos(5 * 3.14159265358979323846 / 180);
  double widest = 1;
  for (int i = 0; i < 1000; ++i) {
    Sample2 u{(rng() >> 8) * 0x1p-24, (rng() >> 8) * 0x1p-24};
    ASSERT_TRUE(cone.sample(p, u, s));
    EXPECT_NEAR(length(s.toLight), 1, 1e-15);
    EXPECT_GE(dot(s.toLight, axis), cosHalf - 1e-12);
    widest = std::min(widest, dot(s.toLight, axis));
  }
  EXPECT_LT(widest, 1 - 0.9 * (1 - cosHalf));   // the samples reach the cone's rim
}
