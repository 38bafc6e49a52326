#pragma once
// The distance constraints of a cloth, projected one after another (non-linear Gauss-Seidel,
// Jakobsen 2001) in the topology's fixed order: structural, shear, bend. Three kernels:
//  - rigid: remove stiffness * (l - r) along the link, shared by inverse mass;
//  - square-root approximation: Jakobsen's l ~ (l^2 + r^2) / 2r, no square root or exact division
//    by l;
//  - compliant (XPBD, Macklin et al. 2016): compliance / dt^2 softens the link so stiffness does
//    not depend on iteration count or time step.

#include "cloth.h"
#include "thread_pool.h"

namespace drape {

// One sweep over all constraints of a cloth. Returns the largest relative violation |l - r| / l met
// before projecting (the residual of the previous sweep). dt is the substep, for XPBD. Batch by
// batch, a large batch's constraints are split between the pool's threads: they share no particle,
// so the result does not depend on how they are split.
float solveDistanceConstraints(Cloth& cloth, float dt, bool sqrtApproximation, ThreadPool& pool);

// Pulls every tethered particle back within its tether's length of its anchor (which is pinned, so
// only the particle moves). Returns the largest relative overshoot (d - L) / d met. Particles are
// split between the pool's threads.
float solveTethers(Cloth& cloth, ThreadPool& pool);

// Zeroes the XPBD multipliers at the start of a substep.
void resetMultipliers(Cloth& cloth);

}  // namespace drape
