#pragma once
// Stage 1 of a substep: Verlet integration of field forces, compensated for the rounding of
// positions.
//   d  = (x - x_prev + carry) * keep + a * dt^2     the displacement over this substep
//   x' = x + d (rounded),  x_prev' = x,  carry' = d - (x' - x)
// keep = max(0, 1 - damping * dt). Pinned particles (inverse mass 0) keep their position and so
// have zero velocity.
//
// Why the carry: Verlet keeps velocity as the difference of two positions, and a float position
// holds a displacement only to its rounding step (1.2e-7 m at 1 m). A substep of 1e-5 s under
// gravity moves a body 5e-10 m further each substep, far below that step, so plain Verlet rounded
// the acceleration away: with 1000 substeps a dropped ball fell at its initial speed for ever. The
// carry keeps what the positions cannot hold (it is that rounding, so it is always below the
// position's rounding step), and the velocity is (x - x_prev + carry) / dt to float precision at
// any substep.

#include "cloth.h"
#include "sphere_pool.h"
#include "thread_pool.h"

namespace drape {

// Accelerations of each particle, m/s^2, one array per component (x == nullptr: none).
struct ParticleAccelerations {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
};

// Particles are split between the pool's threads (each particle's step is independent). Every
// particle takes `acceleration` plus its own from perParticle (aerodynamics); pinned ones neither.
void integrateCloth(Cloth& cloth, Vec3 acceleration, ParticleAccelerations perParticle, float dt, float keep,
                    ThreadPool& pool);
void integrateSpheres(SpherePool& spheres, Vec3 acceleration, float dt, float keep);
// Sphere slot k alone, to the same bytes as integrateSpheres (a sphere woken after the substep's
// integration, sleeping.h).
void integrateSphere(SpherePool& spheres, std::uint32_t k, Vec3 acceleration, float dt, float keep);

// The displacement over the last substep that makes a body move with `velocity` now and then
// follow the exact parabola under `acceleration` (Verlet is exact for constant acceleration when
// x_prev = x(t - dt)).
Vec3 displacementFor(Vec3 velocity, Vec3 acceleration, float dt);

// Gives one component of a body at x the displacement d over the last substep: the previous
// position rounded, and the carry the rounding left.
inline void setDisplacement(float x, float d, float& previous, float& carry) {
  previous = x - d;
  carry = d - (x - previous);
}

}  // namespace drape
