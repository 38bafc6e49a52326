#pragma once
// The first tests of self-collision's pairs (self_collision.h), in two passes. The filter: of the
// particles near a patch, those whose reach boxes overlap one triangle's sweep and that do not lie
// next to it at rest. Then, on the pairs a group of triangles' filters passed, together: those whose
// path relative to the triangle comes near where it is, and whose start lies near its ball, its
// plane and its edges (self_search.cpp says why). They run for every nearby particle of every
// triangle of a patch that is not quiet, so they are laid out by side and done in SIMD lanes where
// the machine has them, the triangles' side of them made for a group at once; every level keeps the
// same particles in the same order (only comparisons and exact-order arithmetic).

#include <cstdint>

#include "aligned_array.h"
#include "boxes.h"
#include "drape/math.h"

namespace drape {

// What the tests read of one particle.
struct NearbyParticle {
  std::uint32_t key = 0, cloth = 0;
  Aabb reach;              // where it may reach in the step
  Vec3 rest;               // its rest position
  Vec3 position;           // at the step's start
  Vec3 move;               // predicted over the step (in the search's frame)
  float thickness = 0.0f;  // its cloth's
};

// The particles a patch's query found, by side.
struct NearbyParticles {
  AlignedArray<std::uint32_t> key, cloth;
  AlignedArray<float> minX, minY, minZ, maxX, maxY, maxZ;
  AlignedArray<float> restX, restY, restZ;
  AlignedArray<float> x, y, z, moveX, moveY, moveZ, thickness;
  std::uint32_t count = 0;
  // count, or count rounded up to whole SIMD blocks by padLanes: the SIMD kernels run to here.
  std::uint32_t lanesEnd = 0;

  // Room for `capacity` particles (a query meets each at most once), and the padding.
  void reserve(std::uint32_t capacity);
  // Starts a new list.
  void clear() { count = lanesEnd = 0; }
  // Fills the last SIMD block with particles that pass no test (an empty reach box; their other
  // sides keep what they held), so that the kernels need no scalar tail.
  void padLanes();
  void add(const NearbyParticle& p) {
    const std::uint32_t n = count++;
    lanesEnd = count;
    key[n] = p.key;
    cloth[n] = p.cloth;
    minX[n] = p.reach.min.x;
    minY[n] = p.reach.min.y;
    minZ[n] = p.reach.min.z;
    maxX[n] = p.reach.max.x;
    maxY[n] = p.reach.max.y;
    maxZ[n] = p.reach.max.z;
    restX[n] = p.rest.x;
    restY[n] = p.rest.y;
    restZ[n] = p.rest.z;
    x[n] = p.position.x;
    y[n] = p.position.y;
    z[n] = p.position.z;
    moveX[n] = p.move.x;
    moveY[n] = p.move.y;
    moveZ[n] = p.move.z;
    thickness[n] = p.thickness;
  }
};

// One triangle's side of the tests.
struct NearbyQuery {
  Aabb box;                 // where the triangle may be in the step (its corners' sweeps)
  std::uint32_t cloth = 0;  // its cloth
  Vec3 rest[3];             // its corners at rest
  float restGap2 = 0.0f;    // squared: a particle of its cloth this near a corner at rest is left out
  Aabb cornerBox;           // the box of its corners now
  Vec3 cornerMove;          // the mean of its corners' moves
  float spread = 0.0f;      // how far a corner's move strays from that mean
  float thickness = 0.0f;   // its cloth's
  float slackOfTravel = 0.0f, slackOfThickness = 0.0f;  // self_collision.cpp's
  Vec3 centre;          // a ball holding its corners now: no point of it is farther from the centre
  float radius = 0.0f;  // than the radius
};

// Where the corners of a group's triangles are, per key (self-collision's per-key arrays).
struct CornerArrays {
  const Vec3* position = nullptr;  // at the search's start
  const Vec3* move = nullptr;      // predicted over its horizon, in its frame
  const float* slack = nullptr;    // how far it may stray from that path
  const Vec3* rest = nullptr;      // at rest
};

// The corners of a group's triangles: triangle t's corner c is the key first + corner[c][t] (each
// array readable for a whole SIMD block from where it points).
struct GroupCorners {
  const std::uint32_t* corner[3] = {nullptr, nullptr, nullptr};
  std::uint32_t first = 0;
};

// The triangle side of the tests for a group of up to kMost triangles of one cloth, by side: lane t
// holds NearbyQuery's fields for the group's triangle t (`sweep` its `box`), so that a group's
// are made in SIMD lanes (prepareQueries) and each triangle's filter reads them in place.
struct NearbyQueries {
  static constexpr std::uint32_t kMost = 16;
  std::uint32_t count = 0;  // triangles in the group
  // The group's, shared by its triangles (the caller's to set).
  std::uint32_t cloth = 0;
  float restGap2 = 0.0f, thickness = 0.0f, slackOfTravel = 0.0f, slackOfThickness = 0.0f;
  Aabb sweeps;  // the union of the triangles' sweeps (prepareQueries)
  // Per triangle.
  alignas(64) float sweepMinX[kMost], sweepMinY[kMost], sweepMinZ[kMost];
  alignas(64) float sweepMaxX[kMost], sweepMaxY[kMost], sweepMaxZ[kMost];
  alignas(64) float restX[3][kMost], restY[3][kMost], restZ[3][kMost];
  alignas(64) float cornerMinX[kMost], cornerMinY[kMost], cornerMinZ[kMost];
  alignas(64) float cornerMaxX[kMost], cornerMaxY[kMost], cornerMaxZ[kMost];
  alignas(64) float moveX[kMost], moveY[kMost], moveZ[kMost], spread[kMost];
  alignas(64) float centreX[kMost], centreY[kMost], centreZ[kMost], radius[kMost];
  // For keepWithinReach: the corners now, the unit normal of (b - a) x (c - a) (zero for a triangle
  // collapsed to a segment or a point), per edge (ab, bc, ca) its unit normal in the plane, away
  // from the triangle, and how much rounding the bound below the distance allows for.
  alignas(64) float cornerX[3][kMost], cornerY[3][kMost], cornerZ[3][kMost];
  alignas(64) float normalX[kMost], normalY[kMost], normalZ[kMost];
  alignas(64) float edgeX[3][kMost], edgeY[3][kMost], edgeZ[3][kMost];
  alignas(64) float tolerance[kMost];

  // Triangle t's query.
  NearbyQuery query(std::uint32_t t) const;
  // Makes triangle t's lane `q`, and the group's fields q's (tests build groups so).
  void set(std::uint32_t t, const NearbyQuery& q);
};

// Fills the lanes of the group's triangles t < count (count at most kMost), and `sweeps`: each
// triangle's sweep (the union of its corners' paths' boxes, grown by their slack), its corners' box
// now, their rest positions, the mean of their moves and how far one strays from it, the ball round
// them now (its radius a little wider than its rounding: the ball test must turn away none that the
// exact start distance keeps), and its corners, plane and edges for keepWithinReach. Every SIMD
// level gives the same bits.
void prepareQueries(const CornerArrays& corners, const GroupCorners& group, std::uint32_t count, NearbyQueries& into);

// The same, one triangle at a time (the reference the SIMD levels match; tests call it).
void prepareQueriesScalar(const CornerArrays& corners, const GroupCorners& group, std::uint32_t count,
                          NearbyQueries& into);

// The pairs a group's filters passed, in order: the place of the particle in the nearby list and
// the triangle's in the group, for each.
struct NearbyPairs {
  AlignedArray<std::uint32_t> place, triangle;
  std::uint32_t count = 0;

  // Room for `capacity` pairs, and the padding of a SIMD block.
  void reserve(std::uint32_t capacity);
  // Whether `more` pairs still fit.
  bool hasRoomFor(std::uint32_t more) const { return count + more <= place.size() - kPadding; }
  static constexpr std::uint32_t kPadding = 16;
};

// Of the pairs, keeps in order those that may meet in the search's horizon: the particle's path
// relative to the triangle (along move - cornerMove), its box grown by the pair's reach, meets the
// box of the triangle's corners now; its start lies within the reach and the path's length of the
// ball round them (farther, it is farther from every point of the triangle, and the exact start
// distance would turn it away), of the triangle's plane (the plane test of self-collision's exact
// tests) and of the triangle by the planes through its edges (a bound below the distance to the
// triangle, loosened by the rounding it may have: none that the exact start distance keeps is
// turned away). The reach (`within`): the pair's thickness, the corners' spread and the slack, a
// share of the path's length and of the thickness. Every level keeps the same.
void keepWithinReach(const NearbyParticles& nearby, const NearbyQueries& queries, NearbyPairs& pairs);

// The same, one pair at a time (the reference; tests call it).
void keepWithinReachScalar(const NearbyParticles& nearby, const NearbyQueries& queries, NearbyPairs& pairs);

// Writes the places (in `nearby`) of the particles that pass triangle t's tests, ascending, to out
// (which has room for nearby.lanesEnd); returns how many.
std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQueries& queries, std::uint32_t t,
                           std::uint32_t* out);

// The same for one query.
std::uint32_t filterNearby(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out);

// Makes `into` the particles of `from` whose reach boxes overlap `box`, in their order, padded (the
// nearby particles of a few triangles together, from those of their patch: each triangle's filter
// then runs over fewer lanes, and keeps the same particles in the same order where `box` holds its
// sweep).
void keepOverlapping(const NearbyParticles& from, const Aabb& box, NearbyParticles& into);

// The same, one particle at a time (the reference the SIMD levels match; tests call it).
std::uint32_t filterNearbyScalar(const NearbyParticles& nearby, const NearbyQuery& query, std::uint32_t* out);

}  // namespace drape
