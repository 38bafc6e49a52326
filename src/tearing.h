#pragma once
// Tearing: links that go over their family's threshold (ConstraintParams::tearStrain, tearForce)
// break, once per step after the relaxation, and the cloth is rebuilt around the break.
//
// The kernels never see a broken link: a grid keeps one rest length per batch and its vector
// kernels run over strided stretches, so a per-link mask would slow every cloth. Instead the check
// is one pass over the links of a cloth that can tear (a length per link, no writes), and a break
// is an event that rebuilds the cloth in mesh form (mesh_topology.h): the triangles the broken
// links belong to are dropped (those with a broken link as a side, and the two a link across an
// edge spans), each particle whose remaining triangles meet at it alone, sharing no side, is split
// into one particle per group, and the links are made again from the triangles left, as a mesh
// cloth's are. A dropped triangle takes its links with it, so a link that broke never comes back,
// and every break drops at least one triangle: a tear never heals, nor breaks again and again. A
// particle left in no triangle keeps its mass and falls on its own. A step with no break allocates
// nothing; a step with one rebuilds that cloth, which allocates.
//
// Splitting keeps mass and momentum: a particle split into copies shares its mass between them by
// the rest area of their triangles (as a uniform sheet's mass is spread), each copy's inverse mass
// rounded once to a float (relative 2^-24), and the copies have its position, previous position
// and carry to the bit, so its velocity. Shares in powers of two (1/2, 1/4, ...) would keep the
// masses' sum to the bit, but leave a corner with one triangle of its six half the mass: the air
// then blew such corners up (aerodynamic forces are per triangle, their limit per unit of mass
// assumes the mass follows the area).

#include <cstdint>
#include <vector>

#include "cloth.h"
#include "drape/cloth_def.h"
#include "drape/mesh_cloth_def.h"

namespace drape {

// Gives a cloth the state tearing needs when some family has a threshold: rest holds each
// particle's rest position. fromGrid: built from a ClothDef (its diagonals stay shear links).
void makeTearing(Cloth& cloth, std::vector<Vec3> rest, bool fromGrid, bool tethers, BendModel bendModel);

// Finds the links over their family's threshold after the relaxation of a substep of dt seconds
// (the force of a compliant link is its multiplier over dt^2), in constraint order, into
// cloth.tearing.torn (reserved: no allocation). Returns how many.
std::uint32_t findTornLinks(Cloth& cloth, float dt);

// Breaks the links in cloth.tearing.torn and rebuilds the cloth: its topology, and every array
// sized per particle, per constraint or per triangle. splitFrom receives, for each particle added
// (in order, after the existing ones), the particle it was split from.
void tearLinks(Cloth& cloth, std::vector<std::uint32_t>& splitFrom);

}  // namespace drape
