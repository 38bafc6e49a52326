#pragma once
// A cloth's shape from a triangle mesh (MeshClothDef): the mesh cleaned, its particles put in a scan
// order that keeps neighbours close in memory, its links built, coloured into batches and cut into
// tiles for the same kernels and wavefront as a grid, its patches for the broad phase, and its
// tethers measured along the surface.

#include <array>
#include <cstdint>
#include <vector>

#include "cloth_topology.h"
#include "drape/mesh_cloth_def.h"

namespace drape {

// The mesh after cleaning, in the definition's vertex indices.
struct CleanedMesh {
  std::vector<std::uint32_t> weldedTo;   // each vertex's representative: the smallest vertex it is welded to
  std::vector<std::uint32_t> triangles;  // the triangles kept, three representatives each, in the definition's order
  std::uint32_t particles = 0;           // representatives that are a corner of a kept triangle
};

// Welds and drops (mesh_cloth_def.h says what); returns "" or, when no triangle is left or the
// mesh has too many particles, what is wrong. def must have indices in range.
const char* cleanMesh(const MeshClothDef& def, CleanedMesh& mesh);

// A mesh cloth ready for makeCloth: its topology and the particles' rest state.
struct MeshCloth {
  ClothTopology topology;
  std::vector<Vec3> positions;  // rest position of each particle
  std::vector<float> mass;      // of each particle, kilograms
  std::vector<std::uint8_t> pinned;
  double area = 0.0;  // of the kept triangles, m^2
};

// Particles per tile a mesh aims at: a grid's. Meshes have more batches than grids (a colour for
// each link of their busiest particle), so more tiles are in flight in a sweep; measured on the
// 50,000-vertex disc and the 256 x 256 grid mesh, tiles of 2,048 to 16,384 particles cost within
// 10 % of each other and smaller ones more (each stage of a tile pays its setup and scalar tail).
inline constexpr std::uint32_t kMeshTileParticles = kTileParticles;

// Builds the cloth of a definition that passed checkMeshClothDef. tileParticles 0 takes
// kMeshTileParticles; any value gives the same simulation, only its speed changes.
MeshCloth buildMeshCloth(const MeshClothDef& def, std::uint32_t tileParticles = 0);

// A torn cloth as its topology is rebuilt from (tearing.h): rest positions, the triangles left,
// pins and what the definition built.
struct TornMesh {
  const std::vector<Vec3>* rest = nullptr;
  const std::vector<std::uint32_t>* triangles = nullptr;
  const std::vector<std::uint8_t>* pinned = nullptr;
  std::array<ConstraintParams, kConstraintKindCount> params;  // which families are built
  BendModel bendModel = BendModel::Links;
  bool tethers = false;
  bool diagonalsAreShear = false;  // made from a grid, whose quad diagonals are shear links
};

// The mesh form of a torn cloth, in one tile, its links made from its triangles as a mesh cloth's
// are, and its tethers measured along what is left of the surface (a piece torn off has none). The
// patches reorder the triangles: order[k] is the index in torn.triangles of the result's triangle k.
ClothTopology buildTornTopology(const TornMesh& torn, std::vector<std::uint32_t>& order);

}  // namespace drape
