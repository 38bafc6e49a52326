#pragma once
/// \file limits.h
/// The ranges of the physical values the library accepts. checkWorldDef, checkClothDef, checkSphereDef
/// and checkCannonDef refuse a value outside them, and the scene loader refuses it naming the field
/// and the limit. Beyond them single-precision arithmetic overflows or vanishes: a time step of 1e30
/// made a sphere's swept box infinite, a cloth mass of 1e-40 made its particles' inverse masses
/// infinite, a compliance of 3e38 overflowed the XPBD update. Inside them the engine stays finite.

#include <cstdint>

namespace drape {

inline constexpr float kMinTimestep = 1e-5f;  ///< seconds per step, smallest
inline constexpr float kMaxTimestep = 0.1f;   ///< seconds per step, largest
inline constexpr int kMaxSolverCount = 1000;  ///< most substeps, and most iterations per substep
/// Shortest substep (timestep / substeps), seconds. A float position holds a displacement to 6e-8 of
/// its size, so below this a fast body's path and the pull of gravity on it are lost to rounding
/// (docs/physics.md, "Integration"); an impact may still cut one step finer (World::step).
inline constexpr float kMinSubstep = 1e-6f;
inline constexpr float kMaxAcceleration = 1000.0f;     ///< largest |gravity|, m/s^2
inline constexpr float kMaxWindPressure = 1e4f;        ///< largest |wind|, N/m^2
inline constexpr float kMaxDamping = 1000.0f;          ///< largest damping rate, 1/s
inline constexpr float kMinMass = 1e-6f;               ///< lightest cloth, sphere or shot, kg
inline constexpr float kMaxMass = 1e6f;                ///< heaviest cloth, sphere or shot, kg
inline constexpr float kMaxCompliance = 1e3f;          ///< softest link, m/N
inline constexpr float kMaxTearStrain = 100.0f;        ///< largest ConstraintParams::tearStrain (relative stretch)
inline constexpr float kMaxRadius = 100.0f;            ///< largest sphere or shot, m
inline constexpr float kMaxSpeed = 1e4f;               ///< fastest sphere or shot, m/s
inline constexpr float kMaxClothSize = 1e4f;           ///< longest side of a cloth, m
inline constexpr float kMaxColliderSize = 1e4f;        ///< largest radius, half-extent or coordinate of a collider, m
inline constexpr float kMaxAngularSpeed = 1e3f;        ///< fastest turning collider, rad/s
inline constexpr float kMaxFriction = 100.0f;          ///< largest Coulomb coefficient
inline constexpr int kMaxColliderTriangles = 1 << 22;  ///< most triangles of a mesh collider
inline constexpr int kMaxSpheresLimit = 1 << 20;       ///< largest WorldDef::maxSpheres (buffers are sized up front)
inline constexpr int kMaxContactsLimit = 1 << 24;      ///< largest WorldDef::maxContacts
inline constexpr float kMaxSleepSeconds = 1e4f;        ///< longest SleepDef::seconds (counted in steps)

// Air (AirDef). Its force is limited per substep to what stops a triangle relative to the wind
// (docs/physics.md, "Aerodynamics"), so these bound only the arithmetic before that limit.
inline constexpr float kMaxAirDensity = 1e4f;         ///< densest AirDef::density, kg/m^3 (water is 1000)
inline constexpr float kMaxAeroCoefficient = 100.0f;  ///< largest drag or lift coefficient
inline constexpr float kMaxGustAmplitude = 10.0f;     ///< largest GustDef::amplitude, a fraction of the mean speed
inline constexpr float kMinGustScale = 1e-3f;         ///< shortest GustDef::lengthScale (m) and period (s)
inline constexpr float kMaxGustScale = 1e6f;          ///< longest GustDef::lengthScale (m) and period (s)

}  // namespace drape
