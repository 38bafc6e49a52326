#include "quiet_patches.h"

#include <algorithm>
#include <cmath>

namespace drape {
namespace {

constexpr float kSmoothAngle = 1.0471976f;  // 60 degrees: the spread of a smooth neighbourhood's normals
constexpr float kHalfTurn = 3.14159265f;

Vec3 positionOf(const ParticleArrays& p, std::uint32_t k) { return {p.x[k], p.y[k], p.z[k]}; }

Aabb unionOf(const Aabb& a, const Aabb& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y), std::min(a.min.z, b.min.z)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y), std::max(a.max.z, b.max.z)}};
}

constexpr Aabb kNoBox{{1e30f, 1e30f, 1e30f}, {-1e30f, -1e30f, -1e30f}};

// Calls visit(triangle) for every triangle of a patch.
template <typename Visit>
void forEachPatchTriangle(const ClothTopology& topology, const ClothPatch& patch, Visit&& visit) {
  if (!topology.isGrid()) {
    for (std::uint32_t t = patch.triangleBegin; t < patch.triangleEnd; ++t) visit(t);
    return;
  }
  const auto cellsU = static_cast<std::uint32_t>(topology.resolutionU - 1);
  for (int j = patch.cellV0; j < patch.cellV1; ++j) {
    for (int i = patch.cellU0; i < patch.cellU1; ++i) {
      const std::uint32_t cell = static_cast<std::uint32_t>(j) * cellsU + static_cast<std::uint32_t>(i);
      visit(2 * cell);
      visit(2 * cell + 1);
    }
  }
}

// Angle between two unit vectors.
float angleBetween(Vec3 a, Vec3 b) { return std::acos(std::clamp(dot(a, b), -1.0f, 1.0f)); }

bool isNeighbour(const QuietPatches& patches, std::uint32_t p, std::uint32_t q) {
  const auto begin = patches.neighbours.begin() + patches.neighbourStart[p];
  const auto end = patches.neighbours.begin() + patches.neighbourStart[p + 1];
  return std::binary_search(begin, end, q);
}

bool isSmooth(const QuietPatches& patches, std::uint32_t p) {
  if (patches.halfAngle[p] > kSmoothAngle) return false;
  for (std::uint32_t n = patches.neighbourStart[p]; n < patches.neighbourStart[p + 1]; ++n) {
    const std::uint32_t q = patches.neighbours[n];
    if (angleBetween(patches.axis[p], patches.axis[q]) + patches.halfAngle[q] > kSmoothAngle) return false;
  }
  return true;
}

// The normals' sum and the box of each patch of one cloth (first: its first patch).
void boundPatches(QuietPatches& patches, const Cloth& cloth, std::uint32_t clothFirst, std::uint32_t first,
                  const Aabb* reach, const Vec3* heading) {
  const ClothTopology& topology = *cloth.topology;
  for (std::uint32_t k = 0; k < topology.patches.size(); ++k) {
    Vec3 sum{};
    Aabb box = kNoBox;
    forEachPatchTriangle(topology, topology.patches[k], [&](std::uint32_t t) {
      const std::uint32_t* c = &topology.triangles[3 * t];
      const Vec3 a = positionOf(cloth.particles, c[0]), b = positionOf(cloth.particles, c[1]),
                 d = positionOf(cloth.particles, c[2]);
      sum += normalize(cross(b - a, d - a));
      const Vec3 ha = heading[clothFirst + c[0]], hb = heading[clothFirst + c[1]], hd = heading[clothFirst + c[2]];
      sum += normalize(cross(hb - ha, hd - ha));
      box =
          unionOf(unionOf(box, reach[clothFirst + c[0]]), unionOf(reach[clothFirst + c[1]], reach[clothFirst + c[2]]));
    });
    patches.normalSum[first + k] = sum;
    patches.box[first + k] = box;
  }
}

// Each patch's mean normal and how far its normals spread from it.
void spreadOfNormals(QuietPatches& patches, const Cloth& cloth, std::uint32_t clothFirst, std::uint32_t first,
                     const Vec3* heading) {
  const ClothTopology& topology = *cloth.topology;
  for (std::uint32_t k = 0; k < topology.patches.size(); ++k) {
    const Vec3 sum = patches.normalSum[first + k];
    const float length2 = lengthSquared(sum);
    if (!(length2 > 1e-12f)) {
      patches.axis[first + k] = {};
      patches.halfAngle[first + k] = kHalfTurn;
      continue;
    }
    const Vec3 axis = sum * (1.0f / std::sqrt(length2));
    float least = 1.0f;
    forEachPatchTriangle(topology, topology.patches[k], [&](std::uint32_t t) {
      const std::uint32_t* c = &topology.triangles[3 * t];
      const Vec3 a = positionOf(cloth.particles, c[0]), b = positionOf(cloth.particles, c[1]),
                 d = positionOf(cloth.particles, c[2]);
      const Vec3 ha = heading[clothFirst + c[0]], hb = heading[clothFirst + c[1]], hd = heading[clothFirst + c[2]];
      // A collapsed triangle has no normal: it counts as pointing anywhere.
      const Vec3 n0 = cross(b - a, d - a), n1 = cross(hb - ha, hd - ha);
      const float l0 = lengthSquared(n0), l1 = lengthSquared(n1);
      least = std::min(least, l0 > 0.0f ? dot(axis, n0) / std::sqrt(l0) : -1.0f);
      least = std::min(least, l1 > 0.0f ? dot(axis, n1) / std::sqrt(l1) : -1.0f);
    });
    patches.axis[first + k] = axis;
    patches.halfAngle[first + k] = std::acos(std::clamp(least, -1.0f, 1.0f));
  }
}

}  // namespace

void reserveQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths,
                         std::span<const std::uint32_t> clothFirst) {
  patches.patchFirst.assign(cloths.size(), UINT32_MAX);
  patches.triangleFirst.assign(cloths.size(), UINT32_MAX);
  std::uint32_t patchCount = 0, triangleCount = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    patches.patchFirst[c] = patchCount;
    patches.triangleFirst[c] = triangleCount;
    patchCount += static_cast<std::uint32_t>(cloths[c].topology->patches.size());
    triangleCount += cloths[c].topology->triangleCount();
  }
  patches.patchCount = patchCount;
  patches.patchOfTriangle = AlignedArray<std::uint32_t>(triangleCount);
  patches.neighbourStart.assign(1, 0u);
  patches.neighbours.clear();
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    const ClothTopology& topology = *cloths[c].topology;
    // The patches each particle is in, then each patch's neighbours through its particles.
    std::vector<std::vector<std::uint32_t>> patchesOf(cloths[c].particles.size());
    for (std::uint32_t k = 0; k < topology.patches.size(); ++k) {
      forEachPatchTriangle(topology, topology.patches[k], [&](std::uint32_t t) {
        patches.patchOfTriangle[patches.triangleFirst[c] + t] = k;
        for (int e = 0; e < 3; ++e) {
          std::vector<std::uint32_t>& list = patchesOf[topology.triangles[3 * t + e]];
          if (list.empty() || list.back() != k) list.push_back(k);
        }
      });
    }
    std::vector<std::vector<std::uint32_t>> around(topology.patches.size());
    for (const std::vector<std::uint32_t>& list : patchesOf) {
      for (std::uint32_t p : list) around[p].insert(around[p].end(), list.begin(), list.end());
    }
    for (std::uint32_t k = 0; k < around.size(); ++k) {
      std::vector<std::uint32_t>& list = around[k];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (std::uint32_t q : list) {
        if (q != k) patches.neighbours.push_back(patches.patchFirst[c] + q);
      }
      patches.neighbourStart.push_back(static_cast<std::uint32_t>(patches.neighbours.size()));
    }
  }
  patches.normalSum = AlignedArray<Vec3>(patchCount);
  patches.axis = AlignedArray<Vec3>(patchCount);
  patches.centre = AlignedArray<Vec3>(patchCount);
  patches.halfAngle = AlignedArray<float>(patchCount);
  patches.box = AlignedArray<Aabb>(patchCount);
  patches.quiet = AlignedArray<std::uint8_t>(patchCount);
  patches.hash.reserve(patchCount);
}

void findQuietPatches(QuietPatches& patches, std::span<const Cloth> cloths, std::span<const std::uint32_t> clothFirst,
                      const Aabb* reach, const Vec3* heading) {
  double sideSum = 0.0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (clothFirst[c] == UINT32_MAX) continue;
    boundPatches(patches, cloths[c], clothFirst[c], patches.patchFirst[c], reach, heading);
    spreadOfNormals(patches, cloths[c], clothFirst[c], patches.patchFirst[c], heading);
  }
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    const Aabb& box = patches.box[p];
    patches.centre[p] = (box.min + box.max) * 0.5f;
    sideSum += std::max({box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z});
    patches.quiet[p] = isSmooth(patches, p) ? 1 : 0;
  }
  if (patches.patchCount == 0) return;
  // Patches that overlap one that is not their neighbour (or of another cloth) are not quiet.
  const auto meanSide = static_cast<float>(sideSum / patches.patchCount);
  patches.hash.build(patches.centre.data(), patches.box.data(), patches.patchCount, std::max(meanSide, 1e-6f),
                     0.5f * meanSide);
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    if (patches.quiet[p] == 0) continue;
    patches.hash.forEachOverlap(patches.box[p], [&](std::uint32_t q) {
      if (q != p && !isNeighbour(patches, p, q)) patches.quiet[p] = 0;
    });
  }
}

}  // namespace drape
