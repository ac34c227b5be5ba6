// A ray o + t d. The direction is not necessarily of unit length: rays carried
// into an object's local space keep the world parameter t, so hits found in
// different local spaces compare directly.
#pragma once

#include "runtime/math/Vec3.h"

namespace imagin {

struct Ray {
  Vec3 origin;
  Vec3 dir;
  Vec3 at(double t) const { return origin + dir * t; }
};

inline double maxAbsComponent(Vec3 v) {
  return maxNum(std::fabs(v.x), maxNum(std::fabs(v.y), std::fabs(v.z)));
}

inline bool isFinite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace imagin
