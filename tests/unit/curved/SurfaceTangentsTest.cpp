// Surface tangents of the prism, the surface of revolution and text: dP/du
// and dP/dv must be the derivatives of the surface point along the shapes'
// own (u, v) coordinates (surface() read back after a small step along each
// one moves u, resp. v, by that step and nothing else), lie in the tangent
// plane, and make a surface bump tilt the normal the right way: an elevation
// rising along +u tilts the bumped normal towards -dP/du.
#include "runtime/noise/TextureEval.h"
#include "runtime/shapes/PrismShape.h"
#include "runtime/shapes/SorShape.h"
#include "runtime/shapes/TextShape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace imagin {
namespace {

Curve2D curve(Curve2D::Kind kind, std::initializer_list<std::pair<double, double>> pts) {
  Curve2D c{};
  c.kind = kind;
  int i = 0;
  for (auto [x, y] : pts) c.x[i] = x, c.y[i] = y, ++i;
  return c;
}

// A closed path of all four curve kinds (as the stress suite's S7).
std::vector<Curve2D> mixedPath() {
  return {curve(Curve2D::Kind::Segment, {{-1, -1}, {1, -1}}),
          curve(Curve2D::Kind::Quadratic, {{1, -1}, {1.6, 0}, {1, 1}}),
          curve(Curve2D::Kind::Bezier, {{1, 1}, {0.5, 1.7}, {-0.5, 0.4}, {-1, 1}}),
          curve(Curve2D::Kind::Spline, {{-0.2, 2}, {-1, 1}, {-1, -1}, {0, -2}})};
}

struct Checked {
  int hits = 0;
};

// Casts random rays at the shape; at every side hit checks the tangents
// against surface() by finite differences, their tangency, and the
// direction of a bump. `size` is the object's size (steps are relative to it).
Checked checkTangents(const Shape &shape, double size, uint32_t sidePart, std::mt19937_64 &rng, Vec3 aim,
                      double aimSpread) {
  std::uniform_real_distribution<double> uni(-1, 1);
  Checked result;
  for (int i = 0; i < 400; ++i) {
    Vec3 o{uni(rng) * 4 * size, uni(rng) * 4 * size, uni(rng) * 4 * size};
    Vec3 target = aim + Vec3{uni(rng), uni(rng), uni(rng)} * aimSpread;
    Ray ray{o, normalize(target - o)};
    Hit hit;
    if (!shape.intersect(ray, 0, 1e9, hit) || hit.part != sidePart) continue;
    Vec3 p = ray.at(hit.t);
    SurfacePoint sp = shape.surface(p, hit);
    Vec3 du, dv;
    if (!shape.tangents(p, hit, du, dv)) continue;   // an apex or the axis: allowed, rare
    ++result.hits;
    Vec3 n = normalize(sp.normal);
    // Tangent to the surface.
    EXPECT_NEAR(dot(n, du) / length(du), 0, 1e-6) << "hit " << i;
    EXPECT_NEAR(dot(n, dv) / length(dv), 0, 1e-6) << "hit " << i;
    EXPECT_GT(length(cross(du, dv)), 1e-6 * length(du) * length(dv));
    // Derivatives of (u, v): a step h along dP/du moves u by h and not v; a
    // step along dP/dv moves v by h and not u (to O(h^2)).
    const double h = 1e-6 * size;
    SurfacePoint a = shape.surface(p + du * h, hit), b = shape.surface(p + dv * h, hit);
    EXPECT_NEAR((a.u - sp.u) / h, 1, 1e-3) << "hit " << i << " u " << sp.u << " v " << sp.v;
    EXPECT_NEAR((a.v - sp.v) / h, 0, 1e-3) << "hit " << i;
    EXPECT_NEAR((b.u - sp.u) / h, 0, 1e-3) << "hit " << i << " u " << sp.u << " v " << sp.v;
    EXPECT_NEAR((b.v - sp.v) / h, 1, 1e-3) << "hit " << i;
    // A bump E = slope * u (the texture gradient (slope, 0) with an identity
    // layer transform, as the tracer's generic surface-bump path computes it).
    const double slope = 0.3;
    SurfaceTangents t{du, dv};
    Vec3 g = surfaceGradientToObject({slope, 0, 0}, Transform::identity(), &t);
    EXPECT_GT(length(g), 0) << "the bump has no effect";
    Vec3 bumped = perturbNormal(n, g);
    Vec3 along = normalize(du);
    // Tilted towards -dP/du, by the amount a slope of slope / |dP/du| per
    // unit of distance along the surface gives: sin(tilt) = k / sqrt(1 + k^2)
    // when the tangents are orthogonal (the prism's and text's walls are not
    // quite, the SOR's not off the profile's points: then only the sign).
    EXPECT_LT(dot(bumped, along), -0.05) << "hit " << i;
    EXPECT_LT(dot(bumped, along), 0);
    if (std::fabs(dot(normalize(du), normalize(dv))) < 1e-9) {
      double k = slope / length(du);
      EXPECT_NEAR(dot(bumped, along), -k / std::sqrt(1 + k * k), 1e-9);
    }
  }
  return result;
}

TEST(SurfaceTangents, PrismWallsOfEveryCurveAndConicFactor) {
  std::mt19937_64 rng(11);
  for (double conic : {1.0, 0.5, 0.0}) {
    PrismShape prism({0.2, -0.1, 0.3}, {0.5, 0.4, 2.3}, mixedPath(), conic, true, false);
    Checked c = checkTangents(prism, 2, 0, rng, {0.4, 0.2, 1.0}, 1.0);
    EXPECT_GT(c.hits, 60) << "conic " << conic;
  }
}

TEST(SurfaceTangents, PrismCapsUseTheFrameAxes) {
  std::mt19937_64 rng(12);
  PrismShape prism({0, 0, 0}, {0, 0, 1}, mixedPath(), 1, true, false);
  Checked c = checkTangents(prism, 2, 1, rng, {0, 0, 0.5}, 0.6);
  EXPECT_GT(c.hits, 30);
}

TEST(SurfaceTangents, PrismUIsTheArcLengthAlongThePath) {
  // A unit circle of four Bezier arcs: u runs 0 ... ~2 pi around it (the
  // Bezier approximation of a quarter circle is 1.0002 times longer), and a
  // full turn of the path starts again at 0.
  std::vector<Curve2D> circle;
  const double k = 0.5522847498;
  const double p[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 0; i < 4; ++i) {
    const double *a = p[i], *b = p[(i + 1) % 4];
    circle.push_back(curve(Curve2D::Kind::Bezier, {{a[0], a[1]}, {a[0] - k * a[1], a[1] + k * a[0]},
                                                   {b[0] + k * b[1], b[1] - k * b[0]}, {b[0], b[1]}}));
  }
  PrismShape prism({0, 0, 0}, {0, 0, 1}, circle, 1, true, false);
  for (int i = 0; i < 16; ++i) {
    double angle = (i + 0.5) * 2 * M_PI / 16;
    Ray ray{{3 * std::cos(angle), 3 * std::sin(angle), 0.5}, {-std::cos(angle), -std::sin(angle), 0}};
    Hit hit;
    ASSERT_TRUE(prism.intersect(ray, 0, 10, hit));
    SurfacePoint sp = prism.surface(ray.at(hit.t), hit);
    EXPECT_NEAR(sp.u, angle, 3e-4 * angle) << "angle " << angle;
    EXPECT_DOUBLE_EQ(sp.v, 0.5);
  }
  // A straight segment: u is exactly its length fraction.
  PrismShape::PowerCurve seg = powerForm(curve(Curve2D::Kind::Segment, {{0, 0}, {3, 4}}));
  EXPECT_NEAR(PrismShape::arcLength(seg, 0.25), 1.25, 1e-14);
  EXPECT_NEAR(PrismShape::arcLength(seg, 1), 5, 1e-14);
}

TEST(SurfaceTangents, SurfaceOfRevolutionSides) {
  std::mt19937_64 rng(13);
  const std::vector<std::pair<double, double>> profile = {
      {-0.001, 0}, {0, 0.118}, {0.54, 0.620}, {0.827, 0.211}, {0.962, 0.194}, {1, 0.287}, {1.034, 0.468}};
  SorShape sor({0.1, 0.2, -0.5}, {0.3, 0.1, 0.9}, profile, true, false);
  Checked c = checkTangents(sor, 1.4, 0, rng, {0.2, 0.15, 0.2}, 0.6);
  EXPECT_GT(c.hits, 60);
}

TEST(SurfaceTangents, TextWalls) {
  Object o{};
  o.kind = Object::Kind::Text;
  o.sweep.edit().text = "Sg&";
  o.sweep.edit().font = IMAGIN_TEST_FONT;
  o.points = {{0, 0, 0}, {0, 0.4, 0}};
  o.scalars = {1};
  o.sweep.edit().conicFactor = 0.7;
  std::string why;
  auto text = makeTextShape(o, why);
  ASSERT_NE(text, nullptr) << why;
  std::mt19937_64 rng(14);
  Bounds3 b = text->bounds();
  Checked c = checkTangents(*text, 2, 0, rng, (b.lo + b.hi) * 0.5, 0.5 * length(b.hi - b.lo));
  EXPECT_GT(c.hits, 30);
}

} // namespace
} // namespace imagin
