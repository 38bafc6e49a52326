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

bool ParticleHash::isPoint(std::uint32_t k) const { return reachFrom(boxes_[k], positions_[k]) <= pointLimit_; }

std::uint64_t ParticleHash::entriesNeeded(const Aabb* boxes, std::uint32_t count) const {
  std::uint64_t needed = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    if (isPoint(k)) {
      ++needed;
      continue;
    }
    const Cell low = cellOf(boxes[k].min), high = cellOf(boxes[k].max);
    needed += static_cast<std::uint64_t>(high.x - low.x + 1) * static_cast<std::uint64_t>(high.y - low.y + 1) *
              static_cast<std::uint64_t>(high.z - low.z + 1);
  }
  return needed;
}

void ParticleHash::build(const Vec3* positions, const Aabb* boxes, std::uint32_t count, float cell, float pointReach) {
  positions_ = positions;
  boxes_ = boxes;
  pointLimit_ = pointReach;
  cell_ = cell;
  inverseCell_ = 1.0f / cell_;
  // Fast particles' boxes may need more entries than there is room for: larger cells need fewer.
  // (Boxes of a non-finite state span the clamped range whatever the cell: give up after a while.)
  for (int doubling = 0; doubling < 32 && entriesNeeded(boxes, count) > entries_.size(); ++doubling) {
    cell_ *= 2.0f;
    inverseCell_ = 1.0f / cell_;
  }
  pointReach_ = 0.0f;
  for (std::uint32_t k = 0; k < count; ++k) {
    if (isPoint(k)) pointReach_ = std::max(pointReach_, reachFrom(boxes[k], positions[k]));
  }
  const std::size_t bucketCount = bucketsFor(count);
  bucketMask_ = static_cast<std::uint32_t>(bucketCount - 1);
  std::fill(cellStart_.data(), cellStart_.data() + bucketCount + 1, 0u);
  std::uint32_t pending = 0;
  const auto add = [&](Cell c, std::uint32_t key) {
    if (pending == entries_.size()) return;  // only in a non-finite state
    const std::uint32_t bucket = bucketOf(c);
    pendingBucket_[pending] = bucket;
    pendingKey_[pending] = key;
    ++pending;
    ++cellStart_[bucket + 1];
  };
  for (std::uint32_t k = 0; k < count; ++k) {
    if (isPoint(k)) {
      add(cellOf(positions[k]), k);
      continue;
    }
    const Cell low = cellOf(boxes[k].min), high = cellOf(boxes[k].max);
    for (int x = low.x; x <= high.x; ++x) {
      for (int y = low.y; y <= high.y; ++y) {
        for (int z = low.z; z <= high.z; ++z) add({x, y, z}, k | kBoxEntry);
      }
    }
  }
  for (std::size_t b = 0; b < bucketCount; ++b) cellStart_[b + 1] += cellStart_[b];
  // Place entries; cellStart_[b] walks forward while filling and is restored afterwards.
  for (std::uint32_t e = 0; e < pending; ++e) entries_[cellStart_[pendingBucket_[e]]++] = pendingKey_[e];
  for (std::size_t b = bucketCount; b > 0; --b) cellStart_[b] = cellStart_[b - 1];
  cellStart_[0] = 0;
}

}  // namespace drape
