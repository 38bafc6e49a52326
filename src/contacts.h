#pragma once
// Collisions, as constraints projected inside the relaxation (as in the seed): sphere-sphere and
// sphere-cloth (the ground and the other colliders: colliders/collider_contacts.h). Candidates are gathered once per
// substep from the swept boxes of the spheres (so a fast sphere finds what lies along its path) and then projected
// every iteration.
//
// Sphere-cloth contacts are against the cloth's triangles, two-way, with a contact plane fixed at the
// start of each substep (sphere_cloth.h).

#include <cstdint>
#include <span>

#include "aligned_array.h"
#include "cloth.h"
#include "drape/world_def.h"
#include "sphere_cloth.h"
#include "sphere_grid.h"
#include "sphere_pool.h"

namespace drape {

struct SpherePairContact {
  std::uint32_t a = 0, b = 0;  // sphere slots
};

// Contacts of one substep, in fixed-capacity arrays.
struct ContactSet {
  ContactSet() = default;
  // The per-contact buffers are not filled: every entry is written before it is read, so a capacity
  // of millions costs memory only as contacts use it (filling them made a world with max_contacts
  // 2^24 take seconds to build and touch 1.3 GB).
  ContactSet(int capacity, int sphereCapacity)
      : pairs(static_cast<std::size_t>(capacity), Unfilled{}),
        clothContacts(static_cast<std::size_t>(capacity), Unfilled{}),
        bySphere(static_cast<std::size_t>(capacity), Unfilled{}),
        sphereFirst(static_cast<std::size_t>(sphereCapacity) + 1),
        scratch(2 * static_cast<std::size_t>(capacity), Unfilled{}),
        corners(3 * static_cast<std::size_t>(capacity), Unfilled{}),
        predicted(static_cast<std::size_t>(sphereCapacity), Unfilled{}) {}

  AlignedArray<SpherePairContact> pairs;
  AlignedArray<SphereClothContact> clothContacts;
  std::uint32_t pairCount = 0;
  std::uint32_t clothContactCount = 0;
  bool overflowed = false;  // some candidates did not fit and were dropped
  // The cloth contacts grouped by sphere (a stable counting sort of their indices): sphere k's are
  // bySphere[sphereFirst[k] .. sphereFirst[k + 1]).
  AlignedArray<std::uint32_t> bySphere;
  AlignedArray<std::uint32_t> sphereFirst;
  // Scratch of the sweeps: the depths of a sphere's contacts, and for the closing pushes (PushScratch)
  // two floats and three corner keys per contact.
  AlignedArray<float> scratch;
  AlignedArray<std::uint64_t> corners;
  // Where integration put each live sphere this substep (its position when the contacts were
  // gathered): the velocity it came into its contacts with (restitution.h).
  AlignedArray<Vec3> predicted;
  std::span<const std::uint32_t> clothContactsOf(std::uint32_t sphere) const {
    return {bySphere.data() + sphereFirst[sphere], sphereFirst[sphere + 1] - sphereFirst[sphere]};
  }
};

// Scratch of the broad phase, sized for the sphere capacity.
struct BroadPhase {
  BroadPhase() = default;
  explicit BroadPhase(int sphereCapacity)
      : grid(sphereCapacity), sphereBoxes(sphereCapacity), liveSpheres(sphereCapacity) {}

  SphereGrid grid;
  AlignedArray<Aabb> sphereBoxes;           // swept box of each live slot, with contact margin
  AlignedArray<std::uint32_t> liveSpheres;  // live slots in slot order
  std::uint32_t liveCount = 0;
  float maxSphereTravel = 0.0f;  // largest distance a sphere moved in this substep
  std::span<const std::uint32_t> live() const { return {liveSpheres.data(), liveCount}; }
};

// The box of the segment from `from` to `to`, grown by `reach` on every side: what a sphere of that
// reach sweeps moving along it.
Aabb sweptBox(Vec3 from, Vec3 to, float reach);

// The thickest cloth's thickness (0 without cloth): part of every sphere's contact margin.
float thickestCloth(std::span<const Cloth> cloths);
// The box in which sphere k looks for contacts this substep: its swept box with the contact margin.
// Sleeping (sleeping.h) wakes what such a box reaches, so it uses the same.
Aabb sphereContactBox(const SpherePool& spheres, std::uint32_t k, float thickest);

// Lists the live spheres and gathers sphere-sphere and sphere-cloth candidates for this substep.
// Expects cloth bounds to be fresh (updateClothBounds after integration). Sleeping spheres and cloths
// are left out: nothing awake reaches them (sleeping.h wakes what it does first).
void gatherContacts(std::span<Cloth> cloths, const SpherePool& spheres, BroadPhase& broadPhase, ContactSet& contacts);

// Separates overlapping spheres, sharing the correction by inverse mass. Returns the deepest overlap
// met, relative to the sum of radii.
float solveSpherePairs(SpherePool& spheres, const ContactSet& contacts);
// Carries each free cloth a sphere drags along with it, as the sphere-and-patch and the rest of the
// cloth: two bodies moved apart or together by mass until the links between them are not stretched
// (carryFreeClothAlong in sphere_cloth.h). Run after the links' sweep.
void carryFreeCloth(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts);
// Keeps spheres in front of their contact planes with the cloth; corners the ground or another
// collider holds do not move (isHeldByColliders). Returns the deepest penetration met, relative to radius plus
// thickness. In the closing sweep (`closing`), each sphere is pushed out of all its contacts at once, by the shortest
// move that clears them: against cloth that pins hold, which does not move, and apart from the patch of free cloth
// under it (sphere_cloth.h).
float solveSphereCloth(std::span<Cloth> cloths, SpherePool& spheres, ContactSet& contacts, bool closing);

}  // namespace drape
