#pragma once
// What a grid cloth's shape is, built once from its definition and never changed by the step: the
// distance constraints (index pairs, grouped by kind into batches, with a rest length per batch),
// the triangles used for sphere collisions, and the patches that the broad phase bounds. Shared
// (const) between instances, the way Jolt separates soft-body shared settings from per-instance
// motion state.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "aligned_array.h"
#include "drape/cloth_def.h"

namespace drape {

// Half-open range [begin, end) of constraint indices.
struct ConstraintRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::uint32_t size() const { return end - begin; }
};

// A stretch of one batch whose two ends both advance by a fixed stride: constraint begin + k links
// particles first + stride * k and second + stride * k. Vector kernels load such a stretch with
// contiguous loads instead of gathers. stride 0 marks constraints with no such pattern, and
// kPairedSkips the pattern of bend links along a row, in pairs of neighbours four apart: constraint
// begin + k links first + 4 (k / 2) + k % 2 and that particle + 2.
struct ConstraintRun {
  std::uint32_t begin = 0;   // first constraint of the run
  std::uint32_t count = 0;   // constraints in the run
  std::uint32_t first = 0;   // particle at the first end of constraint `begin`
  std::uint32_t second = 0;  // particle at the second end of constraint `begin`
  std::uint32_t stride = 0;  // 1, 2 or 4 particles; 0 = irregular; kPairedSkips
};

// The stride code of paired skips (see ConstraintRun).
inline constexpr std::uint32_t kPairedSkips = 3;

// The unit of the broad phase. On a grid, a rectangle of cells [cellU0, cellU1) x [cellV0, cellV1),
// whose particles are rows of consecutive indices. On a mesh, the triangles [triangleBegin,
// triangleEnd) that lie in one cube of space at rest, and their corners, topology.patchCorners
// [cornerBegin, cornerEnd).
struct ClothPatch {
  int cellU0 = 0, cellV0 = 0, cellU1 = 0, cellV1 = 0;
  std::uint32_t triangleBegin = 0, triangleEnd = 0;
  std::uint32_t cornerBegin = 0, cornerEnd = 0;
};

// Most tether layers a cloth gets: a particle is tethered to at most this many groups of pins. Two
// hold a curtain hung by its corners at its length (the lowest point both tethers allow is the
// particle's rest position). Tethers to all four corners of a net would hold it flat and taut, as
// an inextensible sheet pinned at its corners is, and the seed net's balls would roll off it.
inline constexpr int kMaxTetherLayers = 2;
// Most groups of pins a cloth's tethers tell apart; beyond that all pins are one group.
inline constexpr std::size_t kMaxPinGroups = 16;

// Cells per patch side. 8 x 8 cells = 128 triangles: large enough that bounding patches costs little
// next to the constraints, small enough that a sphere tests few triangles it cannot touch.
inline constexpr int kPatchCells = 8;

// A cloth's shape comes in two forms. A grid (resolutionU x resolutionV > 0) is implicit: its links
// have one rest length per batch and its patches are rectangles of cells, found from indices. A mesh
// (resolutionU = resolutionV = 0) keeps what the grid implies: a rest length per link, patches as
// lists of triangles and corners, and each particle's links (for carrying a free cloth). Both are
// coloured into batches and cut into tiles in the same way, so the solver and its kernels do not
// tell them apart; the broad phase and the carry read the form they are given.
struct ClothTopology {
  int resolutionU = 0;  // 0 for a mesh
  int resolutionV = 0;
  AlignedArray<std::uint32_t> first;                         // particle index of each constraint's first end
  AlignedArray<std::uint32_t> second;                        // particle index of each constraint's second end
  std::array<ConstraintRange, kConstraintKindCount> ranges;  // indexed by ConstraintKind
  std::vector<ConstraintRange> batches;                      // consecutive sets of constraints sharing no particle
  std::vector<std::uint8_t> batchKinds;                      // the ConstraintKind of each batch
  std::vector<float> batchRest;                              // rest length of each batch's constraints, metres (grids)
  AlignedArray<float> restLength;  // rest length of each constraint, metres (meshes; empty on grids)
  // Tiles: ranges of consecutive particles, the unit of the wavefront sweep; tile t holds particles
  // [tileStart[t], tileStart[t + 1]). A constraint belongs to the tile of its first end, the lower
  // index, and its second end is in that tile or the next. On a grid a tile is tileRows particle
  // rows (a link reaches at most 2 rows down, and tileRows >= kMinTileRows); on a mesh, rows of its
  // scan order (mesh_topology.cpp).
  int tileRows = 0;  // grids only
  std::uint32_t tileCount = 0;
  std::vector<std::uint32_t> tileStart;
  std::vector<ConstraintRun> runs;  // every batch cut into strided runs, tile by tile, in constraint order
  // Meshes with dihedral bending (BendModel::Dihedral, dihedral_bend.h): hinges of four particles
  // (the shared edge's ends a, b, then the opposite corners c, d), coloured into batches that share
  // no particle and ordered by tile (of the hinge's lowest particle; its others are in that tile or
  // the next, as a link's): batch h's hinges in tile t are [hingeTiles[h * tileCount + t], ... + 1).
  AlignedArray<std::uint32_t> hingeCorners;  // four per hinge
  AlignedArray<float> hingeRest;             // rest angle of each hinge, radians
  std::uint32_t hingeBatches = 0;
  std::vector<std::uint32_t> hingeTiles;  // hingeBatches * tileCount + 1 entries
  // The sweep works on interleaved particles (interleaved_simd.h): chosen for meshes whose links are
  // mostly irregular (runs of stride 0), which gather their ends; the bytes are the same either way.
  bool interleavedSweep = false;
  std::vector<std::uint32_t> tileRuns;    // batch b's runs in tile t: [tileRuns[b * tileCount + t], ... + 1)
  AlignedArray<std::uint32_t> triangles;  // three particle indices per triangle, two per cell
  std::vector<ClothPatch> patches;
  std::vector<std::uint32_t> patchCorners;  // meshes: the particles of each patch's triangles (ClothPatch)
  // Meshes: each particle's structural and shear links, both ways: particle k's are entries
  // [linkStart[k], linkStart[k + 1]) of linkOther, linkRest and linkKind.
  std::vector<std::uint32_t> linkStart, linkOther;
  std::vector<float> linkRest;
  std::vector<std::uint8_t> linkKind;
  // Which particle each vertex of the definition became (kNoParticle for a vertex left out); on a
  // grid, vertex j * resolutionU + i is particle j * resolutionU + i.
  std::vector<std::uint32_t> vertexParticle;
  // Long-range attachments in layers of one entry per particle: entry l * particles + k says that
  // particle k may be at most tetherLength[...] from the pinned particle tetherAnchor[...]. Layer l
  // holds each particle's tether to the l-th nearest group of pins (a group is a connected set of
  // pins: a pinned row is one, each pinned corner another), so a curtain hung by two corners is
  // held by both, and a net pinned at four by its two nearest. An entry without a tether names the particle itself,
  // with an infinite length. One entry per particle and layer keeps the sweep contiguous (vector loads).
  int tetherLayers = 0;
  AlignedArray<std::uint32_t> tetherAnchor;
  AlignedArray<float> tetherLength;

  std::uint32_t constraintCount() const { return static_cast<std::uint32_t>(first.size()); }
  std::uint32_t triangleCount() const { return static_cast<std::uint32_t>(triangles.size() / 3); }
  std::uint32_t hingeCount() const { return static_cast<std::uint32_t>(hingeRest.size()); }
  std::uint32_t particleIndex(int i, int j) const { return static_cast<std::uint32_t>(j * resolutionU + i); }
  bool isGrid() const { return resolutionU > 0; }
};

// Where particle (i, j) of def starts.
Vec3 gridPosition(const ClothDef& def, int i, int j);

// Cuts the constraints of one batch into maximal strided runs.
void appendRuns(const ClothTopology& topology, ConstraintRange batch, std::vector<ConstraintRun>& runs);

// Cuts each batch into its tiles (by the tile of each constraint's first end, which must not
// decrease along a batch) and each tile into runs: fills runs and tileRuns from tileStart.
void buildTileRuns(ClothTopology& topology);

// Particles per tile the default tile height aims at: 9 tiles in flight (8 batches and the tethers
// of a structural + shear cloth, each a tile behind the one before) stay within one core's 1 MiB L2.
inline constexpr std::uint32_t kTileParticles = 4096;
// Tiles are at least as tall as the longest reach of a constraint down the grid (bend links: 2 rows).
inline constexpr int kMinTileRows = 2;

// Rows per tile for a cloth of that resolution: about kTileParticles particles, at least
// kMinTileRows rows, no more than the cloth has (a small cloth is one tile).
int defaultTileRows(int resolutionU, int resolutionV);

// The distance of two points, in double (what the topologies measure rest lengths and lenses with).
inline double distanceOf(Vec3 a, Vec3 b) {
  const double x = double{b.x} - a.x, y = double{b.y} - a.y, z = double{b.z} - a.z;
  return std::sqrt(x * x + y * y + z * z);
}

// Fills the tether layers of `particles` particles from `groups` groups of pins: anchor(g, k) is the
// pin of group g nearest to particle k, rank(g, k) how near (smaller is nearer; ties go to the
// earlier group) and length(g, k) the tether's length. Layer l holds each particle's tether to its
// l-th nearest group; a pin is tethered to itself, with an infinite length.
template <class Anchor, class Rank, class Length>
void layTethers(ClothTopology& topology, std::size_t particles, std::size_t groups, Anchor&& anchor, Rank&& rank,
                Length&& length) {
  const int layers = std::min(static_cast<int>(groups), kMaxTetherLayers);
  topology.tetherLayers = layers;
  topology.tetherAnchor = AlignedArray<std::uint32_t>(particles * static_cast<std::size_t>(layers));
  topology.tetherLength =
      AlignedArray<float>(particles * static_cast<std::size_t>(layers), std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> order(groups);
  for (std::uint32_t k = 0; k < particles; ++k) {
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return rank(a, k) < rank(b, k); });
    const bool isPin = anchor(order[0], k) == k;
    for (int layer = 0; layer < layers; ++layer) {
      const std::size_t entry = static_cast<std::size_t>(layer) * particles + k;
      const std::size_t group = order[static_cast<std::size_t>(layer)];
      topology.tetherAnchor[entry] = isPin ? k : anchor(group, k);
      if (!isPin) topology.tetherLength[entry] = length(group, k);
    }
  }
}

// Where all pins are one group (a border, a ring, scattered pins) of a cloth that is flat and convex
// at rest, so that the straight rest distance between any two of its particles is their distance
// along it: tethers each particle to its pin near[k] and to the pin on its far side that makes the
// thinnest lens with that one (cloth_topology.cpp says how it is found; resolutionU and resolutionV
// of a grid let a big one find the pins beyond a particle along the grid's lines, 0 for a mesh).
// Returns false, laying nothing, where no particle has a pin across.
bool layTethersAcross(ClothTopology& topology, const std::vector<std::uint32_t>& group,
                      const std::vector<std::uint32_t>& near, const std::vector<Vec3>& rest, int resolutionU,
                      int resolutionV);

// Shortens by 2^-20 (a micrometre a metre, far under the links' tolerance) both tethers of each
// particle that lies at rest on the straight line between its two anchors (an edge between two
// pinned corners, a row of a net pinned round its border). Such a particle can be nowhere else, but
// rounding of the two lengths and of the anchors' positions left it a disc about sqrt(2 r eps)
// across (0.5 mm on a 2 m net), in which it wandered until its links saw the stretch, second order
// in the move: the edge of a sheet pinned at its corners jittered at 1e-4 m / h (24 m/s at 1e-5 s
// steps), and a net pinned round its border, with a ball on it, at 0.1 m/s at 8 substeps. Shortened,
// the two balls miss each other by more than rounding, and the particle goes to the point of the line
// between them. A particle off the line keeps its lens (near a corner the lens of the rows under the
// pins is thinner than such a shortening). `rest` holds the particles' rest positions.
void shortenTethersOnLines(ClothTopology& topology, const std::vector<Vec3>& rest);

// Builds constraints (in grid order, which is cache friendly and fixed), triangles and patches.
// tileRows 0 takes defaultTileRows; any height gives the same simulation, only its speed changes.
ClothTopology buildGridTopology(const ClothDef& def, int tileRows = 0);

}  // namespace drape
