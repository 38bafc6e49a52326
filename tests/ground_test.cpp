// The ground plane: nothing ends below it, and friction stops what slides on it.

#include <gtest/gtest.h>

#include "test_support.h"

namespace drape {
namespace {

WorldDef worldWithGround(float friction = 0.5f) {
  WorldDef def = test::makeWorldDef();
  def.ground = GroundDef{0.0f, friction};
  def.cullRestSeconds = 1000.0f;  // keep resting spheres for the test to look at
  return def;
}

TEST(Ground, DroppedClothNeverEndsAStepBelowTheGround) {
  World world(worldWithGround());
  ClothDef clothDef = test::makeCurtain(20, 1.0f, 1.0f, PinPattern::None);
  clothDef.axisV = {0, 0, 1};  // horizontal, 1 m above the ground
  clothDef.thickness = 0.01f;
  const ClothId cloth = world.addCloth(clothDef);
  for (int step = 0; step < 180; ++step) {
    world.step();
    ASSERT_GE(test::lowestParticle(world.cloth(cloth)), 0.01f - 1e-5f) << "step " << step;
  }
}

TEST(Ground, FallingSpheresNeverEndAStepBelowTheGround) {
  World world(worldWithGround());
  std::vector<SphereId> spheres;
  for (float k = 0; k < 5; ++k) {
    spheres.push_back(world.addSphere({{0.3f * k, 2.0f + k, 0}, {0, -5.0f * k, 0}, 0.1f + 0.05f * k, 1.0f}));
  }
  for (int step = 0; step < 240; ++step) {
    world.step();
    for (SphereId sphere : spheres) {
      const SphereState s = world.sphere(sphere);
      ASSERT_GE(s.position.y - s.radius, -1e-5f) << "step " << step;
    }
  }
}

TEST(Ground, FrictionStopsASlidingSphereNearTheCoulombDistance) {
  const float friction = 0.5f;
  World world(worldWithGround(friction));
  const float speed = 2.0f;
  const SphereId sphere = world.addSphere({{0, 0.1f, 0}, {speed, 0, 0}, 0.1f, 1.0f});
  for (int step = 0; step < 120; ++step) world.step();
  const SphereState s = world.sphere(sphere);
  EXPECT_LT(length(s.velocity), 1e-3f);
  // Sliding under Coulomb friction stops after v^2 / (2 mu g) = 0.41 m.
  const float expected = speed * speed / (2.0f * friction * 9.81f);
  EXPECT_NEAR(s.position.x, expected, 0.25f * expected);
}

TEST(Ground, FrictionlessGroundLetsASphereSlide) {
  World world(worldWithGround(0.0f));
  const SphereId sphere = world.addSphere({{0, 0.1f, 0}, {2.0f, 0, 0}, 0.1f, 1.0f});
  for (int step = 0; step < 60; ++step) world.step();
  EXPECT_NEAR(world.sphere(sphere).velocity.x, 2.0f, 1e-3f);
}

}  // namespace
}  // namespace drape
