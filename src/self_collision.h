#pragma once
// Self-collision and cloth-cloth collision (ClothDef::selfCollision, docs/physics.md "Self-collision"):
// every particle of a cloth that has it on stays at least a thickness away from every triangle of
// such a cloth, its own or another's, on the side it came from. Particle-triangle constraints, as in
// Bridson, Fedkiw and Anderson (2002) and Mueller et al.'s Position Based Dynamics (2007, 4.4),
// projected in every sweep of the relaxation next to the links.
//
// Once per step (or per share of a step whose candidates would not fit: World's
// findStepSelfContacts) the candidates are found with a spatial hash over the particles (Teschner et
// al. 2003; Mueller, Ten Minute Physics 15), built from how far each particle is about to move in the
// step: its velocity times the step, measured in the frame moving with the mean velocity of the
// self-colliding particles (a falling or swinging cloth moves mostly as a whole, and only relative
// motion can bring a particle to a triangle), with slack for what the step may add. A pair whose
// distance at the step's start exceeds the thickness plus both travels cannot meet in the step.
//
// At the start of each substep, the contacts that may push in it are chosen: those whose particle
// lies, round the ball of the triangle's corners, within the thickness plus twice the pair's relative
// displacement predicted for the substep (the sweeps may change it by as much again) and a quarter
// thickness, or within the depth a tangle is given up at (a particle through the face by less must
// be pushed back, however it moves). Only those are projected in its sweeps.
//
// The side a particle keeps is decided where it cannot have come through the face: when the pair is
// first found, at the start of each substep where the particle's foot lies outside the triangle (it
// may have gone round an edge), and where the pair was too far apart to meet in the substep before,
// by the sign of its height over the triangle's plane. Over the face it keeps the side it had, from
// the previous substep or, through a merge of the sorted candidate lists, from the previous step,
// however deep it is on the other side. So a particle that a substep carried through a triangle is
// pushed back, however fast it moved, even when one substep's sweeps could not undo all of it.
//
// Pairs that lie within pi/2 thicknesses of each other at rest are left out: a fold of two layers a
// thickness apart needs half a circle of that diameter, pi/2 thicknesses of cloth, so closer pairs
// can never lie over each other, and keeping them would fight the cloth's bending.
//
// A search shares the patches it looks at out between the world's threads (as a split governor
// finds faster): each thread searches a run of them in order into a list of its own, and the lists
// are joined in the patches' order. Everything else runs on the calling thread in a fixed order
// (cloths, triangles, then the hash's insertion order), so the bytes do not depend on the thread
// count; everything is sized when a cloth turns self-collision on (or the thread count changes), so
// a step allocates nothing.
//
// The search, its spans and repairs are in self_search.cpp (the pair tests it runs in SIMD lanes in
// nearby_filter.h); the sides, the projection and the stack's support in self_collision.cpp.

#include <cstdint>
#include <span>
#include <vector>

#include "aligned_array.h"
#include "cloth.h"
#include "nearby_filter.h"
#include "particle_hash.h"
#include "quiet_patches.h"
#include "split_governor.h"
#include "thread_pool.h"

namespace drape {

// A particle that must stay on one side of a triangle, a thickness away.
struct SelfContact {
  std::uint32_t slot = 0;  // the triangle's place among the quiet patches' triangles: the list's order
  std::uint32_t triangleCloth = 0, triangle = 0;  // triangle's corners: topology.triangles[3 triangle ..]
  std::uint32_t particleCloth = 0, particle = 0;
  float side = 1.0f;  // +1: over the triangle's normal (b - a) x (c - a); -1: under it
  // The triangle's normal when the side was decided (unnormalised): a triangle that folds over
  // within the substep turns its normal round, and the side is kept relative to this one.
  Vec3 normal;
};

// One thread's part of a search (its share of the patches that are not quiet): its scratch, and
// where it writes the candidates it finds (the calling thread into SelfCollision::contacts, another
// into its own list, joined on after it in the patches' order).
struct SelfSearchShare {
  AlignedArray<std::uint32_t> met;  // the keys a patch's query of the hash met
  NearbyParticles nearby;           // the particles a patch's query found
  NearbyParticles group;            // those of them that may reach a few of its triangles
  NearbyQueries queries;            // those triangles' side of the filter
  NearbyPairs pairs;                // which of those may meet which of the triangles
  AlignedArray<SelfContact> found;  // room for another thread's candidates
  SelfContact* contacts = nullptr;  // where it writes them, count of capacity so far
  std::uint32_t count = 0, capacity = 0;
  float travelInThicknesses = 0.0f;  // as SelfCollision's, over its candidates
  bool overflowed = false;           // some did not fit
};

// The distance kept between a particle of one cloth and a triangle of another: the thicker's.
inline float pairThickness(const Cloth& a, const Cloth& b) {
  return a.thickness < b.thickness ? b.thickness : a.thickness;
}

// Candidates of the step and the scratch that finds them, sized by reserveSelfCollision.
struct SelfCollision {
  std::vector<std::uint32_t> clothFirst;  // per cloth: its first key (UINT32_MAX: not colliding)
  std::uint32_t keyCount = 0;             // self-colliding particles, of every such cloth
  AlignedArray<std::uint32_t> keyCloth;   // the cloth of each key
  AlignedArray<Vec3> position;            // per key: where it is at the step's start
  // per key, of those the step's hash holds: where it may go in the step, with slack (its path's box
  // grown by it), grown by the thickest cloth's thickness
  AlignedArray<Aabb> reach;
  AlignedArray<Vec3> move;    // per key: its displacement over the step, predicted, less the frame's
  AlignedArray<float> slack;  // per key: how far it may stray from that path
  AlignedArray<float> headingX, headingY, headingZ;  // per key: where it is heading by the step's end
  AlignedArray<Vec3> rest;                           // per key: its rest position (restPositionOf)
  QuietPatches patches;                              // where no contact can be: their triangles are not looked at
  // Per thread of the world, its part of a search ([0]: the calling thread's, which repairs use too),
  // and the patches a search looks at (those not quiet), which the threads share out in order.
  std::vector<SelfSearchShare> shares;
  AlignedArray<std::uint32_t> searched;
  // Whether a search is shared out or done on the calling thread, from how long each takes
  // (split_governor.h: threads pay only while the cores are free).
  SplitGovernor searchGovernor;
  ParticleHash hash;
  AlignedArray<std::uint8_t> hashed;             // per key: whether the step's hash holds it (QuietPatches::reached)
  AlignedArray<std::uint8_t> unpatched;          // per key: 1 for a particle on no triangle (in no patch)
  AlignedArray<SelfContact> contacts, previous;  // this step's and the last step's, sorted
  std::uint32_t contactCount = 0, previousCount = 0;
  // The contacts that may push in this substep (places in contacts, in its order), chosen at its
  // start by updateSelfContactSides: the others are too far apart to meet in it.
  AlignedArray<std::uint32_t> active;
  std::uint32_t activeCount = 0;
  // Per active contact, over the substep's sweeps so far: how far it pushed its particle and
  // triangle apart, which bounds its friction, and how much of their slide its friction took off.
  AlignedArray<float> pushed, braked;
  AlignedArray<std::uint32_t> touching;  // scratch of findStackSupport: the active contacts that touch
  bool overflowed = false;               // some candidates did not fit and were dropped
  // The farthest a candidate's particle moves relative to its triangle over the search's horizon, as
  // predicted, in the pair's thicknesses (pairs of cloths with no thickness left out): what the
  // step's substeps must cut small enough (World's planSubsteps).
  float travelInThicknesses = 0.0f;
  // The same over the last step's searches, per step (a share's times the shares): whether the next
  // step is searched in shares from the start (World's findStepSelfContacts).
  float stepTravelInThicknesses = 0.0f;
  // The last search's prediction, to tell whether its candidates still serve a later step
  // (selfSearchHolds): its horizon in substeps, the skin it looked round the particles' paths with
  // besides the slack (in thicknesses), per key the displacement x - x_prev it predicted with, per
  // cloth what its acceleration adds in a substep (a dt^2; zero for a sleeping cloth).
  float horizon = 0.0f, skin = 0.0f;
  AlignedArray<Vec3> displacement;
  std::vector<Vec3> push;
  // Per key, where the particle was when its prediction was made, and how many substeps after the
  // search: the search's start for most, later for one whose prediction a repair made afresh
  // (repairSelfSearch).
  AlignedArray<Vec3> predictedFrom;
  AlignedArray<float> predictedAt;
  // Scratch of repairSelfSearch: per key, whether it strayed from its prediction; per patch, whether
  // its candidates are searched again.
  AlignedArray<std::uint8_t> strayed, dirty;
  // The keys predicted afresh by repairs since the search, in the order they strayed: the search's
  // hash holds each where it was predicted then, so a repair looks at them besides.
  AlignedArray<std::uint32_t> repredicted;
  std::uint32_t repredictedCount = 0;
  bool hashedAll = false;  // whether the search's hash holds every particle (one of repairSelfSearch's needs)
  // A search of cloths that move little and as predicted looks ahead over several steps, and its
  // candidates serve each of them while its prediction holds (World's findStepSelfContacts): the
  // steps it spans (0 when its prediction no longer counts: the step was searched in shares, or the
  // world was changed by a call since), how many of them have begun, and what the next one spans.
  int spanSteps = 0, spanStepsBegun = 0, nextSpanSteps = 1;
  std::uint32_t searchedPatches = 0;  // the patches the last search looked at (those not quiet)
  bool any() const { return keyCount > 0; }
  // Whether cloth c collides with itself and the others that do.
  bool collides(std::uint32_t c) const { return clothFirst[c] != UINT32_MAX; }
};

// Sizes the scratch for the cloths with selfCollision on (called when that set changes, not in a step),
// for searches split between `threads` threads.
void reserveSelfCollision(SelfCollision& state, std::span<Cloth> cloths, int threads = 1);

// Sizes the threads' parts of a search for `threads` threads (the world's thread count changed).
void sizeSelfSearchShares(SelfCollision& state, int threads);

// Keeps the candidates found last as the previous ones, whose sides the next search's pairs take
// (called before each search but a retry of the same one).
void keepLastSelfContacts(SelfCollision& state);

// What accelerates the particles besides their links and contacts, for predicting where they go: a
// cloth blown hard from rest moves only by it in its first step (a light curtain in a 12 m/s wind
// covers 12 cm in its first step from rest, and went through the curtain 6 cm behind it unseen).
struct SelfSearchForces {
  Vec3 gravity;                 // on every free particle
  Vec3 wind;                    // WorldDef::wind: a cloth's free particles take it times its windPerPressure
  bool air = false;             // with WorldDef::air: each cloth's mean airflow acceleration (the last substep's) too
  float substepSeconds = 0.0f;  // the time x - x_prev is over
};

// Finds the candidates of the next `horizon` substeps (x - x_prev is over one; a fraction is a part
// of one) from the positions, velocities and accelerations now, looking round each particle's
// predicted path by the slack and `skin` thicknesses more (room for candidates that are to serve
// several steps: selfSearchHolds). Wakes a sleeping cloth that an awake one may reach
// (wake), so that it is simulated. With stopAtOverflow, it stops at the first candidate that does
// not fit (SelfCollision::overflowed), for a caller that will search again over a shorter horizon.
// With a pool of several threads, the patches that are not quiet are shared out between them; the
// candidates are the same to the bit (each share's are joined on in the patches' order, and where
// one does not fit, the search is done again on the calling thread alone).
void findSelfContacts(std::span<Cloth> cloths, SelfCollision& state, float horizon, float skin, bool stopAtOverflow,
                      const SelfSearchForces& forces, void (*wake)(void* context, std::uint32_t cloth), void* context,
                      ThreadPool* pool = nullptr);

// Whether every self-colliding particle lies, `elapsed` substeps after the last search, within
// `skin` thicknesses of where it predicted, relative to the mean of those errors (cloths moving
// together other than predicted come no nearer each other). With the search's own skin: whether its
// candidates serve the coming step. It looked round each predicted path by the slack and the skin,
// so a particle that has strayed by no more than the skin keeps the slack for the step to come, as a
// fresh search would.
bool selfSearchHolds(std::span<const Cloth> cloths, const SelfCollision& state, float elapsed, float skin);

// Within a search's span, `elapsed` substeps after it: where every particle lies within the search's
// skin of its prediction (selfSearchHolds), nothing; where a few strayed (a fold settling while the
// rest of a pile lies still), the patches they may reach over the rest of the span, and those they
// are corners of, are searched again from where everything is now, and each of those particles is
// predicted afresh from where it is. The candidates of the other patches still serve: their
// triangles and every particle that may reach them are where the search predicted, within its skin.
// Returns whether the candidates serve the coming step; false where too many strayed or the
// candidates would not fit (the list is left as it was, for the fresh search then needed). Where
// the search's hash left some particles out, or a cloth is asleep, nothing is repaired: as
// selfSearchHolds.
// Whether few enough particles lie, `elapsed` substeps after the last search, more than `skin`
// thicknesses from where it predicted, for repairSelfSearch to search again round them.
bool selfSearchMayBeRepaired(std::span<const Cloth> cloths, const SelfCollision& state, float elapsed, float skin);

bool repairSelfSearch(std::span<const Cloth> cloths, SelfCollision& state, float elapsed);

// Forgets the last search's prediction: the world changed by more than its motion (a call that
// moves particles or changes the forces or the substeps).
inline void forgetSelfSearch(SelfCollision& state) {
  state.spanSteps = 0;
  state.nextSpanSteps = 1;
}

// At the start of a substep (after integration, whose previous positions are the substep's start):
// decides each contact's side where the particle cannot have come through the face, and chooses
// the contacts that may push in the substep (SelfCollision::active).
void updateSelfContactSides(std::span<const Cloth> cloths, SelfCollision& state);

// Shock propagation through a stack of cloth (Guendelman, Bridson and Fedkiw 2003), for a substep in
// which a sphere presses self-colliding cloth (`pressed`; otherwise it only clears every
// Cloth::stacked, so a step without spheres on such cloth pays nothing for it): which particles lie,
// through the substep's active contacts that touch (within kStackGapInThicknesses), on layers of
// cloth that lie in turn on a collider, and from which direction (Cloth::stackSupport). The sphere's
// pushes treat such a particle as the colliders treat one lying on them (restsOnStack): it does not
// give way, and the sphere takes the whole push. Without it the sweeps pushed the top layer down
// onto the next, which gave way as readily, and only the lowest was held: a ball dropped on four
// sheets lying one on another sank into them, leaving up to 576 triangle pairs crossed, and a 10 kg
// one at 40 m/s reached the ground through four 32 x 32 ones (tests/layered_cloth_impact_test.cpp).
void findStackSupport(std::span<Cloth> cloths, SelfCollision& state, bool pressed);

// Whether the stack holds particle v against a push along -n (n: unit, from the cloth towards what
// pushes): it lies on layers of cloth on a collider (layer 2 or more; what lies on a collider itself
// is the colliders' to hold, isHeldByColliders), pressed towards them.
bool restsOnStack(const Cloth& cloth, std::uint32_t v, Vec3 n);

// One Gauss-Seidel pass over the substep's active contacts, with Coulomb friction between the
// cloths (position-based, Mueller et al. 2014; a pair's coefficients are the geometric means of its
// cloths', as Box2D and Jolt combine friction). Returns the deepest penetration of the thickness
// found, relative to it (0 when none).
float solveSelfContacts(std::span<Cloth> cloths, SelfCollision& state);

}  // namespace drape
