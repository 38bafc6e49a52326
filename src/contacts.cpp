#include "contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace drape {
namespace {

Vec3 extent(const Aabb& box) { return box.max - box.min; }
float largestSide(const Aabb& box) {
  const Vec3 e = extent(box);
  return std::max({e.x, e.y, e.z});
}

void gatherSpherePairs(BroadPhase& broadPhase, ContactSet& contacts) {
  for (std::uint32_t a : broadPhase.live()) {
    const Aabb& box = broadPhase.sphereBoxes[a];
    broadPhase.grid.forEachCandidate(box, [&](std::uint32_t b) {
      if (b <= a || !box.overlaps(broadPhase.sphereBoxes[b])) return;
      if (contacts.pairCount == contacts.pairs.size()) {
        contacts.overflowed = true;
        return;
      }
      contacts.pairs[contacts.pairCount++] = {a, b};
    });
  }
}

// The boxes of one patch's cells, each over the current and previous positions of its four corners:
// a cell's box holds the boxes of both its triangles, so a cell whose box misses a sphere's box has
// no candidate, and most of a patch is ruled out at the cost of a few min and max per particle.
struct PatchCellBoxes {
  static constexpr int kCorners = kPatchCells + 1;
  // Per corner of the patch (row-major, kCorners a row): the range of its current and previous position.
  float low[3][kCorners * kCorners];
  float high[3][kCorners * kCorners];

  // Where a particle of the patch is in low and high.
  int cornerOf(std::uint32_t particle) const {
    const int i = static_cast<int>(particle) % resolutionU_, j = static_cast<int>(particle) / resolutionU_;
    return (j - firstRow_) * kCorners + (i - firstColumn_);
  }

  PatchCellBoxes(const ParticleArrays& p, const ClothPatch& patch, int resolutionU)
      : resolutionU_(resolutionU), firstColumn_(patch.cellU0), firstRow_(patch.cellV0) {
    const float* now[3] = {p.x.data(), p.y.data(), p.z.data()};
    const float* before[3] = {p.previousX.data(), p.previousY.data(), p.previousZ.data()};
    const int columns = patch.cellU1 - patch.cellU0 + 1;
    for (int j = 0; j <= patch.cellV1 - patch.cellV0; ++j) {
      const std::size_t row = static_cast<std::size_t>(patch.cellV0 + j) * resolutionU + patch.cellU0;
      for (int axis = 0; axis < 3; ++axis) {
        for (int i = 0; i < columns; ++i) {
          low[axis][j * kCorners + i] = std::min(now[axis][row + i], before[axis][row + i]);
          high[axis][j * kCorners + i] = std::max(now[axis][row + i], before[axis][row + i]);
        }
      }
    }
  }

  // Whether the box over corners `corner` (indices into low and high) overlaps box.
  template <int Count>
  bool overlaps(const int (&corner)[Count], const Aabb& box) const {
    const float boxLow[3] = {box.min.x, box.min.y, box.min.z};
    const float boxHigh[3] = {box.max.x, box.max.y, box.max.z};
    for (int axis = 0; axis < 3; ++axis) {
      float lo = low[axis][corner[0]], hi = high[axis][corner[0]];
      for (int k = 1; k < Count; ++k) {
        lo = std::min(lo, low[axis][corner[k]]);
        hi = std::max(hi, high[axis][corner[k]]);
      }
      if (lo > boxHigh[axis] || hi < boxLow[axis]) return false;
    }
    return true;
  }

 private:
  int resolutionU_, firstColumn_, firstRow_;
};

// Whether the box over the current and previous positions of a triangle's corners overlaps box.
bool triangleMeetsBox(const ParticleArrays& p, const std::uint32_t* corners, const Aabb& box) {
  const float* now[3] = {p.x.data(), p.y.data(), p.z.data()};
  const float* before[3] = {p.previousX.data(), p.previousY.data(), p.previousZ.data()};
  const float boxLow[3] = {box.min.x, box.min.y, box.min.z};
  const float boxHigh[3] = {box.max.x, box.max.y, box.max.z};
  for (int axis = 0; axis < 3; ++axis) {
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (int c = 0; c < 3; ++c) {
      lo = std::min({lo, now[axis][corners[c]], before[axis][corners[c]]});
      hi = std::max({hi, now[axis][corners[c]], before[axis][corners[c]]});
    }
    if (lo > boxHigh[axis] || hi < boxLow[axis]) return false;
  }
  return true;
}

// A mesh's patch: its triangles, each tested by its own box.
void gatherMeshPatchContacts(const Cloth& cloth, std::uint32_t clothIndex, std::size_t patchIndex,
                             const SpherePool& spheres, BroadPhase& broadPhase, ContactSet& contacts) {
  const ClothTopology& topology = *cloth.topology;
  const ClothPatch& patch = topology.patches[patchIndex];
  const Aabb& patchBox = cloth.patchBounds[patchIndex];
  broadPhase.grid.forEachCandidate(patchBox, [&](std::uint32_t sphere) {
    const Aabb& sphereBox = broadPhase.sphereBoxes[sphere];
    if (!patchBox.overlaps(sphereBox)) return;
    for (std::uint32_t triangle = patch.triangleBegin; triangle < patch.triangleEnd; ++triangle) {
      if (!triangleMeetsBox(cloth.particles, &topology.triangles[3 * static_cast<std::size_t>(triangle)], sphereBox))
        continue;
      if (contacts.clothContactCount == contacts.clothContacts.size()) {
        contacts.overflowed = true;
        return;
      }
      contacts.clothContacts[contacts.clothContactCount++] =
          makeSphereClothContact(cloth, clothIndex, triangle, spheres, sphere);
    }
  });
}

void gatherPatchContacts(const Cloth& cloth, std::uint32_t clothIndex, std::size_t patchIndex,
                         const SpherePool& spheres, BroadPhase& broadPhase, ContactSet& contacts) {
  const ClothTopology& topology = *cloth.topology;
  if (!topology.isGrid()) {
    gatherMeshPatchContacts(cloth, clothIndex, patchIndex, spheres, broadPhase, contacts);
    return;
  }
  const ClothPatch& patch = topology.patches[patchIndex];
  const Aabb& patchBox = cloth.patchBounds[patchIndex];
  const int cellsU = topology.resolutionU - 1;
  std::optional<PatchCellBoxes> cellBoxes;  // built for the first sphere that meets the patch
  broadPhase.grid.forEachCandidate(patchBox, [&](std::uint32_t sphere) {
    const Aabb& sphereBox = broadPhase.sphereBoxes[sphere];
    if (!patchBox.overlaps(sphereBox)) return;
    if (!cellBoxes) cellBoxes.emplace(cloth.particles, patch, topology.resolutionU);
    for (int v = patch.cellV0; v < patch.cellV1; ++v) {
      for (int u = patch.cellU0; u < patch.cellU1; ++u) {
        // The cell's corners (u, v), (u + 1, v), (u, v + 1), (u + 1, v + 1), as cellBoxes counts them.
        const int first = cellBoxes->cornerOf(topology.particleIndex(u, v));
        const int cell[4] = {first, first + 1, first + PatchCellBoxes::kCorners, first + PatchCellBoxes::kCorners + 1};
        if (!cellBoxes->overlaps(cell, sphereBox)) continue;
        for (int half = 0; half < 2; ++half) {
          const auto triangle = static_cast<std::uint32_t>(2 * (v * cellsU + u) + half);
          const std::uint32_t* corners = &topology.triangles[3 * static_cast<std::size_t>(triangle)];
          const int local[3] = {cellBoxes->cornerOf(corners[0]), cellBoxes->cornerOf(corners[1]),
                                cellBoxes->cornerOf(corners[2])};
          if (!cellBoxes->overlaps(local, sphereBox)) continue;
          if (contacts.clothContactCount == contacts.clothContacts.size()) {
            contacts.overflowed = true;
            return;
          }
          contacts.clothContacts[contacts.clothContactCount++] =
              makeSphereClothContact(cloth, clothIndex, triangle, spheres, sphere);
        }
      }
    }
  });
}

// A stable counting sort of the cloth contacts' indices by sphere slot.
void groupClothContactsBySphere(std::uint32_t slots, ContactSet& contacts) {
  std::uint32_t* first = contacts.sphereFirst.data();
  std::fill(first, first + slots + 1, 0u);
  for (std::uint32_t k = 0; k < contacts.clothContactCount; ++k) ++first[contacts.clothContacts[k].sphere + 1];
  for (std::uint32_t s = 0; s < slots; ++s) first[s + 1] += first[s];
  // Place each index at its sphere's next free position, then shift the starts back.
  for (std::uint32_t k = 0; k < contacts.clothContactCount; ++k) {
    contacts.bySphere[first[contacts.clothContacts[k].sphere]++] = k;
  }
  for (std::uint32_t s = slots; s > 0; --s) first[s] = first[s - 1];
  first[0] = 0;
}

bool touchesAnySphere(const Cloth& cloth, const BroadPhase& broadPhase) {
  for (std::uint32_t sphere : broadPhase.live()) {
    if (cloth.bounds.overlaps(broadPhase.sphereBoxes[sphere])) return true;
  }
  return false;
}

}  // namespace

Aabb sweptBox(Vec3 from, Vec3 to, float reach) {
  return {{std::min(from.x, to.x) - reach, std::min(from.y, to.y) - reach, std::min(from.z, to.z) - reach},
          {std::max(from.x, to.x) + reach, std::max(from.y, to.y) + reach, std::max(from.z, to.z) + reach}};
}

float thickestCloth(std::span<const Cloth> cloths) {
  float thickest = 0.0f;
  for (const Cloth& cloth : cloths) thickest = std::max(thickest, cloth.thickness);
  return thickest;
}

Aabb sphereContactBox(const SpherePool& spheres, std::uint32_t k, float thickest) {
  // The margin catches what relaxation moves into reach after gathering.
  const float margin = 0.25f * spheres.radius[k] + thickest + 0.005f;
  return sweptBox(spheres.previousPosition(k), spheres.position(k), spheres.radius[k] + margin);
}

void gatherContacts(std::span<Cloth> cloths, const SpherePool& spheres, BroadPhase& broadPhase, ContactSet& contacts) {
  contacts.pairCount = 0;
  contacts.clothContactCount = 0;
  contacts.overflowed = false;
  broadPhase.liveCount = 0;
  broadPhase.maxSphereTravel = 0.0f;

  const float thickest = thickestCloth(cloths);
  float cellSize = 0.0f;
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0 || spheres.asleep[k] != 0) continue;
    broadPhase.sphereBoxes[k] = sphereContactBox(spheres, k, thickest);
    broadPhase.liveSpheres[broadPhase.liveCount++] = k;
    contacts.predicted[k] = spheres.position(k);
    broadPhase.maxSphereTravel =
        std::max(broadPhase.maxSphereTravel, length(spheres.position(k) - spheres.previousPosition(k)));
    cellSize = std::max(cellSize, largestSide(broadPhase.sphereBoxes[k]));
  }
  if (broadPhase.liveCount == 0) {
    groupClothContactsBySphere(spheres.slotsInUse, contacts);
    return;
  }

  for (Cloth& cloth : cloths) {
    cloth.nearSpheres = !cloth.asleep && touchesAnySphere(cloth, broadPhase);
    if (!cloth.nearSpheres) continue;
    for (const Aabb& box : cloth.patchBounds) cellSize = std::max(cellSize, largestSide(box));
  }
  // A little larger than every box, so that rounding cannot make a box span three cells.
  broadPhase.grid.build(broadPhase.live(), broadPhase.sphereBoxes.data(), cellSize * 1.01f + 1e-4f);

  gatherSpherePairs(broadPhase, contacts);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].nearSpheres) continue;
    for (std::size_t patch = 0; patch < cloths[c].patchBounds.size(); ++patch) {
      gatherPatchContacts(cloths[c], c, patch, spheres, broadPhase, contacts);
    }
  }
  groupClothContactsBySphere(spheres.slotsInUse, contacts);
}

float solveSpherePairs(SpherePool& spheres, const ContactSet& contacts) {
  float deepest = 0.0f;
  for (std::uint32_t k = 0; k < contacts.pairCount; ++k) {
    const auto [a, b] = contacts.pairs[k];
    const Vec3 offset = spheres.position(b) - spheres.position(a);
    const float distanceSq = lengthSquared(offset);
    const float reach = spheres.radius[a] + spheres.radius[b];
    if (distanceSq >= reach * reach) continue;
    const float distance = std::sqrt(distanceSq);
    // Coincident centres have no direction; separate them vertically.
    const Vec3 normal = distance > 0.0f ? offset / distance : Vec3{0.0f, 1.0f, 0.0f};
    const float wa = spheres.inverseMass[a];
    const float wb = spheres.inverseMass[b];
    const float lambda = (reach - distance) / (wa + wb);
    deepest = std::max(deepest, (reach - distance) / reach);
    spheres.x[a] -= wa * lambda * normal.x;
    spheres.y[a] -= wa * lambda * normal.y;
    spheres.z[a] -= wa * lambda * normal.z;
    spheres.x[b] += wb * lambda * normal.x;
    spheres.y[b] += wb * lambda * normal.y;
    spheres.z[b] += wb * lambda * normal.z;
  }
  return deepest;
}

namespace {

// Projects the sphere's contacts with every cloth, two-way. The sphere's mass is split between the
// contacts that touch it now, each is projected against the sphere where the sweep found it, and the
// sphere moves by the average of their corrections (mass splitting, Tonge et al. 2012). Unlike moving
// it after each contact, the result does not depend on the order of the contacts, so a deep hit does
// not throw the sphere along whichever tilted contact plane came first.
float projectWithSplitMass(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts, std::uint32_t sphere) {
  const std::span<const std::uint32_t> own = contacts.clothContactsOf(sphere);
  // Which contacts touch now: they share the sphere's mass. One clear now is left to the next sweep
  // even if a push of this one brings it into reach, so each depth is measured once more at most.
  float* touches = contacts.scratch.data();
  int touching = 0;
  for (std::size_t i = 0; i < own.size(); ++i) {
    SphereClothContact& contact = contacts.clothContacts[own[i]];
    touches[i] = retakenDepth(cloths[contact.cloth], spheres, contact);
    if (touches[i] > 0.0f) ++touching;
  }
  if (touching == 0) return 0.0f;
  const float splitInverseMass = spheres.inverseMass[sphere] * static_cast<float>(touching);
  float deepest = 0.0f;
  Vec3 sphereMove{};
  for (std::size_t i = 0; i < own.size(); ++i) {
    if (touches[i] <= 0.0f) continue;
    const SphereClothContact& contact = contacts.clothContacts[own[i]];
    Cloth& cloth = cloths[contact.cloth];
    deepest = std::max(deepest, projectSphereClothContact(cloth, spheres, contact, splitInverseMass, sphereMove));
  }
  spheres.moveBy(sphere, sphereMove / static_cast<float>(touching));
  return deepest;
}

// The closing sweep: the sphere and the free cloth under it are pushed apart, then the sphere is
// pushed out of the cloth that pins hold, which does not move.
float closeContacts(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts, std::uint32_t sphere) {
  const std::span<const std::uint32_t> own = contacts.clothContactsOf(sphere);
  const PushScratch scratch{contacts.scratch.data(), contacts.corners.data()};
  const float free = pushSphereAndFreeClothApart(cloths, spheres, sphere, contacts.clothContacts.data(), own, scratch,
                                                 contacts.predicted[sphere]);
  const float held = pushSphereOutOfHeldCloth(cloths, spheres, sphere, contacts.clothContacts.data(), own, scratch,
                                              contacts.predicted[sphere]);
  return std::max(free, held);
}

}  // namespace

void carryFreeCloth(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts) {
  if (std::all_of(cloths.begin(), cloths.end(), [](const Cloth& cloth) { return cloth.isHeld(); })) return;
  const PushScratch scratch{contacts.scratch.data(), contacts.corners.data()};
  for (std::uint32_t sphere = 0; sphere < spheres.slotsInUse; ++sphere) {
    const std::span<const std::uint32_t> own = contacts.clothContactsOf(sphere);
    if (!own.empty()) carryFreeClothAlong(cloths, spheres, sphere, contacts.clothContacts.data(), own, scratch);
  }
}

float solveSphereCloth(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts, bool closing) {
  float deepest = 0.0f;
  for (std::uint32_t sphere = 0; sphere < spheres.slotsInUse; ++sphere) {
    const std::span<const std::uint32_t> own = contacts.clothContactsOf(sphere);
    if (own.empty()) continue;
    const float depth = closing ? closeContacts(cloths, spheres, contacts, sphere)
                                : projectWithSplitMass(cloths, spheres, contacts, sphere);
    deepest = std::max(deepest, depth);
  }
  return deepest;
}

}  // namespace drape
