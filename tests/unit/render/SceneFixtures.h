// Small scenes built directly as Scene structs (no builder involved).
#pragma once

#include "runtime/scene/Scene.h"

namespace imagin::testing {

inline Object sphere(Vec3 c, double r) {
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {c};
  o.scalars = {r};
  return o;
}

inline Object box(Vec3 origin, double l, double w, double h) {
  Object o;
  o.kind = Object::Kind::Box;
  o.points = {origin};
  o.scalars = {l, w, h};
  return o;
}

inline Object plane(Vec3 p, Vec3 n) {
  Object o;
  o.kind = Object::Kind::Plane;
  o.points = {p, n};
  return o;
}

inline Object cylinder(Vec3 a, Vec3 b, double r, Closure c = Closure::Closed) {
  Object o;
  o.kind = Object::Kind::Cylinder;
  o.points = {a, b};
  o.scalars = {r};
  o.closure = c;
  return o;
}

inline Object csg(Object::Kind kind, Object a, Object b) {
  Object o;
  o.kind = kind;
  o.children = {std::move(a), std::move(b)};
  return o;
}

inline Object composite(std::vector<Object> items) {
  Object o;
  o.kind = Object::Kind::Composite;
  o.children = std::move(items);
  return o;
}

inline Object withColor(Object o, Color c) {
  TextureLayer t;
  t.kind = TextureLayer::Kind::Solid;
  t.color1 = c;
  o.textures = {t};
  return o;
}

inline Light punctual(Vec3 p, double intensity = 1) {
  Light l;
  l.kind = Light::Kind::Punctual;
  l.location = p;
  l.intensity = intensity;
  return l;
}

inline Light ambient(double intensity) {
  Light l;
  l.kind = Light::Kind::Ambient;
  l.intensity = intensity;
  return l;
}

inline Camera camera(Vec3 from, Vec3 to) {
  Camera c;
  c.location = from;
  c.lookAt = to;
  return c;
}

// A red unit sphere standing on the floor z = 0, seen from the front, a point
// light without fade (intensity 2·i/(1+1) = i) and a dim ambient one.
inline Scene sphereOnFloor() {
  Scene s;
  s.camera = camera({0, -6, 2}, {0, 0, 0.5});
  s.background.color = {0.1, 0.2, 0.3};
  s.lights = {punctual({3, -3, 6}, 1), ambient(0.1)};
  s.lights[0].fadePower = 0;
  s.objects = {withColor(sphere({0, 0, 1}, 1), {1, 0, 0}), plane({0, 0, 0}, {0, 0, 1})};
  return s;
}

} // namespace imagin::testing
