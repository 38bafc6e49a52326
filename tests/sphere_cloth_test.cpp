// Sphere-cloth contacts: two-way, momentum conserving, and no tunnelling of small fast spheres.

#include <gtest/gtest.h>

#include "test_support.h"

namespace drape {
namespace {

// Horizontal speed of a sphere thrown at a hanging curtain (or at nothing) after `seconds`.
float speedAfterThrow(bool withCloth, float seconds, float* clothTravel = nullptr) {
  World world(test::makeWorldDef());
  ClothId cloth;
  if (withCloth) cloth = world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  const SphereId sphere = world.addSphere({{0, 1.0f, 2.0f}, {0, 1.0f, -10.0f}, 0.15f, 0.5f});
  while (world.time() < seconds) world.step();
  if (clothTravel != nullptr && withCloth) {
    const ClothView view = world.cloth(cloth);
    float travel = 0.0f;
    for (std::size_t k = 0; k < view.z.size(); ++k) travel = std::max(travel, std::fabs(view.z[k]));
    *clothTravel = travel;
  }
  const Vec3 v = world.sphere(sphere).velocity;
  return std::sqrt(v.x * v.x + v.z * v.z);
}

TEST(SphereCloth, HangingClothSlowsASphereAndIsPushedByIt) {
  float clothTravel = 0.0f;
  const float throughCloth = speedAfterThrow(true, 0.5f, &clothTravel);
  const float throughAir = speedAfterThrow(false, 0.5f);
  EXPECT_NEAR(throughAir, 10.0f, 1e-3f);
  EXPECT_LT(throughCloth, 0.8f * throughAir);
  EXPECT_GT(clothTravel, 0.1f);  // the cloth bulged back by more than 10 cm
}

TEST(SphereCloth, SphereHittingAFreeClothConservesTotalMomentum) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  World world(def);
  const float clothMass = 1.0f;
  const ClothId cloth = world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::None));
  const SphereId sphere = world.addSphere({{0.1f, 1.1f, 1.0f}, {0.5f, 0, -8.0f}, 0.2f, 2.0f});
  const Vec3 before = Vec3{0.5f, 0, -8.0f} * 2.0f;
  bool touched = false;
  for (int step = 0; step < 60; ++step) {
    touched = world.step().contacts > 0 || touched;
  }
  ASSERT_TRUE(touched);
  const SphereState s = world.sphere(sphere);
  const Vec3 after = s.velocity * s.mass + test::clothMomentum(world, cloth, clothMass);
  EXPECT_NEAR(after.x, before.x, 0.01f * length(before));
  EXPECT_NEAR(after.y, before.y, 0.01f * length(before));
  EXPECT_NEAR(after.z, before.z, 0.01f * length(before));
  EXPECT_LT(s.velocity.z, -0.5f);  // still moving, carrying the cloth: a real exchange happened
  EXPECT_GT(s.velocity.z, -8.0f + 0.5f);
}

// Where on the cloth a small fast sphere is aimed, in units of the cell spacing from particle
// (15, 15), and how the world is solved.
struct FastShot {
  const char* name;
  float cellsU, cellsV;
  float mass;  // kg
  int substeps;
};

class FastSphere : public testing::TestWithParam<FastShot> {};

// A 0.04 m sphere at 14 m/s moves 0.23 m per 1/60 s step (more than five radii, three cells) against
// a 30 x 30, 2 m curtain pinned at its border. It must never get behind the cloth and must end
// in front of it, at rest or moving away. With one substep the contacts' memory of the side each
// sphere came from is what catches it. (The border's tethers across hold the curtain flat, as an
// inextensible cloth pinned round its border is, so a sphere that hits it square stops there; a
// sphere much heavier than the particles it touches used to stretch the cloth locally beyond what 10
// sweeps of one substep restore, which is what the 0.1 kg cases have 2 substeps for.)
TEST_P(FastSphere, SmallFastSphereDoesNotPassThroughTheCloth) {
  const FastShot shot = GetParam();
  World world(test::makeWorldDef(10, shot.substeps));
  world.setGravity({});  // a straight shot, so the aim point is the hit point
  ClothDef clothDef = test::makeCurtain(30, 2.0f, 2.0f, PinPattern::None);
  clothDef.pinned = test::borderParticles(30);
  const ClothId cloth = world.addCloth(clothDef);
  const float spacing = 2.0f / 29.0f;
  const Vec3 target{-1.0f + (15 + shot.cellsU) * spacing, 2.0f - (15 + shot.cellsV) * spacing, 0};
  const SphereId sphere = world.addSphere({target + Vec3{0, 0, 0.5f}, {0, 0, -14.0f}, 0.04f, shot.mass});
  for (int step = 0; step < 60; ++step) {
    world.step();
    const Vec3 c = world.sphere(sphere).position;
    // A sphere that got through would fly on behind the cloth; one that is held stays in front of
    // the cloth's deepest point (it may sit in the pocket it pushed, so not in front of every particle).
    const ClothView view = world.cloth(cloth);
    const float deepest = *std::min_element(view.z.begin(), view.z.end());
    ASSERT_GT(c.z, deepest - 0.005f) << shot.name << ": through the cloth at step " << step;
  }
  const SphereState end = world.sphere(sphere);
  EXPECT_GE(end.velocity.z, 0.0f) << shot.name << ": stopped or bounced back";
  EXPECT_GT(end.position.z, 0.0f) << shot.name << ": in front of the cloth's plane";
}

INSTANTIATE_TEST_SUITE_P(
    WhereverItHits, FastSphere,
    testing::Values(FastShot{"vertex", 0.0f, 0.0f, 0.02f, 1}, FastShot{"edge", 0.5f, 0.0f, 0.02f, 1},
                    FastShot{"cell_centre", 0.5f, 0.5f, 0.02f, 1}, FastShot{"diagonal", 0.3f, 0.7f, 0.02f, 1},
                    FastShot{"off_centre_vertex", -4.0f, 6.0f, 0.02f, 1}, FastShot{"heavy_vertex", 0.0f, 0.0f, 0.1f, 2},
                    FastShot{"heavy_edge", 0.5f, 0.0f, 0.1f, 2}, FastShot{"heavy_cell_centre", 0.5f, 0.5f, 0.1f, 2}),
    [](const testing::TestParamInfo<FastShot>& hit) { return std::string(hit.param.name); });

// The seed's net scene settings: 4 substeps of 2 sweeps. A 1 kg ball in a 2 kg net is 450 times
// heavier than the particles it lies on; with one substep of 10 sweeps it slips through.
TEST(SphereCloth, PinnedNetHoldsASphereAboveTheGround) {
  WorldDef def = test::makeWorldDef(2, 4);
  def.ground = GroundDef{0.0f, 0.5f};
  def.damping = 1.0f;  // a little air drag, so the bouncing net settles within the test
  World world(def);
  ClothDef net = test::makeSheet(30, 3.0f, 1.5f, PinPattern::Corners);
  net.mass = 2.0f;
  const ClothId cloth = world.addCloth(net);
  const SphereId sphere = world.addSphere({{0.2f, 3.0f, 0.1f}, {0, 0, 0}, 0.2f, 1.0f});
  for (int step = 0; step < 300; ++step) world.step();
  ASSERT_TRUE(world.isActive(sphere));
  const SphereState s = world.sphere(sphere);
  EXPECT_GT(s.position.y - s.radius, 0.2f);  // well above the ground, held by the net
  EXPECT_LT(length(s.velocity), 0.2f);       // and settling
  EXPECT_GT(test::lowestParticle(world.cloth(cloth)), 0.0f);
}

}  // namespace
}  // namespace drape
