#include "particle_hash.h"

#include <algorithm>
#include <bit>

namespace drape {
namespace {

// Entries per particle the arrays hold: one each, and room for fast particles' boxes besides.
constexpr std::uint32_t kEntriesPerParticle = 4;

// How far a box reaches from a point inside it.
float reachFrom(const Aabb& box, Vec3 p) {
  return std::max(
      {p.x - box.min.x, p.y - box.min.y, p.z - box.min.z, box.max.x - p.x, box.max.y - p.y, box.max.z - p.z});
}

// Eight buckets a particle (at least 16): few cells share one, so a query meets few entries of
// cells it does not cover. reserve and build both size by it (a world of one patch once wrote past
// the table, found by fuzz/load_and_step_fuzz).
std::size_t bucketsFor(std::uint32_t particles) {
  return std::bit_ceil(std::max<std::size_t>(2 * static_cast<std::size_t>(particles), 16));
}

}  // namespace

void ParticleHash::reserve(std::uint32_t particles) {
  const std::size_t entries = static_cast<std::size_t>(std::max(particles, 1u)) * kEntriesPerParticle;
  cellStart_ = AlignedArray<std::uint32_t>(bucketsFor(particles) + 1);
  entries_ = AlignedArray<std::uint32_t>(entries, Unfilled{});
  pendingBucket_ = AlignedArray<std::uint32_t>(entries, Unfilled{});
  pendingKey_ = AlignedArray<std::uint32_t>(entries, Unfilled{});
}

void ParticleHash::build(const Vec3* positions, const Aabb* boxes, std::uint32_t count, float cell, float pointReach,
                         const std::uint8_t* only) {
  positions_ = positions;
  boxes_ = boxes;
  pointLimit_ = pointReach;
  cell_ = cell;
  inverseCell_ = 1.0f / cell_;
  const std::size_t bucketCount = bucketsFor(count);
  bucketMask_ = static_cast<std::uint32_t>(bucketCount - 1);
  // Fast particles' boxes may need more entries than there is room for: larger cells need fewer.
  // (Boxes of a non-finite state span the clamped range whatever the cell: give up after a while.)
  std::uint32_t pending = 0;
  for (int doubling = 0; doubling <= 32; ++doubling) {
    if (collectEntries(count, only, pending) || doubling == 32) break;
    cell_ *= 2.0f;
    inverseCell_ = 1.0f / cell_;
  }
  std::fill(cellStart_.data(), cellStart_.data() + bucketCount + 1, 0u);
  for (std::uint32_t e = 0; e < pending; ++e) ++cellStart_[pendingBucket_[e] + 1];
  for (std::size_t b = 0; b < bucketCount; ++b) cellStart_[b + 1] += cellStart_[b];
  // Place entries; cellStart_[b] walks forward while filling and is restored afterwards.
  for (std::uint32_t e = 0; e < pending; ++e) entries_[cellStart_[pendingBucket_[e]]++] = pendingKey_[e];
  for (std::size_t b = bucketCount; b > 0; --b) cellStart_[b] = cellStart_[b - 1];
  cellStart_[0] = 0;
}

bool ParticleHash::collectEntries(std::uint32_t count, const std::uint8_t* only, std::uint32_t& pending) {
  pending = 0;
  pointReach_ = 0.0f;
  const auto room = static_cast<std::uint32_t>(entries_.size());
  for (std::uint32_t k = 0; k < count; ++k) {
    if (only != nullptr && only[k] == 0) continue;
    const float reach = reachFrom(boxes_[k], positions_[k]);
    if (reach <= pointLimit_) {
      pointReach_ = std::max(pointReach_, reach);
      if (pending == room) return false;
      pendingBucket_[pending] = bucketOf(cellOf(positions_[k]));
      pendingKey_[pending++] = k;
      continue;
    }
    const Cell low = cellOf(boxes_[k].min), high = cellOf(boxes_[k].max);
    const std::uint64_t cells = static_cast<std::uint64_t>(high.x - low.x + 1) *
                                static_cast<std::uint64_t>(high.y - low.y + 1) *
                                static_cast<std::uint64_t>(high.z - low.z + 1);
    if (cells > room - pending) return false;
    for (int x = low.x; x <= high.x; ++x) {
      for (int y = low.y; y <= high.y; ++y) {
        for (int z = low.z; z <= high.z; ++z) {
          pendingBucket_[pending] = bucketOf({x, y, z});
          pendingKey_[pending++] = k | kBoxEntry;
        }
      }
    }
  }
  return true;
}

}  // namespace drape
