/// \file picking.cpp
/// Ray against cloth particles: the nearest particle within a distance of the ray.

#include "drape_render/picking.h"

#include "drape/world.h"

namespace drape_render {

std::optional<ParticlePick> pickParticle(const drape::World& world, const Ray& ray, float maxDistance) {
  std::optional<ParticlePick> best;
  const float maxDistanceSquared = maxDistance * maxDistance;
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothId id = world.clothId(c);
    const drape::ClothView cloth = world.cloth(id);
    for (std::size_t p = 0; p < cloth.x.size(); ++p) {
      const drape::Vec3 toParticle = drape::Vec3{cloth.x[p], cloth.y[p], cloth.z[p]} - ray.origin;
      const float along = drape::dot(toParticle, ray.direction);
      if (along <= 0.0f) continue;  // behind the eye
      const float offRaySquared = drape::lengthSquared(toParticle) - along * along;
      if (offRaySquared > maxDistanceSquared) continue;
      if (!best || along < best->depth) best = ParticlePick{id, static_cast<int>(p), along};
    }
  }
  return best;
}

}  // namespace drape_render
