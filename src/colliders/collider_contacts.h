#pragma once
// Contacts of cloth particles and spheres with colliders, as contact planes (Jolt's approach for
// soft-body vertices): once per substep, each body near a collider gets the plane through the
// collider's surface point nearest to where the body was at the start of the substep, with its
// normal, both carried along by the collider's motion to where it is at the end of the substep. Each
// sweep then keeps the body in front of its planes by its radius (a cloth's thickness, a sphere's
// radius) and applies Coulomb friction against the surface's motion; one projection serves every
// shape. Because a plane comes from where the body was, a body that crosses a thin collider within a
// substep is put back on the side it came from.

#include <cstdint>
#include <span>

#include "../cloth.h"
#include "../sphere_pool.h"
#include "collider.h"
#include "collider_contact.h"

namespace drape {

// Planes a cloth particle may hold at once (the two nearest colliders: a table's top and its edge's
// box, the ground and a wall), and a sphere (a ball in a corner of the ground and two walls).
inline constexpr int kMostPlanesPerParticle = 2;
inline constexpr int kMostPlanesPerSphere = 3;

// Where a collider is over one substep: at its start and end, and the world box of both.
struct ColliderSubstep {
  Transform start, end;
  bool moves = false;  // start and end differ
  Aabb bounds;         // all space for a half-space
  // A half-space that does not turn within the substep is tested as one: points x with
  // dot(planeNormal, x) < planeOffset + reach may touch it.
  bool isPlane = false;
  Vec3 planeNormal;
  float planeOffset = 0.0f;

  // Whether a point, or any point of a box, is within `by` of what the collider covers in the substep.
  bool mayReach(Vec3 point, float by) const;
  bool mayReach(const Aabb& box, float by) const;
};

// Places every collider over the substep from `from` to `to` seconds after its pose.
void placeColliders(std::span<const Collider> colliders, float from, float to, std::span<ColliderSubstep> out);

// The contact planes of a cloth's free particles with the colliders near them. `extraReach` is how far
// something else may push a particle within the substep (the fastest sphere's travel near it).
// `near` is scratch of one entry per collider.
void gatherClothColliderContacts(Cloth& cloth, std::span<const Collider> colliders,
                                 std::span<const ColliderSubstep> placed, float extraReach,
                                 std::span<std::uint32_t> near);
// The same for the live spheres.
void gatherSphereColliderContacts(const SpherePool& spheres, std::span<const std::uint32_t> live,
                                  std::span<const Collider> colliders, std::span<const ColliderSubstep> placed,
                                  ColliderContactList& out, std::span<std::uint32_t> near);

// One sweep's projection of a cloth's or the spheres' contacts. (Their depth is left out of the
// relaxation's stopping test, as the ground's always was: a body resting on a collider is pushed out
// by the first sweep, and the links' stretch says when the rest has settled.)
void solveClothColliderContacts(Cloth& cloth, std::span<const Collider> colliders);
void solveSphereColliderContacts(SpherePool& spheres, const ColliderContactList& list,
                                 std::span<const Collider> colliders);

}  // namespace drape
