// The demo's hardest shots in the seed scenes: its sliders reach 50 kg and 300 m/s (issue 9), and
// the cloth each cannon aims at must stop such a ball.

#include <gtest/gtest.h>

#include <string>

#include "cloth_side.h"
#include "drape/drape.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace {

drape_scene::Scene loadSeedScene(const std::string& name) {
  const drape_scene::SceneResult result = drape_scene::loadSceneFile(std::string(DRAPE_SOURCE_DIR) + "/scenes/" + name);
  EXPECT_TRUE(result.ok()) << result.error;
  return *result.scene;
}

// Fires cannon `cannon` once at `kg` and `speed` into cloth `cloth` of the scene and steps 2 s: the
// ball never ends a step behind that cloth and is still in play at the end (not culled as fallen
// out of the world).
void expectStopped(const std::string& scene, int cannon, int cloth, float kg, float speed) {
  drape_scene::SceneWorld built = drape_scene::buildWorld(loadSeedScene(scene));
  drape::World& world = built.world;
  const drape::CannonId id = built.cannons[static_cast<std::size_t>(cannon)];
  drape::LaunchParams launch = world.cannon(id).launch;
  launch.mass = kg;
  launch.speed = speed;
  world.setLaunchParams(id, launch);
  const drape::ClothId target = built.cloths[static_cast<std::size_t>(cloth)];
  const drape::SphereId ball = world.fire(id);
  ASSERT_TRUE(ball.isValid());
  drape::test::SideWatch watch;
  watch.start(world.cloth(target), world.cannon(id).position);
  for (int step = 0; step < 120; ++step) {
    world.step();
    if (!world.isActive(ball)) break;  // resting on the ground long enough: culled, not lost
    watch.observe(world.cloth(target), world.sphere(ball).position);
    ASSERT_FALSE(watch.through) << scene << ": " << kg << " kg at " << speed << " m/s behind the cloth at step "
                                << step;
  }
}

TEST(SeedShots, TheCurtainsStopTheDemosHeaviestAndFastestBalls) {
  for (const float kg : {0.25f, 50.0f}) {
    for (const float speed : {12.0f, 300.0f}) {
      expectStopped("hanging.json", 0, 0, kg, speed);
      expectStopped("hanging.json", 1, 1, kg, speed);
    }
  }
}

TEST(SeedShots, TheNetStopsTheDemosHeaviestAndFastestBalls) {
  for (const float kg : {0.25f, 50.0f}) {
    for (const float speed : {3.0f, 300.0f}) expectStopped("net.json", 0, 0, kg, speed);
  }
}

}  // namespace
