// Tearing: links break above their family's stretch or force threshold, and only then; a cannon
// ball punches through a curtain that tears and is held by one that does not; the same bytes on
// any number of threads and at every SIMD level.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

// A triangle hanging from its two pinned top corners, 1 m wide and 1 m tall, with a 1 kg particle
// at its bottom corner: each of its two slanted links carries T = m g / (2 cos theta), cos theta =
// 1 / sqrt(1.25), whatever the links' stiffness (statics).
MeshClothDef hangingTriangle(ConstraintParams structural) {
  MeshClothDef def;
  def.positions = {{-0.5f, 0.0f, 0.0f}, {0.5f, 0.0f, 0.0f}, {0.0f, -1.0f, 0.0f}};
  def.triangles = {0, 1, 2};
  def.vertexMasses = {1.0f, 1.0f, 1.0f};
  def.pinned = {0, 1};
  def.structural = structural;
  def.tethers = false;
  return def;
}

// Tension in each slanted link of hangingTriangle under gravity g, newtons.
float slantedTension(float g) { return g * 1.0f / (2.0f * (1.0f / std::sqrt(1.25f))); }

// Gravity raised slowly, 0.01 m/s^2 per step, from 9.81 up to `most`: returns the gravity of the
// step in which the triangle's links broke (0 if they never did) and the links broken in all.
struct Pull {
  float breakingGravity = 0.0f;
  int torn = 0;
};
Pull pullUntilTorn(ConstraintParams structural, float most) {
  WorldDef def = test::makeWorldDef(20, 2);
  def.damping = 5.0f;  // settles each small increase well within the steps before the next (quasi-static)
  World world(def);
  const ClothId cloth = world.addCloth(hangingTriangle(structural));
  Pull pull;
  for (float g = 9.81f; g <= most; g += 0.01f) {
    world.setGravity({0.0f, -g, 0.0f});
    const StepResult result = world.step();
    if (result.tornLinks > 0 && pull.breakingGravity == 0.0f) pull.breakingGravity = g;
  }
  pull.torn = world.clothCounts(cloth).tornLinks;
  return pull;
}

// Tolerances: the load rises by 0.03 % of itself per step, and with 5/s of damping the particle
// lags its static position by much less than that; 20 XPBD sweeps of one particle between two
// links leave its multipliers within 0.1 % of the static tension; the geometry stretches by T
// times the compliance (2 mm of 1.1 m) and turns the links by less than 0.1 %. 1 % covers them.
constexpr float kPullTolerance = 0.01f;

TEST(Tearing, CompliantLinkBreaksWhenItsTensionExceedsItsTearForce) {
  const float force = 20.0f;  // N: reached at g = 35.8 m/s^2
  const Pull pull = pullUntilTorn({true, 1.0f, 1e-4f, 0.0f, force}, 45.0f);
  ASSERT_GT(pull.breakingGravity, 0.0f);
  EXPECT_NEAR(slantedTension(pull.breakingGravity), force, kPullTolerance * force);
  // One slanted link or both (the sweep is not symmetric): the triangle goes with the first, and
  // nothing holds the particle any more.
  EXPECT_GE(pull.torn, 1);
}

TEST(Tearing, LinkBreaksWhenItsStretchExceedsItsTearStrain) {
  // A compliant link stretches by T * compliance: relative stretch 0.02 of its 1.118 m at T = 22.4 N,
  // reached at g = 40.0 m/s^2.
  const float compliance = 1e-3f, strain = 0.02f;
  const Pull pull = pullUntilTorn({true, 1.0f, compliance, strain, 0.0f}, 45.0f);
  ASSERT_GT(pull.breakingGravity, 0.0f);
  const float expected = strain * std::sqrt(1.25f) / compliance;
  EXPECT_NEAR(slantedTension(pull.breakingGravity), expected, kPullTolerance * expected);
}

TEST(Tearing, LinkUnderItsThresholdNeverBreaks) {
  // The most tension the pull reaches is 22.4 N (g = 40): 10 % under the threshold.
  const Pull pull = pullUntilTorn({true, 1.0f, 1e-4f, 0.0f, 1.1f * slantedTension(40.0f)}, 40.0f);
  EXPECT_EQ(pull.breakingGravity, 0.0f);
  EXPECT_EQ(pull.torn, 0);
}

// A 2 kg curtain, 2 m wide, pinned along its top, and a 0.5 kg ball fired at its middle at 25 m/s.
struct Shot {
  float ballZ = 0.0f;      // where the ball is after 0.6 s (the curtain hangs at z = 0, the ball comes from z = 3)
  float ballSpeed = 0.0f;  // its speed then away from the cannon (-z), m/s
  int tornLinks = 0;
  int particles = 0;
  std::vector<float> state;  // the cloth's positions, then the ball's
};

ClothDef shotCurtain(int resolution, float tearStrain) {
  ClothDef cloth = test::makeCurtain(resolution, 2.0f, 2.5f, PinPattern::FirstRow);
  cloth.mass = 2.0f;
  cloth.structural.tearStrain = tearStrain;
  cloth.shear.tearStrain = tearStrain;
  return cloth;
}

Shot fireThroughCurtain(const ClothDef& cloth, int threads = 1, int steps = 36) {
  WorldDef def = test::makeWorldDef(10, 2);
  def.threads = threads;
  World world(def);
  const ClothId id = world.addCloth(cloth);
  const SphereId ball = world.addSphere({{0.05f, 1.45f, 3.0f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
  Shot shot;
  for (int step = 0; step < steps; ++step) shot.tornLinks += world.step().tornLinks;
  const SphereState state = world.sphere(ball);
  shot.ballZ = state.position.z;
  shot.ballSpeed = -state.velocity.z;
  const ClothView view = world.cloth(id);
  shot.particles = static_cast<int>(view.x.size());
  test::appendPositions(view, shot.state);
  shot.state.insert(shot.state.end(), {state.position.x, state.position.y, state.position.z});
  return shot;
}

// World::setTearing(cloth, false) holds a cloth that can tear (the demo's switch): the same shot
// tears nothing and the curtain holds the ball; switched back on, the cloth tears again.
TEST(Tearing, ASwitchedOffClothHoldsAndTearsAgainWhenSwitchedOn) {
  WorldDef def = test::makeWorldDef(10, 2);
  World world(def);
  const ClothId id = world.addCloth(shotCurtain(32, 0.1f));
  const ClothId plain = world.addCloth(test::makeCurtain(8, 1.0f, 5.0f, PinPattern::FirstRow, 5.0f));
  EXPECT_TRUE(world.canTear(id));
  EXPECT_TRUE(world.tearing(id));
  EXPECT_FALSE(world.canTear(plain));
  world.setTearing(plain, true);
  EXPECT_FALSE(world.tearing(plain)) << "a cloth without thresholds cannot be made to tear";
  world.setTearing(id, false);
  EXPECT_FALSE(world.tearing(id));
  const SphereId ball = world.addSphere({{0.05f, 1.45f, 3.0f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
  int torn = 0;
  for (int step = 0; step < 36; ++step) torn += world.step().tornLinks;
  EXPECT_EQ(torn, 0);
  EXPECT_GT(world.sphere(ball).position.z, -1.0f) << "held, as a curtain that cannot tear";
  world.setTearing(id, true);
  world.addSphere({{-0.4f, 1.2f, 3.0f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
  for (int step = 0; step < 36; ++step) torn += world.step().tornLinks;
  EXPECT_GT(torn, 0);
}

TEST(Tearing, CannonBallPunchesThroughATearingCurtainThatOtherwiseHoldsIt) {
  const Shot held = fireThroughCurtain(shotCurtain(32, 0.0f));
  const Shot torn = fireThroughCurtain(shotCurtain(32, 0.1f));
  EXPECT_EQ(held.tornLinks, 0);
  EXPECT_EQ(held.particles, 32 * 32);
  // Held: the pinned curtain and its tethers stop the ball within a metre behind where it hung.
  EXPECT_GT(held.ballZ, -1.0f);
  // Torn: the ball went through a hole (split particles) and on, faster than the held one.
  EXPECT_GT(torn.tornLinks, 0);
  EXPECT_GT(torn.particles, 32 * 32);
  EXPECT_LT(torn.ballZ, -2.0f);
  EXPECT_GT(torn.ballSpeed, held.ballSpeed + 5.0f);
}

TEST(Tearing, TearingGivesTheSameBytesOnOneAndTwoThreads) {
  // Large enough that two threads split its sweep (until it tears) and its bounds.
  const ClothDef cloth = shotCurtain(160, 0.1f);
  const Shot one = fireThroughCurtain(cloth, 1, 24);
  const Shot two = fireThroughCurtain(cloth, 2, 24);
  ASSERT_GT(one.tornLinks, 0);
  EXPECT_EQ(one.tornLinks, two.tornLinks);
  ASSERT_EQ(one.state.size(), two.state.size());
  EXPECT_EQ(std::memcmp(one.state.data(), two.state.data(), one.state.size() * sizeof(float)), 0);
}

TEST(Tearing, TearingGivesTheSameBytesAtEverySimdLevel) {
  const SimdLevel detected = detectedSimdLevel();
  setSimdLevel(SimdLevel::Scalar);
  const Shot scalar = fireThroughCurtain(shotCurtain(32, 0.1f));
  ASSERT_GT(scalar.tornLinks, 0);
  for (SimdLevel level : {SimdLevel::Avx2, SimdLevel::Avx512}) {
    if (static_cast<int>(level) > static_cast<int>(detected)) continue;  // not on this processor
    ASSERT_EQ(setSimdLevel(level), level);
    const Shot vector = fireThroughCurtain(shotCurtain(32, 0.1f));
    EXPECT_EQ(vector.tornLinks, scalar.tornLinks) << simdLevelName(level);
    ASSERT_EQ(vector.state.size(), scalar.state.size()) << simdLevelName(level);
    EXPECT_EQ(std::memcmp(vector.state.data(), scalar.state.data(), scalar.state.size() * sizeof(float)), 0)
        << simdLevelName(level);
  }
  setSimdLevel(detected);
}

TEST(Tearing, ATornCurtainsTrianglesStayValidAndItsHoleShows) {
  WorldDef def = test::makeWorldDef(10, 2);
  World world(def);
  const ClothId id = world.addCloth(shotCurtain(32, 0.1f));
  world.addSphere({{0.05f, 1.45f, 3.0f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
  for (int step = 0; step < 36; ++step) world.step();
  const ClothView view = world.cloth(id);
  EXPECT_EQ(view.resolutionU, 32);  // still a grid for its first 32 x 32 particles
  ASSERT_EQ(view.originalParticle.size(), view.x.size());
  // The triangles of the broken links are gone, the rest are there.
  EXPECT_LT(view.triangles.size(), std::size_t{31} * 31 * 6);
  EXPECT_GT(view.triangles.size(), std::size_t{31} * 31 * 5);
  bool usesCopies = false;
  for (std::uint32_t k : view.triangles) {
    ASSERT_LT(k, view.x.size());
    usesCopies = usesCopies || k >= 32 * 32;
  }
  EXPECT_TRUE(usesCopies);
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    EXPECT_LT(view.originalParticle[k], 32u * 32u);
    EXPECT_TRUE(std::isfinite(view.x[k]) && std::isfinite(view.y[k]) && std::isfinite(view.z[k]));
  }
  EXPECT_EQ(world.clothCounts(id).particles, static_cast<int>(view.x.size()));
  // Each triangle names the triangle it was built as, whose corners it has or copies of them.
  World untorn(def);
  const ClothView built = untorn.cloth(untorn.addCloth(shotCurtain(32, 0.1f)));
  ASSERT_EQ(view.originalTriangle.size() * 3, view.triangles.size());
  for (std::size_t t = 0; t < view.originalTriangle.size(); ++t) {
    const std::size_t o = view.originalTriangle[t];
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_EQ(view.originalParticle[view.triangles[3 * t + c]], built.triangles[3 * o + c]);
  }
}

// Everything sized per particle follows a tear: attachments (their particles' copies are held too),
// the colliders' contact lists (a ground), the air's buffers, the multipliers of compliant links.
TEST(Tearing, AttachedCurtainInAirOverTheGroundTearsAndStaysFinite) {
  WorldDef def = test::makeWorldDef(10, 2);
  def.ground = GroundDef{0.0f, 0.5f};
  AirDef air;
  air.wind = {0.0f, 0.0f, -2.0f};
  def.air = air;
  World world(def);
  ClothDef cloth = shotCurtain(32, 0.1f);
  cloth.pinned.clear();
  cloth.bend.compliance = 1e-3f;
  cloth.bend.tearForce = 50.0f;
  const ClothId id = world.addCloth(cloth);
  std::vector<int> top;
  for (int i = 0; i < 32; ++i) top.push_back(i);
  const AttachmentId rail = world.attach(id, top, Transform{});
  world.addSphere({{0.05f, 1.45f, 3.0f}, {0.0f, 0.0f, -25.0f}, 0.15f, 0.5f});
  int torn = 0;
  for (int step = 0; step < 60; ++step) {
    const StepResult result = world.step();
    torn += result.tornLinks;
    EXPECT_EQ(result.flags & kStepNonFinite, 0u);
    if (step == 20) world.moveAttachment(rail, Transform{{0.2f, 0.0f, 0.0f}, {}});
  }
  ASSERT_GT(torn, 0);
  const ClothView view = world.cloth(id);
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    if (view.originalParticle[k] < 32) {
      EXPECT_EQ(view.inverseMass[k], 0.0f) << k;  // held, copies too
    }
  }
  world.detach(rail);
  for (int step = 0; step < 10; ++step) EXPECT_EQ(world.step().flags & kStepNonFinite, 0u);
}

TEST(Tearing, ThresholdsAreCheckedAtTheLibraryBoundary) {
  ClothDef cloth = test::makeCurtain(8, 1.0f, 1.0f, PinPattern::FirstRow);
  cloth.shear.tearStrain = -0.5f;
  EXPECT_NE(std::string(checkClothDef(cloth)).find("tearStrain"), std::string::npos);
  cloth.shear.tearStrain = 1000.0f;  // over kMaxTearStrain
  EXPECT_NE(std::string(checkClothDef(cloth)).find("tearStrain"), std::string::npos);
  cloth.shear.tearStrain = 0.2f;
  cloth.bend.tearForce = 10.0f;  // a rigid family: no force to compare
  EXPECT_NE(std::string(checkClothDef(cloth)).find("tearForce needs compliance"), std::string::npos);
  cloth.bend.compliance = 1e-4f;
  EXPECT_STREQ(checkClothDef(cloth), "");
  MeshClothDef mesh = hangingTriangle({true, 1.0f, 0.0f, 0.0f, NAN});
  EXPECT_NE(std::string(checkMeshClothDef(mesh)).find("tearForce"), std::string::npos);
}

TEST(Tearing, AClothWithoutThresholdsHasNoTearingState) {
  World world(test::makeWorldDef());
  const ClothId id = world.addCloth(test::makeCurtain(8, 1.0f, 1.0f, PinPattern::FirstRow));
  world.step();
  EXPECT_TRUE(world.cloth(id).originalParticle.empty());
  EXPECT_EQ(world.clothCounts(id).tornLinks, 0);
}

}  // namespace
}  // namespace drape
