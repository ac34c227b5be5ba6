// Camera frame and projections.
#include "runtime/render/CameraModel.h"

#include "runtime/math/Sampling.h"

#include <cmath>

namespace imagin {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

bool CameraModel::setup(const Camera &c, int width, int height, std::string &error) {
  Vec3 view = c.lookAt - c.location;
  if (!(length(view) > 0) || !isFinite(view)) {
    error = "the camera's location and look_at are the same point";
    return false;
  }
  if (!(c.focal > 0) || !(c.diameter > 0)) {
    error = "the camera's focal length and diameter must be positive";
    return false;
  }
  location_ = c.location;
  forward_ = normalize(view);
  Vec3 worldUp{0, 0, 1};
  Vec3 r = cross(forward_, worldUp);
  if (length(r) < 1e-12) r = cross(forward_, Vec3{0, 1, 0});
  right_ = normalize(r);
  up_ = normalize(cross(right_, forward_));
  if (c.roll != 0) {
    double a = c.roll * kPi / 180, s = std::sin(a), co = std::cos(a);
    // Right-handed about the forward axis (NOTES.md): r -> r cos - u sin, u -> u cos + r sin.
    Vec3 nr = right_ * co - up_ * s;
    Vec3 nu = up_ * co + right_ * s;
    right_ = nr;
    up_ = nu;
  }
  projection_ = c.projection;
  width_ = width;
  height_ = height;
  // The perspective image plane: at distance focal, diameter across.
  const double halfWidth = c.diameter / 2, halfHeight = halfWidth * double(height) / double(width);
  if (projection_ == Projection::Fisheye) radius90_ = 0.5 * std::sqrt(double(width) * width + double(height) * height);
  else radius90_ = 0.5 * std::fmin(width, height);
  filmCorner_ = forward_ * c.focal - right_ * halfWidth + up_ * halfHeight;
  filmStepX_ = right_ * (2 * halfWidth / double(width));
  filmStepY_ = up_ * (-2 * halfHeight / double(height));
  lensRadius_ = c.aperture > 0 ? c.focal * c.aperture / 2 : 0;
  focus_ = c.focus ? *c.focus : length(view);
  if (!(focus_ > 0)) focus_ = length(view);
  return true;
}

bool CameraModel::primaryRay(double px, double py, Sample2 lens, Ray &ray) const {
  Vec3 dir;
  if (projection_ == Projection::Perspective) {
    // forward focal + right x + up y, with x = (2 px / width - 1) halfWidth
    // and y = (1 - 2 py / height) halfHeight.
    dir = filmCorner_ + filmStepX_ * px + filmStepY_ * py;
  } else {
    double x = px - width_ / 2, y = height_ / 2 - py;
    double r = std::sqrt(x * x + y * y);
    if (projection_ == Projection::FullFisheye && r > radius90_) return false;
    double theta = (r / radius90_) * (kPi / 2);
    double phi = std::atan2(y, x);
    double s = std::sin(theta);
    dir = forward_ * std::cos(theta) + (right_ * std::cos(phi) + up_ * std::sin(phi)) * s;
  }
  dir = normalize(dir);
  if (lensRadius_ <= 0) {
    ray = {location_, dir};
    return true;
  }
  // Thin lens: every ray through the lens meets the pinhole ray on the focus surface.
  double along = projection_ == Projection::Perspective ? focus_ / dot(dir, forward_) : focus_;
  Vec3 target = location_ + dir * along;
  double lx, ly;
  squareToDisk(lens, lx, ly);
  Vec3 origin = location_ + (right_ * lx + up_ * ly) * lensRadius_;
  ray = {origin, normalize(target - origin)};
  return isFinite(ray.dir);
}

} // namespace imagin
