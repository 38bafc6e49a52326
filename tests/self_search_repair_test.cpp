// Self-collision's repaired searches (src/self_collision.h, repairSelfSearch): a search over several
// steps whose prediction a few particles stray from is searched again round them alone, and its
// candidates must then hold every pair a fresh search from there would find. Two corrugated sheets
// (no patch of them smooth, so every patch is searched and hashed) lie 2.5 thicknesses apart, too
// far for the search to list their pairs; one particle of the upper sheet then strays down towards
// the lower one, whose triangles it may now reach, though none of their corners strayed. Then a
// second particle strays while the first keeps to its fresh prediction: the search's hash still
// holds the first where it was predicted at first, so the repair must look at it besides.

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <span>
#include <tuple>
#include <vector>

#include "cloth.h"
#include "self_collision.h"
#include "test_support.h"

namespace drape {
namespace {

constexpr int kResolution = 16;
constexpr float kSize = 0.3f;
constexpr float kThickness = 0.01f;
constexpr float kGap =
    4.0f * kThickness;  // between the sheets (2.6 thicknesses across the slopes): beyond the search's reach
constexpr float kSubstep = 1.0f / 240.0f;
constexpr float kHorizon = 16.0f;  // substeps: a search spanning 4 steps of 4
constexpr float kSkin = 0.375f;    // thicknesses, as World's spans

// A sheet at height `height`, corrugated along x with a triangle wave of 4 cells and slopes of about
// 50 degrees, lying still.
Cloth corrugatedSheet(float height) {
  ClothDef def = test::makeSheet(kResolution, kSize, height, PinPattern::None);
  def.thickness = kThickness;
  def.selfCollision = true;
  Cloth cloth = makeCloth(def);
  const float cell = kSize / static_cast<float>(kResolution - 1);
  ParticleArrays& p = cloth.particles;
  for (int j = 0; j < kResolution; ++j) {
    for (int i = 0; i < kResolution; ++i) {
      const int k = j * kResolution + i;
      const int phase = i % 4;
      const float rise = static_cast<float>(phase <= 2 ? phase : 4 - phase) * 1.2f * cell;
      p.y[k] = height + rise;
      p.previousY[k] = p.y[k];
    }
  }
  return cloth;
}

// Moves particle k of a cloth by `by`, with the displacement `velocity` (x - x_prev) now.
void stray(Cloth& cloth, std::uint32_t k, Vec3 by, Vec3 velocity) {
  ParticleArrays& p = cloth.particles;
  p.x[k] += by.x, p.y[k] += by.y, p.z[k] += by.z;
  p.previousX[k] = p.x[k] - velocity.x, p.previousY[k] = p.y[k] - velocity.y, p.previousZ[k] = p.z[k] - velocity.z;
}

using Pair = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;

std::set<Pair> pairsOf(const SelfCollision& state) {
  std::set<Pair> pairs;
  for (std::uint32_t i = 0; i < state.contactCount; ++i) {
    const SelfContact& c = state.contacts[i];
    pairs.insert({c.triangleCloth, c.triangle, c.particleCloth, c.particle});
  }
  return pairs;
}

void noWake(void*, std::uint32_t) {}

// The pairs a fresh search from the cloths as they are finds over the rest of the horizon.
std::set<Pair> freshPairs(std::vector<Cloth> cloths, float rest) {
  SelfCollision fresh;
  reserveSelfCollision(fresh, cloths);
  findSelfContacts(cloths, fresh, rest, 0.0f, false, SelfSearchForces{{}, {}, false, kSubstep}, noWake, nullptr);
  return pairsOf(fresh);
}

// How many of the fresh search's pairs the repaired list lacks.
int missing(const std::set<Pair>& repaired, const std::set<Pair>& fresh) {
  int count = 0;
  for (const Pair& pair : fresh) count += repaired.count(pair) == 0 ? 1 : 0;
  return count;
}

TEST(SelfSearchRepair, ARepairHoldsEveryPairAFreshSearchFinds) {
  std::vector<Cloth> cloths;
  cloths.push_back(corrugatedSheet(0.0f));
  cloths.push_back(corrugatedSheet(kGap));
  SelfCollision state;
  reserveSelfCollision(state, cloths);
  findSelfContacts(cloths, state, kHorizon, kSkin, true, SelfSearchForces{{}, {}, false, kSubstep}, noWake, nullptr);
  ASSERT_TRUE(state.hashedAll);
  ASSERT_FALSE(state.overflowed);
  // The sheets lie too far apart for the search: none of their pairs is listed.
  for (const Pair& pair : pairsOf(state)) ASSERT_EQ(std::get<0>(pair), std::get<2>(pair));
  const std::uint32_t centre = kResolution / 2 * kResolution + kResolution / 2;
  // 4 substeps on, the upper sheet's centre has gone 1.5 thicknesses down and moves on down.
  float elapsed = 4.0f;
  stray(cloths[1], centre, {0.0f, -2.5f * kThickness, 0.0f}, {0.0f, -0.1f * kThickness, 0.0f});
  ASSERT_TRUE(repairSelfSearch(cloths, state, elapsed));
  std::set<Pair> fresh = freshPairs(cloths, kHorizon - elapsed);
  bool meetsLower = false;
  for (const Pair& pair : fresh) meetsLower = meetsLower || (std::get<0>(pair) == 0 && std::get<3>(pair) == centre);
  ASSERT_TRUE(meetsLower) << "the strayed particle reaches none of the lower sheet's triangles: nothing is tested";
  EXPECT_EQ(missing(pairsOf(state), fresh), 0) << "of " << fresh.size();
  // 4 more: the centre went on as predicted afresh; a particle beside it strays down too.
  elapsed = 8.0f;
  stray(cloths[1], centre, {0.0f, -0.4f * kThickness, 0.0f}, {0.0f, -0.1f * kThickness, 0.0f});
  stray(cloths[1], centre + 3, {0.0f, -2.5f * kThickness, 0.0f}, {0.0f, -0.1f * kThickness, 0.0f});
  ASSERT_TRUE(repairSelfSearch(cloths, state, elapsed));
  fresh = freshPairs(cloths, kHorizon - elapsed);
  EXPECT_EQ(missing(pairsOf(state), fresh), 0) << "of " << fresh.size();
  // 4 more: a particle of the lower sheet is yanked 10 thicknesses up, through the upper one, so far
  // that where it may go no longer meets its own patches: their triangles, which now cut through the
  // upper sheet, are searched again because it is their corner.
  elapsed = 12.0f;
  stray(cloths[1], centre, {0.0f, -0.4f * kThickness, 0.0f}, {0.0f, -0.1f * kThickness, 0.0f});
  stray(cloths[1], centre + 3, {0.0f, -0.4f * kThickness, 0.0f}, {0.0f, -0.1f * kThickness, 0.0f});
  stray(cloths[0], centre - 2, {0.0f, 10.0f * kThickness, 0.0f}, {});
  ASSERT_TRUE(repairSelfSearch(cloths, state, elapsed));
  fresh = freshPairs(cloths, kHorizon - elapsed);
  EXPECT_EQ(missing(pairsOf(state), fresh), 0) << "of " << fresh.size();
}

}  // namespace
}  // namespace drape
