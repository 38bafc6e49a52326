// Splitting particles when links break (tearing.h): mass and momentum are kept, and
// a crack along a row of edges parts a cloth into two pieces no link joins.

#include <gtest/gtest.h>

#include <cstdlib>
#include <numeric>

#include "cloth.h"
#include "tearing.h"

namespace drape {
namespace {

constexpr int kResolution = 8;

// An 8 x 8 grid cloth that can tear, moving: particle k with velocity depending on k.
Cloth movingCloth() {
  ClothDef def;
  def.origin = {-0.5f, 1.0f, 0.0f};
  def.sizeU = def.sizeV = 1.0f;
  def.resolutionU = def.resolutionV = kResolution;
  def.mass = 0.7f;
  def.pinned = pinnedParticles(PinPattern::FirstRow, kResolution, kResolution);
  def.structural.tearStrain = 0.5f;
  Cloth cloth = makeCloth(def);
  ParticleArrays& p = cloth.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.previousX[k] = p.x[k] - 0.001f * static_cast<float>(k % 5);
    p.previousZ[k] = p.z[k] + 0.0003f * static_cast<float>(k % 7);
  }
  return cloth;
}

// Breaks the links along row `row` of the grid: a crack along its edges, which parts the cloth there.
void breakAlongRow(Cloth& cloth, int row) {
  const ClothTopology& t = *cloth.topology;
  cloth.tearing.torn.clear();
  for (std::uint32_t c = 0; c < t.constraintCount(); ++c) {
    const int a = static_cast<int>(t.first[c]), b = static_cast<int>(t.second[c]);
    if (a / kResolution == row && b / kResolution == row && std::abs(a - b) == 1) cloth.tearing.torn.push_back(c);
  }
}

TEST(TearingSplit, SplitKeepsEachParticlesMassAndMomentumExactly) {
  Cloth cloth = movingCloth();
  const ParticleArrays before = cloth.particles;
  breakAlongRow(cloth, 4);
  std::vector<std::uint32_t> splitFrom;
  tearLinks(cloth, splitFrom);
  const ParticleArrays& after = cloth.particles;
  ASSERT_GT(after.size(), before.size());
  ASSERT_EQ(cloth.tearing.original.size(), after.size());
  // Per particle as built: its copies move as it did (the same position, previous position and
  // carry, to the bit), and their masses add up to its own. Each copy's inverse mass is rounded to
  // a float once (relative error 2^-24), so the sum of its few copies' masses is its own within
  // 1e-6 relative; so are the momenta, the masses times one shared velocity.
  const std::size_t n = before.size();
  std::vector<double> mass(n, 0.0);
  std::vector<int> copies(n, 0);
  for (std::size_t k = 0; k < after.size(); ++k) {
    const std::uint32_t o = cloth.tearing.original[k];
    ++copies[o];
    EXPECT_EQ(after.x[k], before.x[o]);
    EXPECT_EQ(after.previousX[k], before.previousX[o]);
    EXPECT_EQ(after.carryX[k], before.carryX[o]);
    EXPECT_EQ(after.previousZ[k], before.previousZ[o]);
    if (after.inverseMass[k] == 0.0f) {
      EXPECT_EQ(before.inverseMass[o], 0.0f);  // a pin's copies are pinned
      continue;
    }
    mass[o] += 1.0 / static_cast<double>(after.inverseMass[k]);
  }
  int split = 0;
  for (std::size_t o = 0; o < n; ++o) {
    split += copies[o] > 1 ? 1 : 0;
    if (before.inverseMass[o] == 0.0f) continue;
    const double own = 1.0 / static_cast<double>(before.inverseMass[o]);
    EXPECT_NEAR(mass[o], own, 1e-6 * own) << o;
  }
  EXPECT_GT(split, 0);  // particles of the row along which it tore, where the two pieces met
}

// Labels each particle with the smallest particle its links reach.
std::vector<std::uint32_t> pieces(const Cloth& cloth) {
  const ClothTopology& t = *cloth.topology;
  std::vector<std::uint32_t> root(cloth.particles.size());
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](std::uint32_t k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  for (std::uint32_t c = 0; c < t.constraintCount(); ++c) {
    const std::uint32_t a = find(t.first[c]), b = find(t.second[c]);
    root[std::max(a, b)] = std::min(a, b);
  }
  for (std::uint32_t k = 0; k < root.size(); ++k) root[k] = find(k);
  return root;
}

TEST(TearingSplit, CrackAlongARowPartsTheClothIntoTwoPieces) {
  Cloth cloth = movingCloth();
  breakAlongRow(cloth, 4);
  std::vector<std::uint32_t> splitFrom;
  tearLinks(cloth, splitFrom);
  const ClothTopology& t = *cloth.topology;
  const std::vector<std::uint32_t> piece = pieces(cloth);
  const std::uint32_t top = piece[0], bottom = piece[kResolution * kResolution - 1];
  EXPECT_NE(top, bottom);
  // Every triangle left lies in one of the two pieces (a particle left in no triangle is alone).
  for (std::size_t c = 0; c < t.triangles.size(); c += 3) {
    const std::uint32_t p = piece[t.triangles[c]];
    EXPECT_TRUE(p == top || p == bottom);
    EXPECT_EQ(piece[t.triangles[c + 1]], p);
    EXPECT_EQ(piece[t.triangles[c + 2]], p);
  }
  // The triangles along the row went with its links; the others stay.
  EXPECT_LT(t.triangleCount(), 2u * (kResolution - 1) * (kResolution - 1));
  EXPECT_GE(t.triangleCount(), 2u * (kResolution - 1) * (kResolution - 3));
  // The bottom piece lost its tethers to the pins: a piece torn off falls.
  for (int layer = 0; layer < t.tetherLayers; ++layer) {
    for (std::uint32_t k = 0; k < piece.size(); ++k) {
      if (piece[k] == bottom) {
        EXPECT_EQ(t.tetherAnchor[layer * piece.size() + k], k);
      }
    }
  }
}

// Every array sized per particle, per link or per triangle follows the rebuild.
TEST(TearingSplit, EveryArrayFollowsTheNewShape) {
  Cloth cloth = movingCloth();
  cloth.params[static_cast<int>(ConstraintKind::Shear)].compliance = 1e-5f;
  allocateMultipliersIfCompliant(cloth);
  breakAlongRow(cloth, 4);
  std::vector<std::uint32_t> splitFrom;
  tearLinks(cloth, splitFrom);
  const ClothTopology& t = *cloth.topology;
  const std::size_t n = cloth.particles.size();
  EXPECT_EQ(n, std::size_t{kResolution} * kResolution + splitFrom.size());
  for (const AlignedArray<float>* a :
       {&cloth.particles.y, &cloth.particles.previousZ, &cloth.particles.carryY, &cloth.particles.baseInverseMass})
    EXPECT_EQ(a->size(), n);
  EXPECT_EQ(cloth.lambda.size(), t.constraintCount() + t.hingeCount());
  EXPECT_EQ(cloth.interleaved.size(), t.interleavedSweep ? 4 * n : 0);
  EXPECT_EQ(cloth.anchorX.size(), t.tetherAnchor.size());
  EXPECT_EQ(t.tetherAnchor.size(), static_cast<std::size_t>(t.tetherLayers) * n);
  EXPECT_EQ(cloth.patchBounds.size(), t.patches.size());
  EXPECT_EQ(t.linkStart.size(), n + 1);
  EXPECT_EQ(t.tileStart.back(), n);
  EXPECT_EQ(cloth.tearing.rest.size(), n);
  EXPECT_EQ(cloth.tearing.originalTriangle.size(), t.triangleCount());
  EXPECT_EQ(cloth.tearing.torn.capacity() >= t.constraintCount(), true);  // the next check allocates nothing
  for (std::uint32_t c = 0; c < t.constraintCount(); ++c) EXPECT_TRUE(t.first[c] < n && t.second[c] < n);
  std::size_t pinned = 0;
  for (std::size_t k = 0; k < n; ++k) pinned += cloth.particles.inverseMass[k] == 0.0f ? 1 : 0;
  EXPECT_EQ(cloth.pinnedCount, pinned);
}

TEST(TearingSplit, ClothAtRestHasNoLinkOverItsThreshold) {
  Cloth cloth = movingCloth();
  EXPECT_EQ(findTornLinks(cloth, 1.0f / 120.0f), 0u);
}

}  // namespace
}  // namespace drape
