// 3-vectors of doubles: points, directions, normals and RGB colors.
#pragma once

#include <cmath>

namespace imagin {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  constexpr double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  double &operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
  constexpr Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3 operator*(Vec3 o) const { return {x * o.x, y * o.y, z * o.z}; }  // componentwise
  Vec3 &operator+=(Vec3 o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3 &operator-=(Vec3 o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3 &operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  Vec3 &operator*=(Vec3 o) { x *= o.x; y *= o.y; z *= o.z; return *this; }
  constexpr bool operator==(const Vec3 &) const = default;
};
constexpr Vec3 operator*(double s, Vec3 v) { return v * s; }
constexpr double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 v) { return std::sqrt(dot(v, v)); }
inline Vec3 normalize(Vec3 v) { double l = length(v); return l > 0 ? v / l : v; }
// IEEE 754 maxNum / minNum, what std::fmax / std::fmin compute (a NaN
// operand is ignored), without their libm call: GCC inlines those only under
// -ffinite-math-only, and shading calls them a few times a hit.
inline double maxNum(double a, double b) { return (a < b || a != a) ? b : a; }
inline double minNum(double a, double b) { return (b < a || a != a) ? b : a; }
inline double maxComponent(Vec3 v) { return maxNum(v.x, maxNum(v.y, v.z)); }

using Color = Vec3;   // r, g, b in x, y, z

} // namespace imagin
