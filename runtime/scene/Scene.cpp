// What a scene uses (Scene::Features), so the renderer and the code
// generator can leave out what it does not.
#include "runtime/scene/Scene.h"

namespace imagin {
namespace {

bool nonZero(Color c) { return c.x != 0 || c.y != 0 || c.z != 0; }

void visit(const Object &o, Scene::Features &f) {
  switch (o.kind) {
  case Object::Kind::Merge:
  case Object::Kind::Intersection:
  case Object::Kind::Difference:
  case Object::Kind::Extraction:
  case Object::Kind::Cut: f.csg = true; break;
  // Shapes whose intersections need polynomial roots of degree two or more.
  case Object::Kind::Sphere:
  case Object::Kind::Cylinder:
  case Object::Kind::Cone:
  case Object::Kind::Prism:
  case Object::Kind::Sor:
  case Object::Kind::Torus:
  case Object::Kind::Text: f.curved = true; break;
  default: break;
  }
  if (o.hasMaterial) {
    if (nonZero(o.material->transparency)) f.transparency = true;
    if (nonZero(o.material->reflection)) f.reflection = true;
  }
  if (!o.textures.empty()) f.textures = true;
  if (!o.bumps.empty()) f.bumps = true;
  for (const Object &c : o.children) visit(c, f);
}

} // namespace

void computeFeatures(Scene &scene) {
  Scene::Features f;
  for (const Fog &fog : scene.fogs) (fog.ground ? f.groundFog : f.fog) = true;
  for (const Light &l : scene.lights)
    if (l.kind != Light::Kind::Ambient && l.dimension > 0) f.softShadows = true;
  if (scene.camera && scene.camera->aperture > 0) f.depthOfField = true;
  for (const Object &o : scene.objects) visit(o, f);
  scene.features = f;
}

} // namespace imagin
