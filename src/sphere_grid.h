#pragma once
// Broad phase: a uniform grid over the swept boxes of the live spheres, stored as a hash table
// filled by counting sort (one pass to count, a prefix sum, one pass to place). Cells are at least
// as large as the largest box queried or inserted, so each box touches at most 2 x 2 x 2 cells.
// Everything is sized for the sphere capacity up front: building and querying never allocate.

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
  int cellCoordinate(float value) const { return static_cast<int>(std::floor(value * inverseCellSize_)); }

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
  const int x0 = cellCoordinate(box.min.x), x1 = cellCoordinate(box.max.x);
  const int y0 = cellCoordinate(box.min.y), y1 = cellCoordinate(box.max.y);
  const int z0 = cellCoordinate(box.min.z), z1 = cellCoordinate(box.max.z);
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
