#pragma once
/// \file projectile.h
/// Spheres and the cannon that launches them. A sphere is a Verlet particle with a radius: it flies
/// under gravity and collides with other spheres, the ground and the cloth inside the relaxation.

#include <vector>

#include "drape/limits.h"
#include "drape/math.h"

namespace drape {

/// A sphere placed in the world directly.
struct SphereDef {
  Vec3 position;        ///< centre, metres
  Vec3 velocity;        ///< initial velocity, metres per second (at most kMaxSpeed, limits.h)
  float radius = 0.1f;  ///< metres (> 0, <= kMaxRadius)
  float mass = 1.0f;    ///< kilograms (kMinMass to kMaxMass)
  /// Coefficient of restitution (0 to 1) against colliders, the ground and other spheres: the
  /// share of the normal speed of an impact it leaves with (the larger of the two bodies' applies).
  float restitution = 0.0f;
};

/// What a cannon shot looks like: how fast and how big the projectile is.
struct LaunchParams {
  float speed = 10.0f;       ///< muzzle speed, metres per second (0 to kMaxSpeed)
  float radius = 0.1f;       ///< projectile radius, metres (> 0, <= kMaxRadius)
  float mass = 1.0f;         ///< projectile mass, kilograms (kMinMass to kMaxMass)
  float restitution = 0.0f;  ///< projectile coefficient of restitution, 0 to 1 (SphereDef::restitution)
};

/// A cannon: a position, an aim and launch parameters. Shots are fired by World::fire, and also at the
/// scripted times in fireTimes.
struct CannonDef {
  Vec3 position;                      ///< muzzle position: projectiles start here, metres
  Vec3 direction{0.0f, 0.0f, -1.0f};  ///< aim; normalised on use (non-zero)
  LaunchParams launch;                ///< projectile speed, size and mass
  std::vector<float> fireTimes;       ///< scripted shots, seconds of world time, ascending
};

/// Unit aim direction for a yaw (radians about +y, 0 = towards -z) and pitch (radians above the
/// horizontal plane).
Vec3 aimDirection(float yaw, float pitch);

/// Empty string when def is usable, otherwise what is wrong with it.
const char* checkSphereDef(const SphereDef& def);
/// Empty string when def is usable, otherwise what is wrong with it.
const char* checkCannonDef(const CannonDef& def);

}  // namespace drape
