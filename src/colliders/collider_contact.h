#pragma once
// One contact plane of a body (a cloth particle or a sphere) with a collider, and a body's list of
// them for one substep (collider_contacts.h makes and projects them).

#include <cstdint>

#include "../aligned_array.h"
#include "drape/math.h"

namespace drape {

struct ColliderContact {
  std::uint32_t body = 0;      // particle index, or sphere slot
  std::uint32_t collider = 0;  // index into the world's colliders
  Vec3 normal;                 // unit, out of the collider, at the end of the substep
  float offset = 0.0f;         // the body keeps dot(normal, x) >= offset (its radius included)
  Vec3 surfaceMotion;          // how far the surface point moves over the substep (friction is relative to it)
};

// A body's contacts with colliders in one substep, in a buffer sized when the body was added. The
// half-spaces near a cloth (the ground) are listed apart, as whole planes: every particle is tested
// against them in every sweep, in one pass over the particle arrays, which costs less than a
// contact plane per particle of a cloth lying on the ground.
struct ColliderContactList {
  ColliderContactList() = default;
  ColliderContactList(std::size_t capacity, std::size_t colliders)
      : contacts(capacity, Unfilled{}), halfSpaces(colliders, Unfilled{}) {}
  AlignedArray<ColliderContact> contacts;  // by body, ascending
  std::uint32_t count = 0;
  AlignedArray<ColliderContact> halfSpaces;  // each a plane for every body (body unused)
  std::uint32_t halfSpaceCount = 0;
};

// Whether the colliders hold a body of this list where a push would take it to `to`: behind a
// half-space, or behind one of its own contact planes. What rests on a collider is then not pushed
// into it (shock propagation, Guendelman, Bridson and Fedkiw 2003: what supports a stack is frozen
// for the bodies it carries).
bool isHeldByColliders(const ColliderContactList& list, std::uint32_t body, Vec3 to);

// A cloth particle lies on a collider within this many of its cloth's thickness in front of the
// plane it keeps: at rest it lies on it, or a little in front where the sweeps left it.
constexpr float kLyingGapInThicknesses = 0.25f;

// The plane a body of this list at x lies on: the first half-space, or else the first of its own
// contact planes, that x is behind or within `gap` in front of; nullptr where there is none.
const ColliderContact* planeUnder(const ColliderContactList& list, std::uint32_t body, Vec3 x, float gap);

}  // namespace drape
