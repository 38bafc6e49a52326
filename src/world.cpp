#include "drape/world.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "aerodynamics.h"
#include "cloth.h"
#include "colliders/collider_contacts.h"
#include "contacts.h"
#include "denormals.h"
#include "distance_solver.h"
#include "drape/assert.h"
#include "integrate.h"
#include "restitution.h"
#include "self_collision.h"
#include "sleeping.h"
#include "sphere_pool.h"
#include "tearing.h"
#include "thread_pool.h"

namespace drape {

struct CannonState {
  CannonDef def;
  std::size_t nextScripted = 0;  // index into def.fireTimes of the next scripted shot
  int shotsFired = 0;
};

// How one step is cut: its substeps and the sweeps of each.
struct SubstepPlan {
  int substeps = 1;
  int iterations = 1;
};

// Cloth particles held by a moving frame: a collider's, or one of their own moved by moveAttachment.
struct Attachment {
  std::uint32_t cloth = 0;
  std::vector<std::uint32_t> particles;
  std::vector<Vec3> local;              // each particle where it is in the frame
  std::uint32_t collider = UINT32_MAX;  // index into colliders, or UINT32_MAX for its own frame
  Collider frame;                       // its own frame: pose and velocities (no geometry)
  bool active = true;
};

struct World::State {
  WorldDef def;
  std::vector<Cloth> cloths;
  SpherePool spheres;
  std::vector<CannonState> cannons;
  BroadPhase broadPhase;
  ContactSet contacts;
  // The colliders: the ground first when the world has one (a plane, static), then the user's in the
  // order added (ColliderId::index + colliderBase()). Where each is over the current substep, the
  // spheres' contact planes with them, and scratch of the gathers, all sized when one is added.
  std::vector<Collider> colliders;
  std::vector<ColliderSubstep> placedColliders;
  std::vector<std::uint32_t> nearColliders;
  ColliderContactList sphereColliderContacts;
  std::vector<Attachment> attachments;
  std::vector<SphereEvent> events;          // reserved: a step never grows it past 2 x maxSpheres
  std::size_t eventsBeforeLastStepEnd = 0;  // events already reported by the previous step
  std::int64_t steps = 0;
  SelfCollision selfCollision;           // candidates of the cloths with selfCollision on (self_collision.h)
  ThreadPool pool;                       // the calling thread plus def.threads - 1 workers
  SleepState sleep;                      // with def.sleep.enabled only (sleeping.h)
  std::vector<std::uint32_t> splitFrom;  // scratch of tearing: the particles a rebuild split

  float substepSeconds() const { return def.timestep / static_cast<float>(def.solver.substeps); }
  Vec3 velocityOf(std::uint32_t k) const {
    const Vec3 carry{spheres.carryX[k], spheres.carryY[k], spheres.carryZ[k]};
    return (spheres.position(k) - spheres.previousPosition(k) + carry) / substepSeconds();
  }
  std::uint32_t colliderBase() const { return def.ground ? 1u : 0u; }
  // What moves an attachment's particles: its collider, or its own frame.
  const Collider& frameOf(const Attachment& attachment) const {
    return attachment.collider == UINT32_MAX ? attachment.frame : colliders[attachment.collider];
  }
  void addColliderState(const ColliderDef& collider);
  void sizeColliderContacts(Cloth& cloth) const;
  ClothId addCloth(Cloth&& cloth);
  SphereId spawnSphere(Vec3 position, Vec3 velocity, float radius, float mass, float restitution, CannonId cannon,
                       int shot);
  SphereId fireCannon(CannonId id);
  void cull(std::uint32_t k, CullReason reason);

  // The stages of one step, in order.
  std::uint32_t fireScheduledCannons();
  SubstepPlan planSubsteps(int selfSearches) const;
  void integrate(float dt, double seconds, float from, float to);
  void integrateOneCloth(std::uint32_t cloth, float dt, double seconds, float from, float to);
  void moveAttachedParticles(std::uint32_t cloth, float from, float to);
  void gatherColliderContacts(float from, float to);
  void findStackSupport();
  void findSelfContacts(float horizon, bool stopAtOverflow, float dt, float skin = 0.0f);
  int findStepSelfContacts();
  bool mayLookAhead() const;
  void findMidStepSelfContacts(int substeps, int searches, float dt);
  void primeAirflow(Cloth& cloth);
  void relax(float dt, int iterations, StepResult& result);
  float relaxationSweep(float dt, float& maxViolation, bool closing);
  bool isStateFinite() const;
  void cullSpheres();
  int tearCloths(float dt);
  void holdSplitCopies(std::uint32_t cloth, std::uint32_t before);

  // Sleeping (sleeping.h), with def.sleep.enabled only.
  bool clothIsDriven(std::uint32_t cloth) const;
  void wakeDisturbedBodies();
  void wakeReached(float dt, double seconds, float from, float to);
  void fallAsleep();
  void wakeAll() { wakeEverything(cloths, spheres, sleep); }
};

namespace {

// A fast hit stretches the links around it in proportion to how far the sphere travels in one
// substep, measured in link lengths (the sweeps of a substep reach a few links around the contact,
// whatever their number: 2 or 10 sweeps of a 256 curtain hit at 50 m/s stretch alike). A step in
// which a sphere would travel further than this many of its cloth's links per substep is cut into
// more substeps (Small Steps, Macklin et al. 2019).
constexpr float kImpactTravelInLinks = 3.0f;
// A particle may move relative to a triangle it may meet by at most this many of their thickness in
// a substep. Farther, the sweeps of one substep push it back from where it went through a fold by
// more than the thickness while its links pull it on, and the two fight: a 64 x 64 cloth dropped on
// a ball at 1 x 10 tore its links to 6 times their length and still boiled at 4.6 m/s after 10 s
// (probes: 1.2 thicknesses a substep boiled, 0.7 did not). The step is cut into more substeps
// instead (as for a fast hit), which only pairs that move fast past each other ask for: a cloth
// falling or swinging as a whole has no such candidates.
constexpr float kSelfTravelInThicknesses = 0.75f;
// Most substeps an impact may cut a step into: bounds the cost of a step to about this many
// substeps of the settings' sweeps (the sweeps are shared between the substeps, at least 2 each).
constexpr int kMostImpactSubsteps = 64;
// Most self-collision searches a step may take when its candidates do not fit: a power of two that
// divides kMostImpactSubsteps, so that every search starts a whole number of substeps. It bounds what
// a scene that overflows whatever the horizon costs (a fuzzed 7 x 99 cloth, 4 cm thick, exploding
// on the ground: 14 ms a step with one search, 250 ms with 16 shares halved again within the step,
// 53 ms with 4 shares), and 4 shares fit the fine folds (FineFold).
constexpr int kMostSelfSearches = 4;
// A step is searched in shares from the start when the last step's candidates travelled farther than
// this many of their thickness relative to their triangles in one share: a search looks as far
// round each triangle as its pairs may travel over its horizon, so its candidates, each looked at in
// every substep, grow faster than the horizon. The 64 x 64 pile's impact, searched whole: 21,000
// candidates a step and 8 substeps; in halves and quarters: 4,900 in all and 4 to 5 substeps, 14
// to 9 ms a step. (Probes: 2 searched its settling in halves too, 6 its impact whole.)
constexpr float kShareTravelInThicknesses = 3.0f;
// A search may look ahead over up to this many steps (a power of two), and does where the cloths
// move little and as predicted: its span doubles each time the last one's prediction held to its
// end, repaired round what strayed (selfSearchMayBeRepaired), and halves where it did not. Its
// candidates serve each step of it while the prediction holds or can be repaired
// (repairSelfSearch); the next after one cut short looks as far as it served. A settled pile,
// whose search is most of what self-collision costs it, is searched once every few steps. (With
// repairs, spans of 8 and 16 cost the pile's drop 441 and 446 ms against 433: over a longer
// horizon the search looks wider and more strays.)
constexpr int kMostSpanSteps = 4;
// Only where the last step's candidates travelled no farther than this many of their thickness in
// a step: over a longer horizon the search looks farther round them, and finds more. (With a whole
// thickness, scenes/curtains.json, its front curtain pushed into the back one, spent 1.35 ms a step
// against 1.19 on span searches that then served 8 of 180 steps.)
constexpr float kSpanTravelInThicknesses = 0.25f;
// How far beyond the slack a search spanning several steps looks round each particle's predicted
// path, in its cloth's thicknesses: how far a particle may stray from that path before its
// candidates are searched again. (A settled 64 x 64 pile 1 cm thick strays from a step's
// prediction by up to 2 mm in half its steps and 4 mm in three quarters; with a skin of a quarter
// thickness the pile's drop cost 449 ms, with 3/8 443, with a half 451.)
constexpr float kSpanSkinInThicknesses = 0.375f;
// And only where the last search looked at nearly every patch anyway: over a longer horizon the
// patches sweep wider and fewer are quiet (the 256 x 256 bending curtain, mostly quiet, cost 11.9
// ms a step searched every step and 13.1 with spans; the settled pile has 2 quiet patches of 255).
constexpr float kSpanSearchedShare = 0.9f;

// Multiplies every displacement x - x_prev + carry by `ratio` (the substep length changed:
// velocities are kept).
void rescaleSubstepVelocities(std::span<Cloth> cloths, SpherePool& spheres, float ratio) {
  auto rescale = [ratio](const float* x, float* previous, float* carry, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k)
      setDisplacement(x[k], ((x[k] - previous[k]) + carry[k]) * ratio, previous[k], carry[k]);
  };
  for (Cloth& cloth : cloths) {
    ParticleArrays& p = cloth.particles;
    rescale(p.x.data(), p.previousX.data(), p.carryX.data(), p.size());
    rescale(p.y.data(), p.previousY.data(), p.carryY.data(), p.size());
    rescale(p.z.data(), p.previousZ.data(), p.carryZ.data(), p.size());
  }
  rescale(spheres.x.data(), spheres.previousX.data(), spheres.carryX.data(), spheres.slotsInUse);
  rescale(spheres.y.data(), spheres.previousY.data(), spheres.carryY.data(), spheres.slotsInUse);
  rescale(spheres.z.data(), spheres.previousZ.data(), spheres.carryZ.data(), spheres.slotsInUse);
}

// Asserts that the world's settings with one field changed still pass checkWorldDef.
template <typename Change>
void checkChangedDef(const WorldDef& def, Change change) {
  WorldDef changed = def;
  change(changed);
  const char* error = checkWorldDef(changed);
  DRAPE_ASSERT(*error == '\0', error);
}

}  // namespace

// The settings' substeps and sweeps, unless a sphere is about to hit a cloth so fast that it would
// travel more than kImpactTravelInLinks of the cloth's links in a substep: then the step is cut
// finer, and the settings' sweeps per step are shared between the substeps (at least 2 each, or 1
// where the settings ask for 1). The engine does this by itself, only in the steps of such a hit.
SubstepPlan World::State::planSubsteps(int selfSearches) const {
  const int base = def.solver.substeps;
  int substeps = base;
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0) continue;
    const Vec3 position = spheres.position(k);
    const Vec3 travel = (position - spheres.previousPosition(k)) * static_cast<float>(base);  // over the step
    const float distance = length(travel);
    if (distance == 0.0f) continue;
    // Where the sphere may go in this step, with the contact margin and room for the cloth's own
    // motion during the step.
    const Aabb path = sweptBox(position, position + travel, 1.25f * spheres.radius[k] + 0.1f);
    for (const Cloth& cloth : cloths) {
      if (!path.overlaps(cloth.bounds)) continue;
      const float needed = std::ceil(distance / (kImpactTravelInLinks * cloth.spacing));
      // Written so that a NaN or infinite travel (a state the step will flag) asks for the most.
      substeps = std::max(substeps, needed < kMostImpactSubsteps ? static_cast<int>(needed) : kMostImpactSubsteps);
    }
  }
  // Each of the step's self-collision searches needs its share of substeps (the travel is over its
  // share of the step), and the substeps are cut into equal shares. Written so that a NaN or
  // infinite travel asks for the most.
  // (A search spanning several steps predicted the travel over all of them.)
  const float travel = selfCollision.travelInThicknesses / static_cast<float>(std::max(1, selfCollision.spanSteps));
  const float selfNeeded = std::ceil(travel / kSelfTravelInThicknesses) * static_cast<float>(selfSearches);
  substeps = std::max(substeps, selfNeeded < kMostImpactSubsteps ? static_cast<int>(selfNeeded) : kMostImpactSubsteps);
  substeps = std::min(kMostImpactSubsteps, (substeps + selfSearches - 1) / selfSearches * selfSearches);
  if (substeps == base) return {base, def.solver.iterations};
  const int sweeps = base * def.solver.iterations;
  const int least = std::min(def.solver.iterations, 2);
  return {substeps, std::max(least, (sweeps + substeps - 1) / substeps)};
}

ClothId World::State::addCloth(Cloth&& cloth) {
  if (def.air) makeAirflow(cloth);  // a world without air spends no memory on it
  sizeColliderContacts(cloth);
  if (def.sleep.enabled) reserveSleepState(sleep, cloths.size() + 1, def.maxSpheres);
  const bool selfColliding = cloth.selfCollision;
  cloths.push_back(std::move(cloth));
  primeAirflow(cloths.back());
  if (selfColliding || selfCollision.any()) reserveSelfCollision(selfCollision, cloths, pool.size());
  return {static_cast<std::uint32_t>(cloths.size() - 1), 0};
}

SphereId World::State::spawnSphere(Vec3 position, Vec3 velocity, float radius, float mass, float restitution,
                                   CannonId cannon, int shot) {
  const Vec3 displacement = displacementFor(velocity, def.gravity, substepSeconds());
  const SphereId id = spheres.spawn(position, displacement, radius, mass, restitution, cannon, shot);
  if (id.isValid()) {
    events.push_back({SphereEvent::Kind::Spawned, id, cannon, shot, CullReason::Resting, position, velocity});
  }
  return id;
}

SphereId World::State::fireCannon(CannonId id) {
  CannonState& cannon = cannons[id.index];
  const LaunchParams& launch = cannon.def.launch;
  const Vec3 velocity = normalize(cannon.def.direction) * launch.speed;
  const SphereId sphere =
      spawnSphere(cannon.def.position, velocity, launch.radius, launch.mass, launch.restitution, id, cannon.shotsFired);
  if (sphere.isValid()) ++cannon.shotsFired;
  return sphere;
}

void World::State::cull(std::uint32_t k, CullReason reason) {
  if (spheres.asleep[k] != 0) {
    // What rested on it falls: it wakes (at the next substep what they touch wakes too).
    wakeSphere(spheres, k, sleep);
    wakeBodiesNear(sphereContactBox(spheres, k, thickestCloth(cloths)), cloths, spheres, sleep);
  }
  const SphereId id{k, spheres.generation[k]};
  events.push_back({SphereEvent::Kind::Culled, id, CannonId{spheres.cannon[k]}, spheres.shot[k], reason,
                    spheres.position(k), velocityOf(k)});
  spheres.release(k);
}

std::uint32_t World::State::fireScheduledCannons() {
  // A shot scripted for time t leaves at the start of the first step that begins at or after t
  // (with a little slack for times written as multiples of the step).
  const double now = static_cast<double>(steps) * def.timestep;
  const double slack = 1e-4 * def.timestep;
  std::uint32_t flags = 0;
  for (std::uint32_t c = 0; c < cannons.size(); ++c) {
    CannonState& cannon = cannons[c];
    while (cannon.nextScripted < cannon.def.fireTimes.size() &&
           cannon.def.fireTimes[cannon.nextScripted] <= now + slack) {
      ++cannon.nextScripted;
      if (!fireCannon(CannonId{c}).isValid()) flags |= kStepSphereCapacity;
    }
  }
  return flags;
}

// The contact planes of every cloth and sphere with the colliders, for the substep from `from` to `to`
// seconds into the step. After gatherContacts: a cloth near a sphere may be pushed by its travel.
void World::State::gatherColliderContacts(float from, float to) {
  if (colliders.empty()) return;
  placeColliders(colliders, from, to, placedColliders);
  for (Cloth& cloth : cloths) {
    if (cloth.asleep) {
      cloth.colliderContacts.count = 0;
      cloth.colliderContacts.halfSpaceCount = 0;
      continue;
    }
    const float pushed = cloth.nearSpheres ? broadPhase.maxSphereTravel : 0.0f;
    gatherClothColliderContacts(cloth, colliders, placedColliders, pushed, nearColliders);
  }
  gatherSphereColliderContacts(spheres, broadPhase.live(), colliders, placedColliders, sphereColliderContacts,
                               nearColliders);
}

// Where a sphere presses self-colliding cloth in this substep, what holds the stacks it presses
// (self_collision.h findStackSupport); elsewhere nothing is looked at.
void World::State::findStackSupport() {
  bool pressed = false;
  for (std::uint32_t i = 0; i < contacts.clothContactCount && !pressed; ++i) {
    pressed = cloths[contacts.clothContacts[i].cloth].selfCollision;
  }
  drape::findStackSupport(cloths, selfCollision, pressed && selfCollision.activeCount > 0);
}

void World::State::addColliderState(const ColliderDef& collider) {
  colliders.push_back(makeCollider(collider));
  placedColliders.resize(colliders.size());
  nearColliders.resize(colliders.size());
  for (Cloth& cloth : cloths) sizeColliderContacts(cloth);
  if (colliders.size() > 1) return;
  // The first collider: room for the spheres' contact planes.
  sphereColliderContacts = ColliderContactList(kMostPlanesPerSphere * static_cast<std::size_t>(def.maxSpheres), 0);
}

void World::State::sizeColliderContacts(Cloth& cloth) const {
  if (colliders.empty()) return;
  ColliderContactList& list = cloth.colliderContacts;
  if (list.contacts.size() == 0)
    list.contacts = AlignedArray<ColliderContact>(kMostPlanesPerParticle * cloth.particles.size(), Unfilled{});
  list.halfSpaces = AlignedArray<ColliderContact>(colliders.size(), Unfilled{});
}

// Puts the attached particles of a cloth where their frames are at the end of the substep from `from`
// to `to` seconds into the step, having come from where the frames were at its start (so they move
// with the frame's velocity), and takes the tethers' anchors along.
void World::State::moveAttachedParticles(std::uint32_t clothIndex, float from, float to) {
  Cloth& cloth = cloths[clothIndex];
  ParticleArrays& p = cloth.particles;
  bool moved = false;
  for (const Attachment& attachment : attachments) {
    if (!attachment.active || attachment.cloth != clothIndex) continue;
    const Collider& frame = frameOf(attachment);
    const Transform start = frame.poseAfter(from), end = frame.poseAfter(to);
    for (std::size_t i = 0; i < attachment.particles.size(); ++i) {
      const std::uint32_t k = attachment.particles[i];
      const Vec3 before = start.apply(attachment.local[i]), after = end.apply(attachment.local[i]);
      p.x[k] = after.x, p.y[k] = after.y, p.z[k] = after.z;
      setDisplacement(after.x, after.x - before.x, p.previousX[k], p.carryX[k]);
      setDisplacement(after.y, after.y - before.y, p.previousY[k], p.carryY[k]);
      setDisplacement(after.z, after.z - before.z, p.previousZ[k], p.carryZ[k]);
    }
    moved = true;
  }
  if (moved) updateTetherAnchors(cloth);
}

// The self-collision candidates of the next `horizon` substeps of dt seconds (the length x - x_prev
// is over), waking a sleeping cloth that an awake one may reach; stopAtOverflow as
// drape::findSelfContacts.
void World::State::findSelfContacts(float horizon, bool stopAtOverflow, float dt, float skin) {
  const auto wake = [](void* context, std::uint32_t cloth) {
    State& s = *static_cast<State*>(context);
    wakeCloth(s.cloths[cloth], s.sleep);
  };
  const SelfSearchForces forces{def.gravity, def.wind, def.air.has_value(), dt};
  drape::findSelfContacts(cloths, selfCollision, horizon, skin, stopAtOverflow, forces, wake, this, &pool);
}

// Whether the next self-collision search may look ahead over several steps, by what the last one
// found: its candidates travelled little (kSpanTravelInThicknesses), and it looked at nearly every
// patch anyway (kSpanSearchedShare).
bool World::State::mayLookAhead() const {
  const SelfCollision& self = selfCollision;
  return self.stepTravelInThicknesses <= kSpanTravelInThicknesses &&
         static_cast<float>(self.searchedPatches) >= kSpanSearchedShare * static_cast<float>(self.patches.patchCount);
}

// Before the step's substeps: none where the last search looked ahead over several steps and its
// prediction still holds (kMostSpanSteps); else the self-collision candidates of the whole step, or
// of the next 2 or 4 steps where the cloths lie nearly still and move as predicted, or of its first
// half or quarter where the last step's candidates travelled far (kShareTravelInThicknesses) or
// these do not fit (a fast fold of a cloth as fine as its thickness: up to 40 candidates a particle,
// against room for 16), halving the share until they fit or it is the kMostSelfSearches-th of the
// step. Returns how many searches the step takes (0: none), each at the start of its share of the
// substeps (findMidStepSelfContacts).
int World::State::findStepSelfContacts() {
  SelfCollision& self = selfCollision;
  const auto base = static_cast<float>(def.solver.substeps);
  const float elapsed = base * static_cast<float>(self.spanStepsBegun);
  if (self.spanSteps > 1 && self.spanStepsBegun < self.spanSteps) {  // within a span: does it still hold?
    if (repairSelfSearch(cloths, self, elapsed)) {
      ++self.spanStepsBegun;
      return 0;  // its candidates serve this step too, repaired round what strayed
    }
    // Too much strayed for a repair: the next looks as far ahead as this one served (a power of two).
    self.nextSpanSteps = static_cast<int>(std::bit_floor(static_cast<unsigned>(self.spanStepsBegun)));
  } else if (self.spanSteps > 0 && mayLookAhead()) {
    // A search ended: would one looking this far ahead, with a span's skin, have served to its end,
    // repaired round what strayed? If not, the next looks half as far.
    const bool held = selfSearchMayBeRepaired(cloths, self, elapsed, kSpanSkinInThicknesses);
    self.nextSpanSteps = held ? std::min(kMostSpanSteps, 2 * self.spanSteps) : std::max(1, self.spanSteps / 2);
  } else {
    self.nextSpanSteps = 1;
  }
  keepLastSelfContacts(self);
  const int span = mayLookAhead() ? self.nextSpanSteps : 1;
  if (span > 1) {
    findSelfContacts(base * static_cast<float>(span), true, substepSeconds(), kSpanSkinInThicknesses);
    if (!self.overflowed) {
      self.stepTravelInThicknesses = self.travelInThicknesses / static_cast<float>(span);
      self.spanSteps = span;
      self.spanStepsBegun = 1;
      return 1;
    }
  }
  int searches = 1;
  while (searches < kMostSelfSearches &&
         !(self.stepTravelInThicknesses <= kShareTravelInThicknesses * static_cast<float>(searches)))
    searches *= 2;  // (written so that a NaN travel asks for the most)
  findSelfContacts(base / static_cast<float>(searches), searches < kMostSelfSearches, substepSeconds());
  while (self.overflowed && searches < kMostSelfSearches) {
    searches *= 2;
    findSelfContacts(base / static_cast<float>(searches), searches < kMostSelfSearches, substepSeconds());
  }
  self.stepTravelInThicknesses = self.travelInThicknesses * static_cast<float>(searches);
  // A one-step search's prediction tells whether the next may span two; one of a step searched in
  // shares predicted nothing of the next.
  self.spanSteps = searches == 1 ? 1 : 0;
  self.spanStepsBegun = 1;
  return searches;
}

// Within a step cut for self-collision into `searches` shares, at the start of a substep of dt
// seconds: the candidates of the next `substeps` substeps (what does not fit is dropped and flagged).
void World::State::findMidStepSelfContacts(int substeps, int searches, float dt) {
  keepLastSelfContacts(selfCollision);
  findSelfContacts(static_cast<float>(substeps), false, dt);
  selfCollision.stepTravelInThicknesses =
      std::max(selfCollision.stepTravelInThicknesses, selfCollision.travelInThicknesses * static_cast<float>(searches));
}

// The accelerations the air gives a self-colliding cloth now, for self-collision's first search to
// predict its motion with (every substep computes them again before integrating, from the same
// state).
void World::State::primeAirflow(Cloth& cloth) {
  if (!def.air || !cloth.selfCollision) return;
  applyAerodynamics(cloth, *def.air, static_cast<double>(steps) * def.timestep, substepSeconds(), pool);
}

// seconds: the time at the start of the substep (the gusts'); from and to: the substep's span
// within the step (the attachments' frames).
void World::State::integrate(float dt, double seconds, float from, float to) {
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    if (!cloths[c].asleep) integrateOneCloth(c, dt, seconds, from, to);
  }
  integrateSpheres(spheres, def.gravity, dt, std::max(0.0f, 1.0f - def.damping * dt));
}

void World::State::integrateOneCloth(std::uint32_t c, float dt, double seconds, float from, float to) {
  const float keep = std::max(0.0f, 1.0f - def.damping * dt);
  Cloth& cloth = cloths[c];
  ParticleAccelerations aerodynamic;  // none without air: the step then spends nothing on it
  if (def.air) {
    applyAerodynamics(cloth, *def.air, seconds, dt, pool);
    aerodynamic = {cloth.airflow.accelerationX.data(), cloth.airflow.accelerationY.data(),
                   cloth.airflow.accelerationZ.data()};
  }
  integrateCloth(cloth, def.gravity + def.wind * cloth.windPerPressure, aerodynamic, dt, keep, pool);
  if (!attachments.empty()) moveAttachedParticles(c, from, to);
  updateClothBounds(cloth, &pool);
  if (cloth.isCompliant()) resetMultipliers(cloth);
}

// One Gauss-Seidel sweep over every constraint. Returns the deepest relative contact penetration;
// maxViolation receives the largest relative stretch of a distance constraint.
float World::State::relaxationSweep(float dt, float& maxViolation, bool closing) {
  maxViolation = 0.0f;
  for (Cloth& cloth : cloths) {
    if (cloth.asleep) continue;
    maxViolation = std::max(maxViolation, solveClothConstraints(cloth, dt, def.solver.sqrtApproximation, pool));
  }
  const float selfDepth = selfCollision.activeCount > 0 ? solveSelfContacts(cloths, selfCollision) : 0.0f;
  carryFreeCloth(cloths, spheres, contacts);
  for (Cloth& cloth : cloths) {
    if (!cloth.asleep) solveClothColliderContacts(cloth, colliders);
  }
  solveSphereColliderContacts(spheres, sphereColliderContacts, colliders);
  const float pairDepth = solveSpherePairs(spheres, contacts);
  const float clothDepth = solveSphereCloth(cloths, spheres, contacts, closing);
  // The closing sweep pushes a sphere out of cloth that pins hold by the whole depth at once, which
  // could press it into the ground under a hanging cloth (0.18 mm, tests/extreme_parameters_test.cpp):
  // the colliders do not give way either, so they have the last word.
  if (closing) solveSphereColliderContacts(spheres, sphereColliderContacts, colliders);
  return std::max({pairDepth, clothDepth, selfDepth});
}

void World::State::relax(float dt, int iterations, StepResult& result) {
  int iteration = 0;
  float maxViolation = 0.0f;
  while (iteration < iterations) {
    const bool closing = iteration + 1 == iterations;
    const float contactDepth = relaxationSweep(dt, maxViolation, closing);
    ++iteration;
    // Converged when links and contacts are both within the tolerance.
    if (maxViolation <= def.solver.tolerance && contactDepth <= def.solver.tolerance) break;
  }
  result.iterations = std::max(result.iterations, iteration);
  result.maxViolation = maxViolation;
}

namespace {

// Whether some value of a[0, count) is infinite or NaN: its exponent bits are all ones. Integer tests
// OR-ed together, which vectorise and do not depend on order (a float sum would do neither).
bool anyNonFinite(const float* a, std::size_t count) {
  constexpr std::uint32_t kExponent = 0x7f800000u;
  std::uint32_t found = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(a[k]);
    found |= static_cast<std::uint32_t>((bits & kExponent) == kExponent);
  }
  return found != 0;
}

}  // namespace

bool World::State::isStateFinite() const {
  for (const Cloth& cloth : cloths) {
    if (cloth.asleep) continue;  // it fell asleep finite (a NaN is never still) and has not moved since
    const ParticleArrays& p = cloth.particles;
    if (anyNonFinite(p.x.data(), p.size()) || anyNonFinite(p.y.data(), p.size()) || anyNonFinite(p.z.data(), p.size()))
      return false;
  }
  for (std::uint32_t k : broadPhase.live()) {
    if (!isFinite(spheres.position(k))) return false;
  }
  return true;
}

// After the substeps of dt seconds: the links of each awake cloth that can tear and went over a
// threshold break, and that cloth is rebuilt around the break (tearing.h). Returns the links broken.
int World::State::tearCloths(float dt) {
  int torn = 0;
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    Cloth& cloth = cloths[c];
    if (!cloth.tearing.isOn() || cloth.tearing.suspended || cloth.asleep) continue;
    const std::uint32_t count = findTornLinks(cloth, dt);
    if (count == 0) continue;
    const auto before = static_cast<std::uint32_t>(cloth.particles.size());
    tearLinks(cloth, splitFrom);
    holdSplitCopies(c, before);
    torn += static_cast<int>(count);
  }
  // A torn cloth has new particles and triangles: self-collision sizes for them and starts afresh.
  if (torn > 0 && selfCollision.any()) reserveSelfCollision(selfCollision, cloths, pool.size());
  return torn;
}

// A particle an attachment holds holds its split copies too, where it is in the frame (the copies
// are where it is).
void World::State::holdSplitCopies(std::uint32_t cloth, std::uint32_t before) {
  for (Attachment& attachment : attachments) {
    if (!attachment.active || attachment.cloth != cloth) continue;
    const std::size_t held = attachment.particles.size();
    for (std::size_t k = 0; k < splitFrom.size(); ++k) {
      const auto found = std::find(attachment.particles.begin(), attachment.particles.begin() + held, splitFrom[k]);
      if (found == attachment.particles.begin() + held) continue;
      // The index first: pushing onto `particles` may move it, and `found` with it.
      const auto original = static_cast<std::size_t>(found - attachment.particles.begin());
      attachment.particles.push_back(before + static_cast<std::uint32_t>(k));
      attachment.local.push_back(attachment.local[original]);
    }
  }
}

void World::State::cullSpheres() {
  const float touchSlack = 1e-3f;
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    if (spheres.live[k] == 0) continue;
    const Vec3 position = spheres.position(k);
    if (!def.bounds.contains(position)) {
      cull(k, CullReason::OutOfBounds);
      continue;
    }
    const bool onGround = def.ground && position.y - spheres.radius[k] <= def.ground->height + touchSlack;
    const bool slow = length(velocityOf(k)) < def.restSpeed;
    spheres.restSeconds[k] = onGround && slow ? spheres.restSeconds[k] + def.timestep : 0.0f;
    if (onGround && slow && spheres.restSeconds[k] >= def.cullRestSeconds) cull(k, CullReason::Resting);
  }
}

// --- Sleeping (sleeping.h) ---

// Whether something moves cloth c however still it is: an attachment of it moving (its own frame or
// its collider), or gusting air.
bool World::State::clothIsDriven(std::uint32_t c) const {
  if (def.air && def.air->gust.amplitude > 0.0f && def.air->wind != Vec3{}) return true;
  for (const Attachment& attachment : attachments) {
    if (!attachment.active || attachment.cloth != c) continue;
    const Collider& frame = frameOf(attachment);
    if (frame.linearVelocity != Vec3{} || frame.angularVelocity != Vec3{}) return true;
  }
  return false;
}

// At the start of a step: sleeping bodies that a moving collider may reach in it, and cloths that are
// driven, wake (what they touch wakes in the substeps, wakeReachedBodies).
void World::State::wakeDisturbedBodies() {
  if (!colliders.empty()) placeColliders(colliders, 0.0f, def.timestep, placedColliders);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    Cloth& cloth = cloths[c];
    if (cloth.asleep &&
        (clothIsDriven(c) || nearMovingCollider(colliders, placedColliders, cloth.bounds, disturbanceReach(cloth))))
      wakeCloth(cloth, sleep);
  }
  const float thickest = thickestCloth(cloths);
  for (std::uint32_t k = 0; k < spheres.slotsInUse && sleep.sleeping > 0; ++k) {
    if (spheres.live[k] != 0 && spheres.asleep[k] != 0 &&
        nearMovingCollider(colliders, placedColliders, sphereContactBox(spheres, k, thickest), 0.0f))
      wakeSphere(spheres, k, sleep);
  }
}

// Per substep, after integration: sleeping bodies that awake ones reach wake, integrated over the
// substep as they would have been awake.
void World::State::wakeReached(float dt, double seconds, float from, float to) {
  if (sleep.sleeping == 0) return;
  struct Substep {
    State* state;
    float dt;
    double seconds;
    float from, to;
  } substep{this, dt, seconds, from, to};
  WokenBodies woken;
  woken.context = &substep;
  woken.integrate = [](void* context, bool isCloth, std::uint32_t index) {
    const Substep& s = *static_cast<const Substep*>(context);
    if (isCloth) {
      s.state->integrateOneCloth(index, s.dt, s.seconds, s.from, s.to);
    } else {
      const float keep = std::max(0.0f, 1.0f - s.state->def.damping * s.dt);
      integrateSphere(s.state->spheres, index, s.state->def.gravity, s.dt, keep);
    }
  };
  wakeReachedBodies(cloths, spheres, sleep, woken);
}

// At the end of a step: what is disturbed (as wakeDisturbedBodies would wake it) stays awake; the rest
// falls asleep by groups of touching bodies that have been still long enough.
void World::State::fallAsleep() {
  if (!colliders.empty()) placeColliders(colliders, 0.0f, def.timestep, placedColliders);
  for (std::uint32_t c = 0; c < cloths.size(); ++c) {
    sleep.disturbed[c] =
        static_cast<std::uint8_t>(clothIsDriven(c) || nearMovingCollider(colliders, placedColliders, cloths[c].bounds,
                                                                         disturbanceReach(cloths[c])));
  }
  const float thickest = thickestCloth(cloths);
  for (std::uint32_t k = 0; k < spheres.slotsInUse; ++k) {
    sleep.disturbed[sleep.clothCapacity + k] = static_cast<std::uint8_t>(
        spheres.live[k] != 0 &&
        nearMovingCollider(colliders, placedColliders, sphereContactBox(spheres, k, thickest), 0.0f));
  }
  SleepSettings settings;
  settings.clothSpeed = def.sleep.speed;
  settings.sphereSpeed = def.restSpeed;
  settings.substepSeconds = substepSeconds();
  // Still steps: the settings' time in steps, rounded up (with slack for times written as multiples
  // of the step), at least the one step that found the body still.
  const double stillSteps = std::ceil(static_cast<double>(def.sleep.seconds) / def.timestep - 1e-4);
  settings.steps = static_cast<std::uint32_t>(std::max(1.0, stillSteps));
  updateSleep(cloths, spheres, settings, sleep, pool);
}

World::State& World::state() const {
  DRAPE_ASSERT(state_ != nullptr, "this World was moved from: move a World into another, then use that one");
  return *state_;
}

World::World(const WorldDef& def) : state_(std::make_unique<State>()) {
  const char* error = checkWorldDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  state().def = def;
  state().spheres = SpherePool(def.maxSpheres);
  state().broadPhase = BroadPhase(def.maxSpheres);
  state().contacts = ContactSet(def.maxContacts, def.maxSpheres);
  state().events.reserve(2 * static_cast<std::size_t>(def.maxSpheres) + 16);
  if (def.sleep.enabled) reserveSleepState(state().sleep, 0, def.maxSpheres);
  setThreads(def.threads);
  // The ground is the first collider: the half-space below height, static.
  if (def.ground) {
    ColliderDef ground;
    ground.shape = PlaneShape{};
    ground.transform.position = {0.0f, def.ground->height, 0.0f};
    ground.friction = def.ground->friction;
    ground.restitution = def.ground->restitution;
    state().addColliderState(ground);
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

ClothId World::addCloth(const ClothDef& def) {
  const char* error = checkClothDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  return state().addCloth(makeCloth(def));
}

ClothId World::addCloth(const MeshClothDef& def) {
  const char* error = checkMeshClothDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  return state().addCloth(makeCloth(def));
}

SphereId World::addSphere(const SphereDef& def) {
  const char* error = checkSphereDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  return state().spawnSphere(def.position, def.velocity, def.radius, def.mass, def.restitution, CannonId{}, -1);
}

ColliderId World::addCollider(const ColliderDef& def) {
  const char* error = checkColliderDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  state().addColliderState(def);
  state().wakeAll();  // it may be where something sleeps
  return {static_cast<std::uint32_t>(state().colliders.size() - 1 - state().colliderBase())};
}

namespace {

Collider& userCollider(std::vector<Collider>& colliders, std::uint32_t base, ColliderId id) {
  DRAPE_ASSERT(id.isValid() && id.index + base < colliders.size(), "no such collider");
  return colliders[id.index + base];
}

// Sets a collider's or an attachment frame's velocities to reach target in one step, within the limits.
void moveFrameTowards(Collider& frame, const Transform& target, float timestep) {
  DRAPE_ASSERT(isFinite(target.position) && isUnitQuat(target.rotation),
               "target must be finite, its rotation a unit quaternion");
  Collider moved = frame;
  moved.moveTowards(target, timestep);
  DRAPE_ASSERT(length(moved.linearVelocity) <= kMaxSpeed && length(moved.angularVelocity) <= kMaxAngularSpeed,
               "the motion to the target over one step is faster than kMaxSpeed or kMaxAngularSpeed");
  frame = moved;
}

}  // namespace

void World::moveCollider(ColliderId collider, const Transform& target) {
  State& s = state();
  moveFrameTowards(userCollider(s.colliders, s.colliderBase(), collider), target, s.def.timestep);
}

void World::setColliderVelocity(ColliderId collider, Vec3 linear, Vec3 angular) {
  DRAPE_ASSERT(isFinite(linear) && length(linear) <= kMaxSpeed, "linear velocity must be at most kMaxSpeed");
  DRAPE_ASSERT(isFinite(angular) && length(angular) <= kMaxAngularSpeed,
               "angular velocity must be at most kMaxAngularSpeed");
  Collider& c = userCollider(state().colliders, state().colliderBase(), collider);
  c.linearVelocity = linear;
  c.angularVelocity = angular;
}

void World::setColliderTransform(ColliderId collider, const Transform& transform) {
  DRAPE_ASSERT(isFinite(transform.position) && isUnitQuat(transform.rotation),
               "transform must be finite, its rotation a unit quaternion");
  userCollider(state().colliders, state().colliderBase(), collider).pose = {transform.position,
                                                                            normalize(transform.rotation)};
  state().wakeAll();  // it may have left or reached something that sleeps
}

namespace {

void checkAttachedParticles(const Cloth& cloth, std::span<const int> particles) {
  DRAPE_ASSERT(!particles.empty(), "attach needs some particles");
  for (int k : particles) {
    DRAPE_ASSERT(k >= 0 && static_cast<std::size_t>(k) < cloth.particles.size(),
                 "attached particle index out of range");
  }
}

}  // namespace

AttachmentId World::attach(ClothId cloth, std::span<const int> particles, ColliderId collider) {
  State& s = state();
  const AttachmentId id = attach(cloth, particles, userCollider(s.colliders, s.colliderBase(), collider).pose);
  s.attachments.back().collider = collider.index + s.colliderBase();
  return id;
}

AttachmentId World::attach(ClothId cloth, std::span<const int> particles, const Transform& frame) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  State& s = state();
  DRAPE_ASSERT(cloth.index < s.cloths.size(), "no such cloth");
  DRAPE_ASSERT(isFinite(frame.position) && isUnitQuat(frame.rotation),
               "frame must be finite, its rotation a unit quaternion");
  Cloth& target = s.cloths[cloth.index];
  checkAttachedParticles(target, particles);
  Attachment attachment;
  attachment.cloth = cloth.index;
  attachment.frame.pose = {frame.position, normalize(frame.rotation)};
  ParticleArrays& p = target.particles;
  for (int index : particles) {
    const auto k = static_cast<std::uint32_t>(index);
    attachment.particles.push_back(k);
    attachment.local.push_back(attachment.frame.pose.applyInverse({p.x[k], p.y[k], p.z[k]}));
    if (p.inverseMass[k] != 0.0f) ++target.pinnedCount;
    p.inverseMass[k] = 0.0f;
  }
  wakeCloth(target, s.sleep);
  s.attachments.push_back(std::move(attachment));
  return {static_cast<std::uint32_t>(s.attachments.size() - 1)};
}

namespace {
Attachment& attachmentOf(std::vector<Attachment>& attachments, AttachmentId id) {
  DRAPE_ASSERT(id.isValid() && id.index < attachments.size(), "no such attachment");
  return attachments[id.index];
}
}  // namespace

void World::moveAttachment(AttachmentId attachment, const Transform& target) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  Attachment& a = attachmentOf(state().attachments, attachment);
  DRAPE_ASSERT(a.collider == UINT32_MAX, "an attachment to a collider moves with the collider (moveCollider)");
  moveFrameTowards(a.frame, target, state().def.timestep);
  wakeCloth(state().cloths[a.cloth], state().sleep);
}

Transform World::attachmentTransform(AttachmentId attachment) const {
  const Attachment& a = attachmentOf(state().attachments, attachment);
  return state().frameOf(a).pose;
}

void World::detach(AttachmentId attachment) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  Attachment& a = attachmentOf(state().attachments, attachment);
  if (!a.active) return;
  a.active = false;
  Cloth& cloth = state().cloths[a.cloth];
  wakeCloth(cloth, state().sleep);
  ParticleArrays& p = cloth.particles;
  for (std::uint32_t k : a.particles) {
    // A particle another attachment still holds stays held.
    const bool heldElsewhere =
        std::any_of(state().attachments.begin(), state().attachments.end(), [&](const Attachment& other) {
          return other.active && other.cloth == a.cloth &&
                 std::find(other.particles.begin(), other.particles.end(), k) != other.particles.end();
        });
    if (heldElsewhere) continue;
    if (p.inverseMass[k] == 0.0f && p.baseInverseMass[k] != 0.0f) --cloth.pinnedCount;
    p.inverseMass[k] = p.baseInverseMass[k];
  }
}

int World::colliderCount() const { return static_cast<int>(state().colliders.size() - state().colliderBase()); }

ColliderState World::collider(ColliderId collider) const {
  const Collider& c = userCollider(state().colliders, state().colliderBase(), collider);
  return {c.pose, c.linearVelocity, c.angularVelocity};
}

CannonId World::addCannon(const CannonDef& def) {
  const char* error = checkCannonDef(def);
  DRAPE_ASSERT(*error == '\0', error);
  state().cannons.push_back({def, 0, 0});
  return {static_cast<std::uint32_t>(state().cannons.size() - 1)};
}

SphereId World::fire(CannonId cannon) {
  DRAPE_ASSERT(cannon.index < state().cannons.size(), "no such cannon");
  return state().fireCannon(cannon);
}

void World::aimCannon(CannonId cannon, Vec3 direction) {
  DRAPE_ASSERT(cannon.index < state().cannons.size(), "no such cannon");
  DRAPE_ASSERT(isDirection(direction), "aim must be a non-zero vector");
  state().cannons[cannon.index].def.direction = normalize(direction);
}

void World::setLaunchParams(CannonId cannon, const LaunchParams& launch) {
  DRAPE_ASSERT(cannon.index < state().cannons.size(), "no such cannon");
  CannonDef changed = state().cannons[cannon.index].def;
  changed.launch = launch;
  const char* error = checkCannonDef(changed);
  DRAPE_ASSERT(*error == '\0', error);
  state().cannons[cannon.index].def.launch = launch;
}

void World::removeSphere(SphereId sphere) {
  DRAPE_ASSERT(state().spheres.isLive(sphere), "removeSphere needs a live sphere");
  state().cull(sphere.index, CullReason::Removed);
}

StepResult World::step() {
  State& s = state();
  const DenormalsAsZero denormalsAsZero;
  // Drop what the previous step reported; keep what calls since then (fire, removeSphere) reported.
  s.events.erase(s.events.begin(), s.events.begin() + static_cast<std::ptrdiff_t>(s.eventsBeforeLastStepEnd));
  StepResult result;
  result.flags |= s.fireScheduledCannons();
  if (s.sleep.sleeping > 0) s.wakeDisturbedBodies();
  result.selfSearches = s.selfCollision.any() ? s.findStepSelfContacts() : 0;
  const int selfSearches = std::max(1, result.selfSearches);  // the shares the substeps are cut into
  const SubstepPlan plan = s.planSubsteps(selfSearches);
  const int substepsPerSearch = plan.substeps / selfSearches;
  const float ratio = static_cast<float>(s.def.solver.substeps) / static_cast<float>(plan.substeps);
  if (plan.substeps != s.def.solver.substeps) rescaleSubstepVelocities(s.cloths, s.spheres, ratio);
  const float dt = s.def.timestep / static_cast<float>(plan.substeps);
  for (int substep = 0; substep < plan.substeps; ++substep) {
    const float from = static_cast<float>(substep) * dt, to = static_cast<float>(substep + 1) * dt;
    const double seconds = static_cast<double>(s.steps) * s.def.timestep + static_cast<double>(substep) * dt;
    if (substep > 0 && substep % substepsPerSearch == 0)  // the next share of a step cut for self-collision
      s.findMidStepSelfContacts(substepsPerSearch, selfSearches, dt);
    s.integrate(dt, seconds, from, to);
    s.wakeReached(dt, seconds, from, to);  // before contacts: none with a sleeping body
    if (s.selfCollision.contactCount > 0) updateSelfContactSides(s.cloths, s.selfCollision);
    gatherContacts(s.cloths, s.spheres, s.broadPhase, s.contacts);
    s.gatherColliderContacts(from, to);
    if (s.selfCollision.any()) s.findStackSupport();
    s.relax(dt, plan.iterations, result);
    bounceSpheres(s.spheres, s.contacts, s.sphereColliderContacts, s.colliders, s.def.gravity, dt);
    if (s.contacts.overflowed || s.selfCollision.overflowed) result.flags |= kStepContactCapacity;
  }
  // Between steps, x - x_prev is always over the settings' substep (World::substepSeconds()).
  if (plan.substeps != s.def.solver.substeps) rescaleSubstepVelocities(s.cloths, s.spheres, 1.0f / ratio);
  for (Collider& collider : s.colliders) collider.pose = collider.poseAfter(s.def.timestep);
  for (Attachment& attachment : s.attachments) attachment.frame.pose = attachment.frame.poseAfter(s.def.timestep);
  result.substeps = plan.substeps;
  result.contacts = static_cast<int>(s.contacts.pairCount + s.contacts.clothContactCount);
  result.tornLinks = s.tearCloths(dt);
  if (!s.isStateFinite()) result.flags |= kStepNonFinite;
  s.cullSpheres();
  if (s.def.sleep.enabled) s.fallAsleep();
  ++s.steps;
  s.eventsBeforeLastStepEnd = s.events.size();
  result.liveSpheres = s.spheres.liveCount;
  return result;
}

void World::setSolverSettings(const SolverSettings& settings) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  State& s = state();
  checkChangedDef(s.def, [&](WorldDef& def) { def.solver = settings; });
  // Velocities are (x - x_prev) / dt: a new substep length must rescale x - x_prev to keep them.
  if (settings.substeps != s.def.solver.substeps) {
    rescaleSubstepVelocities(s.cloths, s.spheres,
                             static_cast<float>(s.def.solver.substeps) / static_cast<float>(settings.substeps));
  }
  s.def.solver = settings;
  s.wakeAll();
}

void World::setConstraintParams(ClothId cloth, ConstraintKind kind, const ConstraintParams& params) {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  DRAPE_ASSERT(static_cast<int>(kind) < kConstraintKindCount, "no such constraint kind");
  const char* error = checkConstraintParams(params);
  DRAPE_ASSERT(*error == '\0', error);
  DRAPE_ASSERT(!params.tears() || state().cloths[cloth.index].tearing.isOn(),
               "a cloth made with no tear threshold cannot tear: set one in its definition");
  ConstraintParams& target = state().cloths[cloth.index].params[static_cast<int>(kind)];
  const bool enabled = target.enabled;
  target = params;
  target.enabled = enabled;
  allocateMultipliersIfCompliant(state().cloths[cloth.index]);
  wakeCloth(state().cloths[cloth.index], state().sleep);
}

void World::setGravity(Vec3 gravity) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  checkChangedDef(state().def, [&](WorldDef& def) { def.gravity = gravity; });
  state().def.gravity = gravity;
  state().wakeAll();
}

void World::setWind(Vec3 wind) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  checkChangedDef(state().def, [&](WorldDef& def) { def.wind = wind; });
  state().def.wind = wind;
  state().wakeAll();
}

void World::setAir(const std::optional<AirDef>& air) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  checkChangedDef(state().def, [&](WorldDef& def) { def.air = air; });
  if (air) {
    for (Cloth& cloth : state().cloths) makeAirflow(cloth);
  }
  state().def.air = air;
  for (Cloth& cloth : state().cloths) state().primeAirflow(cloth);
  state().wakeAll();
}

void World::setDamping(float damping) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  checkChangedDef(state().def, [&](WorldDef& def) { def.damping = damping; });
  state().def.damping = damping;
  state().wakeAll();
}

void World::setThreads(int threads) {
  DRAPE_ASSERT(threads >= 0 && threads <= kMaxThreads, "threads must be from 0 (all) to kMaxThreads");
  state().def.threads = threads;
  state().pool.resize(threads == 0 ? std::min(hardwareThreads(), kMaxThreads) : threads);
  if (state().selfCollision.any()) sizeSelfSearchShares(state().selfCollision, state().pool.size());
}

int World::threadCount() const { return state().pool.size(); }

void World::setParticle(ClothId cloth, int index, Vec3 position, bool pinned) {
  forgetSelfSearch(state().selfCollision);  // it predicted the motion without this
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  ParticleArrays& p = state().cloths[cloth.index].particles;
  DRAPE_ASSERT(index >= 0 && static_cast<std::size_t>(index) < p.size(), "particle index out of range");
  DRAPE_ASSERT(isFinite(position), "position must be finite");
  const auto k = static_cast<std::size_t>(index);
  p.x[k] = p.previousX[k] = position.x;
  p.y[k] = p.previousY[k] = position.y;
  p.z[k] = p.previousZ[k] = position.z;
  p.carryX[k] = p.carryY[k] = p.carryZ[k] = 0.0f;
  const float inverseMass = pinned ? 0.0f : p.baseInverseMass[k];
  Cloth& target = state().cloths[cloth.index];
  wakeCloth(target, state().sleep);
  if (p.inverseMass[k] == 0.0f && inverseMass != 0.0f) --target.pinnedCount;
  if (p.inverseMass[k] != 0.0f && inverseMass == 0.0f) ++target.pinnedCount;
  p.inverseMass[k] = inverseMass;
  // A tether anchor (a pinned particle) that moved takes its tethers with it.
  if (p.baseInverseMass[k] == 0.0f) updateTetherAnchors(target);
}

const WorldDef& World::def() const { return state().def; }
double World::time() const { return static_cast<double>(state().steps) * state().def.timestep; }
float World::substepSeconds() const { return state().substepSeconds(); }
std::int64_t World::stepCount() const { return state().steps; }
int World::clothCount() const { return static_cast<int>(state().cloths.size()); }

ClothId World::clothId(int i) const {
  DRAPE_ASSERT(i >= 0 && i < clothCount(), "cloth index out of range");
  return {static_cast<std::uint32_t>(i), 0};
}

ClothView World::cloth(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  const Cloth& c = state().cloths[cloth.index];
  const ParticleArrays& p = c.particles;
  // A torn grid is rebuilt in mesh form; its first particles are still its grid's.
  const bool grid = c.topology->isGrid();
  return {grid ? c.topology->resolutionU : c.tearing.resolutionU,
          grid ? c.topology->resolutionV : c.tearing.resolutionV,
          p.x.span(),
          p.y.span(),
          p.z.span(),
          p.previousX.span(),
          p.previousY.span(),
          p.previousZ.span(),
          p.inverseMass.span(),
          c.topology->triangles.span(),
          c.topology->vertexParticle,
          c.tearing.original,
          c.tearing.originalTriangle};
}

ClothCounts World::clothCounts(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  const Cloth& c = state().cloths[cloth.index];
  ClothCounts counts;
  counts.particles = static_cast<int>(c.particles.size());
  for (int kind = 0; kind < kConstraintKindCount; ++kind) {
    counts.constraints[kind] = static_cast<int>(c.topology->ranges[kind].size());
    if (kind == static_cast<int>(ConstraintKind::Bend))
      counts.constraints[kind] += static_cast<int>(c.topology->hingeCount());
  }
  counts.bytes = clothMemoryBytes(c);
  counts.tornLinks = static_cast<int>(c.tearing.tornLinks);
  return counts;
}

bool World::isActive(SphereId sphere) const { return state().spheres.isLive(sphere); }

SphereState World::sphere(SphereId sphere) const {
  DRAPE_ASSERT(state().spheres.isLive(sphere), "sphere() needs a live sphere");
  const SpherePool& pool = state().spheres;
  const std::uint32_t k = sphere.index;
  const float inverseMass = pool.asleep[k] != 0 ? pool.sleepingInverseMass[k] : pool.inverseMass[k];
  return {pool.position(k),         state().velocityOf(k), pool.radius[k], 1.0f / inverseMass, true,
          CannonId{pool.cannon[k]}, pool.shot[k]};
}

bool World::isSleeping(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  return state().cloths[cloth.index].asleep;
}

bool World::isSleeping(SphereId sphere) const {
  DRAPE_ASSERT(state().spheres.isLive(sphere), "isSleeping needs a live sphere");
  return state().spheres.asleep[sphere.index] != 0;
}

void World::setTearing(ClothId cloth, bool on) {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  state().cloths[cloth.index].tearing.suspended = !on;
}

bool World::tearing(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  const ClothTearing& tearing = state().cloths[cloth.index].tearing;
  return tearing.isOn() && !tearing.suspended;
}

bool World::canTear(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  return state().cloths[cloth.index].tearing.isOn();
}

void World::setSelfCollision(ClothId cloth, bool on) {
  State& s = state();
  DRAPE_ASSERT(cloth.index < s.cloths.size(), "no such cloth");
  if (s.cloths[cloth.index].selfCollision == on) return;
  s.cloths[cloth.index].selfCollision = on;
  reserveSelfCollision(s.selfCollision, s.cloths, s.pool.size());
  s.primeAirflow(s.cloths[cloth.index]);
}

bool World::selfCollision(ClothId cloth) const {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  return state().cloths[cloth.index].selfCollision;
}

void World::wake(ClothId cloth) {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  wakeCloth(state().cloths[cloth.index], state().sleep);
}

void World::wake(SphereId sphere) {
  DRAPE_ASSERT(state().spheres.isLive(sphere), "wake needs a live sphere");
  wakeSphere(state().spheres, sphere.index, state().sleep);
}

int World::liveSphereCount() const { return state().spheres.liveCount; }

int World::liveSpheres(std::span<SphereId> out) const {
  const SpherePool& pool = state().spheres;
  std::size_t written = 0;
  for (std::uint32_t k = 0; k < pool.slotsInUse && written < out.size(); ++k) {
    if (pool.live[k] != 0) out[written++] = {k, pool.generation[k]};
  }
  return static_cast<int>(written);
}

int World::cannonCount() const { return static_cast<int>(state().cannons.size()); }

const CannonDef& World::cannon(CannonId cannon) const {
  DRAPE_ASSERT(cannon.index < state().cannons.size(), "no such cannon");
  return state().cannons[cannon.index].def;
}

std::span<const SphereEvent> World::events() const { return state().events; }

}  // namespace drape
