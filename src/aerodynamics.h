#pragma once
// Aerodynamics of cloth, a stage of every substep before integration: the drag and lift of the air on
// every triangle, from the velocity of the wind (with its gusts) relative to the triangle, shared
// equally by the triangle's three corners and turned into an acceleration of each particle, which
// integrateCloth adds to gravity.
//
// The model is the one of NvCloth (SwSolverKernel's wind: drag and lift per triangle from the
// velocity of its centre relative to the wind) and of Bullet's btSoftBody (eAeroModel::
// F_TwoSidedLiftDrag), for a triangle of area A and unit normal n in air of density rho moving at v
// relative to it, theta the angle between n and v:
//   drag  1/2 rho |v|^2 A Cd cos(theta)            along v
//   lift  1/2 rho |v|^2 A Cl cos(theta) sin(theta)  across v, in the plane of n and v
// both two-sided (a cloth has no front). Keckeisen, Kimmerle, Thomaszewski and Wacker ("Modelling
// effects of wind fields in cloth animations", WSCG 2004) derive the same decomposition of the air's
// force on a triangle. docs/physics.md, "Aerodynamics".

#include "cloth.h"
#include "drape/world_def.h"
#include "thread_pool.h"

namespace drape {

// Makes the cloth's aerodynamic buffers (ClothAirflow): each particle's triangles, a force per
// triangle and an acceleration per particle. Once per cloth; the step allocates nothing.
void makeAirflow(Cloth& cloth);

// Fills cloth.airflow's accelerations with the air's drag and lift at time `seconds`, from the
// velocities over the last substep of length dt. The triangles and then the particles are split
// between the pool's threads as the cloth's other stages are; each particle sums its triangles in
// ascending order, so the result is the same bytes for every thread count.
void applyAerodynamics(Cloth& cloth, const AirDef& air, double seconds, float dt, ThreadPool& pool);

// The air's force on one triangle, N: edges e1 = b - a and e2 = c - a of the triangle, relative the
// velocity of the wind relative to the triangle (wind - triangle), m/s. Zero for a degenerate
// triangle or no relative wind.
Vec3 triangleAirForce(Vec3 e1, Vec3 e2, Vec3 relative, const AirDef& air);

}  // namespace drape
