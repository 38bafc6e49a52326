#pragma once
/// \file math.h
/// Small vector and box types used by the public API. The solver itself works on packed float arrays;
/// these types are for definitions, queries and tests.

#include <cmath>

namespace drape {

/// A 3D vector of floats. Units depend on use: metres, metres per second, newtons.
struct Vec3 {
  float x = 0.0f;  ///< x component
  float y = 0.0f;  ///< y component (up, by convention: gravity is usually -y)
  float z = 0.0f;  ///< z component

  constexpr Vec3& operator+=(Vec3 o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3& operator-=(Vec3 o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3& operator*=(float s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  friend constexpr bool operator==(Vec3, Vec3) = default;
};

/// Component-wise sum.
constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
/// Component-wise difference.
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// Negation.
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
/// Scaling by a scalar.
constexpr Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
/// Scaling by a scalar.
constexpr Vec3 operator*(float s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
/// Division by a scalar.
constexpr Vec3 operator/(Vec3 a, float s) { return {a.x / s, a.y / s, a.z / s}; }
/// Dot product.
constexpr float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product (right-handed).
constexpr Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
/// Squared length.
constexpr float lengthSquared(Vec3 a) { return dot(a, a); }
/// Euclidean length.
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }
/// Unit vector along a; the zero vector stays zero.
inline Vec3 normalize(Vec3 a) {
  const float len = length(a);
  return len > 0.0f ? a / len : Vec3{};
}
/// True when every component is finite (no NaN, no infinity).
inline bool isFinite(Vec3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }
/// True when a can be normalised: finite and non-zero, with a finite squared length (a component
/// beyond about 1e19 would overflow it, and normalize would give zero).
inline bool isDirection(Vec3 a) {
  const float squared = lengthSquared(a);
  return isFinite(a) && squared > 0.0f && std::isfinite(squared);
}

/// Axis-aligned box, min and max corners in metres.
struct Aabb {
  Vec3 min;  ///< smallest corner
  Vec3 max;  ///< largest corner

  /// True when p lies inside or on the box.
  constexpr bool contains(Vec3 p) const {
    return p.x >= min.x && p.y >= min.y && p.z >= min.z && p.x <= max.x && p.y <= max.y && p.z <= max.z;
  }
  /// True when the two boxes share a point (touching counts).
  constexpr bool overlaps(const Aabb& b) const {
    return min.x <= b.max.x && b.min.x <= max.x && min.y <= b.max.y && b.min.y <= max.y && min.z <= b.max.z &&
           b.min.z <= max.z;
  }
};

}  // namespace drape
