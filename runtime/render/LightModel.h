// Light sources (chapter 18) as the shader samples them.
//
//  - fade law (punctual and spot): intensity 2 i / (1 + (d / f)^k) at distance d
//    from the light's center, f the fade distance, k the fade power;
//  - spot: full intensity inside the opening half-angle, none beyond the
//    falloff half-angle, a linear or cosine ramp between, by the angle between
//    the spot's axis and the direction towards the lit point;
//  - distant: constant intensity along `direction`;
//  - `dimension` (soft shadows): punctual and spot lights are spheres of that
//    radius, sampled over the disk they present to the lit point; a distant
//    light covers a cone of directions of that apparent diameter in degrees.
#pragma once

#include "runtime/math/Frame.h"
#include "runtime/math/LowDiscrepancy.h"
#include "runtime/scene/Scene.h"

namespace imagin {

struct LightSample {
  Vec3 toLight;       // unit direction from the lit point
  double distance;    // to the sampled point of the light; infinity for distant lights
  Color radiance;     // color × intensity × fade × spot factor
};

class LightModel {
public:
  explicit LightModel(const Light &light);
  bool isAmbient() const { return light_.kind == Light::Kind::Ambient; }
  bool isSoft() const { return soft_; }
  Color ambient() const { return light_.color * light_.intensity; }
  // The light seen from point p, for the sample s of its extent. False when it
  // sends nothing there (outside a spot's cone).
  bool sample(Vec3 p, Sample2 s, LightSample &out) const;

  // Fade and spot laws, exposed for tests.
  static double fade(double intensity, double distance, double fadeDistance, double fadePower);
  double spotFactor(Vec3 fromLight) const;

private:
  Light light_;
  Vec3 axis_;          // spot axis (unit); distant: unit direction towards the light
  double cosOpening_ = 1, cosFalloff_ = 1, openingRad_ = 0, falloffRad_ = 0;
  double cosCone_ = 1; // distant soft: cosine of the half apparent angle
  Frame coneFrame_;    // distant soft: the cone's frame around axis_, made once, not per sample
  bool soft_ = false;
};

} // namespace imagin
