#include "sphere_grid.h"

#include <algorithm>
#include <bit>

namespace drape {
namespace {

constexpr int kCellsPerBox = 8;  // a box no larger than a cell touches at most 2 x 2 x 2 cells

}  // namespace

SphereGrid::SphereGrid(int capacity) {
  const auto maxEntries = static_cast<std::size_t>(std::max(capacity, 1)) * kCellsPerBox;
  const std::size_t maxBuckets = std::bit_ceil(2 * maxEntries);
  cellStart_ = AlignedArray<std::uint32_t>(maxBuckets + 1);
  entries_ = AlignedArray<std::uint32_t>(maxEntries);
  entryBucket_ = AlignedArray<std::uint32_t>(maxEntries);
  entrySphere_ = AlignedArray<std::uint32_t>(maxEntries);
  visitStamp_ = AlignedArray<std::uint32_t>(static_cast<std::size_t>(std::max(capacity, 1)));
}

std::uint32_t SphereGrid::cellHash(int ix, int iy, int iz) const {
  // Large primes mix the three coordinates (Teschner et al. 2003, "Optimized Spatial Hashing").
  const auto h = (static_cast<std::uint32_t>(ix) * 73856093u) ^ (static_cast<std::uint32_t>(iy) * 19349663u) ^
                 (static_cast<std::uint32_t>(iz) * 83492791u);
  return h & bucketMask_;
}

void SphereGrid::build(std::span<const std::uint32_t> spheres, const Aabb* boxes, float cellSize) {
  inverseCellSize_ = 1.0f / cellSize;
  // Table size follows the live count, so an almost empty world clears a small table.
  const std::size_t bucketCount = std::bit_ceil(std::max<std::size_t>(2 * kCellsPerBox * spheres.size(), 16));
  bucketMask_ = static_cast<std::uint32_t>(bucketCount - 1);
  std::fill(cellStart_.data(), cellStart_.data() + bucketCount + 1, 0u);

  std::uint32_t entryCount = 0;
  for (std::uint32_t sphere : spheres) {
    forEachCell(boxes[sphere], [&](std::uint32_t bucket) {
      if (entryCount == entries_.size()) return;  // only if a box outgrew the cell size
      entryBucket_[entryCount] = bucket;
      entrySphere_[entryCount] = sphere;
      ++entryCount;
      ++cellStart_[bucket + 1];
    });
  }
  for (std::size_t b = 0; b < bucketCount; ++b) cellStart_[b + 1] += cellStart_[b];
  // Place entries; cellStart_[b] walks forward while filling and is restored afterwards.
  for (std::uint32_t e = 0; e < entryCount; ++e) entries_[cellStart_[entryBucket_[e]]++] = entrySphere_[e];
  for (std::size_t b = bucketCount; b > 0; --b) cellStart_[b] = cellStart_[b - 1];
  cellStart_[0] = 0;
}

}  // namespace drape
