#pragma once
/// \file ids.h
/// Handles to objects owned by a World. A handle is a slot index plus a generation: when a slot is
/// reused (a culled projectile's slot given to a new one), the generation changes, so an old handle is
/// recognisably stale instead of silently naming the new object.

#include <cstdint>

namespace drape {

/// Handle to a cloth in a World.
struct ClothId {
  std::uint32_t index = UINT32_MAX;  ///< slot index; UINT32_MAX for "no cloth"
  std::uint32_t generation = 0;      ///< generation of the slot when the handle was made
  /// True for a handle that was ever returned by the world (it may still be stale).
  constexpr bool isValid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(ClothId, ClothId) = default;
};

/// Handle to a sphere (a projectile or a placed ball) in a World.
struct SphereId {
  std::uint32_t index = UINT32_MAX;  ///< slot index; UINT32_MAX for "no sphere"
  std::uint32_t generation = 0;      ///< generation of the slot when the handle was made
  /// True for a handle that was ever returned by the world (it may still be stale).
  constexpr bool isValid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(SphereId, SphereId) = default;
};

/// Handle to a cannon in a World. Cannons are never removed, so the index alone is enough.
struct CannonId {
  std::uint32_t index = UINT32_MAX;  ///< cannon index; UINT32_MAX for "no cannon"
  /// True for a handle that names a cannon.
  constexpr bool isValid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(CannonId, CannonId) = default;
};

/// Handle to a collider in a World. Colliders are never removed, so the index alone is enough.
struct ColliderId {
  std::uint32_t index = UINT32_MAX;  ///< collider index; UINT32_MAX for "no collider"
  /// True for a handle that names a collider.
  constexpr bool isValid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(ColliderId, ColliderId) = default;
};

/// Handle to an attachment of cloth particles to a moving frame or collider (World::attach).
struct AttachmentId {
  std::uint32_t index = UINT32_MAX;  ///< attachment index; UINT32_MAX for "no attachment"
  /// True for a handle that names an attachment.
  constexpr bool isValid() const { return index != UINT32_MAX; }
  friend constexpr bool operator==(AttachmentId, AttachmentId) = default;
};

}  // namespace drape
