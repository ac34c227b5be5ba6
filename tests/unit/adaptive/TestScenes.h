// Small scenes for the adaptive tests, built directly as Scene data: every
// sampled effect at once (soft shadows of a point and a distant light, depth
// of field, ground fog, a mirror), so every sample dimension is in use; and
// one of hard edges only.
#pragma once

#include "runtime/scene/Scene.h"

namespace imagin::adaptive_test {

inline Object sphereAt(Vec3 c, double r, Color color) {
  Object o;
  o.kind = Object::Kind::Sphere;
  o.points = {c};
  o.scalars = {r};
  TextureLayer t;
  t.kind = TextureLayer::Kind::Solid;
  t.color1 = color;
  o.textures = {t};
  return o;
}

inline Scene sampledEffectsScene() {
  Scene s;
  Camera c;
  c.location = {0, -9, 2};
  c.lookAt = {0, 0, 0.8};
  c.aperture = 4;
  c.focus = 9;
  s.camera = c;
  Light amb;
  amb.kind = Light::Kind::Ambient;
  amb.intensity = 0.12;
  Light point;
  point.kind = Light::Kind::Punctual;
  point.location = {-3, -3, 5};
  point.intensity = 1.2;
  point.dimension = 0.8;
  Light sun;
  sun.kind = Light::Kind::Distant;
  sun.direction = {1, 0.2, -1};
  sun.intensity = 0.4;
  sun.dimension = 4;
  s.lights = {amb, point, sun};
  s.background.color = {0.5, 0.6, 0.9};
  Fog fog;
  fog.ground = true;
  fog.color = {0.85, 0.87, 0.9};
  fog.density = 0.35;
  fog.threshold = 0.3;
  fog.decrease = 0.4;
  s.fogs = {fog};
  Object floor;
  floor.kind = Object::Kind::Plane;
  floor.points = {{0, 0, 0}, {0, 0, 1}};
  s.objects.push_back(floor);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j)
      s.objects.push_back(sphereAt({2.0 * (i - 2) + j * 0.7, 3.0 * (j - 1), 0.6}, 0.6,
                                   {0.3 + 0.15 * i, 0.8 - 0.2 * j, 0.4 + 0.1 * j}));
  Object mirror = sphereAt({0.5, 1, 1.8}, 0.5, {1, 1, 1});
  mirror.hasMaterial = true;
  mirror.material.edit().reflection = {0.6, 0.6, 0.6};
  s.objects.push_back(mirror);
  computeFeatures(s);
  return s;
}

// A picture of one color: a camera facing the empty sky, every ray the same.
inline Scene flatScene() {
  Scene s;
  Camera c;
  c.location = {0, -5, 0};
  c.lookAt = {0, 0, 0};
  s.camera = c;
  s.background.color = {0.2, 0.4, 0.6};
  return s;
}

// Nothing but hard edges: a pinhole camera, a point light of no size, and
// matte spheres of strong colours in front of the sky and over a floor, so
// that a pixel's samples differ only where an edge (of an object, or of a
// hard shadow) crosses it. What a small first round can miss.
inline Scene sharpEdgesScene() {
  Scene s;
  Camera c;
  c.location = {0, -8, 1.5};
  c.lookAt = {0, 0, 0.7};
  s.camera = c;
  Light amb;
  amb.kind = Light::Kind::Ambient;
  amb.intensity = 0.15;
  Light point;
  point.kind = Light::Kind::Punctual;
  point.location = {-4, -5, 6};
  point.intensity = 1.3;
  s.lights = {amb, point};
  s.background.color = {0.2, 0.3, 0.8};
  Object floor;
  floor.kind = Object::Kind::Plane;
  floor.points = {{0, 0, 0}, {0, 0, 1}};
  s.objects.push_back(floor);
  for (int i = 0; i < 4; ++i)
    s.objects.push_back(sphereAt({1.6 * (i - 1.5), 0.8 * (i % 2), 0.45 + 0.1 * i}, 0.45 + 0.1 * i,
                                 {1.0 - 0.25 * i, 0.2 + 0.2 * i, 0.1}));
  computeFeatures(s);
  return s;
}

} // namespace imagin::adaptive_test
