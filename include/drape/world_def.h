#pragma once
/// \file world_def.h
/// Settings of a World: time step, solver, forces, ground, bounds and capacities.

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

/// Everything a World needs before objects are added.
struct WorldDef {
  float timestep = 1.0f / 60.0f;     ///< seconds per step (kMinTimestep to kMaxTimestep, limits.h)
  SolverSettings solver;             ///< relaxation settings
  Vec3 gravity{0.0f, -9.81f, 0.0f};  ///< acceleration of every particle and sphere, m/s^2 (<= kMaxAcceleration)
  /// Wind pressure on cloth, newtons per square metre of cloth, spread over its particles (a constant
  /// force vector; spheres feel no wind).
  Vec3 wind;
  /// Velocity damping rate, 1/s: each substep keeps a fraction max(0, 1 - damping*dt) of the velocity.
  float damping = 0.0f;
  std::optional<GroundDef> ground;  ///< absent: no ground
  /// Spheres whose centre leaves this box are culled.
  Aabb bounds{{-100.0f, -100.0f, -100.0f}, {100.0f, 100.0f, 100.0f}};
  int maxSpheres = 1024;         ///< cap on live spheres (<= kMaxSpheresLimit); a shot beyond it is refused
  int maxContacts = 1 << 16;     ///< cap on sphere contacts gathered per substep (<= kMaxContactsLimit)
  float restSpeed = 0.05f;       ///< a sphere on the ground slower than this (m/s) is resting
  float cullRestSeconds = 2.0f;  ///< a sphere resting this long on the ground is culled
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
