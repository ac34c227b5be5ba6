// local_base: the side's coordinates continued onto the caps, the caps'
// plane coordinates on the side, tangents against finite differences, and
// the cases that keep the part's own coordinates.
#include "runtime/math/Frame.h"
#include "runtime/texture/LocalBase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace imagin {
namespace {

constexpr double kPi = std::numbers::pi;

Object cylinder(Vec3 base, Vec3 cap, double r, LocalBase lb) {
  Object o{};
  o.kind = Object::Kind::Cylinder;
  o.points = {base, cap};
  o.scalars = {r};
  o.localBase = lb;
  return o;
}

ImgHit hitAt(Vec3 p, uint32_t part, double u = -99, double v = -99) {
  ImgHit h{};
  for (int i = 0; i < 3; ++i) h.object[i] = p[i];
  h.surface[0] = u;
  h.surface[1] = v;
  h.part = part;
  return h;
}

TEST(LocalBase, SideBaseContinuesAcrossTheRimsOfACylinder) {
  Object o = cylinder({0, 0, 0}, {0, 0, 2}, 0.5, LocalBase::Side);
  Vec3 du, dv;
  bool ok;
  ImgHit top = hitAt({0, 0.25, 2}, 1);
  ASSERT_TRUE(applyLocalBase(o, top, du, dv, ok));
  EXPECT_NEAR(top.surface[0], 0.5 * kPi / 2, 1e-15);   // u = R phi
  EXPECT_NEAR(top.surface[1], 2 + 0.25, 1e-15);        // v = height + distance in from the rim
  ImgHit base = hitAt({-0.1, 0, 0}, 1);
  ASSERT_TRUE(applyLocalBase(o, base, du, dv, ok));
  EXPECT_NEAR(base.surface[0], 0.5 * kPi, 1e-15);
  EXPECT_NEAR(base.surface[1], -0.4, 1e-15);
  // At the rims the caps meet the side's own coordinates (u = R phi, v = 0 or h).
  ImgHit rim = hitAt({0.5 * std::cos(1.0), 0.5 * std::sin(1.0), 2}, 1);
  ASSERT_TRUE(applyLocalBase(o, rim, du, dv, ok));
  EXPECT_NEAR(rim.surface[0], 0.5, 1e-15);
  EXPECT_NEAR(rim.surface[1], 2, 1e-15);
  // The side itself keeps its own coordinates.
  ImgHit side = hitAt({0.5, 0, 1}, 0, 0.125, 1);
  EXPECT_FALSE(applyLocalBase(o, side, du, dv, ok));
  EXPECT_EQ(side.surface[0], 0.125);
}

TEST(LocalBase, CapsBaseProjectsTheSideAlongTheAxis) {
  // A tilted axis: the plane coordinates are those of the axis frame.
  Vec3 B{1, 2, 3}, C{1, 4, 3};
  Object o = cylinder(B, C, 0.5, LocalBase::Caps);
  Frame f = frameFromAxis({0, 1, 0});
  Vec3 p = B + f.x * 0.3 + f.y * 0.4 + f.z * 1.5;   // on the side (0.3^2 + 0.4^2 = 0.5^2)
  ImgHit h = hitAt(p, 0);
  Vec3 du, dv;
  bool ok = false;
  ASSERT_TRUE(applyLocalBase(o, h, du, dv, ok));
  EXPECT_TRUE(ok);
  EXPECT_NEAR(h.surface[0], 0.3, 1e-15);
  EXPECT_NEAR(h.surface[1], 0.4, 1e-15);
  EXPECT_NEAR(length(du - f.x), 0, 1e-15);
  EXPECT_NEAR(length(dv - f.y), 0, 1e-15);
  // Caps keep theirs.
  ImgHit cap = hitAt(C, 1, 7, 8);
  EXPECT_FALSE(applyLocalBase(o, cap, du, dv, ok));
  EXPECT_EQ(cap.surface[0], 7);
}

TEST(LocalBase, CapTangentsMatchFiniteDifferences) {
  Object o = cylinder({0, 0, 0}, {0, 0, 2}, 0.5, LocalBase::Side);
  Vec3 du, dv;
  bool ok;
  for (double z : {0.0, 2.0})
    for (double phi : {0.3, 2.0, 4.0}) {
      double rho = 0.3;
      Vec3 p{rho * std::cos(phi), rho * std::sin(phi), z};
      ImgHit h = hitAt(p, 1);
      ASSERT_TRUE(applyLocalBase(o, h, du, dv, ok));
      ASSERT_TRUE(ok);
      // Moving along dP/du by e changes u by e and v by 0, and so on.
      const double e = 1e-7;
      for (int which = 0; which < 2; ++which) {
        Vec3 step = which == 0 ? du : dv;
        ImgHit a = hitAt(p + step * e, 1), b = hitAt(p - step * e, 1);
        Vec3 t1, t2;
        bool k;
        applyLocalBase(o, a, t1, t2, k);
        applyLocalBase(o, b, t1, t2, k);
        EXPECT_NEAR((a.surface[0] - b.surface[0]) / (2 * e), which == 0 ? 1 : 0, 1e-6) << z << " " << phi;
        EXPECT_NEAR((a.surface[1] - b.surface[1]) / (2 * e), which == 1 ? 1 : 0, 1e-6) << z << " " << phi;
      }
    }
  // At the center of a cap phi is undefined: no tangents.
  ImgHit center = hitAt({0, 0, 2}, 1);
  ASSERT_TRUE(applyLocalBase(o, center, du, dv, ok));
  EXPECT_FALSE(ok);
  EXPECT_NEAR(center.surface[1], 2.5, 1e-15);
}

TEST(LocalBase, ConeRimsUseTheSlantAndEachCapsRadius) {
  Object o{};
  o.kind = Object::Kind::Cone;
  o.points = {{0, 0, 0}, {0, 0, 3}};
  o.scalars = {1, 0.25};
  ImgHit top = hitAt({0.25, 0, 3}, 1);
  Vec3 du, dv;
  bool ok;
  ASSERT_TRUE(applyLocalBase(o, top, du, dv, ok));
  EXPECT_NEAR(top.surface[1], std::hypot(3, 0.75), 1e-14);   // the side's v at the top rim
  ImgHit base = hitAt({0, -1, 0}, 1);
  ASSERT_TRUE(applyLocalBase(o, base, du, dv, ok));
  EXPECT_NEAR(base.surface[0], 1 * 1.5 * kPi, 1e-14);
  EXPECT_NEAR(base.surface[1], 0, 1e-15);
}

TEST(LocalBase, SurfaceOfRevolutionRimsFromItsProfile) {
  Object o{};
  o.kind = Object::Kind::Sor;
  o.points = {{0, 0, 0}, {0, 0, 4}};
  o.sweep.edit().profile = {{0, 0}, {1, 0.5}, {2, 1}, {3, 0.8}, {4, 0}};   // drawn from 0.5 to 0.8
  ImgHit top = hitAt({0, 0.3, 4}, 1);
  Vec3 du, dv;
  bool ok;
  ASSERT_TRUE(applyLocalBase(o, top, du, dv, ok));
  EXPECT_NEAR(top.surface[0], 0.8 * kPi / 2, 1e-14);
  EXPECT_NEAR(top.surface[1], 4 + 0.5, 1e-14);
}

TEST(LocalBase, ObjectsThatKeepTheirOwnCoordinates) {
  Vec3 du, dv;
  bool ok;
  Object sphere{};
  sphere.kind = Object::Kind::Sphere;
  sphere.localBase = LocalBase::Caps;
  ImgHit h = hitAt({1, 0, 0}, 0, 3, 4);
  EXPECT_FALSE(applyLocalBase(sphere, h, du, dv, ok));
  EXPECT_EQ(h.surface[0], 3);
  // A prism's caps under `side`: the walls' arc length does not continue.
  Object prism{};
  prism.kind = Object::Kind::Prism;
  prism.points = {{0, 0, 0}, {0, 0, 1}};
  ImgHit cap = hitAt({0.2, 0.1, 1}, 1, 0.2, 0.1);
  EXPECT_FALSE(applyLocalBase(prism, cap, du, dv, ok));
  // Its walls under `caps` take the plane coordinates.
  prism.localBase = LocalBase::Caps;
  ImgHit wall = hitAt({0.2, 0.1, 0.5}, 0, 9, 0.5);
  ASSERT_TRUE(applyLocalBase(prism, wall, du, dv, ok));
  EXPECT_NEAR(wall.surface[0], 0.2, 1e-15);
  EXPECT_NEAR(wall.surface[1], 0.1, 1e-15);
}

} // namespace
} // namespace imagin
