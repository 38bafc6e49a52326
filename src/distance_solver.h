#pragma once
// The distance constraints and tethers of a cloth, projected one after another (non-linear
// Gauss-Seidel, Jakobsen 2001) in the topology's fixed order: structural, shear, bend, tethers. Each
// family is projected by one of three laws (LinkLaw in distance_simd.h, which has the formulas):
//  - rigid: remove stiffness * (l - r) along the link, shared by inverse mass;
//  - square-root approximation: Jakobsen's l ~ (l^2 + r^2) / 2r, no square root;
//  - compliant (XPBD, Macklin et al. 2016): compliance / dt^2 softens the link so stiffness does
//    not depend on iteration count or time step (any family with compliance > 0).

#include "cloth.h"
#include "thread_pool.h"

namespace drape {

// One Gauss-Seidel sweep over the distance constraints of a cloth, batch after batch in the
// topology's order (structural, shear, bend), then its tethers (each tethered particle pulled back
// within its tether's length of its pinned anchor). Returns the largest relative violation
// |l - r| / l met before projecting (the residual of the previous sweep). dt is the substep, for
// XPBD. A large cloth is swept as a wavefront over its tiles (wavefront.h), split between the pool's
// threads; the result is the same bytes as batch after batch on one thread.
float solveClothConstraints(Cloth& cloth, float dt, bool sqrtApproximation, ThreadPool& pool);

// Zeroes the XPBD multipliers at the start of a substep.
void resetMultipliers(Cloth& cloth);

}  // namespace drape
