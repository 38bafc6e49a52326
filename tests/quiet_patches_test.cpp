// Self-collision's quiet patches (src/quiet_patches.h): a flat cloth lying still is quiet everywhere,
// whatever its resolution and thickness (patches meeting at a corner where the triangles' diagonals
// run the other way share no particle, but touch: they are neighbours, and must not make each other
// look reachable), and a fold brings patches that lie apart at rest together, which keeps them from
// being quiet and makes the patches round them reached (QuietPatches::reached, the search's hash).

#include "quiet_patches.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "boxes.h"
#include "cloth.h"
#include "test_support.h"

namespace drape {
namespace {

// The bounds of a cloth whose particles stand still where they are, as self-collision makes them for
// a step (self_collision.cpp: a resting particle's sweep is its point grown by a quarter thickness).
struct StillBounds {
  std::vector<Vec3> position, move;
  std::vector<float> headingX, headingY, headingZ, slack;
  ParticleBounds bounds;

  explicit StillBounds(const Cloth& cloth) {
    const std::size_t n = cloth.particles.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 x{cloth.particles.x[k], cloth.particles.y[k], cloth.particles.z[k]};
      position.push_back(x);
      move.push_back({});
      headingX.push_back(x.x);
      headingY.push_back(x.y);
      headingZ.push_back(x.z);
      slack.push_back(0.25f * cloth.thickness);
    }
    bounds = {position.data(), move.data(),     slack.data(),   headingX.data(),
              headingY.data(), headingZ.data(), cloth.thickness};
  }
};

int quietCount(const QuietPatches& patches) {
  int quiet = 0;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) quiet += patches.quiet[p] ? 1 : 0;
  return quiet;
}

TEST(QuietPatches, AFlatClothLyingStillIsQuietEverywhere) {
  for (int resolution : {8, 17, 32, 45, 64, 97, 128}) {
    for (float thickness : {0.002f, 0.01f, 0.03f}) {
      ClothDef def = test::makeSheet(resolution, 2.0f, 1.0f, PinPattern::None);
      def.thickness = thickness;
      std::vector<Cloth> cloths;
      cloths.push_back(makeCloth(def));
      const std::vector<std::uint32_t> clothFirst{0};
      QuietPatches patches;
      reserveQuietPatches(patches, cloths, clothFirst);
      const StillBounds still(cloths[0]);
      findQuietPatches(patches, cloths, clothFirst, still.bounds);
      ASSERT_GT(patches.patchCount, 0u);
      EXPECT_EQ(quietCount(patches), static_cast<int>(patches.patchCount))
          << resolution << " x " << resolution << ", thickness " << thickness;
    }
  }
}

TEST(QuietPatches, AClothFoldedFlatOnItselfIsNotQuietWhereItsLayersMeet) {
  ClothDef def = test::makeSheet(48, 2.0f, 1.0f, PinPattern::None);
  def.thickness = 0.01f;
  std::vector<Cloth> cloths;
  cloths.push_back(makeCloth(def));
  Cloth& cloth = cloths[0];
  // Fold the half beyond x = 0.2 back over the rest, 1.5 thicknesses above it.
  for (std::size_t k = 0; k < cloth.particles.size(); ++k) {
    if (cloth.particles.x[k] > 0.2f) {
      cloth.particles.x[k] = 0.4f - cloth.particles.x[k];
      cloth.particles.y[k] += 1.5f * def.thickness;
    }
  }
  const std::vector<std::uint32_t> clothFirst{0};
  QuietPatches patches;
  reserveQuietPatches(patches, cloths, clothFirst);
  const StillBounds still(cloth);
  findQuietPatches(patches, cloths, clothFirst, still.bounds);
  // The folded layer lies over the cloth from x = -0.6 to 0.2: the patches there, on either layer,
  // are not quiet; those of the single layer farther out (x < -0.7) are.
  int overlapped = 0, overlappedQuiet = 0, single = 0, singleQuiet = 0;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    const float x = patches.centre[p].x;
    if (x > -0.5f && x < 0.1f) {
      ++overlapped;
      overlappedQuiet += patches.quiet[p] ? 1 : 0;
    } else if (x < -0.7f) {
      ++single;
      singleQuiet += patches.quiet[p] ? 1 : 0;
    }
  }
  ASSERT_GT(overlapped, 0);
  ASSERT_GT(single, 0);
  EXPECT_EQ(overlappedQuiet, 0);
  EXPECT_EQ(singleQuiet, single);
  // The search of the patches that are not quiet meets particles of those and of every patch whose
  // box overlaps one of theirs: all of them are reached, and the single layer's far end is not.
  int reachedFar = 0;
  for (std::uint32_t p = 0; p < patches.patchCount; ++p) {
    bool near = !patches.quiet[p];
    for (std::uint32_t q = 0; q < patches.patchCount && !near; ++q) {
      near = !patches.quiet[q] && patches.box[p].overlaps(patches.box[q]);
    }
    if (near) {
      EXPECT_TRUE(patches.reached[p]) << "patch " << p;
    }
    if (patches.centre[p].x < -0.8f) reachedFar += patches.reached[p] ? 1 : 0;
  }
  EXPECT_EQ(reachedFar, 0);
}

}  // namespace
}  // namespace drape
