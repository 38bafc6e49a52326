#pragma once
/// \file particle_drag.h
/// Dragging a cloth particle with the mouse through the library's moving attachments (the mechanism
/// that carries a cape on a character): the particle is attached to a frame of its own, the frame is
/// moved towards the cursor before every step, and letting go detaches it, so it leaves with the
/// frame's velocity. Nothing here needs a window, so it is unit-tested.

#include <optional>

#include "drape/ids.h"
#include "drape/math.h"
#include "drape/world.h"
#include "drape_render/camera.h"

namespace drape_demo {

/// Fastest a dragged particle is moved, m/s: a cursor thrown across the screen (or a plane met at a
/// grazing angle, far away) would otherwise fling the cloth at the library's speed limit.
inline constexpr float kMaxDragSpeed = 20.0f;

/// Where a dragged frame at `from` aims for in one step towards `to`: `to` itself, or the point on
/// the way that keeps it within maxSpeed over the step.
drape::Vec3 dragStepTarget(drape::Vec3 from, drape::Vec3 to, float timestep, float maxSpeed);

/// One cloth particle held by the mouse.
class ParticleDrag {
 public:
  /// Takes hold of a particle: attaches it to a frame where it is now. It is then dragged in the plane
  /// through that point with normal planeNormal (towards the camera).
  ParticleDrag(drape::World& world, drape::ClothId cloth, int particle, drape::Vec3 planeNormal);

  /// Sets the point the particle is dragged to: where the ray meets its plane (unchanged when the ray
  /// misses the plane).
  void follow(const drape_render::Ray& ray);

  /// Sets the frame moving towards the cursor's point over the next step. Call before every step.
  void beforeStep(drape::World& world) const;

  /// Puts the particle at the cursor's point at once, still (while the simulation is paused, so that
  /// it shows the drag; the frame catches up in the next step).
  void showWhilePaused(drape::World& world) const;

  /// Lets the particle go, with the velocity the frame gave it.
  void release(drape::World& world) const;

  drape::ClothId cloth() const { return cloth_; }                 ///< the cloth held
  int particle() const { return particle_; }                      ///< the particle held
  drape::Vec3 target() const { return target_; }                  ///< where the cursor puts it
  drape::AttachmentId attachment() const { return attachment_; }  ///< its frame in the world

 private:
  drape::ClothId cloth_;
  int particle_ = -1;
  drape::Vec3 planeNormal_;
  drape::Vec3 target_;
  drape::AttachmentId attachment_;
};

}  // namespace drape_demo
