// Scene items other than objects (camera, lights, background, fog) and
// transformations, from construct trees; the converter's entry point.
#include "runtime/abi/ScriptErrors.h"
#include "runtime/scene/SceneConvert.h"

#include <cmath>
#include <string>

namespace imagin {

using namespace scenetree;

namespace {
std::string vecText(Vec3 v) {
  return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}
} // namespace

void SceneConverter::error(uint32_t loc, std::string_view message) {
  failed_ = true;
  if (sink_.error) sink_.error(loc, message);
}

void SceneConverter::warning(uint32_t loc, std::string_view message) {
  if (sink_.warning) sink_.warning(loc, message);
}

void SceneConverter::addItem(const Node &n, Scene &scene) {
  switch (nodeSpec(n.kind).category) {
  case Category::Camera: return camera(n, scene);
  case Category::Light: return light(n, scene);
  case Category::Background: return background(n, scene);
  case Category::Media: return fog(n, scene);
  case Category::Object: {
    std::optional<Built> b = object(n);
    if (b) {
      finalize(b->obj, b->flags, Inherited{});
      scene.objects.push_back(std::move(b->obj));
    }
    return;
  }
  default:
    return error(n.loc, "a " + std::string(categoryName(nodeSpec(n.kind).category)) +
                            " cannot stand alone in a scene");
  }
}

// ---------------------------------------------------------------- camera

void SceneConverter::camera(const Node &n, Scene &scene) {
  if (scene.camera) return error(n.loc, "the scene has a second camera");
  Camera c;
  c.location = vecOr(n, Field::Location);
  c.lookAt = vecOr(n, Field::LookAt);
  c.focal = numOr(n, Field::Focal, c.focal);
  c.diameter = numOr(n, Field::Diameter, c.diameter);
  c.aperture = numOr(n, Field::Aperture, c.aperture);
  if (has(n, Field::Focus)) c.focus = numOr(n, Field::Focus, 0);
  c.roll = numOr(n, Field::Roll, 0);
  c.projection = static_cast<Projection>(enumOr(n, Field::Projection, 0) % 3);
  c.loc.locId = n.loc;
  if (c.location == c.lookAt)
    return error(n.loc, "the camera's location and look_at are the same point");
  if (!(c.focal > 0)) return error(locOf(n, Field::Focal), "the camera's focal length must be positive");
  if (!(c.diameter > 0)) return error(locOf(n, Field::Diameter), "the camera's diameter must be positive");
  if (c.aperture < 0) return error(locOf(n, Field::Aperture), "the camera's aperture must not be negative");
  if (c.focus && !(*c.focus > 0)) return error(locOf(n, Field::Focus), "the camera's focus must be positive");
  scene.camera = c;
}

// ---------------------------------------------------------------- lights

void SceneConverter::light(const Node &n, Scene &scene) {
  Light l;
  switch (n.kind) {
  case NodeKind::AmbientLight: l.kind = Light::Kind::Ambient; break;
  case NodeKind::PunctualLight: l.kind = Light::Kind::Punctual; break;
  case NodeKind::SpotLight: l.kind = Light::Kind::Spot; break;
  default: l.kind = Light::Kind::Distant; break;
  }
  l.color = vecOr(n, Field::Color, l.color);
  l.intensity = numOr(n, Field::Intensity, l.intensity);
  l.location = vecOr(n, Field::Location);
  l.lookAt = vecOr(n, Field::LookAt);
  l.direction = vecOr(n, Field::Direction);
  l.opening = numOr(n, Field::Opening, 0);
  l.falloff = numOr(n, Field::Falloff, 0);
  l.dimension = numOr(n, Field::Dimension, 0);
  l.fadeDistance = numOr(n, Field::FadeDistance, l.fadeDistance);
  l.fadePower = numOr(n, Field::FadePower, l.fadePower);
  l.interpolation = enumOr(n, Field::Interpolation, 0) == 1 ? Interpolation::Cosine : Interpolation::Linear;
  l.loc.locId = n.loc;
  if (l.dimension < 0) return error(locOf(n, Field::Dimension), "a light's dimension must not be negative");
  if (!(l.fadeDistance > 0))
    return error(locOf(n, Field::FadeDistance), "a light's fade distance must be positive");
  if (l.kind == Light::Kind::Spot) {
    if (l.opening < 0 || l.opening > 90)
      return error(locOf(n, Field::Opening),
                   "the spot light's opening angle must lie in [0, 90], not " + formatNumber(l.opening));
    if (l.falloff < 0 || l.falloff > 90)
      return error(locOf(n, Field::Falloff),
                   "the spot light's falloff angle must lie in [0, 90], not " + formatNumber(l.falloff));
    if (l.opening > l.falloff)
      return error(n.loc, "the spot light's opening angle (" + formatNumber(l.opening) +
                              ") is larger than its falloff angle (" + formatNumber(l.falloff) + ")");
    if (l.location == l.lookAt) return error(n.loc, "the spot light's location and look_at are the same point");
  }
  if (l.kind == Light::Kind::Distant && l.direction == Vec3{})
    return error(locOf(n, Field::Direction), "the distant light's direction is the zero vector");
  scene.lights.push_back(l);
}

// ---------------------------------------------------------------- background and fog

void SceneConverter::background(const Node &n, Scene &scene) {
  Background b;
  if (const Node *map = n.firstChild(Field::Color)) {
    b.isMap = true;
    b.map = colorMap(*map);
  } else {
    b.color = vecOr(n, Field::Color);
  }
  if (backgroundSet_) warning(n.loc, "a second background replaces the first");
  backgroundSet_ = true;
  scene.background = b;
}

void SceneConverter::fog(const Node &n, Scene &scene) {
  Fog f;
  f.ground = n.kind == NodeKind::GroundFog;
  f.color = vecOr(n, Field::Color);
  f.density = numOr(n, Field::Density, 0);
  f.threshold = numOr(n, Field::Threshold, 0);
  f.decrease = numOr(n, Field::Decrease, 1);
  f.loc.locId = n.loc;
  if (f.density < 0) return error(locOf(n, Field::Density), "a fog's density must not be negative");
  if (f.ground && !(f.decrease > 0))
    return error(locOf(n, Field::Decrease), "a ground fog's decrease coefficient must be positive");
  scene.fogs.push_back(f);
}

// ---------------------------------------------------------------- transformations

Transform SceneConverter::transformOp(const Node &n) {
  switch (n.kind) {
  case NodeKind::Translate: return Transform::translate(vecOr(n, Field::Vector));
  case NodeKind::Scale: {
    Vec3 s = vecOr(n, Field::Vector, {1, 1, 1});
    if (s.x == 0 || s.y == 0 || s.z == 0) {
      error(locOf(n, Field::Vector), "scale factor 0 in scale " + vecText(s));
      return Transform::identity();
    }
    return Transform::scale(s);
  }
  case NodeKind::XRotate: return Transform::rotateX(numOr(n, Field::Angle, 0));
  case NodeKind::YRotate: return Transform::rotateY(numOr(n, Field::Angle, 0));
  case NodeKind::ZRotate: return Transform::rotateZ(numOr(n, Field::Angle, 0));
  case NodeKind::AxisRotate: {
    Vec3 axis = vecOr(n, Field::Axis);
    if (axis == Vec3{}) {
      error(locOf(n, Field::Axis), "the rotation axis is the zero vector");
      return Transform::identity();
    }
    return Transform::rotateAxis(axis, numOr(n, Field::Angle, 0));
  }
  case NodeKind::EulerRotate: return Transform::euler(vecOr(n, Field::Vector));
  default: return Transform::identity();
  }
}

Transform SceneConverter::transform(const Node &n) {
  if (nodeSpec(n.kind).category == Category::TransformOp) return transformOp(n);
  Transform t = Transform::identity();
  for (const auto &c : n.children) t = t.then(transform(*c));
  return t;
}

Transform SceneConverter::transformsOf(const Node &n) {
  Transform t = Transform::identity();
  for (const Node *c : n.childrenOf(Field::TransformField)) t = t.then(transform(*c));
  return t;
}

} // namespace imagin
