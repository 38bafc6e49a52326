// Cloth that holds (issue 9): inextensible at any resolution and nothing below the ground, at the
// library's default solver settings (1 substep x 10 sweeps) unless a case says otherwise.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.h"

namespace drape {
namespace {

// Largest and mean relative stretch (l - r) / r of the structural links of a size x size cloth.
struct Stretch {
  float worst = 0.0f;
  float mean = 0.0f;
};

Stretch structuralStretch(const ClothView& view, float size) {
  const int n = view.resolutionU;
  const float rest = size / static_cast<float>(n - 1);
  Stretch stretch;
  double sum = 0.0;
  int links = 0;
  auto link = [&](std::size_t a, std::size_t b) {
    const float s = (length(test::particle(view, a) - test::particle(view, b)) - rest) / rest;
    stretch.worst = std::max(stretch.worst, s);
    sum += std::fabs(s);
    ++links;
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(j * n + i);
      if (i + 1 < n) link(k, k + 1);
      if (j + 1 < n) link(k, k + static_cast<std::size_t>(n));
    }
  }
  stretch.mean = static_cast<float>(sum / links);
  return stretch;
}

// The curtain: N x N, 2 m, 1 kg, pinned at its two top corners, structural and shear links
// only, rigid, 1 x 10, damping 0.5 / s, settled for 3 s.
Stretch settledCornerCurtain(int n) {
  WorldDef def = test::makeWorldDef(10, 1);
  def.damping = 0.5f;
  World world(def);
  ClothDef cloth = test::makeCurtain(n, 2.0f, 2.0f, PinPattern::FirstRowEnds);
  cloth.bend.enabled = false;
  const ClothId id = world.addCloth(cloth);
  for (int step = 0; step < 180; ++step) world.step();
  return structuralStretch(world.cloth(id), 2.0f);
}

class InextensibleCurtain : public testing::TestWithParam<int> {};

// Tethers to both corners hold every particle inside the lens of two balls whose lowest point is
// its rest position, so the curtain cannot hang longer than it is, whatever N (it was 264 % at
// 128 and 720 % at 256 with tethers to the nearest corner only).
TEST_P(InextensibleCurtain, HangsFromTwoCornersWithoutStretching) {
  const Stretch stretch = settledCornerCurtain(GetParam());
  EXPECT_LE(stretch.worst, 0.10f);
  EXPECT_LE(stretch.mean, 0.01f);
}

INSTANTIATE_TEST_SUITE_P(AnyResolution, InextensibleCurtain, testing::Values(30, 64, 128, 256));

// A ball 100 times the cloth's mass dropped on a sheet lying on the ground: the ground holds the
// particles under it, so none ends a step below the floor (ground plus thickness) and the ball
// stays on top of the sheet (it used to push them 1.6 to 1.9 cm under).
TEST(GroundHolds, AHeavyBallOnClothOnTheGroundPushesNoParticleUnder) {
  for (const auto& [iterations, substeps] : {std::pair{10, 1}, std::pair{2, 4}}) {
    WorldDef def = test::makeWorldDef(iterations, substeps, 1e-3f);
    def.ground = GroundDef{0.0f, 0.5f};
    World world(def);
    ClothDef sheet = test::makeSheet(20, 1.0f, 0.02f, PinPattern::None);
    sheet.mass = 0.5f;
    const ClothId cloth = world.addCloth(sheet);
    const SphereId ball = world.addSphere({{0.0f, 0.5f, 0.0f}, {0, 0, 0}, 0.1f, 50.0f});
    for (int step = 0; step < 60; ++step) {
      world.step();
      const ClothView view = world.cloth(cloth);
      ASSERT_GE(test::lowestParticle(view), sheet.thickness - 1e-6f)
          << substeps << " x " << iterations << " step " << step;
      const SphereState s = world.sphere(ball);
      // On top of the sheet: the bottom of the ball clears the floor by the sheet's thickness too.
      ASSERT_GE(s.position.y - s.radius, 2.0f * sheet.thickness - 1e-4f)
          << substeps << " x " << iterations << " step " << step;
    }
  }
}

}  // namespace
}  // namespace drape
