// Which pins a grid cloth's tethers go to (cloth_topology.cpp, buildTethers): a particle is tethered
// to its nearest pin, and to the nearest pin of a second group or, where all pins are one group, to
// the pin across from it that makes the thinnest lens. A net pinned round its border is then held at
// its rest shape: each particle lies on the line between its two pins.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cloth_topology.h"
#include "drape/drape.h"
#include "mesh_shapes.h"
#include "mesh_topology.h"
#include "test_support.h"

namespace drape {
namespace {

ClothTopology topologyOf(const ClothDef& def) { return buildGridTopology(def); }

class NetPinnedRoundItsBorder : public testing::TestWithParam<int> {};

// 12 x 12: every pin is searched; 384 x 384 (1,532 pins, 147,456 particles) is past the search's
// budget, which then takes every 4th pin and the first pin beyond the particle along each grid line.
TEST_P(NetPinnedRoundItsBorder, EachParticleIsTetheredAcrossItsRowOrColumn) {
  const int n = GetParam();
  ClothDef def = test::makeSheet(n, 2.0f, 1.0f, PinPattern::None);
  def.pinned = test::borderParticles(n);
  const ClothTopology topology = topologyOf(def);
  ASSERT_EQ(topology.tetherLayers, 2);
  const auto count = static_cast<std::uint32_t>(n * n);
  const float spacing = 2.0f / static_cast<float>(n - 1);
  for (int j = 1; j < n - 1; ++j) {
    for (int i = 1; i < n - 1; ++i) {
      const std::uint32_t k = topology.particleIndex(i, j);
      const std::uint32_t a = topology.tetherAnchor[k], b = topology.tetherAnchor[count + k];
      const int ai = static_cast<int>(a) % n, aj = static_cast<int>(a) / n;
      const int bi = static_cast<int>(b) % n, bj = static_cast<int>(b) / n;
      // The two pins lie on opposite borders, in the particle's row or its column.
      const bool row = aj == j && bj == j && ((ai == 0 && bi == n - 1) || (ai == n - 1 && bi == 0));
      const bool column = ai == i && bi == i && ((aj == 0 && bj == n - 1) || (aj == n - 1 && bj == 0));
      ASSERT_TRUE(row || column) << i << ", " << j << ": " << ai << "," << aj << " " << bi << "," << bj;
      // Their lengths add up to a little less than the distance between the pins: a point lens.
      const float between = spacing * static_cast<float>(n - 1);
      const float sum = topology.tetherLength[k] + topology.tetherLength[count + k];
      ASSERT_LT(sum, between) << i << ", " << j;
      ASSERT_GT(sum, between * (1.0f - 1e-4f)) << i << ", " << j;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TetherLayers, NetPinnedRoundItsBorder, testing::Values(12, 384));

TEST(TetherLayers, ACurtainPinnedAlongItsTopHasOneLayerAndANetPinnedAtItsCornersTwo) {
  EXPECT_EQ(topologyOf(test::makeCurtain(12, 2.0f, 2.0f, PinPattern::FirstRow)).tetherLayers, 1);
  // Four groups: the nearest two corners, as before (the seed net's pocket).
  const ClothTopology corners = topologyOf(test::makeSheet(12, 2.0f, 1.0f, PinPattern::Corners));
  ASSERT_EQ(corners.tetherLayers, 2);
  const std::uint32_t k = corners.particleIndex(3, 4), count = 144;
  EXPECT_EQ(corners.tetherAnchor[k], corners.particleIndex(0, 0));
  EXPECT_EQ(corners.tetherAnchor[count + k], corners.particleIndex(0, 11));
}

// The edge of a sheet pinned at its corners lies on the straight line between two pins, and its
// tethers, a little shorter than at rest (shortenTethersOnLines), hold it at a point of that line:
// at 1e-4 s steps it does not move (before: rounding left each particle a disc 0.5 mm across, and the
// edge jittered at 2.5 m/s at 1e-4 s steps, 24 m/s at 1e-5 s), while the rest of the sheet still
// swings freely below it.
TEST(TetherLayers, TheEdgeOfASheetPinnedAtItsCornersDoesNotJitterAtShortSteps) {
  WorldDef def = test::makeWorldDef(10, 1);
  def.timestep = 1e-4f;
  World world(def);
  const int n = 30;
  const ClothId cloth = world.addCloth(test::makeSheet(n, 2.0f, 1.0f, PinPattern::Corners));
  std::vector<float> before;
  float fastestEdge = 0.0f, fastestInside = 0.0f;
  for (int step = 0; step < 3000; ++step) {
    before.clear();
    test::appendPositions(world.cloth(cloth), before);
    world.step();
    if (step < 2900) continue;
    std::vector<float> after;
    test::appendPositions(world.cloth(cloth), after);
    const std::size_t count = static_cast<std::size_t>(n) * n;
    for (std::size_t k = 0; k < count; ++k) {
      const float dx = after[k] - before[k], dy = after[count + k] - before[count + k],
                  dz = after[2 * count + k] - before[2 * count + k];
      const float speed = std::sqrt(dx * dx + dy * dy + dz * dz) / def.timestep;
      const int i = static_cast<int>(k) % n, j = static_cast<int>(k) / n;
      float& fastest = (i == 0 || j == 0 || i == n - 1 || j == n - 1) ? fastestEdge : fastestInside;
      fastest = std::max(fastest, speed);
    }
  }
  EXPECT_LT(fastestEdge, 1e-3f);
  EXPECT_GT(fastestInside, 0.01f) << "the sheet below the edges still swings";
}

// A mesh pinned in one group is tethered across only where it is a flat, convex sheet, where the
// straight distance to any pin is the distance along the cloth: the disc pinned at its rim has two
// layers, each particle's second pin on the far side of it; the same disc with its rim pinned but a
// wedge cut out (concave), the quarter cylinder pinned along both its curved edges, and a disc with a
// fold of one triangle flipped over keep one, along the surface.
TEST(TetherLayers, AMeshIsTetheredAcrossOnlyWhereItIsFlatAndConvex) {
  MeshClothDef disc = mesh_shapes::discMesh(8, 1.0f, 1.0f);
  disc.pinned = mesh_shapes::discRim(8);
  const MeshCloth flat = buildMeshCloth(disc);
  ASSERT_EQ(flat.topology.tetherLayers, 2);
  const std::size_t count = flat.positions.size();
  int across = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    if (flat.pinned[k]) continue;
    const Vec3 x = flat.positions[k];
    const Vec3 a = flat.positions[flat.topology.tetherAnchor[k]],
               b = flat.positions[flat.topology.tetherAnchor[count + k]];
    EXPECT_LT(dot(a - x, b - x), 0.0f) << "particle " << k << ": its pins lie on either side of it";
    ++across;
  }
  EXPECT_GT(across, 100);

  MeshClothDef notched = disc;  // drop the triangles whose centre lies in a wedge of 60 degrees
  notched.triangles.clear();
  for (std::size_t t = 0; t < disc.triangles.size(); t += 3) {
    const Vec3 centre = (disc.positions[disc.triangles[t]] + disc.positions[disc.triangles[t + 1]] +
                         disc.positions[disc.triangles[t + 2]]) *
                        (1.0f / 3.0f);
    if (centre.x > 0.05f && std::fabs(centre.z) < 0.5f * centre.x) continue;
    notched.triangles.insert(notched.triangles.end(), disc.triangles.begin() + t, disc.triangles.begin() + t + 3);
  }
  EXPECT_EQ(buildMeshCloth(notched).topology.tetherLayers, 1);

  MeshClothDef strip = mesh_shapes::bentStrip(12, 6, 1.0f, 1.0f);
  for (std::uint32_t i = 0; i < 12; ++i) strip.pinned.insert(strip.pinned.end(), {i, 5 * 12 + i});
  for (std::uint32_t j = 1; j + 1 < 6; ++j) strip.pinned.insert(strip.pinned.end(), {j * 12, j * 12 + 11});
  EXPECT_EQ(buildMeshCloth(strip).topology.tetherLayers, 1);

  MeshClothDef folded = disc;  // one triangle turned the other way round: not one sheet facing one way
  std::swap(folded.triangles[1], folded.triangles[2]);
  EXPECT_EQ(buildMeshCloth(folded).topology.tetherLayers, 1);
}

}  // namespace
}  // namespace drape
