#pragma once
// Which patches of the self-colliding cloths cannot hold a self-contact in the coming step, so that
// self-collision does not look for contacts on their triangles (self_collision.h). A flat or gently
// curved cloth hanging by itself is quiet everywhere, and costs a pass over its triangles' normals.
//
// A patch P is quiet when
// - its *neighbourhood* (P and the patches that share a particle with it) is smooth: every triangle
//   normal there, at the step's start and where the step is heading, lies within 45 degrees of P's
//   mean normal; and
// - no other patch's box (of where its particles may reach in the step) overlaps P's.
// A smooth neighbourhood is a height field over the plane normal to P's mean normal (Volino and
// Magnenat-Thalmann 1994; Provot 1997: a surface whose normals lie within a cone of less than 90
// degrees, and small enough that it cannot wind round, does not meet itself). A particle over a
// triangle of P within the thickness is then within thickness x tan 45 = one thickness of it along
// the cloth, so within two at rest unless the cloth is compressed by half: pairs that close at rest
// are left out anyway (self_collision.h). Particles of patches farther along the cloth, or of other
// cloths, cannot reach P without their boxes overlapping P's.

#include <cstdint>
#include <span>
#include <vector>

#include "aligned_array.h"
#include "cloth.h"
#include "particle_hash.h"

namespace drape {

struct QuietPatches {
  // Per cloth: its first patch and first triangle in the arrays below (UINT32_MAX when the cloth
  // does not collide with itself).
  std::vector<std::uint32_t> patchFirst, triangleFirst;
  std::uint32_t patchCount = 0;
  AlignedArray<std::uint32_t> patchOfTriangle;  // per triangle: its patch, numbered per cloth
  // Patches sharing a particle with patch p (itself not included): neighbours[neighbourStart[p] ..
  // neighbourStart[p + 1]), ascending.
  std::vector<std::uint32_t> neighbourStart, neighbours;
  // Per patch, refreshed every step.
  AlignedArray<Vec3> normalSum, axis, centre;
  AlignedArray<float> halfAngle;  // radians; pi when its normals spread over a half-space or more
  AlignedArray<Aabb> box;
  AlignedArray<std::uint8_t> quiet;
  ParticleHash hash;
  bool isQuiet(std::uint32_t cloth, std::uint32_t triangle) const {
    return quiet[patchFirst[cloth] + patchOfTriangle[triangleFirst[cloth] + triangle]] != 0;
  }
};

// Sizes the arrays and finds each patch's neighbours for the cloths whose clothFirst is set.
void reserveQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths,
                         std::span<const std::uint32_t> clothFirst);

// Marks the quiet patches of the step. reach: per particle key (clothFirst[c] + k), where it may
// reach in the step; heading: where it is heading by the step's end.
void findQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths, std::span<const std::uint32_t> clothFirst,
                      const Aabb* reach, const Vec3* heading);

}  // namespace drape
