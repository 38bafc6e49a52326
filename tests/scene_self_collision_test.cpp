// The shipped self-collision scenes. scenes/curtains.json: a pole pushes one curtain into another
// hanging behind it, and at no time do they pass through each other (they do without
// self-collision). scenes/pile.json: a sheet dropped nearly upright onto a small box on the ground
// piles into folds. Stepped until it has settled, no two of its triangles pass through
// each other (tests/triangle_intersection.h) and no particle is below the ground by more than the
// thickness. Without self-collision the same drop ends with 96 pairs of triangles through each other.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "triangle_intersection.h"

namespace {

const std::string kPileScene = std::string(DRAPE_SOURCE_DIR) + "/scenes/pile.json";
const std::string kCurtainsScene = std::string(DRAPE_SOURCE_DIR) + "/scenes/curtains.json";

/// Steps of the check: 2.5 s. The sheet lands at about 0.3 s and is at rest in its folds by 1.5 s
/// (the README's picture is at 2 s).
constexpr int kSettleSteps = 150;

/// The lowest particle of every cloth of the world, metres.
float lowestParticle(const drape::World& world) {
  float lowest = 1e30f;
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothView view = world.cloth(world.clothId(c));
    for (float y : view.y) lowest = std::min(lowest, y);
  }
  return lowest;
}

/// The highest particle of every cloth of the world, metres.
float highestParticle(const drape::World& world) {
  float highest = -1e30f;
  for (int c = 0; c < world.clothCount(); ++c) {
    const drape::ClothView view = world.cloth(world.clothId(c));
    for (float y : view.y) highest = std::max(highest, y);
  }
  return highest;
}

TEST(ScenePile, TheShippedPileHasSelfCollisionOnAndAGround) {
  const drape_scene::SceneResult result = drape_scene::loadSceneFile(kPileScene);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.scene->cloths.size(), 1u);
  EXPECT_TRUE(result.scene->cloths[0].cloth.selfCollision);
  EXPECT_TRUE(result.scene->world.ground.has_value());
}

// The check self-collision exists for: a cloth piled on itself does not pass through itself.
TEST(ScenePile, ThePileSettlesWithNoTrianglesThroughEachOtherAndNothingUnderTheGround) {
  const drape_scene::SceneResult result = drape_scene::loadSceneFile(kPileScene);
  ASSERT_TRUE(result.ok()) << result.error;
  const drape_scene::Scene& scene = *result.scene;
  drape_scene::SceneWorld built = drape_scene::buildWorld(scene);
  const float ground = scene.world.ground->height;
  const float thickness = scene.cloths[0].cloth.thickness;
  int droppingSteps = 0;  // steps that found more self-contacts than the library had room for
  for (int step = 0; step < kSettleSteps; ++step) {
    const drape::StepResult stepped = drape_scene::stepScene(built);
    ASSERT_EQ(stepped.flags & drape::kStepNonFinite, 0u) << "step " << step;
    if (stepped.flags & drape::kStepContactCapacity) ++droppingSteps;
  }
  const int crossings = drape::testing::intersectingTrianglePairs(built.world);
  const float lowest = lowestParticle(built.world);
  const float highest = highestParticle(built.world);
  const std::string numbers = "after " + std::to_string(kSettleSteps) + " steps: " + std::to_string(crossings) +
                              " pairs of triangles through each other, lowest particle " + std::to_string(lowest) +
                              " m, highest " + std::to_string(highest) + " m (ground " + std::to_string(ground) +
                              " m, thickness " + std::to_string(thickness) + " m); " + std::to_string(droppingSteps) +
                              " steps dropped contacts";
  std::printf("pile: %s\n", numbers.c_str());
  EXPECT_LT(highest, 0.5f) << "the sheet has fallen onto the box: " << numbers;
  EXPECT_GE(lowest, ground - thickness) << numbers;
  EXPECT_EQ(droppingSteps, 0) << numbers;
  EXPECT_EQ(crossings, 0) << numbers;
}

// Cloth-cloth contact: the front curtain, pushed by the pole, presses on the back one and neither
// passes through the other, checked every quarter second over 3 s (the pole's swing and back).
// Without self-collision the same run has 353 pairs through each other at 0.5 s.
TEST(SceneCurtains, PushedIntoEachOtherTheCurtainsNeverPassThrough) {
  const drape_scene::SceneResult result = drape_scene::loadSceneFile(kCurtainsScene);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.scene->cloths.size(), 2u);
  for (const drape_scene::NamedCloth& cloth : result.scene->cloths) EXPECT_TRUE(cloth.cloth.selfCollision);
  drape_scene::SceneWorld built = drape_scene::buildWorld(*result.scene);
  for (int step = 1; step <= 180; ++step) {
    const drape::StepResult stepped = drape_scene::stepScene(built);
    ASSERT_EQ(stepped.flags & drape::kStepNonFinite, 0u) << "step " << step;
    if (step % 15 == 0) {
      ASSERT_EQ(drape::testing::intersectingTrianglePairs(built.world), 0) << "step " << step;
    }
  }
}

}  // namespace
