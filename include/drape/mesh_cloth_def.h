#pragma once
/// \file mesh_cloth_def.h
/// Definition of a cloth made from any triangle mesh: a flag with a sleeve, a cape, a round
/// tablecloth, a net with a coarse rim. World::addCloth builds its links from the triangles: a
/// structural link along every edge, and across every edge shared by two triangles a link between
/// the two vertices opposite it -- a shear link where the shared edge is the longest of both
/// triangles (the diagonal of a quad, whose other diagonal it is), a bend link otherwise. On a
/// triangulated grid these are exactly the grid's three families.

#include <cstdint>
#include <vector>

#include "drape/cloth_def.h"
#include "drape/limits.h"
#include "drape/math.h"

namespace drape {

/// Vertex index meaning "no particle" (a vertex that is in no triangle, or a dropped one).
inline constexpr std::uint32_t kNoParticle = 0xFFFFFFFFu;

/// How a mesh cloth's bend family resists folding across its edges.
enum class BendModel : std::uint8_t {
  /// A distance link between the two vertices opposite each shared edge that is not a quad's
  /// diagonal, as a grid's bend links: it also resists stretching across the edge.
  Links,
  /// The angle between the two triangles of every shared edge kept at its rest angle (Mueller et
  /// al. 2007, "Position Based Dynamics", in its XPBD form): it resists folding only, never
  /// stretching, and keeps a mesh modelled curved (a cape's drape, a sleeve) curved. The bend
  /// family's stiffness and compliance (radians per newton-metre) apply to the angles.
  Dihedral,
};

/// Definition of a cloth from a triangle mesh, in world space.
///
/// The mesh is cleaned before it is simulated, never refused for its shape: vertices closer than
/// weldDistance become one particle (seams of UV-mapped meshes repeat their vertices); triangles
/// with a repeated corner or no area, and repeats of a triangle, are dropped; an edge shared by more
/// than two triangles (non-manifold) gets one structural link and a link across it for every pair of
/// its triangles; pieces that do not touch are simulated together as one cloth; vertices in no
/// triangle are left out. What is refused (checkMeshClothDef) is what has no meaning: an index out of
/// range, a non-finite position, a mesh with no triangle left, or more than kMaxClothParticles.
struct MeshClothDef {
  std::vector<Vec3> positions;           ///< vertex positions at rest, metres
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  /// Total mass, kilograms (kMinMass to kMaxMass), spread over the particles by area: each gets a
  /// third of the area of every triangle it is a corner of, as a uniform sheet would.
  float mass = 1.0f;
  /// Optional: the mass of each vertex, kilograms (kMinVertexMass to kMaxMass each); welded vertices
  /// add theirs up. When given, `mass` is not used. Empty: `mass` spread by area.
  std::vector<float> vertexMasses;
  std::vector<std::uint32_t> pinned;       ///< vertices with infinite mass (they never move)
  float weldDistance = 1e-6f;              ///< vertices closer than this are one particle, metres (>= 0)
  float thickness = 0.01f;                 ///< collision thickness against spheres and the ground, metres (>= 0)
  float friction = 0.5f;                   ///< Coulomb coefficient against spheres and cloth (as ClothDef)
  float staticFriction = -1.0f;            ///< static friction against them (as ClothDef; negative: friction)
  bool selfCollision = false;              ///< collides with itself and other such cloths (as ClothDef)
  ConstraintParams structural;             ///< links along the edges
  ConstraintParams shear;                  ///< links across quad diagonals
  ConstraintParams bend;                   ///< links across the other shared edges, or the dihedral angles
  BendModel bendModel = BendModel::Links;  ///< what the bend family is
  /// Long-range attachments to the pins, as ClothDef::tethers, with lengths measured along the
  /// surface (through the mesh, not through the air), so a curved cape is not pulled flat.
  bool tethers = true;
};

/// Lightest vertex of MeshClothDef::vertexMasses, kilograms: the lightest particle a grid cloth can
/// have (kMinMass shared by kMaxClothParticles).
inline constexpr float kMinVertexMass = kMinMass / static_cast<float>(kMaxClothParticles);

/// Empty string when def can be built, otherwise what is wrong with it, naming the field. It cleans
/// the mesh as World::addCloth will, so it also refuses a mesh that has no triangle left after
/// cleaning. World::addCloth asserts this.
const char* checkMeshClothDef(const MeshClothDef& def);

}  // namespace drape
