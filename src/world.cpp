#include "drape/world.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include "aerodynamics.h"
#include "cloth.h"
#include "contacts.h"
#include "denormals.h"
#include "distance_solver.h"
#include "drape/assert.h"
#include "integrate.h"
#include "sphere_pool.h"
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

struct World::State {
  WorldDef def;
  std::vector<Cloth> cloths;
  SpherePool spheres;
  std::vector<CannonState> cannons;
  BroadPhase broadPhase;
  ContactSet contacts;
  std::vector<SphereEvent> events;          // reserved: a step never grows it past 2 x maxSpheres
  std::size_t eventsBeforeLastStepEnd = 0;  // events already reported by the previous step
  std::int64_t steps = 0;
  ThreadPool pool;  // the calling thread plus def.threads - 1 workers

  float substepSeconds() const { return def.timestep / static_cast<float>(def.solver.substeps); }
  Vec3 velocityOf(std::uint32_t k) const {
    const Vec3 carry{spheres.carryX[k], spheres.carryY[k], spheres.carryZ[k]};
    return (spheres.position(k) - spheres.previousPosition(k) + carry) / substepSeconds();
  }
  ClothId addCloth(Cloth&& cloth);
  SphereId spawnSphere(Vec3 position, Vec3 velocity, float radius, float mass, CannonId cannon, int shot);
  SphereId fireCannon(CannonId id);
  void cull(std::uint32_t k, CullReason reason);

  // The stages of one step, in order.
  std::uint32_t fireScheduledCannons();
  SubstepPlan planSubsteps() const;
  void integrate(float dt, double seconds);
  void relax(float dt, int iterations, StepResult& result);
  float relaxationSweep(float dt, float& maxViolation, bool closing);
  bool isStateFinite() const;
  void cullSpheres();
};

namespace {

// A fast hit stretches the links around it in proportion to how far the sphere travels in one
// substep, measured in link lengths (the sweeps of a substep reach a few links around the contact,
// whatever their number: 2 or 10 sweeps of a 256 curtain hit at 50 m/s stretch alike). A step in
// which a sphere would travel further than this many of its cloth's links per substep is cut into
// more substeps (Small Steps, Macklin et al. 2019).
constexpr float kImpactTravelInLinks = 3.0f;
// Most substeps an impact may cut a step into: bounds the cost of a step to about this many
// substeps of the settings' sweeps (the sweeps are shared between the substeps, at least 2 each).
constexpr int kMostImpactSubsteps = 64;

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
SubstepPlan World::State::planSubsteps() const {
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
  if (substeps == base) return {base, def.solver.iterations};
  const int sweeps = base * def.solver.iterations;
  const int least = std::min(def.solver.iterations, 2);
  return {substeps, std::max(least, (sweeps + substeps - 1) / substeps)};
}

ClothId World::State::addCloth(Cloth&& cloth) {
  if (def.air) makeAirflow(cloth);  // a world without air spends no memory on it
  cloths.push_back(std::move(cloth));
  return {static_cast<std::uint32_t>(cloths.size() - 1), 0};
}

SphereId World::State::spawnSphere(Vec3 position, Vec3 velocity, float radius, float mass, CannonId cannon, int shot) {
  const Vec3 displacement = displacementFor(velocity, def.gravity, substepSeconds());
  const SphereId id = spheres.spawn(position, displacement, radius, mass, cannon, shot);
  if (id.isValid()) {
    events.push_back({SphereEvent::Kind::Spawned, id, cannon, shot, CullReason::Resting, position, velocity});
  }
  return id;
}

SphereId World::State::fireCannon(CannonId id) {
  CannonState& cannon = cannons[id.index];
  const LaunchParams& launch = cannon.def.launch;
  const Vec3 velocity = normalize(cannon.def.direction) * launch.speed;
  const SphereId sphere = spawnSphere(cannon.def.position, velocity, launch.radius, launch.mass, id, cannon.shotsFired);
  if (sphere.isValid()) ++cannon.shotsFired;
  return sphere;
}

void World::State::cull(std::uint32_t k, CullReason reason) {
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

// seconds: the time at the start of the substep (the gusts').
void World::State::integrate(float dt, double seconds) {
  const float keep = std::max(0.0f, 1.0f - def.damping * dt);
  for (Cloth& cloth : cloths) {
    ParticleAccelerations aerodynamic;  // none without air: the step then spends nothing on it
    if (def.air) {
      applyAerodynamics(cloth, *def.air, seconds, dt, pool);
      aerodynamic = {cloth.airflow.accelerationX.data(), cloth.airflow.accelerationY.data(),
                     cloth.airflow.accelerationZ.data()};
    }
    integrateCloth(cloth, def.gravity + def.wind * cloth.windPerPressure, aerodynamic, dt, keep, pool);
    updateClothBounds(cloth, &pool);
    if (cloth.isCompliant()) resetMultipliers(cloth);
  }
  integrateSpheres(spheres, def.gravity, dt, keep);
}

// One Gauss-Seidel sweep over every constraint. Returns the deepest relative contact penetration;
// maxViolation receives the largest relative stretch of a distance constraint.
float World::State::relaxationSweep(float dt, float& maxViolation, bool closing) {
  maxViolation = 0.0f;
  for (Cloth& cloth : cloths) {
    maxViolation = std::max(maxViolation, solveClothConstraints(cloth, dt, def.solver.sqrtApproximation, pool));
  }
  carryFreeCloth(cloths, spheres, contacts);
  const GroundDef* ground = def.ground ? &*def.ground : nullptr;
  if (ground != nullptr) {
    for (Cloth& cloth : cloths) {
      if (isNearGround(cloth, *ground, broadPhase.maxSphereTravel)) solveGroundForCloth(cloth, *ground);
    }
    solveGroundForSpheres(spheres, broadPhase.live(), *ground);
  }
  const float pairDepth = solveSpherePairs(spheres, contacts);
  const float clothDepth = solveSphereCloth(cloths, spheres, contacts, ground, closing);
  // The closing sweep pushes a sphere out of cloth that pins hold by the whole depth at once, which
  // could press it into the ground under a hanging cloth (0.18 mm, tests/extreme_parameters_test.cpp):
  // the ground does not give way either, so it has the last word.
  if (closing && ground != nullptr) solveGroundForSpheres(spheres, broadPhase.live(), *ground);
  return std::max(pairDepth, clothDepth);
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
    const ParticleArrays& p = cloth.particles;
    if (anyNonFinite(p.x.data(), p.size()) || anyNonFinite(p.y.data(), p.size()) || anyNonFinite(p.z.data(), p.size()))
      return false;
  }
  for (std::uint32_t k : broadPhase.live()) {
    if (!isFinite(spheres.position(k))) return false;
  }
  return true;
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
  setThreads(def.threads);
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
  return state().spawnSphere(def.position, def.velocity, def.radius, def.mass, CannonId{}, -1);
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
  const SubstepPlan plan = s.planSubsteps();
  const float ratio = static_cast<float>(s.def.solver.substeps) / static_cast<float>(plan.substeps);
  if (plan.substeps != s.def.solver.substeps) rescaleSubstepVelocities(s.cloths, s.spheres, ratio);
  const float dt = s.def.timestep / static_cast<float>(plan.substeps);
  for (int substep = 0; substep < plan.substeps; ++substep) {
    s.integrate(dt, static_cast<double>(s.steps) * s.def.timestep + static_cast<double>(substep) * dt);
    gatherContacts(s.cloths, s.spheres, s.broadPhase, s.contacts);
    s.relax(dt, plan.iterations, result);
    if (s.contacts.overflowed) result.flags |= kStepContactCapacity;
  }
  // Between steps, x - x_prev is always over the settings' substep (World::substepSeconds()).
  if (plan.substeps != s.def.solver.substeps) rescaleSubstepVelocities(s.cloths, s.spheres, 1.0f / ratio);
  result.substeps = plan.substeps;
  result.contacts = static_cast<int>(s.contacts.pairCount + s.contacts.clothContactCount);
  if (!s.isStateFinite()) result.flags |= kStepNonFinite;
  s.cullSpheres();
  ++s.steps;
  s.eventsBeforeLastStepEnd = s.events.size();
  result.liveSpheres = s.spheres.liveCount;
  return result;
}

void World::setSolverSettings(const SolverSettings& settings) {
  State& s = state();
  checkChangedDef(s.def, [&](WorldDef& def) { def.solver = settings; });
  // Velocities are (x - x_prev) / dt: a new substep length must rescale x - x_prev to keep them.
  if (settings.substeps != s.def.solver.substeps) {
    rescaleSubstepVelocities(s.cloths, s.spheres,
                             static_cast<float>(s.def.solver.substeps) / static_cast<float>(settings.substeps));
  }
  s.def.solver = settings;
}

void World::setConstraintParams(ClothId cloth, ConstraintKind kind, const ConstraintParams& params) {
  DRAPE_ASSERT(cloth.index < state().cloths.size(), "no such cloth");
  DRAPE_ASSERT(static_cast<int>(kind) < kConstraintKindCount, "no such constraint kind");
  const char* error = checkConstraintParams(params);
  DRAPE_ASSERT(*error == '\0', error);
  ConstraintParams& target = state().cloths[cloth.index].params[static_cast<int>(kind)];
  const bool enabled = target.enabled;
  target = params;
  target.enabled = enabled;
  allocateMultipliersIfCompliant(state().cloths[cloth.index]);
}

void World::setGravity(Vec3 gravity) {
  checkChangedDef(state().def, [&](WorldDef& def) { def.gravity = gravity; });
  state().def.gravity = gravity;
}

void World::setWind(Vec3 wind) {
  checkChangedDef(state().def, [&](WorldDef& def) { def.wind = wind; });
  state().def.wind = wind;
}

void World::setAir(const std::optional<AirDef>& air) {
  checkChangedDef(state().def, [&](WorldDef& def) { def.air = air; });
  if (air) {
    for (Cloth& cloth : state().cloths) makeAirflow(cloth);
  }
  state().def.air = air;
}

void World::setDamping(float damping) {
  checkChangedDef(state().def, [&](WorldDef& def) { def.damping = damping; });
  state().def.damping = damping;
}

void World::setThreads(int threads) {
  DRAPE_ASSERT(threads >= 0 && threads <= kMaxThreads, "threads must be from 0 (all) to kMaxThreads");
  state().def.threads = threads;
  state().pool.resize(threads == 0 ? std::min(hardwareThreads(), kMaxThreads) : threads);
}

int World::threadCount() const { return state().pool.size(); }

void World::setParticle(ClothId cloth, int index, Vec3 position, bool pinned) {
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
  return {c.topology->resolutionU,
          c.topology->resolutionV,
          p.x.span(),
          p.y.span(),
          p.z.span(),
          p.previousX.span(),
          p.previousY.span(),
          p.previousZ.span(),
          p.inverseMass.span(),
          c.topology->triangles.span(),
          c.topology->vertexParticle};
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
  return counts;
}

bool World::isActive(SphereId sphere) const { return state().spheres.isLive(sphere); }

SphereState World::sphere(SphereId sphere) const {
  DRAPE_ASSERT(state().spheres.isLive(sphere), "sphere() needs a live sphere");
  const SpherePool& pool = state().spheres;
  const std::uint32_t k = sphere.index;
  return {pool.position(k),         state().velocityOf(k), pool.radius[k], 1.0f / pool.inverseMass[k], true,
          CannonId{pool.cannon[k]}, pool.shot[k]};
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
