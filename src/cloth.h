#pragma once
// One cloth in a world: its shared topology plus its own particle state, XPBD multipliers and the
// bounds the broad phase refreshes every substep.

#include <memory>
#include <vector>

#include "cloth_topology.h"
#include "colliders/collider_contact.h"
#include "drape/cloth_def.h"
#include "drape/math.h"
#include "drape/mesh_cloth_def.h"
#include "particles.h"
#include "split_governor.h"

namespace drape {

class ThreadPool;

// What aerodynamics (aerodynamics.h) needs of a cloth, made once when the world has air: each
// particle's triangles in ascending order (triangles of particle k: triangleOf[triangleStart[k] ..
// triangleStart[k + 1])), a third of each triangle's force per substep, and each particle's
// aerodynamic acceleration. Empty while the world has no air.
struct ClothAirflow {
  AlignedArray<std::uint32_t> triangleStart;                        // particles + 1 offsets into triangleOf
  AlignedArray<std::uint32_t> triangleOf;                           // three entries per triangle
  AlignedArray<float> forceX, forceY, forceZ;                       // per triangle: a third of its force, N
  AlignedArray<float> accelerationX, accelerationY, accelerationZ;  // per particle, m/s^2
  bool isMade() const { return triangleStart.size() > 0; }
};

// What tearing (tearing.h) keeps of a cloth made with a tear threshold; empty (isOn() false) for the
// others, which pay nothing for it.
struct ClothTearing {
  std::vector<Vec3> rest;                       // each particle's rest position (a split copy has its original's)
  std::vector<std::uint32_t> original;          // each particle's particle as built; empty until a tear
  std::vector<std::uint32_t> originalTriangle;  // each triangle's triangle as built; empty until a tear
  std::vector<std::uint32_t> torn;              // the links over a threshold at the last check, in index order
  std::uint32_t builtParticles = 0;             // particles the cloth was built with
  std::int64_t tornLinks = 0;                   // links broken since the cloth was made
  bool fromGrid = false;                        // built from a ClothDef: quad diagonals are shear, as the grid's
  int resolutionU = 0, resolutionV = 0;         // of the grid it was built as (ClothView keeps them); 0 for a mesh
  bool tethers = false;                         // the definition asked for tethers
  BendModel bendModel = BendModel::Links;
  bool suspended = false;  // World::setTearing(cloth, false): it can tear but does not now
  bool isOn() const { return !rest.empty(); }
};

// How a particle of a self-colliding cloth is held in a stack (self_collision.h findStackSupport):
// the unit direction in which what it lies on pushes back, and through how much: 0 nothing, 1 a
// collider, n > 1 that many layers of cloth lying one on another on a collider.
struct StackSupport {
  Vec3 from;
  std::uint32_t layer = 0;
};

struct Cloth {
  std::shared_ptr<const ClothTopology> topology;
  ParticleArrays particles;
  // XPBD Lagrange multipliers, one per constraint, zeroed every substep; empty while no family is
  // compliant (a rigid cloth does not pay 4 bytes per constraint for them).
  AlignedArray<float> lambda;
  std::array<ConstraintParams, kConstraintKindCount> params;
  float thickness = 0.0f;        // metres
  float friction = 0.0f;         // Coulomb coefficient against spheres (kinetic)
  float staticFriction = 0.0f;   // and static
  float windPerPressure = 0.0f;  // acceleration per unit of wind pressure: area / mass (m^2/kg)
  float spacing = 0.0f;          // shortest rest length of its links, metres: what a hit may travel in a substep
  // Self-collision (self_collision.h): on or off, and where its particles are at rest, to leave out
  // pairs that lie close on the cloth itself. A grid is flat at rest, particle (i, j) at
  // (i restSpacingU, j restSpacingV); a mesh keeps its particles' rest positions (restPosition).
  bool selfCollision = false;
  float restSpacingU = 0.0f, restSpacingV = 0.0f;
  std::vector<Vec3> restPosition;  // meshes only
  Aabb bounds;                     // of current and previous positions, refreshed per substep
  std::vector<Aabb> patchBounds;   // same, per patch of the topology
  bool nearSpheres = false;        // a live sphere's box overlaps bounds (set by gatherContacts)
  // Where each particle's tether anchor is (topology.tetherAnchor). Anchors are pinned, so their
  // positions change only through World::setParticle; keeping a copy beside the particles lets the
  // tether sweep read them with contiguous loads instead of gathers.
  AlignedArray<float> anchorX, anchorY, anchorZ;
  // Where a sweep on interleaved particles works (topology.interleavedSweep): x, y, z and inverse
  // mass of particle k at 4k .. 4k + 3, filled and emptied tile by tile within the sweep; empty
  // for cloths that sweep the particle arrays themselves.
  AlignedArray<float> interleaved;
  // Its particles' contact planes with colliders in this substep (colliders/collider_contacts.h):
  // room for kMostPlanesPerParticle a particle once the world has a collider, none before.
  ColliderContactList colliderContacts;
  // Per particle, how the stack it lies in holds it, in a substep where a sphere presses
  // self-colliding cloth (stacked then; self_collision.h findStackSupport). Sized for self-colliding
  // cloths only.
  AlignedArray<StackSupport> stackSupport;
  bool stacked = false;
  ClothAirflow airflow;  // empty while the world has no air
  ClothTearing tearing;  // empty unless made with a tear threshold

  // Sleeping (sleeping.h): while asleep it is not integrated, bounded or swept and has no contacts;
  // its positions equal its previous ones (zero velocity). stillSteps counts the steps in a row in
  // which every particle was slower than SleepDef::speed.
  bool asleep = false;
  std::uint32_t stillSteps = 0;

  // Particles with inverse mass 0 (pinned or drag-pinned): counted by makeCloth, kept by World::setParticle.
  std::size_t pinnedCount = 0;
  // Whether its stages run on all of the pool's threads, when it is large enough to split at all
  // (worthSplitting): decided from measured sweep times, so that a busy machine does not make it slower.
  SplitGovernor splitGovernor;

  bool isCompliant() const;  // some family has compliance > 0, so XPBD multipliers are needed
  // Pins hold it: what rests on it is carried by the pins, through the links and tethers.
  bool isHeld() const { return pinnedCount > 0; }
};

// Builds a cloth from a definition that passed checkClothDef.
Cloth makeCloth(const ClothDef& def);
// Builds a cloth from a definition that passed checkMeshClothDef.
Cloth makeCloth(const MeshClothDef& def);

// Makes the cloth sweep on interleaved particles or not, whatever its topology chose (the results
// are the same bytes; tests and benchmarks compare the two). Gives the cloth a topology of its own.
void setInterleavedSweep(Cloth& cloth, bool interleaved);

// Where particle k lies at rest, in the cloth's own rest frame (self-collision leaves out pairs that
// are close there).
Vec3 restPositionOf(const Cloth& cloth, std::uint32_t k);

// Copies the anchor positions of the tethers from the particles (after a pinned particle moved).
void updateTetherAnchors(Cloth& cloth);

// Makes the XPBD multipliers once some family is compliant (at creation, or when its parameters
// change between steps).
void allocateMultipliersIfCompliant(Cloth& cloth);

// Bytes held by the cloth and its topology (counted whole, even when shared).
std::size_t clothMemoryBytes(const Cloth& cloth);

// Whether the cloth's stages are split between the pool's threads now: it is large enough
// (worthSplitting) and its governor finds splitting faster.
bool splitsNow(const Cloth& cloth, const ThreadPool& pool);

// Refreshes bounds and patchBounds from the current and previous positions; a large cloth's patches
// are split between the pool's threads when there is one.
void updateClothBounds(Cloth& cloth, ThreadPool* pool = nullptr);

}  // namespace drape
