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

/// A rotation as a unit quaternion (x, y, z vector part, w scalar part); the default is no rotation.
struct Quat {
  float x = 0.0f;  ///< vector part, x
  float y = 0.0f;  ///< vector part, y
  float z = 0.0f;  ///< vector part, z
  float w = 1.0f;  ///< scalar part
  friend constexpr bool operator==(Quat, Quat) = default;
};

/// The rotation by `angle` radians about `axis` (normalised here; a zero axis gives no rotation).
inline Quat axisAngle(Vec3 axis, float angle) {
  const Vec3 unit = normalize(axis);
  const float s = std::sin(0.5f * angle);
  return {unit.x * s, unit.y * s, unit.z * s, std::cos(0.5f * angle)};
}
/// The rotation by |v| radians about v (a rotation vector: angular velocity times time).
inline Quat rotationVector(Vec3 v) {
  const float angle = length(v);
  return angle > 0.0f ? axisAngle(v, angle) : Quat{};
}
/// The rotation a then b (b * a: a applied first).
constexpr Quat operator*(Quat b, Quat a) {
  return {b.w * a.x + b.x * a.w + b.y * a.z - b.z * a.y, b.w * a.y - b.x * a.z + b.y * a.w + b.z * a.x,
          b.w * a.z + b.x * a.y - b.y * a.x + b.z * a.w, b.w * a.w - b.x * a.x - b.y * a.y - b.z * a.z};
}
/// The inverse of a unit quaternion.
constexpr Quat conjugate(Quat q) { return {-q.x, -q.y, -q.z, q.w}; }
/// q scaled to unit length (a zero quaternion becomes no rotation).
inline Quat normalize(Quat q) {
  const float len = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return len > 0.0f ? Quat{q.x / len, q.y / len, q.z / len, q.w / len} : Quat{};
}
/// The rotation vector of a unit quaternion: its axis times its angle, the angle in [0, pi].
inline Vec3 rotationVectorOf(Quat q) {
  if (q.w < 0.0f) q = {-q.x, -q.y, -q.z, -q.w};  // the same rotation, the short way round
  const Vec3 axis{q.x, q.y, q.z};
  const float s = length(axis);
  return s > 0.0f ? axis * (2.0f * std::atan2(s, q.w) / s) : Vec3{};
}
/// v rotated by the unit quaternion q.
constexpr Vec3 rotate(Quat q, Vec3 v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = cross(u, v) * 2.0f;
  return v + t * q.w + cross(u, t);
}
/// True when every component is finite and the length is 1 within 1e-3.
inline bool isUnitQuat(Quat q) {
  const float squared = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  return std::isfinite(squared) && std::fabs(squared - 1.0f) <= 2e-3f;
}

/// A rigid placement: rotate, then translate. Maps a body's local coordinates to world ones.
struct Transform {
  Vec3 position;  ///< metres: where the local origin is
  Quat rotation;  ///< unit quaternion: how the local axes are turned
  /// A local point in world coordinates.
  constexpr Vec3 apply(Vec3 local) const { return rotate(rotation, local) + position; }
  /// A world point in local coordinates.
  constexpr Vec3 applyInverse(Vec3 world) const { return rotate(conjugate(rotation), world - position); }
};

}  // namespace drape
