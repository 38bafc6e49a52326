#pragma once
// Stage 1 of a substep: Verlet integration of field forces.
//   x' = x + (x - x_prev) * keep + a * dt^2,   x_prev' = x
// keep = max(0, 1 - damping * dt). Pinned particles (inverse mass 0) keep their position and so
// have zero velocity.

#include "cloth.h"
#include "sphere_pool.h"
#include "thread_pool.h"

namespace drape {

// Particles are split between the pool's threads (each particle's step is independent).
void integrateCloth(Cloth& cloth, Vec3 acceleration, float dt, float keep, ThreadPool& pool);
void integrateSpheres(SpherePool& spheres, Vec3 acceleration, float dt, float keep);

// The previous position that makes a body at `position` move with `velocity` now and then follow
// the exact parabola under `acceleration` (Verlet is exact for constant acceleration when
// x_prev = x(t - dt)).
Vec3 previousPositionFor(Vec3 position, Vec3 velocity, Vec3 acceleration, float dt);

}  // namespace drape
