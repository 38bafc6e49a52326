// The hot path allocates nothing: World::step after set-up never calls operator new.

#include <gtest/gtest.h>

#include <algorithm>

#include "allocation_counter.h"
#include "test_support.h"

namespace drape {
namespace {

TEST(Allocation, SteppingABusyWorldAllocatesNothing) {
  WorldDef def = test::makeWorldDef(10, 2, 1e-3f);
  def.ground = GroundDef{0.0f, 0.5f};
  def.cullRestSeconds = 0.2f;
  World world(def);
  world.addCloth(test::makeCurtain(30, 2.0f, 2.5f, PinPattern::FirstRow));
  CannonDef cannonDef;
  cannonDef.position = {0, 1.5f, 4};
  cannonDef.launch = {10.0f, 0.15f, 0.25f};
  for (int k = 0; k < 10; ++k) cannonDef.fireTimes.push_back(0.2f * static_cast<float>(k));
  const CannonId cannon = world.addCannon(cannonDef);
  world.step();  // first step: nothing lazy may remain after it
  const long before = test::allocationCount.load();
  for (int step = 0; step < 300; ++step) {
    world.step();
    if (step % 30 == 0) world.fire(cannon);
  }
  EXPECT_EQ(test::allocationCount.load() - before, 0);
  EXPECT_GT(world.stepCount(), 300);
}

// A cloth that can tear, hit by balls that do not tear it: the check after each step's relaxation
// fills a buffer reserved when the cloth was made (only a step that tears rebuilds, and allocates).
TEST(Allocation, SteppingAClothThatCanTearButDoesNotAllocatesNothing) {
  World world(test::makeWorldDef(10, 2));
  ClothDef cloth = test::makeCurtain(30, 2.0f, 2.5f, PinPattern::FirstRow);
  cloth.structural.tearStrain = 10.0f;
  cloth.shear.compliance = 1e-5f;
  cloth.shear.tearForce = 1e4f;
  const ClothId id = world.addCloth(cloth);
  world.addSphere({{0.1f, 1.5f, 2.0f}, {0.0f, 0.0f, -10.0f}, 0.15f, 0.5f});
  world.step();
  const long before = test::allocationCount.load();
  int torn = 0;
  for (int step = 0; step < 60; ++step) torn += world.step().tornLinks;
  EXPECT_EQ(test::allocationCount.load() - before, 0);
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(world.clothCounts(id).tornLinks, 0);
}

// A cloth large enough to be split between two threads and swept as a wavefront over many tiles,
// with compliant (XPBD) shear links, bend links and a ball: the pool, the seam waits and the
// multipliers allocate nothing per step either.
TEST(Allocation, SteppingALargeClothOnTwoThreadsAllocatesNothing) {
  WorldDef def = test::makeWorldDef(4, 2);
  def.threads = 2;
  World world(def);
  ClothDef cloth = test::makeCurtain(200, 4.0f, 4.2f, PinPattern::FirstRowEnds);
  cloth.resolutionV = 190;
  cloth.shear.compliance = 1e-6f;
  world.addCloth(cloth);
  world.addSphere({{0.1f, 2.5f, 2.0f}, {0.0f, 0.0f, -12.0f}, 0.3f, 0.5f});
  ASSERT_EQ(world.threadCount(), 2);
  world.step();
  const long before = test::allocationCount.load();
  for (int step = 0; step < 20; ++step) world.step();
  EXPECT_EQ(test::allocationCount.load() - before, 0);
}

// Aerodynamics in gusting wind on a cloth split between two threads, with a cloth added after the
// air and air given to a world after its cloth: their buffers are made when the cloth or the air is
// added, never in a step.
TEST(Allocation, SteppingClothInGustingAirAllocatesNothing) {
  WorldDef def = test::makeWorldDef(4, 2);
  def.threads = 2;
  AirDef air;
  air.wind = {0.0f, 0.0f, 6.0f};
  air.gust = {0.5f, 1.0f, 0.5f, 9};
  def.air = air;
  World world(def);
  world.addCloth(test::makeCurtain(200, 4.0f, 4.2f, PinPattern::FirstRow));
  World later(test::makeWorldDef(4, 2));
  later.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  later.setAir(air);
  world.step();
  later.step();
  const long before = test::allocationCount.load();
  for (int step = 0; step < 20; ++step) {
    world.step();
    later.step();
  }
  EXPECT_EQ(test::allocationCount.load() - before, 0);
}

// A 300 m/s shot cuts its steps into impact substeps (World's planSubsteps): the cut, the velocity
// rescaling and the extra substeps allocate nothing either.
TEST(Allocation, AStepCutByAFastHitAllocatesNothing) {
  World world(test::makeWorldDef(10, 1));
  world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  world.step();
  world.addSphere({{0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, -300.0f}, 0.04f, 0.1f});
  const long before = test::allocationCount.load();
  int mostSubsteps = 0;
  for (int step = 0; step < 10; ++step) mostSubsteps = std::max(mostSubsteps, world.step().substeps);
  EXPECT_EQ(test::allocationCount.load() - before, 0);
  EXPECT_GT(mostSubsteps, 1);
}

// Colliders of every shape, one of them moved every step by moveCollider, with cloth draped on them
// and balls rolling over them: their contact planes, the mesh's BVH queries and the moves allocate
// nothing.
TEST(Allocation, SteppingClothOnMovingCollidersAllocatesNothing) {
  WorldDef def = test::makeWorldDef(4, 2);
  def.ground = GroundDef{};
  World world(def);
  ColliderDef table;
  table.shape = BoxShape{{0.5f, 0.4f, 0.5f}};
  table.transform.position = {0.0f, 0.4f, 0.0f};
  const ColliderId moving = world.addCollider(table);
  ColliderDef pole;
  pole.shape = CapsuleShape{0.1f, 0.5f};
  pole.transform.position = {0.6f, 0.5f, 0.0f};
  pole.angularVelocity = {0.0f, 1.0f, 0.0f};
  world.addCollider(pole);
  ColliderDef ball;
  ball.shape = SphereShape{0.2f};
  ball.transform.position = {-0.6f, 0.6f, 0.0f};
  world.addCollider(ball);
  ColliderDef plate;
  plate.shape = TriangleMeshShape{{{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}, {0, 1, 2, 0, 2, 3}, 0.01f};
  plate.transform.position = {0.0f, 0.9f, 0.8f};
  world.addCollider(plate);
  world.addCloth(test::makeSheet(40, 2.0f, 1.0f, PinPattern::None));
  for (int k = 0; k < 4; ++k) world.addSphere({{0.3f * static_cast<float>(k) - 0.5f, 1.5f, 0.8f}, {}, 0.1f, 1.0f});
  world.step();
  const long before = test::allocationCount.load();
  for (int step = 0; step < 60; ++step) {
    world.moveCollider(moving, {{0.002f * static_cast<float>(step), 0.4f, 0.0f}, {}});
    world.step();
  }
  EXPECT_EQ(test::allocationCount.load() - before, 0);
}

// Sleeping: a net and the ball on it fall asleep, a second ball wakes them, they sleep again, the
// balls on the ground sleep and are culled; on two threads with a cloth large enough to split. The
// groups, the wake queue and the grids of sleeping are sized when the world and its cloths are made.
TEST(Allocation, FallingAsleepAndWakingAllocatesNothing) {
  WorldDef def = test::makeWorldDef(10, 1, 1e-3f);
  def.ground = GroundDef{};
  def.damping = 2.0f;
  def.threads = 2;
  def.sleep.enabled = true;
  def.sleep.seconds = 0.2f;
  World world(def);
  const ClothId net = world.addCloth(test::makeSheet(30, 2.0f, 1.5f, PinPattern::Corners));
  const ClothId floor = world.addCloth(test::makeSheet(160, 4.0f, 0.05f, PinPattern::None));
  world.addSphere({{0.0f, 1.8f, 0.0f}, {}, 0.15f, 0.5f});
  world.step();
  const long before = test::allocationCount.load();
  bool slept = false, woke = false;
  for (int step = 0; step < 900; ++step) {
    world.step();
    if (step == 450) {
      world.addSphere({{0.0f, 2.5f, 0.0f}, {}, 0.15f, 0.5f});
      world.addSphere({{1.5f, 0.5f, 1.5f}, {}, 0.1f, 0.5f});  // lands on the floor cloth
    }
    slept = slept || (world.isSleeping(net) && world.isSleeping(floor));
    woke = woke || (slept && !world.isSleeping(net));
  }
  EXPECT_EQ(test::allocationCount.load() - before, 0);
  EXPECT_TRUE(slept);
  EXPECT_TRUE(woke);
}

// Self-collision finds its candidates and sides in arrays sized when a cloth turns it on: piling up
// on a ball (the hash, contacts, quiet patches and sides all busy) allocates nothing per step.
TEST(Allocation, SelfCollisionAllocatesNothing) {
  WorldDef def = test::makeWorldDef(5, 2);
  def.ground = GroundDef{};
  World world(def);
  ColliderDef ball;
  ball.shape = SphereShape{0.2f};
  ball.transform.position = {0.0f, 0.2f, 0.0f};
  world.addCollider(ball);
  ClothDef cloth = test::makeSheet(32, 1.0f, 0.6f, PinPattern::None);
  cloth.selfCollision = true;
  world.addCloth(cloth);
  world.step();
  const long before = test::allocationCount.load();
  for (int step = 0; step < 90; ++step) world.step();
  EXPECT_EQ(test::allocationCount.load() - before, 0);
}

}  // namespace
}  // namespace drape
