// The spatial hash of self-collision (src/particle_hash.h): a query meets every particle whose box
// overlaps it exactly once, points and boxes alike, from wherever in a box particle's cells it starts.
// (The case fuzz/load_and_step_fuzz found, a box particle met twice where two of its cells share a
// bucket, is replayed from fuzz/corpus/load_and_step/self_collision_thick_small_cloth.json.)

#include "particle_hash.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "drape/simd.h"

namespace drape {
namespace {

TEST(ParticleHash, AQueryMeetsEachOverlappingParticleOnce) {
  // One fast particle whose box spans 5 x 5 x 4 cells, 100 cells in a table of 512 buckets (so some
  // share one), and 40 resting ones in a row beside it.
  std::vector<Vec3> positions{{0.0f, 0.0f, 0.0f}};
  std::vector<Aabb> boxes{{{0.0f, 0.0f, 0.0f}, {0.45f, 0.45f, 0.35f}}};
  for (int k = 0; k < 40; ++k) {
    const Vec3 p{-1.0f + 0.05f * static_cast<float>(k), 0.2f, 0.2f};
    positions.push_back(p);
    boxes.push_back({p - Vec3{0.01f, 0.01f, 0.01f}, p + Vec3{0.01f, 0.01f, 0.01f}});
  }
  const auto count = static_cast<std::uint32_t>(positions.size());
  ParticleHash hash;
  hash.reserve(count);
  hash.build(positions.data(), boxes.data(), count, 0.1f, 0.02f);
  // Queries starting in each of the fast particle's cells: a cell whose bucket holds another of its
  // cells would meet it twice.
  std::vector<Aabb> queries{{{-2.0f, -2.0f, -2.0f}, {2.0f, 2.0f, 2.0f}}, {{-0.5f, 0.0f, 0.0f}, {0.1f, 0.4f, 0.4f}}};
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      for (int k = 0; k < 4; ++k) {
        const Vec3 corner{0.1f * static_cast<float>(i) + 0.05f, 0.1f * static_cast<float>(j) + 0.05f,
                          0.1f * static_cast<float>(k) + 0.05f};
        queries.push_back({corner, corner + Vec3{0.3f, 0.3f, 0.3f}});
      }
    }
  }
  for (const Aabb& query : queries) {
    std::vector<int> met(count, 0);
    hash.forEachOverlap(query, [&](std::uint32_t k) { ++met[k]; });
    for (std::uint32_t k = 0; k < count; ++k) {
      ASSERT_EQ(met[k], boxes[k].overlaps(query) ? 1 : 0) << "particle " << k;
    }
  }
}

// With a mask (ParticleHash::build's `only`), the left-out particles are never met and the others
// exactly as without it: self-collision hashes only the particles near patches that are not quiet.
TEST(ParticleHash, AMaskLeavesOutItsParticlesAndNoOther) {
  std::vector<Vec3> positions;
  std::vector<Aabb> boxes;
  std::vector<std::uint8_t> only;
  for (int k = 0; k < 60; ++k) {
    const Vec3 p{0.03f * static_cast<float>(k % 10), 0.03f * static_cast<float>(k / 10), 0.0f};
    const float reach = k % 7 == 0 ? 0.2f : 0.01f;  // some fast particles, in several cells
    positions.push_back(p);
    boxes.push_back({p - Vec3{reach, reach, reach}, p + Vec3{reach, reach, reach}});
    only.push_back(k % 3 == 0 ? 0 : 1);
  }
  const auto count = static_cast<std::uint32_t>(positions.size());
  ParticleHash hash;
  hash.reserve(count);
  hash.build(positions.data(), boxes.data(), count, 0.05f, 0.02f, only.data());
  for (int q = 0; q < 20; ++q) {
    const Vec3 corner{0.015f * static_cast<float>(q) - 0.05f, 0.01f * static_cast<float>(q), -0.01f};
    const Aabb query{corner, corner + Vec3{0.05f, 0.05f, 0.02f}};
    std::vector<int> met(count, 0);
    hash.forEachOverlap(query, [&](std::uint32_t k) { ++met[k]; });
    for (std::uint32_t k = 0; k < count; ++k) {
      ASSERT_EQ(met[k], only[k] != 0 && boxes[k].overlaps(query) ? 1 : 0) << "particle " << k << ", query " << q;
    }
  }
}

// ParticleHash::overlapping scans each bucket a SIMD block at a time: at every level it meets the
// particles forEachOverlap meets, in the same order (self-collision's candidates follow that order),
// for point and box particles alike, the box ones' repeated entries met once, and the masked ones not
// at all.
TEST(ParticleHash, TheSimdScanMeetsWhatTheScalarQueryMeetsInItsOrder) {
  std::vector<Vec3> positions;
  std::vector<Aabb> boxes;
  std::vector<std::uint8_t> only;
  for (int k = 0; k < 400; ++k) {
    // A jittered block of points, 12 a cell along its rows so that buckets hold more than a block.
    const Vec3 p{0.004f * static_cast<float>(k % 40) + 0.0013f * static_cast<float>(k % 7),
                 0.01f * static_cast<float>(k / 40), 0.003f * static_cast<float>(k % 3)};
    const float reach = k % 23 == 0 ? 0.12f : 0.004f;  // fast particles with boxes over many cells
    positions.push_back(p);
    boxes.push_back({p - Vec3{reach, reach, 0.5f * reach}, p + Vec3{reach, 0.5f * reach, reach}});
    only.push_back(k % 11 == 0 ? 0 : 1);
  }
  const auto count = static_cast<std::uint32_t>(positions.size());
  ParticleHash hash;
  hash.reserve(count);
  // Cells of 5 cm in a table of 1,024 buckets: the fast particles' boxes share buckets.
  hash.build(positions.data(), boxes.data(), count, 0.05f, 0.008f, only.data());
  const SimdLevel detected = detectedSimdLevel();
  std::vector<std::uint32_t> out(count);
  for (int q = 0; q < 60; ++q) {
    const Vec3 corner{0.003f * static_cast<float>(q) - 0.02f, 0.0017f * static_cast<float>(q) - 0.01f, -0.01f};
    const Aabb query{corner, corner + Vec3{0.03f + 0.001f * static_cast<float>(q), 0.04f, 0.02f}};
    std::vector<std::uint32_t> expected;
    hash.forEachOverlap(query, [&](std::uint32_t k) { expected.push_back(k); });
    for (const SimdLevel level : {SimdLevel::Scalar, SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (static_cast<int>(level) > static_cast<int>(detected)) continue;
      setSimdLevel(level);
      const std::uint32_t found = hash.overlapping(query, out.data());
      setSimdLevel(detected);
      ASSERT_EQ(std::vector<std::uint32_t>(out.begin(), out.begin() + found), expected)
          << "query " << q << " at " << simdLevelName(level);
    }
    if (q == 0) {
      ASSERT_FALSE(expected.empty()) << "the query met nothing: nothing was tested";
    }
  }
}

}  // namespace
}  // namespace drape
