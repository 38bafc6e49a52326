// The demo's drag through moving attachments (particle_drag.h) and its simulation switches
// (simulation_switches.h), with no window: a grabbed particle follows the cursor's point in its plane
// step by step, no faster than kMaxDragSpeed, and leaves with the drag's velocity when let go; the
// wind switch takes the scene's air and wind pressure away and gives them back; the self-collision
// switch turns it on and off for every cloth.

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "demo_input.h"
#include "drape/drape.h"
#include "particle_drag.h"
#include "simulation_switches.h"

namespace {

using namespace drape_demo;

/// A 10 x 10 curtain, 1 m wide, hanging from its top row in the plane z = 0.
struct Curtain {
  drape::World world;
  drape::ClothId cloth;
};

Curtain makeCurtain() {
  drape::WorldDef def;
  def.solver = {4, 4, 0.0f, false};
  Curtain curtain{drape::World(def), {}};
  drape::ClothDef cloth;
  cloth.origin = {-0.5f, 2.0f, 0.0f};
  cloth.resolutionU = cloth.resolutionV = 10;
  cloth.pinned = drape::pinnedParticles(drape::PinPattern::FirstRow, 10, 10);
  curtain.cloth = curtain.world.addCloth(cloth);
  return curtain;
}

drape::Vec3 position(const drape::World& world, drape::ClothId cloth, int k) {
  const drape::ClothView view = world.cloth(cloth);
  return {view.x[k], view.y[k], view.z[k]};
}

drape::Vec3 velocity(const drape::World& world, drape::ClothId cloth, int k) {
  const drape::ClothView view = world.cloth(cloth);
  return drape::Vec3{view.x[k] - view.previousX[k], view.y[k] - view.previousY[k], view.z[k] - view.previousZ[k]} /
         world.substepSeconds();
}

TEST(DemoDrag, AStepTowardsTheCursorIsHeldWithinTheSpeedLimit) {
  const drape::Vec3 from{1.0f, 2.0f, 3.0f};
  EXPECT_EQ(dragStepTarget(from, {1.1f, 2.0f, 3.0f}, 0.1f, 2.0f), (drape::Vec3{1.1f, 2.0f, 3.0f}));
  const drape::Vec3 far = dragStepTarget(from, {11.0f, 2.0f, 3.0f}, 0.1f, 2.0f);
  EXPECT_NEAR(far.x, 1.2f, 1e-6f);
  EXPECT_EQ(far.y, 2.0f);
}

// The bottom corner, grabbed and dragged 0.3 m towards the camera's right, follows the cursor's
// point, is held by an attachment meanwhile (inverse mass 0), and is let go moving as it was dragged.
TEST(DemoDrag, AGrabbedParticleFollowsTheCursorAndLeavesWithTheDragsVelocity) {
  Curtain curtain = makeCurtain();
  drape::World& world = curtain.world;
  for (int step = 0; step < 30; ++step) world.step();  // hanging still
  const int corner = 99;                               // (9, 9)
  const drape::Vec3 start = position(world, curtain.cloth, corner);
  ParticleDrag drag(world, curtain.cloth, corner, {0.0f, 0.0f, 1.0f});  // the camera on +z
  EXPECT_EQ(world.cloth(curtain.cloth).inverseMass[corner], 0.0f);
  const drape::Vec3 eye{0.0f, start.y, 5.0f};
  // The cursor moves 1 cm to the right a step, for 30 steps (0.6 m/s).
  for (int step = 1; step <= 30; ++step) {
    const drape::Vec3 point = start + drape::Vec3{0.01f * static_cast<float>(step), 0.0f, 0.0f};
    drag.follow({eye, drape::normalize(point - eye)});
    EXPECT_NEAR(drag.target().z, start.z, 1e-5f) << "in the plane facing the camera";
    drag.beforeStep(world);
    world.step();
    const drape::Vec3 now = position(world, curtain.cloth, corner);
    ASSERT_NEAR(now.x, point.x, 1e-4f) << "step " << step;
    ASSERT_NEAR(now.y, point.y, 1e-4f) << "step " << step;
  }
  drag.release(world);
  EXPECT_GT(world.cloth(curtain.cloth).inverseMass[corner], 0.0f) << "free again";
  EXPECT_NEAR(velocity(world, curtain.cloth, corner).x, 0.6f, 1e-2f) << "moving as it was dragged";
}

// A cursor that jumps 10 m away pulls the particle there at kMaxDragSpeed, not at once.
TEST(DemoDrag, AFarJumpOfTheCursorIsFollowedAtTheDragSpeedLimit) {
  Curtain curtain = makeCurtain();
  drape::World& world = curtain.world;
  const int corner = 99;
  const drape::Vec3 start = position(world, curtain.cloth, corner);
  ParticleDrag drag(world, curtain.cloth, corner, {0.0f, 0.0f, 1.0f});
  const drape::Vec3 eye{start.x, start.y, 5.0f};
  drag.follow({eye, drape::normalize(start + drape::Vec3{10.0f, 0.0f, 0.0f} - eye)});
  drag.beforeStep(world);
  world.step();
  const float moved = position(world, curtain.cloth, corner).x - start.x;
  EXPECT_NEAR(moved, kMaxDragSpeed * world.def().timestep, 1e-4f);
}

TEST(DemoSwitches, EverySwitchHasAKeyWithAHelpLineAndAFlag) {
  for (const SimulationSwitch& each : simulationSwitches()) {
    const KeyBinding* binding = findKeyBinding(each.key);
    ASSERT_NE(binding, nullptr) << each.label;
    EXPECT_EQ(binding->action, Action::Switch) << each.label;
    EXPECT_NE(binding->description[0], '\0') << each.label;
    EXPECT_EQ(findSwitch(each.key), &each);
    EXPECT_NE(each.on, nullptr);
    EXPECT_NE(each.apply, nullptr);
  }
  EXPECT_NE(findSwitch(GLFW_KEY_A), nullptr) << "A switches the wind";
  EXPECT_NE(findSwitch(GLFW_KEY_C), nullptr) << "C switches self-collision";
  EXPECT_EQ(findSwitch(GLFW_KEY_H), nullptr);
}

// Off, the wind switch leaves the world without air or wind pressure; on again, the scene's air
// (its density and coefficients) comes back with the panel's wind and gusts.
TEST(DemoSwitches, TheWindSwitchTakesTheAirAwayAndGivesTheScenesBack) {
  drape::WorldDef def;
  drape::AirDef sceneAir;
  sceneAir.wind = {6.0f, 0.0f, 0.0f};
  sceneAir.density = 0.9f;
  sceneAir.gust.amplitude = 0.3f;
  def.air = sceneAir;
  def.wind = {0.0f, 0.0f, 1.0f};
  drape::World world(def);
  Controls controls;
  controls.sceneAir = def.air;
  controls.windVelocity = {2.0f, 0.0f, 0.0f};  // the panel's
  controls.gusts = 0.1f;
  controls.wind = def.wind;
  controls.windOn = false;
  applyWind(world, controls);
  EXPECT_FALSE(world.def().air.has_value());
  EXPECT_EQ(world.def().wind, drape::Vec3{});
  controls.windOn = true;
  applyWind(world, controls);
  ASSERT_TRUE(world.def().air.has_value());
  EXPECT_EQ(world.def().air->wind, (drape::Vec3{2.0f, 0.0f, 0.0f}));
  EXPECT_EQ(world.def().air->density, 0.9f);
  EXPECT_EQ(world.def().air->gust.amplitude, 0.1f);
  EXPECT_EQ(world.def().wind, (drape::Vec3{0.0f, 0.0f, 1.0f}));
  // A scene without air gets none while the panel asks for no wind.
  Controls still;
  EXPECT_FALSE(airOf(still).has_value());
  still.windVelocity = {1.0f, 0.0f, 0.0f};
  EXPECT_TRUE(airOf(still).has_value());
}

// The self-collision switch starts as the scene has it (on when any cloth has it) and turns it on
// and off for every cloth, whatever each had.
TEST(DemoSwitches, TheSelfCollisionSwitchTurnsItForEveryCloth) {
  drape::World world{drape::WorldDef{}};
  drape::ClothDef plain;
  plain.resolutionU = plain.resolutionV = 4;
  const drape::ClothId first = world.addCloth(plain);
  const drape::ClothId second = world.addCloth(plain);
  EXPECT_FALSE(anySelfCollision(world)) << "off by default";
  world.setSelfCollision(second, true);
  EXPECT_TRUE(anySelfCollision(world)) << "one cloth is enough to start the switch on";

  Controls controls;
  controls.selfCollisionOn = true;
  applySelfCollision(world, controls);
  EXPECT_TRUE(world.selfCollision(first));
  EXPECT_TRUE(world.selfCollision(second));
  controls.selfCollisionOn = false;
  applySelfCollision(world, controls);
  EXPECT_FALSE(world.selfCollision(first));
  EXPECT_FALSE(world.selfCollision(second));
  EXPECT_FALSE(anySelfCollision(world));
  // The world still steps with it flipped on between steps (its scratch is sized by the setter).
  controls.selfCollisionOn = true;
  applySelfCollision(world, controls);
  for (int s = 0; s < 3; ++s) EXPECT_EQ(world.step().flags & drape::kStepNonFinite, 0u);
}

// The tearing switch holds or frees every cloth that can tear, and leaves the others as they are.
TEST(DemoSwitches, TheTearingSwitchHoldsAndFreesEveryTearingCloth) {
  drape::World world{drape::WorldDef{}};
  drape::ClothDef tearing;
  tearing.resolutionU = tearing.resolutionV = 4;
  tearing.structural.tearStrain = 0.2f;
  drape::ClothDef plain;
  plain.resolutionU = plain.resolutionV = 4;
  const drape::ClothId torn = world.addCloth(tearing);
  const drape::ClothId other = world.addCloth(plain);
  Controls controls;
  EXPECT_TRUE(controls.tearingOn) << "a scene's tearing cloths tear at first";
  controls.tearingOn = false;
  applyTearing(world, controls);
  EXPECT_FALSE(world.tearing(torn));
  EXPECT_FALSE(world.tearing(other));
  controls.tearingOn = true;
  applyTearing(world, controls);
  EXPECT_TRUE(world.tearing(torn));
  EXPECT_FALSE(world.tearing(other)) << "it cannot tear: no threshold";
  EXPECT_NE(findSwitch(GLFW_KEY_T), nullptr);
}

}  // namespace
