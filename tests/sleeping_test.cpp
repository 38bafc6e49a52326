// Sleeping (WorldDef::sleep, docs/physics.md "Sleeping"): cloth and spheres at rest stop being
// simulated, keep their bytes while asleep, and wake, exactly as bodies that were awake and at rest,
// when something reaches or moves them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cloth_side.h"
#include "test_support.h"

namespace drape {
namespace {

constexpr int kMostSteps = 1200;  // 20 s: every cloth of these tests settles well within it

// The seed scenes' solver (4 substeps of 2 sweeps) with sleeping on, and damping that brings a
// swinging curtain to rest within 10 s (with the seed net's 0.5 it swings for 30 s).
WorldDef sleepyWorldDef(bool ground, float sleepSeconds = 0.5f) {
  WorldDef def = test::makeWorldDef(2, 4, 1e-3f);
  def.damping = 2.0f;
  if (ground) def.ground = GroundDef{0.0f, 0.5f};
  def.sleep.enabled = true;
  def.sleep.speed = 0.01f;
  def.sleep.seconds = sleepSeconds;
  return def;
}

// Steps until the cloth sleeps; returns the steps taken (kMostSteps + 1 if it never did).
int stepUntilAsleep(World& world, ClothId cloth) {
  for (int step = 1; step <= kMostSteps; ++step) {
    world.step();
    if (world.isSleeping(cloth)) return step;
  }
  return kMostSteps + 1;
}

std::vector<float> positionsOf(const World& world, ClothId cloth) {
  std::vector<float> state;
  test::appendPositions(world.cloth(cloth), state);
  return state;
}

float fastestParticle(const World& world, ClothId cloth) {
  const ClothView view = world.cloth(cloth);
  float fastest = 0.0f;
  for (std::size_t k = 0; k < view.x.size(); ++k)
    fastest = std::max(fastest, length(test::particleVelocity(world, view, k)));
  return fastest;
}

// A world with a curtain that starts horizontal, held along one edge, swings down and comes to rest
// hanging from it; stepped until it sleeps.
struct SleepingCurtain {
  explicit SleepingCurtain(float sleepSeconds = 0.5f, bool ground = false)
      : world(sleepyWorldDef(ground, sleepSeconds)),
        cloth(world.addCloth(test::makeSheet(30, 2.0f, 3.0f, PinPattern::FirstRow))),
        stepsToSleep(stepUntilAsleep(world, cloth)) {}
  World world;
  ClothId cloth;
  int stepsToSleep;
};

TEST(Sleeping, IsOffByDefault) {
  const WorldDef def;
  EXPECT_FALSE(def.sleep.enabled);
  World world(test::makeWorldDef(2, 4));
  const ClothId cloth = world.addCloth(test::makeCurtain(10, 1.0f, 1.0f, PinPattern::FirstRow));
  for (int step = 0; step < 600; ++step) world.step();
  EXPECT_FALSE(world.isSleeping(cloth));
}

TEST(Sleeping, AHangingCurtainFallsAsleepAfterTheSettingsTimeStillAndKeepsItsBytes) {
  SleepingCurtain curtain;
  World& world = curtain.world;
  ASSERT_LE(curtain.stepsToSleep, kMostSteps) << "the curtain never fell asleep";
  std::printf("the curtain fell asleep after %d steps\n", curtain.stepsToSleep);
  // It swung for seconds, and fell asleep 0.5 s (30 steps) after it stopped: not before.
  EXPECT_GT(curtain.stepsToSleep, 120);
  // Asleep it has zero velocity, and every byte stays while nothing wakes it.
  EXPECT_EQ(fastestParticle(world, curtain.cloth), 0.0f);
  const std::vector<float> asleep = positionsOf(world, curtain.cloth);
  for (int step = 0; step < 600; ++step) world.step();
  EXPECT_TRUE(world.isSleeping(curtain.cloth));
  EXPECT_EQ(positionsOf(world, curtain.cloth), asleep);
  // It hangs: its lowest row is about the curtain's length below the pins (2 m, stretched a little).
  const ClothView view = world.cloth(curtain.cloth);
  const float lowest = *std::min_element(view.y.begin(), view.y.end());
  EXPECT_NEAR(lowest, 1.0f, 0.05f);
}

// Where the sleeping cloth stopped is where an awake one comes to rest: it fell asleep moving slower
// than 1 cm/s.
TEST(Sleeping, ACurtainSleepsWhereTheSameCurtainAwakeComesToRest) {
  SleepingCurtain curtain;
  ASSERT_LE(curtain.stepsToSleep, kMostSteps);
  WorldDef awakeDef = sleepyWorldDef(false);
  awakeDef.sleep.enabled = false;
  World awake(awakeDef);
  const ClothId cloth = awake.addCloth(test::makeSheet(30, 2.0f, 3.0f, PinPattern::FirstRow));
  for (int step = 0; step < curtain.stepsToSleep + 600; ++step) awake.step();
  const std::vector<float> asleep = positionsOf(curtain.world, curtain.cloth);
  const std::vector<float> rest = positionsOf(awake, cloth);
  float farthest = 0.0f;
  for (std::size_t k = 0; k < rest.size(); ++k) farthest = std::max(farthest, std::fabs(rest[k] - asleep[k]));
  EXPECT_LT(farthest, 0.01f) << "the awake curtain came to rest this far (m) from where the other fell asleep";
  EXPECT_LT(fastestParticle(awake, cloth), 0.01f);
}

TEST(Sleeping, ASheetDroppedOnTheGroundFallsAsleepThere) {
  World world(sleepyWorldDef(true));
  const ClothId sheet = world.addCloth(test::makeSheet(30, 2.0f, 0.5f, PinPattern::None));
  const int steps = stepUntilAsleep(world, sheet);
  ASSERT_LE(steps, kMostSteps) << "the sheet never fell asleep";
  EXPECT_GT(steps, 30);  // it fell for about 0.3 s, then rested 0.5 s at least
  const std::vector<float> asleep = positionsOf(world, sheet);
  const ClothView view = world.cloth(sheet);
  for (const float y : view.y) EXPECT_NEAR(y, 0.0f, 0.01f);  // on the ground (its thickness above it)
  for (int step = 0; step < 300; ++step) world.step();
  EXPECT_EQ(positionsOf(world, sheet), asleep);
}

}  // namespace
}  // namespace drape
