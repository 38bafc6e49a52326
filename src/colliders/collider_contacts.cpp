#include "collider_contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drape {
namespace {

// The colliders that may come within `by` of box in the substep, into near; returns how many.
std::uint32_t collidersNear(const Aabb& box, float by, std::span<const ColliderSubstep> placed,
                            std::span<std::uint32_t> near) {
  std::uint32_t count = 0;
  for (std::uint32_t c = 0; c < placed.size(); ++c) {
    if (placed[c].mayReach(box, by)) near[count++] = c;
  }
  return count;
}

// A surface point found for a body, kept while it is among the body's nearest.
struct Candidate {
  std::uint32_t collider = 0;
  SurfacePoint surface;
};

// The nearest `Most` colliders' surface points to `from` (where the body was at the start of the
// substep) within reach, nearest first (the lower collider index first at equal distance, so the
// choice does not depend on anything but the state). With planesApart, half-spaces are left out (a
// cloth solves them whole). Returns how many were found.
template <int Most>
int nearestSurfaces(Vec3 from, float reach, std::span<const Collider> colliders,
                    std::span<const ColliderSubstep> placed, std::span<const std::uint32_t> near, bool planesApart,
                    Candidate (&found)[Most]) {
  int count = 0;
  for (std::uint32_t c : near) {
    if ((planesApart && placed[c].isPlane) || !placed[c].mayReach(from, reach)) continue;
    SurfacePoint surface;
    if (!colliders[c].geometry->nearestSurface(placed[c].start.applyInverse(from), reach, surface)) continue;
    int slot = count < Most ? count++ : Most;
    while (slot > 0 && found[slot - 1].surface.distance > surface.distance) {
      if (slot < Most) found[slot] = found[slot - 1];
      --slot;
    }
    if (slot < Most) found[slot] = {c, surface};
  }
  return count;
}

// The contact plane of a surface point (in the collider's frame) for a body of `radius`, where the
// collider is at the end of the substep, and how far that point moves over the substep.
ColliderContact contactFor(std::uint32_t body, const Candidate& candidate, const ColliderSubstep& placed,
                           float radius) {
  const Vec3 normal = rotate(placed.end.rotation, candidate.surface.normal);
  const Vec3 pointAtEnd = placed.end.apply(candidate.surface.point);
  // A collider that stands still moves no surface point (and is most of them: spare the transform).
  const Vec3 motion = placed.moves ? pointAtEnd - placed.start.apply(candidate.surface.point) : Vec3{};
  return {body, candidate.collider, normal, dot(normal, pointAtEnd) + radius, motion};
}

// Keeps a body at (x, y, z) in front of a contact plane, then takes Coulomb friction off its slide
// over the substep relative to the surface (position-based friction, Mueller et al. 2014, "Unified
// Particle Physics for Real-Time Applications", 6.1): a slide shorter than the static coefficient
// times the push is undone (the body sticks), a longer one shortened by the kinetic coefficient times
// the push.
void projectOntoContact(float& x, float& y, float& z, float previousX, float previousY, float previousZ,
                        const ColliderContact& contact, const Collider& collider) {
  const Vec3 n = contact.normal;
  const float gap = n.x * x + n.y * y + n.z * z - contact.offset;
  if (gap >= 0.0f) return;
  const float depth = -gap;
  x += n.x * depth;
  y += n.y * depth;
  z += n.z * depth;
  const Vec3 slide = Vec3{x - previousX, y - previousY, z - previousZ} - contact.surfaceMotion;
  const Vec3 tangential = slide - n * dot(n, slide);
  const float squared = dot(tangential, tangential);
  if (squared <= 0.0f) return;
  // Sticking, the common case of what rests on a collider, needs no square root.
  const float held = collider.staticFriction * depth;
  const float removed = squared <= held * held ? 1.0f : std::min(1.0f, collider.friction * depth / std::sqrt(squared));
  x -= tangential.x * removed;
  y -= tangential.y * removed;
  z -= tangential.z * removed;
}

}  // namespace

bool ColliderSubstep::mayReach(Vec3 p, float by) const {
  if (isPlane) return dot(planeNormal, p) < planeOffset + by;
  return p.x >= bounds.min.x - by && p.y >= bounds.min.y - by && p.z >= bounds.min.z - by && p.x <= bounds.max.x + by &&
         p.y <= bounds.max.y + by && p.z <= bounds.max.z + by;
}

bool ColliderSubstep::mayReach(const Aabb& box, float by) const {
  if (isPlane) {
    // The box's corner deepest along the normal.
    const Vec3 centre = (box.min + box.max) * 0.5f, half = (box.max - box.min) * 0.5f;
    const float spread =
        std::fabs(planeNormal.x) * half.x + std::fabs(planeNormal.y) * half.y + std::fabs(planeNormal.z) * half.z;
    return dot(planeNormal, centre) - spread < planeOffset + by;
  }
  const Vec3 b{by, by, by};
  return bounds.overlaps({box.min - b, box.max + b});
}

void placeColliders(std::span<const Collider> colliders, float from, float to, std::span<ColliderSubstep> out) {
  for (std::size_t c = 0; c < colliders.size(); ++c) {
    const Collider& collider = colliders[c];
    ColliderSubstep& placed = out[c];
    placed.start = collider.poseAfter(from);
    placed.end = collider.poseAfter(to);
    placed.moves = !(placed.start.position == placed.end.position && placed.start.rotation == placed.end.rotation);
    if (collider.geometry->isHalfSpace()) {
      constexpr float kInfinity = std::numeric_limits<float>::infinity();
      placed.bounds = {{-kInfinity, -kInfinity, -kInfinity}, {kInfinity, kInfinity, kInfinity}};
      placed.isPlane = placed.start.rotation == placed.end.rotation;
      placed.planeNormal = rotate(placed.end.rotation, {0.0f, 1.0f, 0.0f});
      placed.planeOffset =
          std::fmax(dot(placed.planeNormal, placed.start.position), dot(placed.planeNormal, placed.end.position));
      continue;
    }
    const Aabb a = placedBounds(collider.localBounds, placed.start);
    const Aabb b = placedBounds(collider.localBounds, placed.end);
    placed.bounds = {{std::fmin(a.min.x, b.min.x), std::fmin(a.min.y, b.min.y), std::fmin(a.min.z, b.min.z)},
                     {std::fmax(a.max.x, b.max.x), std::fmax(a.max.y, b.max.y), std::fmax(a.max.z, b.max.z)}};
  }
}

void gatherClothColliderContacts(Cloth& cloth, std::span<const Collider> colliders,
                                 std::span<const ColliderSubstep> placed, float extraReach,
                                 std::span<std::uint32_t> near) {
  ColliderContactList& list = cloth.colliderContacts;
  list.count = 0;
  list.halfSpaceCount = 0;
  if (list.contacts.size() == 0) return;
  // What may bring a particle into contact within the substep besides its own travel: something
  // pushing it, and its links pulling it (a quarter link covers the swing of a relaxed cloth).
  const float margin = cloth.thickness + extraReach + 0.25f * cloth.spacing;
  const std::uint32_t nearCount = collidersNear(cloth.bounds, margin, placed, near);
  if (nearCount == 0) return;
  const std::span<const std::uint32_t> nearby = near.first(nearCount);
  list.halfSpaceCount = 0;
  bool others = false;
  for (std::uint32_t c : nearby) {
    if (placed[c].isPlane) {
      // The plane as one contact, for every particle: it does not turn, so its points all move alike.
      const ColliderSubstep& plane = placed[c];
      list.halfSpaces[list.halfSpaceCount++] = {0, c, plane.planeNormal,
                                                dot(plane.planeNormal, plane.end.position) + cloth.thickness,
                                                plane.end.position - plane.start.position};
    } else {
      others = true;
    }
  }
  if (!others) return;
  const ParticleArrays& p = cloth.particles;
  for (std::uint32_t k = 0; k < p.size(); ++k) {
    if (p.inverseMass[k] == 0.0f) continue;
    const Vec3 from{p.previousX[k], p.previousY[k], p.previousZ[k]};
    const float reach = margin + length(Vec3{p.x[k], p.y[k], p.z[k]} - from);
    Candidate found[kMostPlanesPerParticle];
    const int count = nearestSurfaces(from, reach, colliders, placed, nearby, true, found);
    for (int i = 0; i < count; ++i)
      list.contacts[list.count++] = contactFor(k, found[i], placed[found[i].collider], cloth.thickness);
  }
}

void gatherSphereColliderContacts(const SpherePool& spheres, std::span<const std::uint32_t> live,
                                  std::span<const Collider> colliders, std::span<const ColliderSubstep> placed,
                                  ColliderContactList& out, std::span<std::uint32_t> near) {
  out.count = 0;
  if (out.contacts.size() == 0) return;
  for (std::uint32_t k : live) {
    const Vec3 from = spheres.previousPosition(k);
    const float radius = spheres.radius[k];
    // As the broad phase's margin: what other spheres and the cloth may push it within the substep.
    const float reach = 1.25f * radius + 0.005f + length(spheres.position(k) - from);
    const std::uint32_t nearCount = collidersNear(Aabb{from, from}, reach, placed, near);
    Candidate found[kMostPlanesPerSphere];
    const int count = nearestSurfaces(from, reach, colliders, placed, near.first(nearCount), false, found);
    for (int i = 0; i < count; ++i)
      out.contacts[out.count++] = contactFor(k, found[i], placed[found[i].collider], radius);
  }
}

void solveClothColliderContacts(Cloth& cloth, std::span<const Collider> colliders) {
  ParticleArrays& p = cloth.particles;
  const ColliderContactList& list = cloth.colliderContacts;
  for (std::uint32_t h = 0; h < list.halfSpaceCount; ++h) {
    const ColliderContact& contact = list.halfSpaces[h];
    const std::uint32_t c = contact.collider;
    const Vec3 n = contact.normal;
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      if (n.x * p.x[k] + n.y * p.y[k] + n.z * p.z[k] >= contact.offset || p.inverseMass[k] == 0.0f) continue;
      projectOntoContact(p.x[k], p.y[k], p.z[k], p.previousX[k], p.previousY[k], p.previousZ[k], contact, colliders[c]);
    }
  }
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const ColliderContact& contact = list.contacts[i];
    const std::uint32_t k = contact.body;
    projectOntoContact(p.x[k], p.y[k], p.z[k], p.previousX[k], p.previousY[k], p.previousZ[k], contact,
                       colliders[contact.collider]);
  }
}

void solveSphereColliderContacts(SpherePool& spheres, const ColliderContactList& list,
                                 std::span<const Collider> colliders) {
  for (std::uint32_t i = 0; i < list.count; ++i) {
    const ColliderContact& contact = list.contacts[i];
    const std::uint32_t k = contact.body;
    projectOntoContact(spheres.x[k], spheres.y[k], spheres.z[k], spheres.previousX[k], spheres.previousY[k],
                       spheres.previousZ[k], contact, colliders[contact.collider]);
  }
}

bool isHeldByColliders(const ColliderContactList& list, std::uint32_t body, Vec3 to) {
  return planeUnder(list, body, to, 0.0f) != nullptr;
}

const ColliderContact* planeUnder(const ColliderContactList& list, std::uint32_t body, Vec3 x, float gap) {
  for (std::uint32_t h = 0; h < list.halfSpaceCount; ++h) {
    const ColliderContact& plane = list.halfSpaces[h];
    if (plane.normal.x * x.x + plane.normal.y * x.y + plane.normal.z * x.z < plane.offset + gap) return &plane;
  }
  const ColliderContact* first = list.contacts.data();
  const ColliderContact* last = first + list.count;
  const ColliderContact* own =
      std::lower_bound(first, last, body, [](const ColliderContact& c, std::uint32_t b) { return c.body < b; });
  for (; own != last && own->body == body; ++own) {
    if (dot(own->normal, x) < own->offset + gap) return own;
  }
  return nullptr;
}

}  // namespace drape
