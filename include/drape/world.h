#pragma once
/// \file world.h
/// The World: the scene manager that owns cloths, spheres, cannons and the ground, and advances them
/// with one fixed time step at a time.
///
/// One step, split into SolverSettings::substeps substeps, runs these stages in this order:
///  1. fire the cannons whose scripted time has come, find the self-collision candidates of the
///     step (of its first half or quarter where they would not fit; each later share is searched
///     at its start), and plan the substeps: a step in which a sphere would travel more than 3 of a
///     cloth's links per substep, or a self-collision pair more than 3/4 of its thickness, is cut
///     into more (at most 64), the settings' sweeps shared between them (at least 2 each) --
///     StepResult::substeps;
///  2. per substep: aerodynamics (drag and lift of the air on every cloth triangle, when the world
///     has air), integrate (Verlet, gravity, wind, damping), gather contacts (sphere-sphere and
///     sphere-cloth candidates from a uniform grid), relax (distance constraints and tethers, then
///     ground, sphere-sphere and sphere-cloth contacts, repeated to the tolerance or the iteration cap);
///  3. finish: check for non-finite state, cull resting or escaped spheres, count, and with
///     WorldDef::sleep put to sleep the groups of touching bodies that have been still long enough
///     (a sleeping body is left out of every stage until something reaches or moves it), and tear
///     the links of cloths with a tear threshold that went over it (tearing.h): a cloth that tore is
///     rebuilt with split particles, outside the substeps.
/// The order of work is fixed, so the same world stepped the same way gives identical bytes.
/// step() allocates nothing: every buffer is sized when objects are added (a step in which a cloth
/// tears rebuilds that cloth, and allocates).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "drape/cloth_def.h"
#include "drape/collider_def.h"
#include "drape/ids.h"
#include "drape/math.h"
#include "drape/mesh_cloth_def.h"
#include "drape/projectile.h"
#include "drape/world_def.h"

namespace drape {

/// Bits of StepResult::flags.
enum StepFlags : std::uint32_t {
  kStepNonFinite = 1u << 0,       ///< a position became NaN or infinite; the state is unusable
  kStepSphereCapacity = 1u << 1,  ///< a scripted shot was refused: maxSpheres live already
  /// More contacts than maxContacts, or self-collision candidates that did not fit even a quarter
  /// of the step; the extra ones were dropped.
  kStepContactCapacity = 1u << 2,
};

/// What one step did.
struct StepResult {
  int iterations = 0;  ///< relaxation sweeps used, the most over this step's substeps
  /// Substeps this step was cut into: SolverSettings::substeps, or more in a step where a sphere
  /// hits cloth so fast that it would travel more than a few of its links in one substep, or where
  /// self-colliding cloth moves fast past itself (docs/physics.md, "Self-collision").
  int substeps = 0;
  /// Self-collision searches of this step: 1 for the whole step (or, where the cloths lie nearly
  /// still and move as predicted, for the next 2 or 4 steps too), or 2 or 4, each over its share of
  /// the substeps, in a step whose candidate pairs travelled far relative to each other in the last
  /// step or do not fit their room; 0 without self-collision, or where an earlier search that looked
  /// ahead still serves (searched again only round the particles that strayed from its prediction).
  int selfSearches = 0;
  float maxViolation = 0.0f;  ///< largest relative stretch |l - r| / l met in the last sweep
  int contacts = 0;           ///< sphere-sphere plus sphere-cloth candidate contacts, last substep
  int liveSpheres = 0;        ///< active spheres after the step
  /// Links that broke in this step, all cloths together (ConstraintParams::tearStrain, tearForce);
  /// a cloth that tore has a new topology (ClothView) from the end of this step.
  int tornLinks = 0;
  std::uint32_t flags = 0;  ///< StepFlags
};

/// Why a sphere left the simulation.
enum class CullReason : std::uint8_t {
  Resting,      ///< lay on the ground, slower than restSpeed, for cullRestSeconds
  OutOfBounds,  ///< its centre left WorldDef::bounds
  Removed,      ///< World::removeSphere
};

/// A sphere appeared or left during the last step (or by a call since).
struct SphereEvent {
  /// What happened to the sphere.
  enum class Kind : std::uint8_t { Spawned, Culled };
  Kind kind = Kind::Spawned;                ///< what happened
  SphereId sphere;                          ///< which sphere (stale after a Culled event)
  CannonId cannon;                          ///< the cannon that fired it, if any
  int shot = -1;                            ///< shot number of that cannon, from 0; -1 for placed spheres
  CullReason reason = CullReason::Resting;  ///< for Culled events
  Vec3 position;                            ///< position at the moment of the event
  Vec3 velocity;                            ///< velocity at the moment of the event
};

/// State of one sphere.
struct SphereState {
  Vec3 position;        ///< centre, metres
  Vec3 velocity;        ///< (x - x_prev) / dt over the last substep, m/s
  float radius = 0.0f;  ///< metres
  float mass = 0.0f;    ///< kilograms
  bool active = false;  ///< false once culled
  CannonId cannon;      ///< the cannon that fired it, if any
  int shot = -1;        ///< shot number of that cannon; -1 for placed spheres
};

/// Where a collider is and how it moves.
struct ColliderState {
  Transform transform;   ///< its placement now
  Vec3 linearVelocity;   ///< m/s, of its origin
  Vec3 angularVelocity;  ///< rad/s, about its origin
};

/// Read-only view of a cloth's particles, valid until the world changes shape (an object is added,
/// or a step tears the cloth: StepResult::tornLinks > 0).
struct ClothView {
  int resolutionU = 0;             ///< particles along axis_u (0 for a mesh cloth)
  int resolutionV = 0;             ///< particles along axis_v (0 for a mesh cloth)
  std::span<const float> x, y, z;  ///< positions: of a grid at index j*resolutionU + i; of a mesh see vertexParticle
  /// Positions one substep ago: velocity = (x - previousX) / World::substepSeconds(), to within a
  /// position's rounding step per substep (the integrator keeps the rest of the displacement itself).
  std::span<const float> previousX, previousY, previousZ;
  std::span<const float> inverseMass;        ///< 0 for pinned particles
  std::span<const std::uint32_t> triangles;  ///< three particle indices per triangle
  /// The particle each vertex of the definition became: a mesh's particles are welded and put in an
  /// order of the library's (close vertices share one, and vertices in no triangle have
  /// kNoParticle); a grid's vertex j*resolutionU + i is its particle of that index.
  std::span<const std::uint32_t> vertexParticle;
  /// Empty until the cloth tears. Then one entry per particle: the particle of the cloth as built
  /// that it was split from (its own index for those). Tearing drops the triangles of the links that
  /// broke (a hole), appends the copies of the particles it splits after the particles as built,
  /// which keep their indices (a grid's first resolutionU*resolutionV are still its grid), and
  /// re-points the triangles at them: so triangles and particles change in number.
  std::span<const std::uint32_t> originalParticle;
  /// Empty until the cloth tears. Then one entry per triangle: the triangle of the cloth as built
  /// that it is (its corners in the same order, each that triangle's particle or a copy of it); a
  /// triangle as built that is not listed was dropped.
  std::span<const std::uint32_t> originalTriangle;
};

/// Per-cloth constraint counts.
struct ClothCounts {
  int particles = 0;  ///< number of particles
  int constraints[kConstraintKindCount] =
      {};  ///< constraints per ConstraintKind (a mesh's dihedral hinges are its bend ones)
  /// Memory the cloth holds, bytes: particle state, constraints (indices, rest lengths, shares, XPBD
  /// multipliers, batches and runs), tethers, triangles and broad-phase patches.
  std::size_t bytes = 0;
  int tornLinks = 0;  ///< links broken since the cloth was made (tearing)
};

/// The scene manager: owns all objects and steps them.
class World {
 public:
  /// Makes an empty world; def must pass checkWorldDef.
  explicit World(const WorldDef& def);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Builds a cloth (particles, constraints, triangles); def must pass checkClothDef.
  ClothId addCloth(const ClothDef& def);
  /// Builds a cloth from a triangle mesh; def must pass checkMeshClothDef. Its particles are numbered
  /// by the library: ClothView::vertexParticle maps the definition's vertices to them.
  ClothId addCloth(const MeshClothDef& def);
  /// Places a sphere; def must pass checkSphereDef. Returns an invalid id when maxSpheres are live.
  SphereId addSphere(const SphereDef& def);
  /// Adds a cannon; def must pass checkCannonDef.
  CannonId addCannon(const CannonDef& def);
  /// Adds a collider; def must pass checkColliderDef. (WorldDef::ground is a collider of its own,
  /// not counted here.)
  ColliderId addCollider(const ColliderDef& def);

  /// Sets a collider's velocities so that it reaches `target` at the end of the next step (the way
  /// to move a kinematic collider every step: what touches it feels its velocity). The velocities
  /// are kept after that step until changed.
  void moveCollider(ColliderId collider, const Transform& target);
  /// Sets a collider's velocities (m/s of its origin, rad/s about it), kept from step to step.
  void setColliderVelocity(ColliderId collider, Vec3 linear, Vec3 angular);
  /// Puts a collider somewhere at once, with no velocity felt by what touches it (a teleport).
  void setColliderTransform(ColliderId collider, const Transform& transform);

  /// Fires a cannon now: a projectile at its muzzle with its launch parameters. Returns an invalid id
  /// when maxSpheres are live.
  SphereId fire(CannonId cannon);
  /// Points a cannon (normalised; must be non-zero).
  void aimCannon(CannonId cannon, Vec3 direction);
  /// Changes what a cannon fires.
  void setLaunchParams(CannonId cannon, const LaunchParams& launch);
  /// Removes a sphere now (it is reported as a Culled event with reason Removed).
  void removeSphere(SphereId sphere);

  /// Advances the world by one time step. Forgets the previous step's events first (but not those of
  /// calls made since it).
  StepResult step();

  /// Changes the solver settings between steps (iterations, substeps, tolerance).
  void setSolverSettings(const SolverSettings& settings);
  /// Changes one constraint family's stiffness and compliance (its enabled flag is ignored: a family
  /// that was not built cannot be switched on).
  void setConstraintParams(ClothId cloth, ConstraintKind kind, const ConstraintParams& params);
  /// Changes gravity, m/s^2.
  void setGravity(Vec3 gravity);
  /// Changes the wind pressure, N/m^2 (WorldDef::wind).
  void setWind(Vec3 wind);
  /// Changes the air (WorldDef::air: wind velocity, density, drag and lift, gusts), or removes it
  /// (std::nullopt). The first air a world gets makes each cloth's aerodynamic buffers (here, not
  /// in a step).
  void setAir(const std::optional<AirDef>& air);
  /// Changes the damping rate, 1/s.
  void setDamping(float damping);
  /// Changes how many threads step the world (as WorldDef::threads: 0 = all hardware threads).
  void setThreads(int threads);
  /// Threads that step the world now (WorldDef::threads with 0 resolved to the hardware's count).
  int threadCount() const;

  /// Attaches cloth particles to a collider: from now on they are held (inverse mass 0) where they
  /// are in the collider's frame, and move with it in every substep, with its velocity. Attach a
  /// cloth's pinned particles (ClothDef::pinned, MeshClothDef::pinned) and its tethers follow them:
  /// a cape on a moving capsule, a flag on a swinging pole. Indices as ClothView's.
  AttachmentId attach(ClothId cloth, std::span<const int> particles, ColliderId collider);
  /// Attaches cloth particles to a frame of their own, placed at `frame` now and moved only by
  /// moveAttachment (a curtain rail, a hand dragging a corner).
  AttachmentId attach(ClothId cloth, std::span<const int> particles, const Transform& frame);
  /// Sets an attachment's frame moving so that it reaches `target` at the end of the next step (its
  /// particles move with it through the step's substeps); it keeps that velocity until changed. For
  /// attachments to a frame; one to a collider follows the collider.
  void moveAttachment(AttachmentId attachment, const Transform& target);
  /// Where an attachment's frame is now (for one to a collider, the collider's transform).
  Transform attachmentTransform(AttachmentId attachment) const;
  /// Lets an attachment's particles go, to their original masses, moving as the frame moved them.
  void detach(AttachmentId attachment);

  /// Moves one cloth particle to a position and holds it there for the next step if pinned is true
  /// (for dragging with the mouse); its velocity is set to zero. Passing pinned = false releases it
  /// to its original mass.
  void setParticle(ClothId cloth, int index, Vec3 position, bool pinned);

  /// The settings the world was made with, as changed by the setters.
  const WorldDef& def() const;
  /// Seconds simulated so far (steps * timestep).
  double time() const;
  /// Length of one substep, seconds (timestep / substeps).
  float substepSeconds() const;
  /// Steps taken so far.
  std::int64_t stepCount() const;

  /// Number of cloth slots; cloth i has the id returned by clothId(i).
  int clothCount() const;
  /// Handle of the i-th cloth in the order they were added.
  ClothId clothId(int i) const;
  /// Read-only view of a cloth's particles.
  ClothView cloth(ClothId cloth) const;
  /// Particle and constraint counts of a cloth.
  ClothCounts clothCounts(ClothId cloth) const;

  /// True while a sphere handle names a live sphere.
  bool isActive(SphereId sphere) const;
  /// State of a live sphere (asserts that it is live).
  SphereState sphere(SphereId sphere) const;
  /// Number of live spheres.
  int liveSphereCount() const;
  /// Handles of the live spheres, in slot order, written to out; returns how many were written.
  int liveSpheres(std::span<SphereId> out) const;
  /// Number of colliders added; collider i has id ColliderId{i}.
  int colliderCount() const;
  /// Where a collider is and how it moves.
  ColliderState collider(ColliderId collider) const;
  /// Number of cannons; cannon i has id CannonId{i}.
  int cannonCount() const;
  /// A cannon's current definition (aim and launch parameters as changed since).
  const CannonDef& cannon(CannonId cannon) const;

  /// Lets a cloth that can tear (canTear) tear or holds its links whatever their strain, between
  /// steps (the demo's tearing switch); no effect on a cloth that cannot.
  void setTearing(ClothId cloth, bool on);
  /// Whether a cloth tears now: it can (canTear) and setTearing has not switched it off.
  bool tearing(ClothId cloth) const;
  /// Whether a cloth can tear at all: one of its families has a tear threshold (ConstraintParams).
  bool canTear(ClothId cloth) const;

  /// Turns a cloth's self-collision and cloth-cloth collision on or off (ClothDef::selfCollision),
  /// between steps; the scratch it needs is sized here, not in a step.
  void setSelfCollision(ClothId cloth, bool on);
  /// Whether a cloth collides with itself and the other self-colliding cloths.
  bool selfCollision(ClothId cloth) const;

  /// Whether a cloth is asleep (WorldDef::sleep): at rest, not simulated until something wakes it.
  bool isSleeping(ClothId cloth) const;
  /// Whether a live sphere is asleep (WorldDef::sleep).
  bool isSleeping(SphereId sphere) const;
  /// Wakes a sleeping cloth (with zero velocity; what touches it wakes in the next step). Setters that
  /// change a cloth or the forces on it (setParticle, setConstraintParams, attach, moveAttachment,
  /// detach, setWind, setAir, setGravity, ...) wake it by themselves.
  void wake(ClothId cloth);
  /// Wakes a sleeping sphere.
  void wake(SphereId sphere);

  /// Spawns and culls of the last step, and of calls (addSphere, fire, removeSphere) made before it
  /// and since the step before it, in the order they happened.
  std::span<const SphereEvent> events() const;

 private:
  struct State;
  // The state, through an assertion: a moved-from World has none, and stepping it dereferenced null.
  State& state() const;
  std::unique_ptr<State> state_;
};

}  // namespace drape
