#include "particle_hash.h"

#include <algorithm>
#include <bit>
#include <cfloat>

#include "drape/simd.h"

#if defined(__x86_64__) || defined(_M_X64)
#define DRAPE_X86_64 1
#include <immintrin.h>
#endif

namespace drape {
namespace {

// Entries per particle the arrays hold: one each, and room for fast particles' boxes besides.
constexpr std::uint32_t kEntriesPerParticle = 4;
// The widest SIMD block the scans read past a bucket's end (its lanes are masked off).
constexpr std::size_t kBlock = 16;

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
  // Padded and filled, so that a block past the last bucket reads numbers (masked off).
  entryKey_ = AlignedArray<std::uint32_t>(entries + kBlock);
  for (AlignedArray<float>* side : {&entryMinX_, &entryMinY_, &entryMinZ_, &entryMaxX_, &entryMaxY_, &entryMaxZ_}) {
    *side = AlignedArray<float>(entries + kBlock);
  }
  for (AlignedArray<std::int32_t>* side : {&entryCellX_, &entryCellY_, &entryCellZ_}) {
    *side = AlignedArray<std::int32_t>(entries + kBlock);
  }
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
  layOutEntries(bucketCount);
}

void ParticleHash::layOutEntries(std::size_t bucketCount) {
  for (std::size_t b = 0; b < bucketCount; ++b) {
    for (std::uint32_t e = cellStart_[b]; e < cellStart_[b + 1]; ++e) {
      const std::uint32_t entry = entries_[e];
      const std::uint32_t k = entry & ~kBoxEntry;
      const bool repeat = (entry & kBoxEntry) != 0 && e > cellStart_[b] && entries_[e - 1] == entry;
      const Aabb box = repeat ? Aabb{{FLT_MAX, FLT_MAX, FLT_MAX}, {-FLT_MAX, -FLT_MAX, -FLT_MAX}} : boxes_[k];
      entryKey_[e] = k;
      entryMinX_[e] = box.min.x;
      entryMinY_[e] = box.min.y;
      entryMinZ_[e] = box.min.z;
      entryMaxX_[e] = box.max.x;
      entryMaxY_[e] = box.max.y;
      entryMaxZ_[e] = box.max.z;
      const Cell cell = (entry & kBoxEntry) != 0 ? Cell{kBoxCell, kBoxCell, kBoxCell} : cellOf(positions_[k]);
      entryCellX_[e] = cell.x;
      entryCellY_[e] = cell.y;
      entryCellZ_[e] = cell.z;
    }
  }
}

bool ParticleHash::beginsHere(std::uint32_t e, const Aabb& box, Cell here) const {
  const Vec3 start{std::max(entryMinX_[e], box.min.x), std::max(entryMinY_[e], box.min.y),
                   std::max(entryMinZ_[e], box.min.z)};
  return cellOf(start) == here;
}

#ifdef DRAPE_X86_64

__attribute__((target("avx512f"))) std::uint32_t ParticleHash::overlappingAvx512(const Aabb& box,
                                                                                 std::uint32_t* out) const {
  std::uint32_t found = 0;
  if (bucketMask_ == 0) return found;
  const Vec3 grow{pointReach_, pointReach_, pointReach_};
  const Cell low = cellOf(box.min - grow), high = cellOf(box.max + grow);
  const __m512 loX = _mm512_set1_ps(box.min.x), loY = _mm512_set1_ps(box.min.y), loZ = _mm512_set1_ps(box.min.z);
  const __m512 hiX = _mm512_set1_ps(box.max.x), hiY = _mm512_set1_ps(box.max.y), hiZ = _mm512_set1_ps(box.max.z);
  const __m512i boxCell = _mm512_set1_epi32(kBoxCell);
  for (int x = low.x; x <= high.x; ++x) {
    const __m512i hereX = _mm512_set1_epi32(x);
    for (int y = low.y; y <= high.y; ++y) {
      const __m512i hereY = _mm512_set1_epi32(y);
      for (int z = low.z; z <= high.z; ++z) {
        const __m512i hereZ = _mm512_set1_epi32(z);
        const std::uint32_t bucket = bucketOf({x, y, z});
        const std::uint32_t end = cellStart_[bucket + 1];
        for (std::uint32_t e = cellStart_[bucket]; e < end; e += 16) {
          const std::uint32_t left = end - e;
          const auto lanes = static_cast<__mmask16>(left >= 16 ? 0xFFFFu : (1u << left) - 1u);
          // reach.overlaps(box), as forEachOverlap.
          __mmask16 overlap = _mm512_mask_cmp_ps_mask(lanes, _mm512_loadu_ps(entryMinX_.data() + e), hiX, _CMP_LE_OQ);
          overlap &= _mm512_cmp_ps_mask(loX, _mm512_loadu_ps(entryMaxX_.data() + e), _CMP_LE_OQ);
          overlap &= _mm512_cmp_ps_mask(_mm512_loadu_ps(entryMinY_.data() + e), hiY, _CMP_LE_OQ);
          overlap &= _mm512_cmp_ps_mask(loY, _mm512_loadu_ps(entryMaxY_.data() + e), _CMP_LE_OQ);
          overlap &= _mm512_cmp_ps_mask(_mm512_loadu_ps(entryMinZ_.data() + e), hiZ, _CMP_LE_OQ);
          overlap &= _mm512_cmp_ps_mask(loZ, _mm512_loadu_ps(entryMaxZ_.data() + e), _CMP_LE_OQ);
          if (overlap == 0) continue;
          const __m512i cellX = _mm512_loadu_si512(entryCellX_.data() + e);
          __mmask16 pass = overlap & _mm512_cmpeq_epi32_mask(cellX, hereX);
          pass &= _mm512_cmpeq_epi32_mask(_mm512_loadu_si512(entryCellY_.data() + e), hereY);
          pass &= _mm512_cmpeq_epi32_mask(_mm512_loadu_si512(entryCellZ_.data() + e), hereZ);
          // Box particles' entries (few: fast ones), one at a time.
          for (unsigned bits = overlap & _mm512_cmpeq_epi32_mask(cellX, boxCell); bits != 0; bits &= bits - 1) {
            const auto lane = static_cast<unsigned>(__builtin_ctz(bits));
            if (beginsHere(e + lane, box, {x, y, z})) pass |= static_cast<__mmask16>(1u << lane);
          }
          _mm512_mask_compressstoreu_epi32(out + found, pass, _mm512_loadu_si512(entryKey_.data() + e));
          found += static_cast<std::uint32_t>(__builtin_popcount(pass));
        }
      }
    }
  }
  _mm256_zeroupper();  // (nearby_filter.cpp says why)
  return found;
}

__attribute__((target("avx2"))) std::uint32_t ParticleHash::overlappingAvx2(const Aabb& box, std::uint32_t* out) const {
  std::uint32_t found = 0;
  if (bucketMask_ == 0) return found;
  const Vec3 grow{pointReach_, pointReach_, pointReach_};
  const Cell low = cellOf(box.min - grow), high = cellOf(box.max + grow);
  const __m256 loX = _mm256_set1_ps(box.min.x), loY = _mm256_set1_ps(box.min.y), loZ = _mm256_set1_ps(box.min.z);
  const __m256 hiX = _mm256_set1_ps(box.max.x), hiY = _mm256_set1_ps(box.max.y), hiZ = _mm256_set1_ps(box.max.z);
  const __m256i boxCell = _mm256_set1_epi32(kBoxCell);
  for (int x = low.x; x <= high.x; ++x) {
    const __m256i hereX = _mm256_set1_epi32(x);
    for (int y = low.y; y <= high.y; ++y) {
      const __m256i hereY = _mm256_set1_epi32(y);
      for (int z = low.z; z <= high.z; ++z) {
        const __m256i hereZ = _mm256_set1_epi32(z);
        const std::uint32_t bucket = bucketOf({x, y, z});
        const std::uint32_t end = cellStart_[bucket + 1];
        for (std::uint32_t e = cellStart_[bucket]; e < end; e += 8) {
          const std::uint32_t left = end - e;
          const unsigned lanes = left >= 8 ? 0xFFu : (1u << left) - 1u;
          __m256 overlap = _mm256_cmp_ps(_mm256_loadu_ps(entryMinX_.data() + e), hiX, _CMP_LE_OQ);
          overlap = _mm256_and_ps(overlap, _mm256_cmp_ps(loX, _mm256_loadu_ps(entryMaxX_.data() + e), _CMP_LE_OQ));
          overlap = _mm256_and_ps(overlap, _mm256_cmp_ps(_mm256_loadu_ps(entryMinY_.data() + e), hiY, _CMP_LE_OQ));
          overlap = _mm256_and_ps(overlap, _mm256_cmp_ps(loY, _mm256_loadu_ps(entryMaxY_.data() + e), _CMP_LE_OQ));
          overlap = _mm256_and_ps(overlap, _mm256_cmp_ps(_mm256_loadu_ps(entryMinZ_.data() + e), hiZ, _CMP_LE_OQ));
          overlap = _mm256_and_ps(overlap, _mm256_cmp_ps(loZ, _mm256_loadu_ps(entryMaxZ_.data() + e), _CMP_LE_OQ));
          const unsigned overlapBits = static_cast<unsigned>(_mm256_movemask_ps(overlap)) & lanes;
          if (overlapBits == 0) continue;
          const __m256i cellX = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(entryCellX_.data() + e));
          __m256i point = _mm256_cmpeq_epi32(cellX, hereX);
          point = _mm256_and_si256(
              point,
              _mm256_cmpeq_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(entryCellY_.data() + e)), hereY));
          point = _mm256_and_si256(
              point,
              _mm256_cmpeq_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(entryCellZ_.data() + e)), hereZ));
          unsigned pass = overlapBits & static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(point)));
          const unsigned boxBits =
              overlapBits &
              static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(cellX, boxCell))));
          for (unsigned bits = boxBits; bits != 0; bits &= bits - 1) {
            const auto lane = static_cast<unsigned>(__builtin_ctz(bits));
            if (beginsHere(e + lane, box, {x, y, z})) pass |= 1u << lane;
          }
          for (; pass != 0; pass &= pass - 1) out[found++] = entryKey_[e + static_cast<unsigned>(__builtin_ctz(pass))];
        }
      }
    }
  }
  _mm256_zeroupper();
  return found;
}

#endif

std::uint32_t ParticleHash::overlapping(const Aabb& box, std::uint32_t* out) const {
#ifdef DRAPE_X86_64
  switch (simdLevel()) {
    case SimdLevel::Avx512:
      return overlappingAvx512(box, out);
    case SimdLevel::Avx2:
      return overlappingAvx2(box, out);
    case SimdLevel::Scalar:
      break;
  }
#endif
  std::uint32_t found = 0;
  forEachOverlap(box, [&](std::uint32_t k) { out[found++] = k; });
  return found;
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
