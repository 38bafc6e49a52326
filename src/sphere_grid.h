#pragma once
// Broad phase: a uniform grid over the swept boxes of the live spheres, stored as a hash table
// filled by counting sort (one pass to count, a prefix sum, one pass to place). Cells are at least
// as large as the largest box queried or inserted, so each box touches at most 2 x 2 x 2 cells.
// Everything is sized for the sphere capacity up front: building and querying never allocate.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "aligned_array.h"
#include "drape/math.h"

namespace drape {

class SphereGrid {
 public:
  SphereGrid() = default;
  explicit SphereGrid(int capacity);

  // Inserts spheres[k] with box boxes[spheres[k]] for every k, in order, into cells of size cellSize.
  void build(std::span<const std::uint32_t> spheres, const Aabb* boxes, float cellSize);

  // Calls visit(sphere) once for each inserted sphere whose box may overlap `box` (the caller still
  // tests the boxes). The order is fixed by the insertion order.
  template <typename Visit>
  void forEachCandidate(const Aabb& box, Visit&& visit);

 private:
  // Calls visit(bucket) for the bucket of every cell that box overlaps.
  template <typename Visit>
  void forEachCell(const Aabb& box, Visit&& visit) const;
  std::uint32_t cellHash(int ix, int iy, int iz) const;
  // The cell of a coordinate, clamped to +-kFarthestCell so that a non-finite or huge value (a state
  // the step reports as non-finite) cannot reach an undefined float-to-int cast; NaN goes to the
  // lowest cell. A NaN box once made the build loop from INT_MIN and never return.
  int cellCoordinate(float value) const {
    const float cell = std::floor(value * inverseCellSize_);
    if (!(cell >= -kFarthestCell)) return -static_cast<int>(kFarthestCell);
    return cell <= kFarthestCell ? static_cast<int>(cell) : static_cast<int>(kFarthestCell);
  }
  static constexpr float kFarthestCell = 1 << 24;

  AlignedArray<std::uint32_t> cellStart_;    // bucket b holds entries [cellStart_[b], cellStart_[b + 1])
  AlignedArray<std::uint32_t> entries_;      // sphere indices, grouped by bucket
  AlignedArray<std::uint32_t> entryBucket_;  // bucket of each pending entry during build
  AlignedArray<std::uint32_t> entrySphere_;
  AlignedArray<std::uint32_t> visitStamp_;  // per sphere slot: last query that reported it
  std::uint32_t bucketMask_ = 0;
  std::uint32_t query_ = 0;
  float inverseCellSize_ = 1.0f;
};

template <typename Visit>
void SphereGrid::forEachCell(const Aabb& box, Visit&& visit) const {
  // Cells are at least as large as any box, so a box spans at most two cells along each axis; one
  // that seems to span more has non-finite or overflowing bounds, and gets its first two.
  const int x0 = cellCoordinate(box.min.x), x1 = std::min(cellCoordinate(box.max.x), x0 + 1);
  const int y0 = cellCoordinate(box.min.y), y1 = std::min(cellCoordinate(box.max.y), y0 + 1);
  const int z0 = cellCoordinate(box.min.z), z1 = std::min(cellCoordinate(box.max.z), z0 + 1);
  for (int ix = x0; ix <= x1; ++ix) {
    for (int iy = y0; iy <= y1; ++iy) {
      for (int iz = z0; iz <= z1; ++iz) visit(cellHash(ix, iy, iz));
    }
  }
}

template <typename Visit>
void SphereGrid::forEachCandidate(const Aabb& box, Visit&& visit) {
  if (bucketMask_ == 0) return;
  if (++query_ == 0) {  // the stamp wrapped: forget every old stamp
    std::fill(visitStamp_.data(), visitStamp_.data() + visitStamp_.size(), 0u);
    query_ = 1;
  }
  forEachCell(box, [&](std::uint32_t bucket) {
    for (std::uint32_t e = cellStart_[bucket]; e < cellStart_[bucket + 1]; ++e) {
      const std::uint32_t sphere = entries_[e];
      if (visitStamp_[sphere] == query_) continue;
      visitStamp_[sphere] = query_;
      visit(sphere);
    }
  });
}

}  // namespace drape
