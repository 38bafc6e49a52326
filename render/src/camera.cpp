/// \file camera.cpp
/// Camera matrices, the orbit controller and the framing of a world.

#include "drape_render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drape/world.h"

namespace drape_render {
namespace {

using drape::Vec3;

constexpr float kDegrees = std::numbers::pi_v<float> / 180.0f;
constexpr float kMaxPitch = 89.0f * kDegrees;
constexpr float kMinDistance = 0.2f;
constexpr float kMaxDistance = 500.0f;

/// The camera's right, up and backward unit vectors (eye space x, y, z in world space).
struct Basis {
  Vec3 right, up, back;
};

Basis cameraBasis(const Camera& camera) {
  const Vec3 back = drape::normalize(camera.position - camera.target);
  // Looking straight up or down: any right vector perpendicular to the view will do.
  Vec3 right = drape::cross(Vec3{0.0f, 1.0f, 0.0f}, back);
  if (drape::lengthSquared(right) < 1e-12f) right = Vec3{1.0f, 0.0f, 0.0f};
  right = drape::normalize(right);
  return {right, drape::cross(back, right), back};
}

}  // namespace

Mat4 viewMatrix(const Camera& camera) {
  const Basis b = cameraBasis(camera);
  const Vec3 eye = camera.position;
  Mat4 view;
  const Vec3 rows[3] = {b.right, b.up, b.back};
  for (int row = 0; row < 3; ++row) {
    view.m[0 * 4 + row] = rows[row].x;
    view.m[1 * 4 + row] = rows[row].y;
    view.m[2 * 4 + row] = rows[row].z;
    view.m[3 * 4 + row] = -drape::dot(rows[row], eye);
  }
  return view;
}

Mat4 projectionMatrix(const Camera& camera, float aspect, float nearPlane, float farPlane) {
  const float f = 1.0f / std::tan(0.5f * camera.fovDegrees * kDegrees);
  Mat4 p;
  p.m[0] = f / aspect;
  p.m[5] = f;
  p.m[10] = (farPlane + nearPlane) / (nearPlane - farPlane);
  p.m[11] = -1.0f;
  p.m[14] = 2.0f * farPlane * nearPlane / (nearPlane - farPlane);
  p.m[15] = 0.0f;
  return p;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) sum += a.m[k * 4 + row] * b.m[column * 4 + k];
      r.m[column * 4 + row] = sum;
    }
  }
  return r;
}

Ray cameraRay(const Camera& camera, float aspect, float ndcX, float ndcY) {
  const Basis b = cameraBasis(camera);
  const float halfHeight = std::tan(0.5f * camera.fovDegrees * kDegrees);
  const Vec3 direction = b.right * (ndcX * halfHeight * aspect) + b.up * (ndcY * halfHeight) - b.back;
  return {camera.position, drape::normalize(direction)};
}

Camera frameWorld(const drape::World& world) {
  drape::Aabb box{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};
  auto include = [&box](Vec3 p) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y), std::min(box.min.z, p.z)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y), std::max(box.max.z, p.z)};
  };
  for (int i = 0; i < world.clothCount(); ++i) {
    const drape::ClothView cloth = world.cloth(world.clothId(i));
    for (std::size_t p = 0; p < cloth.x.size(); ++p) include({cloth.x[p], cloth.y[p], cloth.z[p]});
  }
  for (int i = 0; i < world.cannonCount(); ++i)
    include(world.cannon(drape::CannonId{static_cast<std::uint32_t>(i)}).position);
  if (box.min.x > box.max.x) include({0.0f, 1.0f, 0.0f});
  Camera camera;
  camera.target = (box.min + box.max) * 0.5f;
  const float radius = std::max(1.0f, 0.5f * drape::length(box.max - box.min));
  // Far enough that a sphere of that radius fits the vertical field of view, from the front and above.
  const float distance = 1.2f * radius / std::sin(0.5f * camera.fovDegrees * kDegrees);
  camera.position = camera.target + drape::normalize(Vec3{0.0f, 0.35f, 1.0f}) * distance;
  return camera;
}

OrbitCamera OrbitCamera::fromCamera(const Camera& camera) {
  OrbitCamera orbit;
  orbit.target = camera.target;
  orbit.fovDegrees = camera.fovDegrees;
  const Vec3 offset = camera.position - camera.target;
  orbit.distance = std::clamp(drape::length(offset), kMinDistance, kMaxDistance);
  orbit.yaw = std::atan2(offset.x, offset.z);
  orbit.pitch = std::clamp(std::asin(std::clamp(offset.y / drape::length(offset), -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  return orbit;
}

Camera OrbitCamera::camera() const {
  const Vec3 offset{std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
  return {target + offset * distance, target, fovDegrees};
}

void OrbitCamera::rotate(float deltaYaw, float deltaPitch) {
  yaw = std::remainder(yaw + deltaYaw, 2.0f * std::numbers::pi_v<float>);
  pitch = std::clamp(pitch + deltaPitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float right, float up) {
  const Basis b = cameraBasis(camera());
  target += (b.right * right + b.up * up) * distance;
}

void OrbitCamera::zoom(float factor) { distance = std::clamp(distance * factor, kMinDistance, kMaxDistance); }

}  // namespace drape_render
