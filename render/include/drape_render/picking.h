#pragma once
/// \file picking.h
/// Finding the cloth particle under the mouse, for grabbing and dragging it.

#include <optional>

#include "drape/ids.h"
#include "drape_render/camera.h"

namespace drape {
class World;
}

namespace drape_render {

/// A particle hit by a ray.
struct ParticlePick {
  drape::ClothId cloth;  ///< the cloth it belongs to
  int particle = -1;     ///< its index in that cloth
  float depth = 0.0f;    ///< distance along the ray to the point nearest the particle, metres
};

/// The particle nearest the ray's origin among those within maxDistance (metres) of the ray and in
/// front of it; none when no particle is that close. Pinned particles are candidates too.
std::optional<ParticlePick> pickParticle(const drape::World& world, const Ray& ray, float maxDistance);

}  // namespace drape_render
