// Primary rays of the camera (chapter 9, NOTES.md scene conventions).
//
// Frame: forward f from location to look_at; right r = f × z (f × y when f is
// vertical), up u = r × f, then r and u turned about f by `roll` degrees
// (right-handed about f, as every rotation: counterclockwise seen from in front
// of the camera, so seen from behind it the camera turns clockwise and the
// scene in the picture turns counterclockwise).
//  - perspective: an image plane at distance `focal` of width `diameter`, so the
//    horizontal angle of view is 2 atan(diameter / (2 focal));
//  - fisheye: equidistant (angle from the axis proportional to the distance
//    from the picture's center), 180 degrees across the diagonal;
//  - fullfisheye: the same with 180 degrees across the inscribed circle;
//    outside it the pixel is black (primaryRay returns false).
// Depth of field (thin lens): the lens is a disk of diameter focal × aperture
// centered on the location; a ray through lens point l aims at the point the
// pinhole ray reaches on the focus surface (the plane at distance `focus` for
// the perspective lens, the sphere of radius `focus` for the fisheyes).
#pragma once

#include "runtime/math/LowDiscrepancy.h"
#include "runtime/math/Ray.h"
#include "runtime/scene/Scene.h"

#include <string>

namespace imagin {

class CameraModel {
public:
  // False with a message for an unusable camera (location equal to look_at,
  // non-positive focal or diameter).
  bool setup(const Camera &camera, int width, int height, std::string &error);

  // Ray through picture position (px, py) in pixels (0,0 the top-left corner,
  // y downwards) and the lens sample. Direction unit length.
  bool primaryRay(double px, double py, Sample2 lens, Ray &ray) const;

  bool hasDepthOfField() const { return lensRadius_ > 0; }

private:
  Vec3 location_, forward_, right_, up_;
  Projection projection_ = Projection::Perspective;
  double width_ = 1, height_ = 1, radius90_ = 1;        // pixels; radius for 90 degrees (fisheyes)
  double lensRadius_ = 0, focus_ = 1;
  // The perspective film: the direction through the picture's top-left corner
  // and its steps a pixel right and down, so a primary ray costs multiplies
  // and adds, not the two divisions of px / width and py / height.
  Vec3 filmCorner_, filmStepX_, filmStepY_;
};

} // namespace imagin
