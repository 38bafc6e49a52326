#pragma once
// The first test of self-collision's pairs (self_collision.h): of the particles near a patch, those
// whose reach boxes overlap one triangle's sweep and that do not lie next to it at rest. It runs for
// every nearby particle of every triangle of a patch that is not quiet, so it is laid out by side and
// done in SIMD lanes where the machine has them; every level keeps the same particles in the same
// order (only comparisons and exact-order arithmetic).

#include <cstdint>

#include "aligned_array.h"
#include "drape/math.h"

namespace drape {

// The particles a patch's query found, by side: their reach boxes, rest positions and cloths.
struct NearbyParticles {
  AlignedArray<std::uint32_t> key, cloth;
  AlignedArray<float> minX, minY, minZ, maxX, maxY, maxZ;
  AlignedArray<float> restX, restY, restZ;
  std::uint32_t count = 0;

  // Room for `capacity` particles (a query meets each at most once).
  void reserve(std::uint32_t capacity);
  void add(std::uint32_t k, std::uint32_t clothOfK, const Aabb& reach, Vec3 rest) {
    key[count] = k;
    cloth[count] = clothOfK;
    minX[count] = reach.min.x;
    minY[count] = reach.min.y;
    minZ[count] = reach.min.z;
    maxX[count] = reach.max.x;
    maxY[count] = reach.max.y;
    maxZ[count] = reach.max.z;
    restX[count] = rest.x;
    restY[count] = rest.y;
    restZ[count] = rest.z;
    ++count;
  }
};

// One triangle's side of the test.
struct NearbyQuery {
  Aabb box;                 // where the triangle may be in the step
  std::uint32_t cloth = 0;  // its cloth
  Vec3 rest[3];             // its corners at rest
  float restGap2 = 0.0f;    // squared: a particle of its cloth this near a corner at rest is left out
};

// Writes the places (in `nearby`) of the particles that pass, ascending, to out; returns how many.
std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out);

// The same, one particle at a time (the reference the SIMD levels match; tests call it).
std::uint32_t filterNearbyScalar(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out);

}  // namespace drape
