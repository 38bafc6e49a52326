// One fixed hash of every position after stepping each seed scene, the same for every thread count
// and every SIMD level this machine has (and, checked when the constants were taken, for gcc 12 and
// clang 14): the order of work is fixed, so the bytes are. A deliberate change to the solver updates
// the constants in the same commit; an accidental one fails here.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "test_support.h"

namespace {

constexpr int kSteps = 600;  // 10 s: every ball of both scenes has been fired and has landed

// FNV-1a over the bytes of every cloth particle's and live sphere's position, in world order.
std::uint64_t positionsHash(const drape::World& world) {
  std::uint64_t hash = 14695981039346656037ull;
  const auto add = [&](const float* values, std::size_t count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(values);
    for (std::size_t b = 0; b < count * sizeof(float); ++b) hash = (hash ^ bytes[b]) * 1099511628211ull;
  };
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothView view = world.cloth(drape::ClothId{static_cast<std::uint32_t>(c), 0});
    add(view.x.data(), view.x.size());
    add(view.y.data(), view.y.size());
    add(view.z.data(), view.z.size());
  }
  drape::SphereId live[64];
  const int count = world.liveSpheres(live);
  for (int k = 0; k < count; ++k) {
    const drape::Vec3 p = world.sphere(live[k]).position;
    const float values[3] = {p.x, p.y, p.z};
    add(values, 3);
  }
  return hash;
}

std::uint64_t hashAfterSteps(const std::string& scene, int threads, drape::SimdLevel level) {
  const drape_scene::SceneResult loaded =
      drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + scene);
  EXPECT_TRUE(loaded.ok()) << loaded.error;
  drape_scene::SceneWorld built = drape_scene::buildWorld(*loaded.scene);
  built.world.setThreads(threads);
  const drape::SimdLevel previous = drape::simdLevel();
  drape::setSimdLevel(level);
  for (int step = 0; step < kSteps; ++step) built.world.step();
  drape::setSimdLevel(previous);
  return positionsHash(built.world);
}

class DeterminismHash : public testing::TestWithParam<std::pair<const char*, std::uint64_t>> {};

TEST_P(DeterminismHash, IsTheFixedConstantForEveryThreadCountAndSimdLevel) {
  const auto [scene, expected] = GetParam();
  for (const drape::SimdLevel level : {drape::SimdLevel::Scalar, drape::SimdLevel::Avx2, drape::SimdLevel::Avx512}) {
    if (static_cast<int>(level) > static_cast<int>(drape::detectedSimdLevel())) continue;
    for (const int threads : {1, 2, 3}) {
      EXPECT_EQ(hashAfterSteps(scene, threads, level), expected)
          << scene << ", " << threads << " threads, " << drape::simdLevelName(level);
    }
  }
}

// The seed cloths are too small to be split between threads; this one (192 x 192: 12,288 particles for
// each of 3 threads) is, so its sweep, integration and bounds run on every thread the
// world has, and a ball hits it while it swings: contacts with a split cloth.
std::uint64_t largeClothHash(int threads, drape::SimdLevel level) {
  drape::WorldDef def = drape::test::makeWorldDef(10, 1);
  def.threads = threads;
  drape::World world(def);
  drape::ClothDef cloth = drape::test::makeCurtain(192, 2.0f, 2.0f, drape::PinPattern::FirstRowEnds);
  cloth.shear.compliance = 1e-7f;  // a compliant family too: XPBD multipliers
  world.addCloth(cloth);
  world.addSphere({{0.1f, 1.2f, 1.0f}, {0.0f, 0.0f, -15.0f}, 0.15f, 0.5f});
  const drape::SimdLevel previous = drape::simdLevel();
  drape::setSimdLevel(level);
  for (int step = 0; step < 30; ++step) world.step();
  drape::setSimdLevel(previous);
  return positionsHash(world);
}

TEST(DeterminismHash, ALargeClothSplitBetweenThreadsHasOneFixedHash) {
  constexpr std::uint64_t kExpected = 1828050623649496581u;
  for (const drape::SimdLevel level : {drape::SimdLevel::Scalar, drape::SimdLevel::Avx2, drape::SimdLevel::Avx512}) {
    if (static_cast<int>(level) > static_cast<int>(drape::detectedSimdLevel())) continue;
    for (const int threads : {1, 2, 3}) {
      EXPECT_EQ(largeClothHash(threads, level), kExpected) << threads << " threads, " << drape::simdLevelName(level);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, DeterminismHash,
                         testing::Values(std::pair{"hanging.json", std::uint64_t{4734669328142953821u}},
                                         std::pair{"net.json", std::uint64_t{2653775249954800525u}}));

}  // namespace
