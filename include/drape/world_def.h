#pragma once
/// \file world_def.h
/// Settings of a World: time step, solver, forces, ground, bounds and capacities.

#include <cstdint>
#include <optional>

#include "drape/limits.h"
#include "drape/math.h"

namespace drape {

/// Settings of the relaxation (non-linear Gauss-Seidel over all constraints and contacts).
struct SolverSettings {
  /// Each step is split into this many equal substeps (>= 1); the engine cuts the step of a fast
  /// hit into more by itself (StepResult::substeps).
  int substeps = 1;
  int iterations = 10;  ///< most relaxation sweeps per substep (>= 1)
  /// Stop sweeping once every distance constraint is within this relative stretch |l - r| / l
  /// (0 = always run all iterations).
  float tolerance = 1e-3f;
  /// Use Jakobsen's square-root approximation (one Newton step of sqrt around the rest length)
  /// instead of an exact length in rigid distance constraints.
  bool sqrtApproximation = false;
};

/// An infinite horizontal ground plane y = height.
struct GroundDef {
  float height = 0.0f;       ///< metres
  float friction = 0.5f;     ///< Coulomb coefficient (>= 0) for spheres and cloth particles touching it
  float restitution = 0.0f;  ///< coefficient of restitution (0 to 1) of spheres bouncing on it
};

/// Gusts: a deterministic deviation of the wind from its mean, smooth in space and time. Each
/// component of the deviation is value noise over (position / lengthScale, time / period): values
/// drawn from the seed at the points of a lattice of that spacing, uniform in [-1, 1], blended with
/// smoothstep weights, so two places lengthScale apart, or two moments period apart, blow
/// independently. The same seed gives the same gusts on every machine.
struct GustDef {
  /// Largest deviation of each component of the wind from the mean wind, as a fraction of the mean
  /// speed (0 to kMaxGustAmplitude; 0: a steady wind). A still mean wind has no gusts.
  float amplitude = 0.0f;
  float lengthScale = 4.0f;  ///< metres between independent gusts (kMinGustScale to kMaxGustScale)
  float period = 2.0f;       ///< seconds between independent gusts (kMinGustScale to kMaxGustScale)
  std::uint32_t seed = 0;    ///< which gusts
};

/// Air that moves cloth by aerodynamic drag and lift on every triangle, from the velocity of the
/// wind relative to the triangle (docs/physics.md, "Aerodynamics"): the drag
/// 1/2 rho |v|^2 A Cd cos(theta) along v and the lift 1/2 rho |v|^2 A Cl cos(theta) sin(theta) across
/// it, theta the angle between the triangle's normal and v. A cloth moving through still air is
/// slowed by it, and a cloth moving with the wind feels none.
struct AirDef {
  Vec3 wind;                     ///< mean wind velocity, m/s (length at most kMaxSpeed)
  float density = 1.2f;          ///< kg/m^3: air at sea level and 20 C (0 to kMaxAirDensity)
  float dragCoefficient = 1.2f;  ///< Cd: 1.2 is a flat plate across the flow (0 to kMaxAeroCoefficient)
  float liftCoefficient = 1.0f;  ///< Cl (0 to kMaxAeroCoefficient)
  GustDef gust;                  ///< gusts around the mean wind
};

/// The wind's velocity at a point and time, m/s: air.wind plus its gusts there and then.
Vec3 windVelocityAt(const AirDef& air, Vec3 position, double seconds);

/// Sleeping (docs/physics.md, "Sleeping"): bodies that have come to rest stop being simulated, at
/// almost no cost, until something reaches them or moves them. A cloth is still while every particle
/// moves slower than `speed`, a sphere while it is slower than WorldDef::restSpeed; a group of bodies
/// that touch one another (boxes overlapping, as the broad phase finds them) falls asleep together
/// once every body in it has been still for `seconds`, with zero velocity. A sleeping body wakes, with
/// what it touches, when an awake sphere or cloth comes near it, a collider near it or an attachment
/// of it moves, or the world's forces or its own settings change (World::wake, World::isSleeping).
/// Gusting air keeps every cloth awake.
struct SleepDef {
  bool enabled = false;  ///< off: every body is simulated every step (the step spends nothing on sleeping)
  float speed = 0.05f;   ///< m/s (> 0, at most kMaxSpeed): a cloth whose particles are all slower is still
  float seconds = 0.5f;  ///< how long a group of bodies must be still to fall asleep (0 to kMaxSleepSeconds)
};

/// Everything a World needs before objects are added.
struct WorldDef {
  float timestep = 1.0f / 60.0f;     ///< seconds per step (kMinTimestep to kMaxTimestep, limits.h)
  SolverSettings solver;             ///< relaxation settings
  Vec3 gravity{0.0f, -9.81f, 0.0f};  ///< acceleration of every particle and sphere, m/s^2 (<= kMaxAcceleration)
  /// Wind pressure on cloth, newtons per square metre of cloth, spread over its particles: a constant
  /// force vector, whatever the cloth's shape, orientation or motion (spheres feel no wind). For
  /// wind that depends on how the cloth meets it, see air; the two add up.
  Vec3 wind;
  /// Aerodynamic drag and lift on cloth triangles from a wind velocity (with gusts); absent: none,
  /// and the step spends nothing on it. Spheres feel no air.
  std::optional<AirDef> air;
  /// Velocity damping rate, 1/s: each substep keeps a fraction max(0, 1 - damping*dt) of the velocity.
  float damping = 0.0f;
  std::optional<GroundDef> ground;  ///< absent: no ground
  /// Spheres whose centre leaves this box are culled.
  Aabb bounds{{-100.0f, -100.0f, -100.0f}, {100.0f, 100.0f, 100.0f}};
  int maxSpheres = 1024;         ///< cap on live spheres (<= kMaxSpheresLimit); a shot beyond it is refused
  int maxContacts = 1 << 16;     ///< cap on sphere contacts gathered per substep (<= kMaxContactsLimit)
  float restSpeed = 0.05f;       ///< a sphere on the ground slower than this (m/s) is resting
  float cullRestSeconds = 2.0f;  ///< a sphere resting this long on the ground is culled (asleep or not)
  SleepDef sleep;                ///< bodies at rest stop being simulated (off by default)
  /// Threads that step the world: 1 is the calling thread only, 0 all hardware threads, at most
  /// kMaxThreads. Cloth integration, constraint batches and tethers are split between them; the
  /// result is the same, to the bit, for every count.
  int threads = 1;
};

/// Largest accepted WorldDef::threads.
inline constexpr int kMaxThreads = 64;

/// Empty string when def is usable, otherwise what is wrong with it.
const char* checkWorldDef(const WorldDef& def);

}  // namespace drape
