#pragma once
// Sphere-cloth contacts, two-way, against the cloth's triangles.
//
// Each candidate (sphere, triangle) found by the broad phase becomes a contact plane for the
// substep, computed from where sphere and triangle were at its start: the closest point of the
// triangle to the sphere's centre (as barycentric weights) and the unit normal from that point to
// the centre. Every sweep then keeps the centre at least radius + thickness in front of the moving
// point that those weights pick on the triangle, along that normal:
//     C = dot(c - (w0 x0 + w1 x1 + w2 x2), n) - reach >= 0,
// and removes a violation by moving sphere and corners along n in proportion to their inverse
// masses and weights (momentum is conserved: the cloth slows the sphere and the sphere pushes it).
//
// Fixing the plane at the start of the substep (as Jolt does for soft-body vertices) is what makes it
// robust: a sphere that moves through the cloth within one substep is pushed back to the side it came
// from (continuous collision without substeps), a cloth sweeping past a sphere is caught the same
// way, and the normal cannot flip or tilt as corrections bend the triangles within a sweep, which
// would fling the light particles away from a heavy sphere.
//
// Where the sphere slides over the cloth rather than hits it, a sweep re-takes a pressed contact's
// plane where sphere and triangle are then (retakenDepth): the start plane of a triangle ahead of a
// sliding sphere is tilted back against its motion and would brake it.
//
// The closing sweep of a substep treats a sphere's contacts together instead of one by one: pushed
// out of cloth that pins hold, which does not move (shock propagation: the pins' support reaches a
// ball of any weight), or apart from the patch of free cloth under it, by mass (momentum kept). Both
// use the shortest move that clears every contact at once, which does not depend on their order.

#include <cstdint>
#include <span>

#include "cloth.h"
#include "sphere_pool.h"

namespace drape {

struct SphereClothContact {
  std::uint32_t sphere = 0;
  std::uint32_t cloth = 0;
  std::uint32_t triangle = 0;
  float weights[3] = {1.0f, 0.0f, 0.0f};  // barycentric weights of the contact point
  Vec3 normal;                            // unit, from the triangle towards the sphere
};

// A point of a triangle and its barycentric weights.
struct ClosestPoint {
  Vec3 point;
  float weights[3];
};

// The point of triangle (a, b, c) closest to x, by the region of the triangle's plane that x falls
// in: beyond a corner, beyond an edge, or over the face (Ericson, Real-Time Collision Detection,
// 5.1.5). Each region is told by the signs of dot products of the edges with x's offsets from the
// corners, so only that region's point is computed: one division, where projecting onto the face and
// then onto all three edges took four (most of a sphere's candidate triangles lie beside it, with an
// edge or a corner closest). A triangle collapsed to a segment or a point gives its closest edge point.
ClosestPoint closestOnTriangle(Vec3 a, Vec3 b, Vec3 c, Vec3 x);

// The contact plane of a sphere and a triangle from their positions at the start of the substep.
SphereClothContact makeSphereClothContact(const Cloth& cloth, std::uint32_t clothIndex, std::uint32_t triangle,
                                          const SpherePool& spheres, std::uint32_t sphere);

// How far the sphere is inside radius + thickness of the contact's plane now (negative: clear).
float sphereClothDepth(const Cloth& cloth, const SpherePool& spheres, const SphereClothContact& contact);

// sphereClothDepth, after re-taking the contact's plane where the sphere and the triangle are now
// if the sphere presses it: the plane tangent to the sphere at the triangle's closest point. Each
// sweep takes its depths this way. A plane from the start of the substep is tangent where the sphere
// was: one of a triangle just ahead of a sphere sliding over the cloth is tilted back against its
// motion, and pushing out of it braked the sphere and threw it up (a ball sliding at 2 m/s stopped
// 25 % short of where Coulomb friction says, on a taut net and on cloth lying on a box, at 1 x 10).
// The plane is kept where the sphere is behind it or on the other side of the triangle's plane than
// it started (it went through the cloth: only the start knows the side it came from), where the new
// normal would face the other way, and where the sphere moved, relative to the triangle, by more than
// a quarter of radius + thickness across the triangle's plane in the substep (a hit, which the start
// planes catch however fast).
float retakenDepth(const Cloth& cloth, const SpherePool& spheres, SphereClothContact& contact);

// Projects one contact, moving the cloth's corners and adding the sphere's share of the correction
// to sphereMove (the caller moves the sphere): sphereInverseMass is the sphere's inverse mass times
// the number of its contacts that share it (mass splitting, Tonge et al. 2012). A corner that the
// push would take behind the ground or another collider (isHeldByColliders, with the cloth's
// contact planes of this substep) is held by it: it does not move and the sphere takes its share.
// Returns the depth removed relative to radius + thickness (0 if none).
float projectSphereClothContact(Cloth& cloth, const SpherePool& spheres, const SphereClothContact& contact,
                                float sphereInverseMass, Vec3& sphereMove);

// Scratch of the closing pushes: 2 floats and 3 corner keys per contact of the sphere.
struct PushScratch {
  float* floats = nullptr;
  std::uint64_t* corners = nullptr;
};

// Moves the sphere, and nothing else, by the shortest displacement that clears its contacts
// all[contacts[i]] with cloth that pins hold (Cloth::isHeld): such cloth is treated as immovable, as
// shock propagation treats what supports a stack (Guendelman et al. 2003); then static and kinetic
// Coulomb friction with the cloth's coefficients, bounded by the normal push of the whole substep
// (what the contacts pushed the sphere from `predicted`, where integration put it). The depths are
// retakenDepth's, which may re-take a contact's plane. Returns the deepest penetration met, relative
// to radius + thickness.
float pushSphereOutOfHeldCloth(std::span<const Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                               SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch,
                               Vec3 predicted);

// Separates the sphere from free cloth (no pins): the shortest displacement that clears its contacts
// with such cloth is shared between the sphere and the patch of particles under it (every corner of
// those contacts, moved as one) in inverse proportion to their masses, so momentum is kept and the
// patch, wider than the point the sphere hit, stays in front of it. A patch that would be pushed
// behind the ground or another collider (isHeldByColliders) does not move. Then static and kinetic
// Coulomb friction with the cloth's coefficients between the sphere and the patch, shared the same
// way and bounded by the normal push of the whole substep (what the contacts pushed the sphere from
// `predicted`, where integration put it). The depths are retakenDepth's, as for held cloth.
float pushSphereAndFreeClothApart(std::span<Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                                  SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch,
                                  Vec3 predicted);

// Carries free cloth along with a sphere that drags the patch under it ahead of the rest: a coarse
// correction of two bodies. A light cloth hit by a heavy sphere lags behind the patch the sphere
// pushes, the links around the patch stretch by several times (the sweeps bring the rest of the
// cloth along a few links at a time) and the sphere breaks through the stretched cloth. So, after
// the links' sweep, the sphere with the patch it presses (every corner of its touching contacts with
// free cloth) and the rest of the cloth are treated as two rigid bodies, and translated so that the
// rigid links between them (structural and shear) are no longer stretched: each such link is
// projected as between two particles of the bodies' masses, over a few passes. Momentum is kept (the
// bodies' moves are inverse to their masses); what remains of the lag inside each body is the
// sweeps' to take up. Only a lag of more than 1 % of a link, only rigid links (a compliant family keeps
// its XPBD law), only unilaterally (where the links pull the patch off the sphere, the patch goes
// alone) and only a cloth that lies on no collider (within kLyingGapInThicknesses of its planes):
// what lies on one is held by it, and moving all of it as one threw a pile of cloth in the air. The
// sphere's scratch holds a float and three corner keys per contact.
void carryFreeClothAlong(std::span<Cloth> cloths, SpherePool& spheres, std::uint32_t sphere,
                         const SphereClothContact* all, std::span<const std::uint32_t> contacts, PushScratch scratch);

}  // namespace drape
