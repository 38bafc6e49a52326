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
struct CornerCurtain {
  World world{worldDef()};
  ClothId id;

  explicit CornerCurtain(int n) {
    ClothDef cloth = test::makeCurtain(n, 2.0f, 2.0f, PinPattern::FirstRowEnds);
    cloth.bend.enabled = false;
    id = world.addCloth(cloth);
    for (int step = 0; step < 180; ++step) world.step();
  }
  static WorldDef worldDef() {
    WorldDef def = test::makeWorldDef(10, 1);
    def.damping = 0.5f;
    return def;
  }
};

Stretch settledCornerCurtain(int n) {
  const CornerCurtain curtain(n);
  return structuralStretch(curtain.world.cloth(curtain.id), 2.0f);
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

INSTANTIATE_TEST_SUITE_P(AnyResolution, InextensibleCurtain, testing::Values(30, 64, 128, 256, 1024));

// The impact: a 0.1 kg, 5 cm ball at 50 m/s into the settled 256 curtain, 1 m in front of
// its centre. At 1 x 10 the ball would travel 106 links of 7.8 mm in the step of the hit and
// stretch the links round it 17.5 times; the engine cuts that step into substeps in which it
// travels at most 3 links (36 here), so while the ball touches the cloth no link stretches by more
// than a quarter. Steps without a fast hit keep the settings' single substep.
TEST(InextensibleCurtain, AFastHitIsCutIntoSubstepsAndStretchesNoLinkBeyondAQuarterWhileItTouches) {
  CornerCurtain curtain(256);
  World& world = curtain.world;
  ASSERT_EQ(world.step().substeps, 1);  // no sphere: the settings' substep
  const Vec3 start{0.0f, 1.0f, 1.0f};
  const SphereId ball = world.addSphere({start, {0.0f, 0.0f, -50.0f}, 0.05f, 0.1f});
  test::SideWatch watch;
  watch.start(world.cloth(curtain.id), start);
  int cutSteps = 0, touchingSteps = 0;
  float worstWhileTouching = 0.0f;
  for (int step = 0; step < 30; ++step) {
    const StepResult result = world.step();
    cutSteps += result.substeps > 1 ? 1 : 0;
    watch.observe(world.cloth(curtain.id), world.sphere(ball).position);
    ASSERT_FALSE(watch.through) << "step " << step;
    if (result.contacts == 0) continue;
    ++touchingSteps;
    worstWhileTouching = std::max(worstWhileTouching, structuralStretch(world.cloth(curtain.id), 2.0f).worst);
  }
  EXPECT_GE(touchingSteps, 1);
  EXPECT_GE(cutSteps, 1);
  EXPECT_LE(cutSteps, 4);  // the hit and the ball's rebound only
  EXPECT_LE(worstWhileTouching, 0.25f);
}

// The 2 kg ball and one 100 times the cloth's mass dropped on a sheet lying on the ground:
// the ground holds the particles under it, so none ends a step below the floor (ground plus
// thickness) and the ball stays on top of the sheet (a 2 kg ball used to push them 1.6 to 1.9 cm under).
class GroundHolds : public testing::TestWithParam<float> {};

TEST_P(GroundHolds, AHeavyBallOnClothOnTheGroundPushesNoParticleUnder) {
  const float kg = GetParam();
  for (const auto& [iterations, substeps] : {std::pair{10, 1}, std::pair{2, 4}}) {
    WorldDef def = test::makeWorldDef(iterations, substeps, 1e-3f);
    def.ground = GroundDef{0.0f, 0.5f};
    World world(def);
    ClothDef sheet = test::makeSheet(20, 1.0f, 0.02f, PinPattern::None);
    sheet.mass = 0.5f;
    const ClothId cloth = world.addCloth(sheet);
    const SphereId ball = world.addSphere({{0.0f, 0.5f, 0.0f}, {0, 0, 0}, 0.1f, kg});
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

INSTANTIATE_TEST_SUITE_P(FourAndOneHundredTimesTheSheet, GroundHolds, testing::Values(2.0f, 50.0f));

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// Relaxation settings of a case: the library's default (1 x 10) and the seed scenes' (4 x 2).
struct Settings {
  int iterations;
  int substeps;
};
// 1 x 10, 4 x 2, 4 x 10, then the default sweeps at other substep counts: 2, 3, 8 and 16 x 10.
constexpr Settings kSettings[] = {{10, 1}, {2, 4}, {10, 4}, {10, 2}, {10, 3}, {10, 8}, {10, 16}};

// The seed net (3 m square, 2 kg, corners pinned at 1.5 m, ground at 0) at N x N, with a ball of
// radius 0.2 m and the given mass dropped on it from 1.5 m above, 0.2 m off centre.
class NetsCarryAnyLoad : public testing::TestWithParam<std::tuple<int, float, int>> {};

// Pins hold the net, so in the closing sweep the ball is pushed out of the net and the net is not
// moved (shock propagation): the support of the pins reaches the ball through the links however
// heavy it is. It used to fall through at 2 kg.
TEST_P(NetsCarryAnyLoad, TheBallComesToRestOnTheNetWellAboveTheGround) {
  const auto [n, kg, setting] = GetParam();
  WorldDef def = test::makeWorldDef(kSettings[setting].iterations, kSettings[setting].substeps, 1e-3f);
  def.damping = 0.5f;
  def.ground = GroundDef{0.0f, 0.5f};
  World world(def);
  ClothDef net = test::makeSheet(n, 3.0f, 1.5f, PinPattern::Corners);
  net.mass = 2.0f;
  const ClothId cloth = world.addCloth(net);
  const Vec3 drop{0.2f, 3.0f, 0.1f};
  const SphereId ball = world.addSphere({drop, {0, 0, 0}, 0.2f, kg});
  test::SideWatch watch;
  watch.start(world.cloth(cloth), drop);
  Vec3 secondLeft;
  const int steps = 240;  // 4 s
  for (int step = 0; step < steps; ++step) {
    world.step();
    ASSERT_TRUE(world.isActive(ball)) << "step " << step;
    const SphereState s = world.sphere(ball);
    if (n <= 64 || step % 4 == 0) watch.observe(world.cloth(cloth), s.position);
    ASSERT_FALSE(watch.through) << "the ball went through the net at step " << step;
    if (step == steps - 61) secondLeft = s.position;
  }
  const SphereState s = world.sphere(ball);
  // Rigid links let the net sag only a little: the ball's bottom stays above 1 m (the pins are at
  // 1.5 m; it is 1.2 to 1.35 m in every case).
  EXPECT_GE(s.position.y - s.radius, 1.0f);
  // At rest where it landed: it stays within 1 cm in the plane over the last second. The net still
  // breathes up and down with it, the swing dying at the world's damping rate (< 0.15 m/s at 4 s).
  EXPECT_LT(std::hypot(s.position.x - secondLeft.x, s.position.z - secondLeft.z), 0.01f);
  EXPECT_LT(length(s.velocity), 0.2f);
}

INSTANTIATE_TEST_SUITE_P(SeedNetAndFiner, NetsCarryAnyLoad,
                         testing::Combine(testing::Values(30, 64, 128), testing::Values(0.5f, 2.0f, 10.0f, 50.0f),
                                          testing::Values(0, 1)));

// The seed net's ball as a user would push it: the net 4 times finer (120 x 120), the ball 10 times
// heavier (2.5 kg) and fired 10 times faster (30 m/s, straight down), the default 1 x 10 and no
// damping. The ball would cross 25 of the net's 2.5 cm links in its first step of contact, so that
// step is cut into impact substeps; without them it dragged the net down through its links and
// ended on the ground.
TEST(NetsCarryAnyLoad, AFinerNetHoldsAHeavierBallFiredFaster) {
  WorldDef def = test::makeWorldDef(10, 1, 1e-3f);
  def.ground = GroundDef{0.0f, 0.5f};
  World world(def);
  ClothDef net = test::makeSheet(120, 3.0f, 1.5f, PinPattern::Corners);
  net.mass = 2.0f;
  const ClothId cloth = world.addCloth(net);
  for (int step = 0; step < 60; ++step) world.step();
  const Vec3 start{0.2f, 2.5f, 0.1f};
  const SphereId ball = world.addSphere({start, {0.0f, -30.0f, 0.0f}, 0.15f, 2.5f});
  test::SideWatch watch;
  watch.start(world.cloth(cloth), start);
  int cutSteps = 0;
  for (int step = 0; step < 240; ++step) {
    cutSteps += world.step().substeps > 1 ? 1 : 0;
    ASSERT_TRUE(world.isActive(ball)) << "step " << step;
    if (step % 4 == 0) watch.observe(world.cloth(cloth), world.sphere(ball).position);
    ASSERT_FALSE(watch.through) << "the ball went through the net at step " << step;
  }
  EXPECT_GE(cutSteps, 1);
  const SphereState s = world.sphere(ball);
  EXPECT_GE(s.position.y - s.radius, 1.0f);  // on the net, well above the ground (1.23 m measured)
}

// A 4 cm sphere shot square at a 30 x 30, 2 m, 1 kg curtain pinned along its top, 0.3 m in front
// of a vertex, an edge's midpoint or a cell's centre near the middle (mass, speed, hit, settings).
class NoPassThrough : public testing::TestWithParam<std::tuple<float, float, int, int>> {};

// Contact planes are fixed at the start of the substep from where the sphere was, so a sphere whose
// whole path in one step crosses the cloth is still pushed back to the side it came from; the
// closing sweep does that against the cloth as it is, which the pins hold. The sphere must never end
// a step on the far side, whatever it then does (it may be thrown around the edge by the swinging
// curtain: that is not through).
TEST_P(NoPassThrough, TheSphereNeverEndsAStepBehindTheCurtain) {
  const auto [kg, speed, hit, setting] = GetParam();
  World world(test::makeWorldDef(kSettings[setting].iterations, kSettings[setting].substeps));
  const int n = 30;
  const float size = 2.0f;
  const ClothId cloth = world.addCloth(test::makeCurtain(n, size, 2.0f, PinPattern::FirstRow));
  const float spacing = size / static_cast<float>(n - 1);
  const float du = hit == 0 ? 0.0f : 0.5f;  // vertex, edge, cell centre
  const float dv = hit == 2 ? 0.5f : 0.0f;
  const Vec3 target{-size / 2 + (15.0f + du) * spacing, 2.0f - (15.0f + dv) * spacing, 0.0f};
  const Vec3 start = target + Vec3{0.0f, 0.0f, 0.3f};
  const SphereId ball = world.addSphere({start, {0.0f, 0.0f, -speed}, 0.04f, kg});
  test::SideWatch watch;
  watch.start(world.cloth(cloth), start);
  for (int step = 0; step < 60; ++step) {
    world.step();
    ASSERT_TRUE(world.isActive(ball));
    watch.observe(world.cloth(cloth), world.sphere(ball).position);
    ASSERT_FALSE(watch.through) << "behind the curtain at step " << step;
  }
}

INSTANTIATE_TEST_SUITE_P(AnyMassAnySpeed, NoPassThrough,
                         testing::Combine(testing::Values(0.001f, 0.01f, 0.1f, 1.0f, 10.0f),
                                          testing::Values(1.0f, 14.0f, 50.0f, 100.0f, 300.0f), testing::Values(0, 1, 2),
                                          testing::Values(0, 1)));
// Any substep count: the heavier and faster shots at 2, 3, 8 and 16 substeps of 10 sweeps.
INSTANTIATE_TEST_SUITE_P(AnySubstepCount, NoPassThrough,
                         testing::Combine(testing::Values(0.01f, 1.0f, 10.0f), testing::Values(14.0f, 100.0f, 300.0f),
                                          testing::Values(0, 1, 2), testing::Values(3, 4, 5, 6)));
INSTANTIATE_TEST_SUITE_P(FourSubstepsOfTen, NoPassThrough,
                         testing::Combine(testing::Values(0.001f, 0.01f, 0.1f, 1.0f, 10.0f),
                                          testing::Values(1.0f, 14.0f, 50.0f, 100.0f, 300.0f), testing::Values(0, 1, 2),
                                          testing::Values(2)));

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// The same shots at the same curtain with nothing pinned and no gravity (mass, speed, hit, settings):
// a free cloth can only slow a sphere by taking its momentum.
class FreeClothNoPassThrough : public testing::TestWithParam<std::tuple<float, float, int, int>> {};

// In the closing sweep sphere and patch of cloth under it are pushed apart by their masses, so the
// patch, wider than the vertex or edge the sphere struck, stays in front of it; a heavy sphere carries
// the rest of the cloth along with the patch (carryFreeClothAlong), so the links around the patch do
// not stretch open for it. Momentum is kept.
TEST_P(FreeClothNoPassThrough, TheSphereStaysInFrontAndMomentumIsKept) {
  const auto [kg, speed, hit, setting] = GetParam();
  WorldDef def = test::makeWorldDef(kSettings[setting].iterations, kSettings[setting].substeps);
  def.gravity = {};
  def.bounds = {{-1e3f, -1e3f, -1e3f}, {1e3f, 1e3f, 1e3f}};  // a 300 m/s shot carries the cloth 300 m
  World world(def);
  const int n = 30;
  const float size = 2.0f;
  const ClothDef curtain = test::makeCurtain(n, size, 2.0f, PinPattern::None);
  const ClothId cloth = world.addCloth(curtain);
  const float spacing = size / static_cast<float>(n - 1);
  const float du = hit == 0 ? 0.0f : 0.5f;
  const float dv = hit == 2 ? 0.5f : 0.0f;
  const Vec3 target{-size / 2 + (15.0f + du) * spacing, 2.0f - (15.0f + dv) * spacing, 0.0f};
  const Vec3 start = target + Vec3{0.0f, 0.0f, 0.3f};
  const Vec3 velocity{0.0f, 0.0f, -speed};
  const SphereId ball = world.addSphere({start, velocity, 0.04f, kg});
  const Vec3 momentum = velocity * kg;
  test::SideWatch watch;
  watch.start(world.cloth(cloth), start);
  for (int step = 0; step < 60; ++step) {
    world.step();
    ASSERT_TRUE(world.isActive(ball));
    const SphereState s = world.sphere(ball);
    watch.observe(world.cloth(cloth), s.position);
    ASSERT_FALSE(watch.through) << "behind the cloth at step " << step;
    const Vec3 total = s.velocity * kg + test::clothMomentum(world, cloth, curtain.mass);
    // 2 %, plus what measuring can resolve: velocities come from float positions (2^-23 of their size
    // apart, the cloth travelling with the sphere), so the cloth's momentum is known to its mass x
    // that spacing / substep.
    const float reach = std::max(2.0f, length(s.position) + size);
    const float resolution = curtain.mass * reach * 1.2e-7f / world.substepSeconds();
    ASSERT_LE(length(total - momentum), 0.02f * length(momentum) + resolution) << "step " << step;
  }
}

// The whole range: 0.001 to 10 kg (ten times the cloth), 1 to 300 m/s (5 m a step).
INSTANTIATE_TEST_SUITE_P(AnyShot, FreeClothNoPassThrough,
                         testing::Combine(testing::Values(0.001f, 0.01f, 0.1f, 1.0f, 10.0f),
                                          testing::Values(1.0f, 14.0f, 50.0f, 100.0f, 300.0f), testing::Values(0, 1, 2),
                                          testing::Values(0, 1, 2)));
// Any substep count, as for the pinned curtain (the lightest and slowest shots left out: at 16
// substeps the float positions cannot resolve a 1 g ball's momentum in a 1 kg cloth to 2 %).
INSTANTIATE_TEST_SUITE_P(AnySubstepCount, FreeClothNoPassThrough,
                         testing::Combine(testing::Values(0.01f, 1.0f, 10.0f), testing::Values(14.0f, 100.0f, 300.0f),
                                          testing::Values(0, 1, 2), testing::Values(3, 4, 5, 6)));

}  // namespace
}  // namespace drape

namespace drape {
namespace {

// A particle held by a drag makes the cloth one that pins hold; letting it go makes it free again,
// so a shot into it keeps its momentum (the closing sweep pushes sphere and cloth apart by mass).
TEST(FreeClothNoPassThrough, ADragLetGoLeavesTheClothFree) {
  WorldDef def = test::makeWorldDef(10, 1);
  def.gravity = {};
  World world(def);
  const ClothDef curtain = test::makeCurtain(30, 2.0f, 2.0f, PinPattern::None);
  const ClothId cloth = world.addCloth(curtain);
  const int dragged = 15 * 30 + 15;
  const ClothView view = world.cloth(cloth);
  const Vec3 at = test::particle(view, static_cast<std::size_t>(dragged));
  world.setParticle(cloth, dragged, at, true);
  world.setParticle(cloth, dragged, at, true);  // pinned twice: still one pin to let go of
  world.setParticle(cloth, dragged, at, false);
  const float kg = 0.01f;
  const Vec3 velocity{0.0f, 0.0f, -14.0f};
  const SphereId ball = world.addSphere({at + Vec3{0.0f, 0.0f, 0.3f}, velocity, 0.04f, kg});
  for (int step = 0; step < 30; ++step) {
    world.step();
    const Vec3 total = world.sphere(ball).velocity * kg + test::clothMomentum(world, cloth, curtain.mass);
    const float resolution = curtain.mass * 2.4e-7f / world.substepSeconds();  // as in the test above
    ASSERT_LE(length(total - velocity * kg), 0.02f * length(velocity * kg) + resolution) << "step " << step;
  }
}

}  // namespace
}  // namespace drape
