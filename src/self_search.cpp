#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>
#include <utility>

#include "boxes.h"
#include "segment_distance.h"
#include "self_collision.h"
#include "sphere_cloth.h"

// Self-collision's search (self_collision.h): the candidates of a step, or of a span of steps, found
// with a spatial hash over the particles and the patches' triangles, shared out between threads, and
// a span's candidates repaired round what strayed from its prediction. Which of them push in a
// substep, and how, is self_collision.cpp's.

namespace drape {
namespace {

// What a step may add to a particle's predicted travel, relative to what it may meet: a tenth of it
// (its velocity changes within the step by what its links and contacts do, not by gravity, which
// moves everything alike) and a quarter of its cloth's thickness (so a cloth at rest still looks a
// little around it). What this misses is caught by the side a pair keeps once found.
constexpr float kSlackOfTravel = 0.1f;
constexpr float kSlackOfThickness = 0.25f;
// A pair is a candidate where the particle's path, swept past the triangle, comes within the reach
// and this share of its length: the sweeps may bend a path (contacts with colliders turn it), and a
// pair seen keeps its side from step to step. (With none, a thin cloth piled at 2 x 5 crossed
// itself in 29 pairs.)
constexpr float kSlackOfPath = 0.5f;
// Room for this many contacts per self-colliding particle: a particle in a pile lies near the
// triangles of the layers above and below it, a few each, and one landing fast on cloth near those
// along its path (10 m/s onto a 24 x 24 cloth: 11 each).
constexpr std::uint32_t kContactsPerParticle = 16;
// Pairs closer than this many thicknesses at rest never collide (the header says why).
constexpr float kRestGapInThicknesses = 2.0f;
// A patch's triangles are filtered this many at a time, in their order (those of a patch lie in
// rows: a group's sweeps lie close together). The pile's drop: 412 ms with all of a patch's at once,
// 405 with 16, 407 with 8, 426 with 4 (taking a group's particles apart costs more than it saves).
constexpr std::uint32_t kTrianglesPerGroup = 16;
static_assert(kTrianglesPerGroup <= NearbyQueries::kMost);

float distanceToTriangle(Vec3 a, Vec3 b, Vec3 c, Vec3 x) { return length(closestOnTriangle(a, b, c, x).point - x); }

// A mean of vectors summed in double in the order they come: the same bytes every time.
struct VectorMean {
  double x = 0.0, y = 0.0, z = 0.0;
  std::size_t count = 0;
  void add(Vec3 v) {
    x += v.x;
    y += v.y;
    z += v.z;
    ++count;
  }
  Vec3 mean() const {
    const double scale = 1.0 / static_cast<double>(count);
    return {static_cast<float>(x * scale), static_cast<float>(y * scale), static_cast<float>(z * scale)};
  }
};

// Where a free particle's acceleration takes it over `horizon` substeps of `dt` beyond its velocity:
// a dt^2 (1 + 2 + ... + horizon), as Verlet integration adds it up.
Vec3 accelerationOver(Vec3 acceleration, float horizon, float dt) {
  return acceleration * (dt * dt * 0.5f * horizon * (horizon + 1.0f));
}

// The mean of what the air accelerates a cloth's free particles by (the last substep's, summed in
// index order in double). The search predicts a cloth's parts blown as a whole: its links hold the
// parts together against the differences, which in the folds of a gusting curtain would have asked
// for substeps its folds never needed (the 256 x 256 bending curtain: 1.08 -> 1.17 substeps a step).
Vec3 meanAirAcceleration(const Cloth& cloth) {
  const ParticleArrays& p = cloth.particles;
  const ClothAirflow& air = cloth.airflow;
  if (air.accelerationX.size() != p.size()) return {};
  VectorMean mean;
  for (std::uint32_t k = 0; k < p.size(); ++k) {
    if (p.inverseMass[k] > 0.0f) mean.add({air.accelerationX[k], air.accelerationY[k], air.accelerationZ[k]});
  }
  return mean.count > 0 ? mean.mean() : Vec3{};
}

// How far each self-colliding particle's velocity and acceleration take it over the horizon
// (SelfCollision::move, before the frame is taken off), and their mean over the awake ones (summed in
// index order in double: the same bytes every time), the frame the search measures in. Returns
// whether any is awake.
bool predictTravel(std::span<const Cloth> cloths, SelfCollision& state, float horizon, const SelfSearchForces& forces,
                   Vec3& frame) {
  VectorMean mean;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const Cloth& cloth = cloths[c];
    const ParticleArrays& p = cloth.particles;
    const std::uint32_t first = state.clothFirst[c];
    for (std::uint32_t k = 0; k < p.size(); ++k) state.predictedFrom[first + k] = positionOf(p, k);
    std::fill(state.predictedAt.data() + first, state.predictedAt.data() + first + p.size(), 0.0f);
    if (cloth.asleep) {  // a sleeping cloth does not move (nor count in the mean)
      std::fill(state.move.data() + first, state.move.data() + first + p.size(), Vec3{});
      std::fill(state.displacement.data() + first, state.displacement.data() + first + p.size(), Vec3{});
      state.push[c] = {};
      continue;
    }
    const Vec3 acceleration =
        forces.gravity + forces.wind * cloth.windPerPressure + (forces.air ? meanAirAcceleration(cloth) : Vec3{});
    const Vec3 pushed = accelerationOver(acceleration, horizon, forces.substepSeconds);
    state.push[c] = acceleration * (forces.substepSeconds * forces.substepSeconds);
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      const Vec3 displacement = displacementOf(p, k);
      state.displacement[first + k] = displacement;
      Vec3 travel = displacement * horizon;
      if (p.inverseMass[k] > 0.0f) travel += pushed;
      state.move[first + k] = travel;
      mean.add(travel);
    }
  }
  if (mean.count == 0) return false;
  frame = mean.mean();
  return true;
}

// Where each self-colliding particle may go over the horizon, in the frame of the mean travel: what
// the quiet patches read of every particle (the reach boxes, of those the hash holds, come later).
void sweepParticles(std::span<const Cloth> cloths, SelfCollision& state, Vec3 frame) {
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const Cloth& cloth = cloths[c];
    const ParticleArrays& p = cloth.particles;
    const float thicknessSlack = (kSlackOfThickness + state.skin) * cloth.thickness;
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      const std::uint32_t key = state.clothFirst[c] + k;
      const Vec3 x = positionOf(p, k);
      const Vec3 travel = state.move[key];
      const Vec3 move = travel - frame;
      state.move[key] = move;
      state.position[key] = x;
      const Vec3 heading = x + travel;
      state.headingX[key] = heading.x;
      state.headingY[key] = heading.y;
      state.headingZ[key] = heading.z;
      state.slack[key] = kSlackOfTravel * length(move) + thicknessSlack;
    }
  }
}

// Where a particle may go in the step: the box of its path, grown by its slack.
Aabb sweepOf(const SelfCollision& state, std::uint32_t key) {
  const Vec3 x = state.position[key];
  return boxOf(x, x + state.move[key], state.slack[key]);
}

// The reach boxes of the particles the step's hash holds (SelfCollision::hashed): their sweeps grown
// by the thickest cloth's thickness.
void reachHashed(SelfCollision& state, float thickest) {
  for (std::uint32_t key = 0; key < state.keyCount; ++key) {
    if (!state.hashed[key]) continue;
    const Vec3 x = state.position[key];
    state.reach[key] = boxOf(x, x + state.move[key], state.slack[key] + thickest);
  }
}

// Whether a particle (at rest at x) and a triangle of its own cloth (at rest at corners) lie within
// the rest gap of each other.
bool isNearAtRest(const Cloth& cloth, Vec3 x, const Vec3* corners) {
  return distanceToTriangle(corners[0], corners[1], corners[2], x) < kRestGapInThicknesses * cloth.thickness;
}

// The contacts' order: by the triangle's place among the patches' triangles (QuietPatches), then by
// particle. Fixed while the cloths are, so that the lists of two steps merge.
bool contactLess(const SelfContact& a, const SelfContact& b) {
  return std::tie(a.slot, a.particleCloth, a.particle) < std::tie(b.slot, b.particleCloth, b.particle);
}

// Sorts the contacts of one triangle (a few) by particle, so that the whole list is sorted.
void sortByParticle(SelfContact* begin, SelfContact* end) {
  for (SelfContact* i = begin + 1; i < end; ++i) {
    const SelfContact value = *i;
    SelfContact* j = i;
    for (; j > begin && contactLess(value, *(j - 1)); --j) *j = *(j - 1);
    *j = value;
  }
}

// The contacts of triangle t of a group (at `slot` among the patches' triangles) with the nearby
// particles its tests passed (passCount places in share.group).
void findTriangleContacts(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share,
                          std::uint32_t triangleCloth, std::uint32_t slot, const NearbyQueries& queries,
                          std::uint32_t t, const std::uint32_t* places, std::uint32_t passCount) {
  const std::uint32_t triangle = state.patches.patchTriangles[slot];
  const Cloth& owner = cloths[triangleCloth];
  const std::uint32_t* corners = &owner.topology->triangles[3 * triangle];
  const std::uint32_t first = state.clothFirst[triangleCloth];
  const Vec3 a = state.position[first + corners[0]], b = state.position[first + corners[1]],
             c = state.position[first + corners[2]];
  const Vec3 cornerMove{queries.moveX[t], queries.moveY[t], queries.moveZ[t]};
  const float spread = queries.spread[t];
  const Vec3 cornerRest[3] = {state.rest[first + corners[0]], state.rest[first + corners[1]],
                              state.rest[first + corners[2]]};
  const std::uint32_t begin = share.count;
  const Vec3 normal = cross(b - a, c - a);
  for (std::uint32_t o = 0; o < passCount; ++o) {
    const std::uint32_t key = share.group.key[places[o]];
    const std::uint32_t particleCloth = state.keyCloth[key];
    const std::uint32_t particle = key - state.clothFirst[particleCloth];
    const Cloth& cloth = cloths[particleCloth];
    if (cloth.asleep && owner.asleep) continue;
    const bool sameCloth = particleCloth == triangleCloth;
    // (filterNearby left out its own cloth's particles next to a corner at rest: these too, unless
    // the cloth has no thickness.)
    if (sameCloth && (particle == corners[0] || particle == corners[1] || particle == corners[2])) continue;
    const Vec3 x = positionOf(cloth.particles, particle);
    // Relative to the triangle's mean motion, the particle moves along rel, and the triangle's
    // points stray from that mean by at most spread: the pair can meet in the step only if the
    // particle's path comes within the thickness, spread and slack of the triangle where it is now
    // (`within`).
    const Vec3 rel = state.move[key] - cornerMove;
    const float thickness = pairThickness(cloth, owner);
    const float within =
        thickness + spread + kSlackOfTravel * length(rel) + (kSlackOfThickness + state.skin) * thickness;
    // (filterNearby tested the path's box against the corners' box and the ball round them,
    // keepWithinReach the plane, and a bound below the start distance by the edges' planes.) The
    // distance of the particle's start tells most of the rest apart; the path itself, swept past
    // the triangle, the rest of those that move by more than the slack.
    const float travel = length(rel);
    const float startDistance2 = lengthSquared(closestOnTriangle(a, b, c, x).point - x);
    if (std::sqrt(startDistance2) > within + travel) continue;
    if (sameCloth && isNearAtRest(cloth, state.rest[key], cornerRest)) continue;
    if (travel > kSlackOfThickness * thickness) {
      const float loose = within + kSlackOfPath * travel;
      if (!isSegmentWithin(a, b, c, x, x + rel, loose * loose, startDistance2)) continue;
    }
    if (share.count == share.capacity) {
      share.overflowed = true;
      continue;
    }
    // Every candidate asks for substeps short enough for its motion, not only those whose straight
    // path comes within reach: a thin cloth piled at 2 x 5 crossed itself in 26 pairs with those alone.
    if (thickness > 0.0f) share.travelInThicknesses = std::max(share.travelInThicknesses, travel / thickness);
    share.contacts[share.count++] = {
        slot, triangleCloth, triangle, particleCloth, particle, dot(x - a, normal) >= 0.0f ? 1.0f : -1.0f, normal};
  }
  sortByParticle(share.contacts + begin, share.contacts + share.count);
}

// The contacts of the triangles of one patch that is not quiet: one query of the hash with the box
// of the patch's sweep finds the particles near it, and each triangle looks among those.
void addNearby(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share, std::uint32_t key) {
  const std::uint32_t cloth = state.keyCloth[key];
  share.nearby.add(
      {key, cloth, state.reach[key], state.rest[key], state.position[key], state.move[key], cloths[cloth].thickness});
}

// The contacts of the pairs of a group (its first triangle at `slot`) that its filters passed: those
// within reach are kept (keepWithinReach, a group's pairs in SIMD lanes together), and each
// triangle's tests the rest.
void findPairContacts(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share,
                      std::uint32_t cloth, std::uint32_t slot) {
  NearbyPairs& pairs = share.pairs;
  keepWithinReach(share.group, share.queries, pairs);
  for (std::uint32_t begin = 0, end = 0; begin < pairs.count; begin = end) {
    const std::uint32_t t = pairs.triangle[begin];
    for (end = begin + 1; end < pairs.count && pairs.triangle[end] == t; ++end) {
    }
    findTriangleContacts(cloths, state, share, cloth, slot + t, share.queries, t, pairs.place.data() + begin,
                         end - begin);
  }
  pairs.count = 0;
}

// The contacts of the triangles of patch `patch` with the nearby particles found, a few triangles
// at a time: those of the nearby particles that may reach one of them are taken apart first
// (keepOverlapping), so that each triangle's filter looks at fewer of them; the triangles' side of
// the filter is made for the few together (prepareQueries), in SIMD lanes.
void findNearbyContacts(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share,
                        std::uint32_t patch) {
  const QuietPatches& patches = state.patches;
  const std::uint32_t cloth = patches.patchCloth[patch], first = state.clothFirst[cloth];
  const Cloth& owner = cloths[cloth];
  const std::uint32_t end = patches.patchStart[patch + 1];
  const CornerArrays corners{state.position.data(), state.move.data(), state.slack.data(), state.rest.data()};
  NearbyQueries& queries = share.queries;
  share.nearby.padLanes();  // (so that keepOverlapping's SIMD blocks need no scalar tail)
  const float gap = kRestGapInThicknesses * owner.thickness;
  queries.cloth = cloth;
  queries.restGap2 = gap * gap;
  queries.thickness = owner.thickness;
  queries.slackOfTravel = kSlackOfTravel;
  queries.slackOfThickness = kSlackOfThickness + state.skin;
  for (std::uint32_t group = patches.patchStart[patch]; group < end; group += kTrianglesPerGroup) {
    const std::uint32_t count = std::min(kTrianglesPerGroup, end - group);
    prepareQueries(corners, {{&patches.cornerA[group], &patches.cornerB[group], &patches.cornerC[group]}, first}, count,
                   queries);
    keepOverlapping(share.nearby, queries.sweeps, share.group);
    NearbyPairs& pairs = share.pairs;
    pairs.count = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      if (!pairs.hasRoomFor(share.group.lanesEnd)) findPairContacts(cloths, state, share, cloth, group);
      const std::uint32_t passed = filterNearby(share.group, queries, i, pairs.place.data() + pairs.count);
      std::fill_n(pairs.triangle.data() + pairs.count, passed, i);
      pairs.count += passed;
    }
    findPairContacts(cloths, state, share, cloth, group);
  }
}

void findPatchContacts(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share,
                       std::uint32_t patch) {
  share.nearby.clear();
  const std::uint32_t metCount = state.hash.overlapping(state.patches.sweep[patch], share.met.data());
  for (std::uint32_t i = 0; i < metCount; ++i) addNearby(cloths, state, share, share.met[i]);
  findNearbyContacts(cloths, state, share, patch);
}

// Starts a share writing to `contacts` from `count` on, with room for `capacity` in all.
void beginShare(SelfSearchShare& share, SelfContact* contacts, std::uint32_t count, std::uint32_t capacity) {
  share.contacts = contacts;
  share.count = count;
  share.capacity = capacity;
  share.travelInThicknesses = 0.0f;
  share.overflowed = false;
}

// The calling thread's share, writing to the search's list from where it is.
SelfSearchShare& callingShare(SelfCollision& state) {
  SelfSearchShare& share = state.shares[0];
  beginShare(share, state.contacts.data(), state.contactCount, static_cast<std::uint32_t>(state.contacts.size()));
  return share;
}

// Takes what the calling thread's share found into the search's list.
void endCallingShare(SelfCollision& state) {
  const SelfSearchShare& share = state.shares[0];
  state.contactCount = share.count;
  state.overflowed = state.overflowed || share.overflowed;
  state.travelInThicknesses = std::max(state.travelInThicknesses, share.travelInThicknesses);
}

// A pair seen in the last step keeps the side it had then (the substeps decide again only where
// the particle cannot have come through). Both lists are sorted: one merge.
void rememberSides(SelfCollision& state) {
  std::uint32_t old = 0;
  for (std::uint32_t i = 0; i < state.contactCount; ++i) {
    SelfContact& contact = state.contacts[i];
    while (old < state.previousCount && contactLess(state.previous[old], contact)) ++old;
    if (old == state.previousCount) break;
    const SelfContact& before = state.previous[old];
    if (!contactLess(contact, before))
      contact.side = dot(before.normal, contact.normal) >= 0.0f ? before.side : -before.side;
  }
}

// The particles a query of a patch that is not quiet may meet: those of the patches it reaches
// (QuietPatches::reached). The hash holds these alone; a cloth hanging quiet but for a fold hashes
// the particles round the fold.
void markHashed(SelfCollision& state) {
  const QuietPatches& patches = state.patches;
  std::copy(state.unpatched.data(), state.unpatched.data() + state.keyCount, state.hashed.data());
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    if (!patches.reached[p]) continue;
    const std::uint32_t first = state.clothFirst[patches.patchCloth[p]];
    for (std::uint32_t i = patches.particleStart[p]; i < patches.particleStart[p + 1]; ++i) {
      state.hashed[first + patches.patchParticles[i]] = 1;
    }
  }
}

void sizeKeys(SelfCollision& state, std::uint32_t count) {
  state.keyCount = count;
  state.keyCloth = AlignedArray<std::uint32_t>(count);
  state.reach = AlignedArray<Aabb>(count);
  state.move = AlignedArray<Vec3>(count);
  state.displacement = AlignedArray<Vec3>(count);
  state.predictedFrom = AlignedArray<Vec3>(count);
  state.predictedAt = AlignedArray<float>(count);
  state.strayed = AlignedArray<std::uint8_t>(count);
  state.repredicted = AlignedArray<std::uint32_t>(count, Unfilled{});
  state.slack = AlignedArray<float>(count);
  state.position = AlignedArray<Vec3>(count);
  state.headingX = AlignedArray<float>(count);
  state.headingY = AlignedArray<float>(count);
  state.headingZ = AlignedArray<float>(count);
  state.rest = AlignedArray<Vec3>(count);
  state.hash.reserve(count);
  state.hashed = AlignedArray<std::uint8_t>(count);
  state.unpatched = AlignedArray<std::uint8_t>(count);
  state.contacts = AlignedArray<SelfContact>(kContactsPerParticle * count, Unfilled{});
  state.previous = AlignedArray<SelfContact>(kContactsPerParticle * count, Unfilled{});
  state.active = AlignedArray<std::uint32_t>(kContactsPerParticle * count, Unfilled{});
  state.pushed = AlignedArray<float>(kContactsPerParticle * count, Unfilled{});
  state.braked = AlignedArray<float>(kContactsPerParticle * count, Unfilled{});
  state.touching = AlignedArray<std::uint32_t>(kContactsPerParticle * count, Unfilled{});
}

}  // namespace

void sizeSelfSearchShares(SelfCollision& state, int threads) {
  const std::uint32_t count = state.keyCount;
  state.shares.resize(static_cast<std::size_t>(std::max(threads, 1)));
  for (std::size_t w = 0; w < state.shares.size(); ++w) {
    SelfSearchShare& share = state.shares[w];
    if (share.met.size() != count) {
      share.nearby.reserve(count);
      share.group.reserve(count);
      share.pairs.reserve(count + 16);  // (a triangle's filter passes at most the padded group)
      share.met = AlignedArray<std::uint32_t>(count, Unfilled{});
    }
    // Another thread's list has room for half the search's: where its share finds more, the search
    // is done again on the calling thread (kept are the first that fit, as there).
    const std::size_t room = w == 0 ? 0 : state.contacts.size() / 2;
    if (share.found.size() != room) share.found = AlignedArray<SelfContact>(room, Unfilled{});
  }
}

void reserveSelfCollision(SelfCollision& state, std::span<Cloth> cloths, int threads) {
  state.clothFirst.assign(cloths.size(), UINT32_MAX);
  std::uint32_t count = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].selfCollision) continue;
    state.clothFirst[c] = count;
    count += static_cast<std::uint32_t>(cloths[c].particles.size());
  }
  state.contactCount = state.previousCount = state.activeCount = 0;
  state.overflowed = false;
  state.travelInThicknesses = 0.0f;  // no step of a world without self-collision asks for substeps
  state.stepTravelInThicknesses = 0.0f;
  state.push.assign(cloths.size(), Vec3{});
  forgetSelfSearch(state);  // its keys and cloths may have changed
  reserveQuietPatches(state.patches, cloths, state.clothFirst);
  state.dirty = AlignedArray<std::uint8_t>(state.patches.patchCount);
  if (count != state.keyCount || state.keyCloth.size() != count) sizeKeys(state, count);
  state.searched = AlignedArray<std::uint32_t>(state.patches.patchCount, Unfilled{});
  sizeSelfSearchShares(state, threads);
  // A particle on no triangle is in no patch: every hash holds it.
  std::fill(state.unpatched.data(), state.unpatched.data() + count, std::uint8_t{1});
  const QuietPatches& patches = state.patches;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    const std::uint32_t first = state.clothFirst[patches.patchCloth[p]];
    for (std::uint32_t i = patches.particleStart[p]; i < patches.particleStart[p + 1]; ++i) {
      state.unpatched[first + patches.patchParticles[i]] = 0;
    }
  }
  // Rest positions change with the topology (a tear splits particles), which calls this again.
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    cloths[c].stacked = false;
    cloths[c].stackSupport = AlignedArray<StackSupport>(state.collides(c) ? cloths[c].particles.size() : 0);
    if (!state.collides(c)) continue;
    for (std::uint32_t k = 0; k < cloths[c].particles.size(); ++k) {
      state.rest[state.clothFirst[c] + k] = restPositionOf(cloths[c], k);
      state.keyCloth[state.clothFirst[c] + k] = c;
    }
  }
}

namespace {

// The thickness of the thickest self-colliding cloth.
float thickestOf(std::span<const Cloth> cloths, const SelfCollision& state) {
  float thickest = 0.0f;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (state.collides(c)) thickest = std::max(thickest, cloths[c].thickness);
  }
  return thickest;
}

// What a search looks with, from each particle's travel over the horizon (SelfCollision::move) in
// the frame of their mean: the particles' sweeps, the quiet patches and every patch's bounds, and
// the hash of the particles a query of a patch that is not quiet may meet.
void sweepAndHash(std::span<const Cloth> cloths, SelfCollision& state, Vec3 frame) {
  const float thickest = thickestOf(cloths, state);
  sweepParticles(cloths, state, frame);
  const ParticleBounds bounds{
      state.position.data(), state.move.data(), state.slack.data(), state.headingX.data(), state.headingY.data(),
      state.headingZ.data(), thickest};
  findQuietPatches(state.patches, cloths, state.clothFirst, bounds);
  // Cells somewhat smaller than a query (a patch's sweep and a resting particle's reach on either
  // side); particles that reach up to twice as far as a resting one are points in it.
  const float resting = (1.0f + kSlackOfThickness + state.skin) * thickest;
  const float cell = 0.7f * (state.patches.meanSweepSide + 2.0f * resting);
  markHashed(state);
  state.hashedAll = std::all_of(state.hashed.data(), state.hashed.data() + state.keyCount,
                                [](std::uint8_t hashed) { return hashed != 0; });
  reachHashed(state, thickest);
  state.hash.build(state.position.data(), state.reach.data(), state.keyCount, std::max(cell, 1e-6f), 2.0f * resting,
                   state.hashed.data());
}

// A sleeping cloth that an awake one may reach wakes now, to be simulated in this step.
void wakeReached(std::span<Cloth> cloths, const SelfCollision& state, void (*wake)(void* context, std::uint32_t cloth),
                 void* context) {
  for (std::uint32_t i = 0; i < state.contactCount; ++i) {
    const SelfContact& contact = state.contacts[i];
    if (cloths[contact.triangleCloth].asleep) wake(context, contact.triangleCloth);
    if (cloths[contact.particleCloth].asleep) wake(context, contact.particleCloth);
  }
}

}  // namespace

void keepLastSelfContacts(SelfCollision& state) {
  std::swap(state.contacts, state.previous);
  state.previousCount = state.contactCount;
  state.contactCount = state.activeCount = 0;
}

namespace {

// A search is shared out between threads only where it looks at this many patches or more: a
// share of a few patches costs less than waking a thread.
constexpr std::uint32_t kLeastPatchesToShare = 32;

// The patches a search looks at (those that are not quiet), in order; returns how many.
std::uint32_t listSearchedPatches(SelfCollision& state) {
  std::uint32_t count = 0;
  for (std::uint32_t p = 0; p < state.patches.patchCount; ++p) {
    if (!state.patches.quiet[p]) state.searched[count++] = p;
  }
  return count;
}

// The search of the listed patches on the calling thread, in order, stopping at the first candidate
// that does not fit with stopAtOverflow.
void searchOnCallingThread(std::span<const Cloth> cloths, SelfCollision& state, std::uint32_t count,
                           bool stopAtOverflow) {
  SelfSearchShare& share = callingShare(state);
  state.searchedPatches = 0;
  for (std::uint32_t i = 0; i < count && !(stopAtOverflow && share.overflowed); ++i) {
    findPatchContacts(cloths, state, share, state.searched[i]);
    ++state.searchedPatches;
  }
  endCallingShare(state);
}

// The same shared out between `workers` threads, each taking the next run of the listed patches;
// false where some share's candidates did not fit (nothing is kept then).
bool searchInShares(std::span<const Cloth> cloths, SelfCollision& state, std::uint32_t count, ThreadPool& pool,
                    int workers) {
  auto search = [&](int worker) {
    if (worker >= workers) return;
    SelfSearchShare& share = state.shares[static_cast<std::size_t>(worker)];
    if (worker == 0) {
      beginShare(share, state.contacts.data(), 0, static_cast<std::uint32_t>(state.contacts.size()));
    } else {
      beginShare(share, share.found.data(), 0, static_cast<std::uint32_t>(share.found.size()));
    }
    const Share range = shareOf(count, worker, workers, 1);
    for (std::uint32_t i = range.begin; i < range.end && !share.overflowed; ++i) {
      findPatchContacts(cloths, state, share, state.searched[i]);
    }
  };
  pool.forEachWorker(search);
  std::uint32_t total = 0;
  for (int w = 0; w < workers; ++w) {
    const SelfSearchShare& share = state.shares[static_cast<std::size_t>(w)];
    if (share.overflowed) return false;
    total += share.count;
  }
  if (total > state.contacts.size()) return false;
  endCallingShare(state);
  for (int w = 1; w < workers; ++w) {
    const SelfSearchShare& share = state.shares[static_cast<std::size_t>(w)];
    std::copy(share.contacts, share.contacts + share.count, state.contacts.data() + state.contactCount);
    state.contactCount += share.count;
    state.travelInThicknesses = std::max(state.travelInThicknesses, share.travelInThicknesses);
  }
  state.searchedPatches = count;
  return true;
}

}  // namespace

void findSelfContacts(std::span<Cloth> cloths, SelfCollision& state, float horizon, float skin, bool stopAtOverflow,
                      const SelfSearchForces& forces, void (*wake)(void* context, std::uint32_t cloth), void* context,
                      ThreadPool* pool) {
  state.horizon = horizon;
  state.skin = skin;
  state.contactCount = state.activeCount = 0;
  state.overflowed = false;
  state.travelInThicknesses = 0.0f;
  if (!state.any()) return;
  Vec3 frame;
  if (!predictTravel(cloths, state, horizon, forces, frame)) return;
  sweepAndHash(cloths, state, frame);
  state.repredictedCount = 0;
  const std::uint32_t count = listSearchedPatches(state);
  const int most = pool == nullptr || count < kLeastPatchesToShare
                       ? 1
                       : std::min({pool->size(), static_cast<int>(state.shares.size()), static_cast<int>(count)});
  const int workers = most > 1 && state.searchGovernor.splitting() ? most : 1;
  const auto start = std::chrono::steady_clock::now();
  if (workers == 1 || !searchInShares(cloths, state, count, *pool, workers)) {
    state.contactCount = 0;
    state.travelInThicknesses = 0.0f;
    searchOnCallingThread(cloths, state, count, stopAtOverflow);
  }
  if (most > 1) {
    state.searchGovernor.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  rememberSides(state);
  wakeReached(cloths, state, wake, context);
}

namespace {

// Where the last search predicted a particle to be `n` substeps after it, less where it was
// (predictTravel's prediction, which is over its horizon).
Vec3 predictedTravel(const SelfCollision& state, std::uint32_t cloth, std::uint32_t key, bool free, float n) {
  Vec3 travel = state.displacement[key] * n;
  if (free) travel += state.push[cloth] * (0.5f * n * (n + 1.0f));
  return travel;
}

// How far a particle is, `elapsed` substeps after the last search, from where its prediction has it.
Vec3 predictionError(const SelfCollision& state, const ParticleArrays& p, std::uint32_t cloth, std::uint32_t k,
                     float elapsed) {
  const std::uint32_t key = state.clothFirst[cloth] + k;
  return positionOf(p, k) - (state.predictedFrom[key] + predictedTravel(state, cloth, key, p.inverseMass[k] > 0.0f,
                                                                        elapsed - state.predictedAt[key]));
}

}  // namespace

namespace {

// The mean of every self-colliding particle's prediction error, `elapsed` substeps after the search
// (cloths moving together other than predicted come no nearer each other: each error counts
// relative to it). False where there is none.
bool meanPredictionError(std::span<const Cloth> cloths, const SelfCollision& state, float elapsed, Vec3& mean) {
  VectorMean errors;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const ParticleArrays& p = cloths[c].particles;
    for (std::uint32_t k = 0; k < p.size(); ++k) errors.add(predictionError(state, p, c, k, elapsed));
  }
  if (errors.count == 0) return false;
  mean = errors.mean();
  return true;
}

// Whether particle k of cloth c strayed by more than `skin` of its cloth's thicknesses from its
// prediction (written so that a NaN error strays).
bool hasStrayed(std::span<const Cloth> cloths, const SelfCollision& state, std::uint32_t c, std::uint32_t k,
                float elapsed, float skin, Vec3 mean) {
  const float tolerance = skin * cloths[c].thickness;
  return !(lengthSquared(predictionError(state, cloths[c].particles, c, k, elapsed) - mean) <= tolerance * tolerance);
}

}  // namespace

bool selfSearchHolds(std::span<const Cloth> cloths, const SelfCollision& state, float elapsed, float skin) {
  if (!state.any() || !(elapsed <= state.horizon)) return false;
  // (The errors are computed twice, for their mean and against it: cheaper than keeping them.)
  Vec3 mean;
  if (!meanPredictionError(cloths, state, elapsed, mean)) return false;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    for (std::uint32_t k = 0; k < cloths[c].particles.size(); ++k) {
      if (hasStrayed(cloths, state, c, k, elapsed, skin, mean)) return false;
    }
  }
  return true;
}

namespace {

// A repair searches again around the particles that strayed only where they are at most this share
// of all: beyond it, most patches would be searched again, and a fresh search costs no more.
constexpr float kMostStrayedShare = 0.125f;
// A repair looks round each path by this many times the span's skin: a particle that kept to its
// prediction is up to a skin from it now, and may stray by a skin more before it counts as strayed.
constexpr float kRepairSkins = 2.0f;
// And only where the particles it looks at (strayed, or predicted afresh before) times the patches
// are at most this many times the particles: each is tested against every patch's box, and a fresh
// search costs some tens of such tests a particle (a fine cloth has thousands of patches).
constexpr std::uint32_t kRepairTestsPerParticle = 32;

// Marks the particles that strayed from their prediction by more than the search's skin; returns
// how many.
std::uint32_t markStrayed(std::span<const Cloth> cloths, SelfCollision& state, float elapsed, Vec3 mean) {
  std::uint32_t count = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const std::uint32_t first = state.clothFirst[c];
    for (std::uint32_t k = 0; k < cloths[c].particles.size(); ++k) {
      const bool strayed = hasStrayed(cloths, state, c, k, elapsed, state.skin, mean);
      state.strayed[first + k] = strayed ? 1 : 0;
      count += strayed ? 1 : 0;
    }
  }
  return count;
}

// What a particle's prediction has it move by in the substep that ended `elapsed` substeps after the
// search, less what it moved by (x - x_prev).
Vec3 displacementError(const SelfCollision& state, const ParticleArrays& p, std::uint32_t cloth, std::uint32_t k,
                       float elapsed) {
  const std::uint32_t key = state.clothFirst[cloth] + k;
  Vec3 predicted = state.displacement[key];
  if (p.inverseMass[k] > 0.0f) predicted += state.push[cloth] * (elapsed - state.predictedAt[key]);
  return predicted - displacementOf(p, k);
}

// Each particle's travel from where it is to where it goes by the span's end (SelfCollision::move):
// along its prediction where it kept to it, or along one made afresh from here where it strayed
// (that particle's predictedFrom, predictedAt and displacement). The fresh one starts from the
// particle's own displacement and the mean of the predictions' errors in it, which the others keep
// (a pile lying still is predicted to fall with gravity: the others fall on with what they were to
// have gathered by now, and so must it, or it would seem to rise through them). Returns the mean
// travel, the frame.
Vec3 travelToSpanEnd(std::span<const Cloth> cloths, SelfCollision& state, float elapsed) {
  VectorMean errors;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const ParticleArrays& p = cloths[c].particles;
    for (std::uint32_t k = 0; k < p.size(); ++k) errors.add(displacementError(state, p, c, k, elapsed));
  }
  const Vec3 commonError = errors.mean();
  VectorMean mean;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    const ParticleArrays& p = cloths[c].particles;
    const std::uint32_t first = state.clothFirst[c];
    for (std::uint32_t k = 0; k < p.size(); ++k) {
      const std::uint32_t key = first + k;
      const Vec3 x = positionOf(p, k);
      if (state.strayed[key]) {
        if (state.predictedAt[key] == 0.0f) state.repredicted[state.repredictedCount++] = key;
        state.predictedFrom[key] = x;
        state.predictedAt[key] = elapsed;
        state.displacement[key] = displacementOf(p, k) + commonError;
      }
      const bool free = p.inverseMass[k] > 0.0f;
      const float at = state.predictedAt[key];
      state.move[key] =
          predictedTravel(state, c, key, free, state.horizon - at) - predictedTravel(state, c, key, free, elapsed - at);
      mean.add(state.move[key]);
    }
  }
  return mean.mean();
}

// The patches whose candidates a repair finds again: those a strayed particle is a corner of, and
// those whose sweep a strayed particle's reach overlaps (as a query of the hash would meet it).
void markDirtyPatches(SelfCollision& state) {
  const QuietPatches& patches = state.patches;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    const std::uint32_t first = state.clothFirst[patches.patchCloth[p]];
    state.dirty[p] = 0;
    for (std::uint32_t i = patches.particleStart[p]; i < patches.particleStart[p + 1] && !state.dirty[p]; ++i) {
      state.dirty[p] = state.strayed[first + patches.patchParticles[i]];
    }
  }
  for (std::uint32_t key = 0; key < state.keyCount; ++key) {
    if (!state.strayed[key]) continue;
    for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
      if (!state.dirty[p] && state.reach[key].overlaps(patches.sweep[p])) state.dirty[p] = 1;
    }
  }
}

// The reach boxes of the particles that strayed, from their fresh predictions to the span's end.
void reachStrayed(std::span<const Cloth> cloths, SelfCollision& state) {
  const float thickest = thickestOf(cloths, state);
  for (std::uint32_t key = 0; key < state.keyCount; ++key) {
    if (!state.strayed[key]) continue;
    const Vec3 x = state.position[key];
    state.reach[key] = boxOf(x, x + state.move[key], state.slack[key] + thickest);
  }
}

// The contacts of a dirty patch, from where its particles are now to the span's end. The search's
// hash still finds every particle that kept to its prediction (its reach box there covers where it
// may go: within the skin of its path); those predicted afresh in the span are looked at besides,
// by the reach boxes of their fresh predictions.
void findRepairedPatchContacts(std::span<const Cloth> cloths, const SelfCollision& state, SelfSearchShare& share,
                               std::uint32_t patch) {
  const QuietPatches& patches = state.patches;
  const std::uint32_t first = state.clothFirst[patches.patchCloth[patch]];
  Aabb sweep = kEmptyBox;
  for (std::uint32_t i = patches.particleStart[patch]; i < patches.particleStart[patch + 1]; ++i) {
    sweep = unionOf(sweep, sweepOf(state, first + patches.patchParticles[i]));
  }
  share.nearby.clear();
  const std::uint32_t metCount = state.hash.overlapping(sweep, share.met.data());
  for (std::uint32_t i = 0; i < metCount; ++i) {
    if (state.predictedAt[share.met[i]] == 0.0f) addNearby(cloths, state, share, share.met[i]);
  }
  for (std::uint32_t r = 0; r < state.repredictedCount; ++r) {
    if (state.reach[state.repredicted[r]].overlaps(sweep)) addNearby(cloths, state, share, state.repredicted[r]);
  }
  findNearbyContacts(cloths, state, share, patch);
}

// The candidates after a repair, in the list's order: the last ones of each clean patch, and those
// of each dirty patch found again (taking the sides their pairs had; a patch quiet at the search
// may not be now).
void spliceCandidates(std::span<const Cloth> cloths, SelfCollision& state) {
  const QuietPatches& patches = state.patches;
  SelfSearchShare& share = callingShare(state);
  std::uint32_t old = 0;
  for (std::uint32_t p = 0; p < patches.patchCount && !share.overflowed; ++p) {
    const std::uint32_t end = patches.patchStart[p + 1];
    if (state.dirty[p]) {
      while (old < state.previousCount && state.previous[old].slot < end) ++old;
      findRepairedPatchContacts(cloths, state, share, p);
      continue;
    }
    for (; old < state.previousCount && state.previous[old].slot < end; ++old) {
      if (share.count == share.capacity) {
        share.overflowed = true;
        break;
      }
      share.contacts[share.count++] = state.previous[old];
    }
  }
  endCallingShare(state);
  rememberSides(state);
}

}  // namespace

bool selfSearchMayBeRepaired(std::span<const Cloth> cloths, const SelfCollision& state, float elapsed, float skin) {
  if (!state.any() || !(elapsed <= state.horizon)) return false;
  Vec3 mean;
  if (!meanPredictionError(cloths, state, elapsed, mean)) return false;
  const auto most = static_cast<std::uint32_t>(kMostStrayedShare * static_cast<float>(state.keyCount));
  std::uint32_t strayed = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!state.collides(c)) continue;
    for (std::uint32_t k = 0; k < cloths[c].particles.size(); ++k) {
      if (hasStrayed(cloths, state, c, k, elapsed, skin, mean) && ++strayed > most) return false;
    }
  }
  return true;
}

bool repairSelfSearch(std::span<const Cloth> cloths, SelfCollision& state, float elapsed) {
  if (!state.any() || !(elapsed < state.horizon)) return false;
  // Where the search's hash left particles out (their patches were quiet and met none that was not),
  // or a cloth is asleep (one that an awake one may reach must wake: a fresh search finds which),
  // the candidates serve only where nothing strayed.
  bool repairable = state.hashedAll;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) repairable = repairable && !(state.collides(c) && cloths[c].asleep);
  if (!repairable) return selfSearchHolds(cloths, state, elapsed, state.skin);
  Vec3 mean;
  if (!meanPredictionError(cloths, state, elapsed, mean)) return false;
  const std::uint32_t strayed = markStrayed(cloths, state, elapsed, mean);
  if (strayed == 0) return true;
  // (Those predicted afresh before and strayed again count twice: the bound is loose by them.)
  const std::uint32_t looked = strayed + state.repredictedCount;
  if (looked > static_cast<std::uint32_t>(kMostStrayedShare * static_cast<float>(state.keyCount)) ||
      static_cast<std::uint64_t>(looked) * state.patches.patchCount >
          std::uint64_t{kRepairTestsPerParticle} * state.keyCount)
    return false;
  const float spanSkin = state.skin, spanTravel = state.travelInThicknesses;
  keepLastSelfContacts(state);
  state.overflowed = false;
  state.skin = kRepairSkins * spanSkin;
  state.travelInThicknesses = 0.0f;
  sweepParticles(cloths, state, travelToSpanEnd(cloths, state, elapsed));
  reachStrayed(cloths, state);
  markDirtyPatches(state);
  spliceCandidates(cloths, state);
  state.skin = spanSkin;
  if (state.overflowed) {  // as it was: the fresh search that follows starts from these
    std::swap(state.contacts, state.previous);
    state.contactCount = state.previousCount;
    state.travelInThicknesses = spanTravel;
    state.overflowed = false;
    return false;
  }
  // The repaired pairs' travel is over the rest of the span: as fast over the whole of it.
  state.travelInThicknesses =
      std::max(spanTravel, state.travelInThicknesses * state.horizon / (state.horizon - elapsed));
  return true;
}

}  // namespace drape
