#include "collider.h"

#include <cmath>
#include <variant>

#include "drape/limits.h"

namespace drape {

Transform Collider::poseAfter(float seconds) const {
  return {pose.position + linearVelocity * seconds,
          normalize(rotationVector(angularVelocity * seconds) * pose.rotation)};
}

void Collider::moveTowards(const Transform& target, float seconds) {
  linearVelocity = (target.position - pose.position) / seconds;
  angularVelocity = rotationVectorOf(normalize(target.rotation) * conjugate(pose.rotation)) / seconds;
}

Collider makeCollider(const ColliderDef& def) {
  Collider collider;
  collider.geometry = std::visit(
      [](const auto& shape) -> std::shared_ptr<const ColliderGeometry> { return makeGeometry(shape); }, def.shape);
  collider.localBounds = collider.geometry->bounds();
  collider.pose = {def.transform.position, normalize(def.transform.rotation)};
  collider.linearVelocity = def.linearVelocity;
  collider.angularVelocity = def.angularVelocity;
  collider.friction = def.friction;
  collider.staticFriction = def.staticFriction < 0.0f ? def.friction : def.staticFriction;
  collider.restitution = def.restitution;
  return collider;
}

Aabb placedBounds(const Aabb& local, const Transform& pose) {
  const Vec3 centre = (local.min + local.max) * 0.5f;
  const Vec3 half = (local.max - local.min) * 0.5f;
  // Each world axis spans the absolute values of the rotated local axes times the half sides.
  const Vec3 ex = rotate(pose.rotation, {1.0f, 0.0f, 0.0f}), ey = rotate(pose.rotation, {0.0f, 1.0f, 0.0f}),
             ez = rotate(pose.rotation, {0.0f, 0.0f, 1.0f});
  const Vec3 spread{std::fabs(ex.x) * half.x + std::fabs(ey.x) * half.y + std::fabs(ez.x) * half.z,
                    std::fabs(ex.y) * half.x + std::fabs(ey.y) * half.y + std::fabs(ez.y) * half.z,
                    std::fabs(ex.z) * half.x + std::fabs(ey.z) * half.y + std::fabs(ez.z) * half.z};
  const Vec3 middle = pose.apply(centre);
  return {middle - spread, middle + spread};
}

const char* checkColliderDef(const ColliderDef& def) {
  const char* shapeError = std::visit([](const auto& shape) { return checkShape(shape); }, def.shape);
  if (*shapeError != '\0') return shapeError;
  const Vec3 p = def.transform.position;
  if (!isFinite(p) || std::fabs(p.x) > kMaxColliderSize || std::fabs(p.y) > kMaxColliderSize ||
      std::fabs(p.z) > kMaxColliderSize)
    return "collider position must be finite and within kMaxColliderSize of the origin";
  if (!isUnitQuat(def.transform.rotation)) return "collider rotation must be a unit quaternion";
  if (!isFinite(def.linearVelocity) || !(length(def.linearVelocity) <= kMaxSpeed))
    return "collider linearVelocity must be at most kMaxSpeed";
  if (!isFinite(def.angularVelocity) || !(length(def.angularVelocity) <= kMaxAngularSpeed))
    return "collider angularVelocity must be at most kMaxAngularSpeed";
  if (!(def.friction >= 0.0f && def.friction <= kMaxFriction))
    return "collider friction must be from 0 to kMaxFriction";
  if (!(def.staticFriction <= kMaxFriction) || std::isnan(def.staticFriction))
    return "collider staticFriction must be at most kMaxFriction (negative: the same as friction)";
  if (!(def.restitution >= 0.0f && def.restitution <= 1.0f)) return "collider restitution must be from 0 to 1";
  return "";
}

}  // namespace drape
