#pragma once
// The spatial hash of self-collision (self_collision.h): particles by the cell of their position
// (Teschner et al. 2003), each with a box of where it may reach in the step. A particle whose box is
// that reaches little from its position goes in once, at its position's cell; one with a larger box
// (a fast one) goes in every cell its box overlaps. A query with a box visits the cells of that box grown by a cell,
// so it meets every particle whose box overlaps it exactly once: a point entry in its one cell, a box
// entry only in the cell where the two boxes' overlap begins. (A query box grows by how far the point
// particles' boxes reach from their positions.) Cells somewhat smaller than a query keep the entries
// a query meets close to those that overlap it. Filled by counting sort into arrays
// sized up front (reserve): building and querying never allocate.

#include <cmath>
#include <cstdint>
#include <span>

#include "aligned_array.h"
#include "drape/math.h"

namespace drape {

class ParticleHash {
 public:
  // Room for `particles` particles (and for box entries, kEntriesPerParticle per particle in all).
  void reserve(std::uint32_t particles);

  // Inserts particles 0 .. count - 1 at positions[k] with reach boxes[k], in cells of at least
  // `cell` metres (larger if the box entries would not fit). A particle whose box reaches no farther
  // than pointReach from its position is a point entry; any other, a box entry. With `only`, the
  // particles k with only[k] == 0 are left out.
  void build(const Vec3* positions, const Aabb* boxes, std::uint32_t count, float cell, float pointReach,
             const std::uint8_t* only = nullptr);

  // Calls visit(k) once for every particle whose box overlaps `box`, in a fixed order: never twice,
  // even where a box particle's cells share a bucket (fuzz/load_and_step_fuzz found a patch's query
  // meeting a particle twice and overrunning the list sized for each once).
  template <typename Visit>
  void forEachOverlap(const Aabb& box, Visit&& visit) const;

  // The same particles in the same order, written to `out` (room for every particle built; returns
  // how many): each bucket's entries tested a SIMD block at a time, where the machine has them.
  std::uint32_t overlapping(const Aabb& box, std::uint32_t* out) const;

 private:
  struct Cell {
    int x = 0, y = 0, z = 0;
    friend bool operator==(Cell, Cell) = default;
  };
  int coordinate(float value) const {
    const float cell = std::floor(value * inverseCell_);
    if (!(cell >= -kFarthestCell)) return -static_cast<int>(kFarthestCell);  // NaN goes lowest
    return cell <= kFarthestCell ? static_cast<int>(cell) : static_cast<int>(kFarthestCell);
  }
  Cell cellOf(Vec3 p) const { return {coordinate(p.x), coordinate(p.y), coordinate(p.z)}; }
  std::uint32_t bucketOf(Cell c) const {
    const auto h = (static_cast<std::uint32_t>(c.x) * 73856093u) ^ (static_cast<std::uint32_t>(c.y) * 19349663u) ^
                   (static_cast<std::uint32_t>(c.z) * 83492791u);
    return h & bucketMask_;
  }
  // Writes the entries (bucket and key, in the particles' order) of every particle that `only` keeps
  // to the pending arrays at this cell size: false when they do not fit.
  bool collectEntries(std::uint32_t count, const std::uint8_t* only, std::uint32_t& pending);
  // Lays the placed entries out by side for the SIMD scans (entryKey and the rest below).
  void layOutEntries(std::size_t bucketCount);
#if defined(__x86_64__) || defined(_M_X64)
  std::uint32_t overlappingAvx512(const Aabb& box, std::uint32_t* out) const;
  std::uint32_t overlappingAvx2(const Aabb& box, std::uint32_t* out) const;
#endif
  // Whether a box particle's entry at `here` is where its overlap with `box` begins (forEachOverlap's
  // test).
  bool beginsHere(std::uint32_t e, const Aabb& box, Cell here) const;

  static constexpr float kFarthestCell = 1 << 20;
  static constexpr std::uint32_t kBoxEntry = 1u << 31;  // set on the key of a box particle's entries

  AlignedArray<std::uint32_t> cellStart_;  // bucket b holds entries [cellStart_[b], cellStart_[b + 1])
  AlignedArray<std::uint32_t> entries_;    // particle keys (kBoxEntry for a box particle), by bucket
  AlignedArray<std::uint32_t> pendingBucket_, pendingKey_;
  // The entries by side, in their order (padded by a SIMD block): the particle, its box (empty for
  // a box particle's entry that repeats the one before it in its bucket: met once only), and the
  // cell of a point particle's position (kBoxCell for a box particle's entry).
  AlignedArray<std::uint32_t> entryKey_;
  AlignedArray<float> entryMinX_, entryMinY_, entryMinZ_, entryMaxX_, entryMaxY_, entryMaxZ_;
  AlignedArray<std::int32_t> entryCellX_, entryCellY_, entryCellZ_;
  static constexpr std::int32_t kBoxCell = INT32_MIN;  // below every clamped coordinate
  const Vec3* positions_ = nullptr;
  const Aabb* boxes_ = nullptr;
  std::uint32_t bucketMask_ = 0;
  float cell_ = 1.0f, inverseCell_ = 1.0f;
  float pointLimit_ = 0.0f;  // farthest a point particle's box may reach from its position
  float pointReach_ = 0.0f;  // farthest a point particle's box reaches from its position
};

template <typename Visit>
void ParticleHash::forEachOverlap(const Aabb& box, Visit&& visit) const {
  if (bucketMask_ == 0) return;
  const Vec3 grow{pointReach_, pointReach_, pointReach_};
  const Cell low = cellOf(box.min - grow), high = cellOf(box.max + grow);
  for (int x = low.x; x <= high.x; ++x) {
    for (int y = low.y; y <= high.y; ++y) {
      for (int z = low.z; z <= high.z; ++z) {
        const Cell here{x, y, z};
        const std::uint32_t bucket = bucketOf(here);
        for (std::uint32_t e = cellStart_[bucket]; e < cellStart_[bucket + 1]; ++e) {
          const std::uint32_t entry = entries_[e];
          const std::uint32_t k = entry & ~kBoxEntry;
          const Aabb& reach = boxes_[k];
          if (!reach.overlaps(box)) continue;
          if ((entry & kBoxEntry) == 0) {
            if (!(cellOf(positions_[k]) == here)) continue;  // another cell's, sharing the bucket
          } else {
            // A box particle's cells that share a bucket leave it there more than once, side by side
            // (it inserts its cells one after another, and the sort keeps their order): once only.
            if (e > cellStart_[bucket] && entries_[e - 1] == entry) continue;
            const Vec3 start{std::max(reach.min.x, box.min.x), std::max(reach.min.y, box.min.y),
                             std::max(reach.min.z, box.min.z)};
            if (!(cellOf(start) == here)) continue;  // met in the cell where the overlap begins
          }
          visit(k);
        }
      }
    }
  }
}

}  // namespace drape
