#pragma once
// What a grid cloth's shape is, built once from its definition and never changed by the step: the
// distance constraints (index pairs, grouped by kind into batches, with a rest length per batch),
// the triangles used for sphere collisions, and the patches that the broad phase bounds. Shared
// (const) between instances, the way Jolt separates soft-body shared settings from per-instance
// motion state.

#include <array>
#include <cstdint>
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

// A rectangle of grid cells [cellU0, cellU1) x [cellV0, cellV1): the unit of the broad phase.
struct ClothPatch {
  int cellU0 = 0, cellV0 = 0, cellU1 = 0, cellV1 = 0;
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

struct ClothTopology {
  int resolutionU = 0;
  int resolutionV = 0;
  AlignedArray<std::uint32_t> first;                         // particle index of each constraint's first end
  AlignedArray<std::uint32_t> second;                        // particle index of each constraint's second end
  std::array<ConstraintRange, kConstraintKindCount> ranges;  // indexed by ConstraintKind
  std::vector<ConstraintRange> batches;                      // consecutive sets of constraints sharing no particle
  std::vector<std::uint8_t> batchKinds;                      // the ConstraintKind of each batch
  std::vector<float> batchRest;                              // rest length of each batch's constraints, metres
  // Tiles: bands of tileRows particle rows, the unit of the wavefront sweep. A constraint belongs to
  // the tile of its first end, which is on its top row; it reaches at most 2 rows down, so into the
  // next tile at most (tileRows >= kMinTileRows).
  int tileRows = 0;
  std::uint32_t tileCount = 0;
  std::vector<ConstraintRun> runs;        // every batch cut into strided runs, tile by tile, in constraint order
  std::vector<std::uint32_t> tileRuns;    // batch b's runs in tile t: [tileRuns[b * tileCount + t], ... + 1)
  AlignedArray<std::uint32_t> triangles;  // three particle indices per triangle, two per cell
  std::vector<ClothPatch> patches;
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
  std::uint32_t particleIndex(int i, int j) const { return static_cast<std::uint32_t>(j * resolutionU + i); }
};

// Where particle (i, j) of def starts.
Vec3 gridPosition(const ClothDef& def, int i, int j);

// Cuts the constraints of one batch into maximal strided runs.
void appendRuns(const ClothTopology& topology, ConstraintRange batch, std::vector<ConstraintRun>& runs);

// Particles per tile the default tile height aims at: 9 tiles in flight (8 batches and the tethers
// of a structural + shear cloth, each a tile behind the one before) stay within one core's 1 MiB L2.
inline constexpr std::uint32_t kTileParticles = 4096;
// Tiles are at least as tall as the longest reach of a constraint down the grid (bend links: 2 rows).
inline constexpr int kMinTileRows = 2;

// Rows per tile for a cloth of that resolution: about kTileParticles particles, at least
// kMinTileRows rows, no more than the cloth has (a small cloth is one tile).
int defaultTileRows(int resolutionU, int resolutionV);

// Builds constraints (in grid order, which is cache friendly and fixed), triangles and patches.
// tileRows 0 takes defaultTileRows; any height gives the same simulation, only its speed changes.
ClothTopology buildGridTopology(const ClothDef& def, int tileRows = 0);

}  // namespace drape
