// Sleeping (WorldDef::sleep, docs/physics.md "Sleeping"): cloth and spheres at rest stop being
// simulated, keep their bytes while asleep, and wake, exactly as bodies that were awake and at rest,
// when something reaches or moves them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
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

// The sheet of the curtain tests hangs from its edge at z = -1 (its pinned row), down to y = 1.
constexpr float kCurtainPlane = -1.0f;

// A ball 5 cm in front of the hanging curtain's plane (its contact box reaches the cloth in the first
// substep), thrown at it at 5 m/s.
SphereDef ballAtCurtain() { return {{0.0f, 2.0f, kCurtainPlane + 0.16f}, {0.0f, 0.0f, -5.0f}, 0.1f, 0.25f}; }

// The same cloth, awake, put where the sleeping one is with zero velocity (setParticle).
ClothId copyOfSleepingCloth(World& awake, const World& asleep, ClothId sleeping, const ClothDef& def) {
  const ClothId copy = awake.addCloth(def);
  const ClothView view = asleep.cloth(sleeping);
  for (std::size_t k = 0; k < view.x.size(); ++k)
    awake.setParticle(copy, static_cast<int>(k), test::particle(view, k), false);  // pins stay pinned
  return copy;
}

// A ball thrown at a sleeping curtain wakes it in the substep it comes near, and from then on the two
// move exactly (to the bit) as a curtain that was awake, at rest where the sleeping one was, and the
// same ball do. The curtain catches the ball: it does not pass through.
TEST(Sleeping, ABallThrownAtASleepingCurtainWakesItAndItMovesExactlyAsAnAwakeCurtain) {
  SleepingCurtain curtain(1.0f);  // a second still to sleep: it cannot fall asleep again within the test
  ASSERT_LE(curtain.stepsToSleep, kMostSteps);
  WorldDef awakeDef = sleepyWorldDef(false);
  awakeDef.sleep.enabled = false;
  World awake(awakeDef);
  const ClothId copy =
      copyOfSleepingCloth(awake, curtain.world, curtain.cloth, test::makeSheet(30, 2.0f, 3.0f, PinPattern::FirstRow));
  const SphereId ball = curtain.world.addSphere(ballAtCurtain());
  const SphereId awakeBall = awake.addSphere(ballAtCurtain());
  test::SideWatch watch;
  watch.start(curtain.world.cloth(curtain.cloth), curtain.world.sphere(ball).position);
  ASSERT_NE(watch.side, 0);
  for (int step = 0; step < 45; ++step) {
    curtain.world.step();
    awake.step();
    ASSERT_FALSE(curtain.world.isSleeping(curtain.cloth)) << "step " << step;
    ASSERT_EQ(positionsOf(curtain.world, curtain.cloth), positionsOf(awake, copy)) << "step " << step;
    const Vec3 p = curtain.world.sphere(ball).position, q = awake.sphere(awakeBall).position;
    ASSERT_TRUE(p.x == q.x && p.y == q.y && p.z == q.z) << "step " << step;
    watch.observe(curtain.world.cloth(curtain.cloth), p);
  }
  EXPECT_FALSE(watch.through);
  // The hit moved the curtain: it gave way by centimetres (at rest a particle moves under 0.2 mm a step).
  const ClothView view = curtain.world.cloth(curtain.cloth);
  EXPECT_LT(*std::min_element(view.z.begin(), view.z.end()), kCurtainPlane - 0.02f);
}

// Each way the user can change a sleeping cloth or the forces on it wakes it at once, and the cloth
// then moves.
TEST(Sleeping, SettersThatChangeTheClothOrItsForcesWakeIt) {
  struct Case {
    const char* name;
    void (*change)(World&, ClothId);
  };
  const Case cases[] = {
      {"setParticle",
       [](World& w, ClothId c) {
         w.setParticle(c, 900 - 15, {0.0f, 1.0f, kCurtainPlane + 0.5f}, false);
       }},
      {"setWind",
       [](World& w, ClothId) {
         w.setWind({0.0f, 0.0f, 2.0f});
       }},
      {"setAir",
       [](World& w, ClothId) {
         AirDef air;
         air.wind = {0.0f, 0.0f, 4.0f};
         w.setAir(air);
       }},
      {"setGravity",
       [](World& w, ClothId) {
         w.setGravity({3.0f, -9.81f, 0.0f});
       }},
      {"setConstraintParams",
       [](World& w, ClothId c) {
         ConstraintParams soft;
         soft.compliance = 1e-3f;
         w.setConstraintParams(c, ConstraintKind::Structural, soft);
       }},
      {"wake", [](World& w, ClothId c) { w.wake(c); }},
  };
  for (const Case& change : cases) {
    SleepingCurtain curtain;
    ASSERT_LE(curtain.stepsToSleep, kMostSteps);
    const std::vector<float> asleep = positionsOf(curtain.world, curtain.cloth);
    change.change(curtain.world, curtain.cloth);
    EXPECT_FALSE(curtain.world.isSleeping(curtain.cloth)) << change.name;
    for (int step = 0; step < 10; ++step) curtain.world.step();
    if (std::string(change.name) == "wake") {
      // Nothing changed: woken, it stays where it slept to within its motion at rest (sub-millimetre).
      const std::vector<float> now = positionsOf(curtain.world, curtain.cloth);
      for (std::size_t k = 0; k < now.size(); ++k) ASSERT_NEAR(now[k], asleep[k], 1e-3f) << k;
    } else {
      EXPECT_NE(positionsOf(curtain.world, curtain.cloth), asleep) << change.name;
    }
  }
}

// A curtain held by an attachment sleeps while the attachment stands still, and wakes when it moves:
// a frame of its own moved by moveAttachment, or a collider that is given a velocity (noticed at the
// start of the next step).
TEST(Sleeping, AMovingAttachmentWakesItsCloth) {
  for (const bool toCollider : {false, true}) {
    World world(sleepyWorldDef(false));
    const ClothId cloth = world.addCloth(test::makeSheet(30, 2.0f, 3.0f, PinPattern::FirstRow));
    std::vector<int> row(30);
    for (int i = 0; i < 30; ++i) row[i] = i;
    ColliderDef rail;
    rail.shape = CapsuleShape{0.02f, 1.2f};
    rail.transform.position = {0.0f, 3.2f, kCurtainPlane};
    const ColliderId collider = world.addCollider(rail);
    const AttachmentId attachment =
        toCollider ? world.attach(cloth, row, collider) : world.attach(cloth, row, Transform{});
    ASSERT_LE(stepUntilAsleep(world, cloth), kMostSteps) << "to collider " << toCollider;
    for (int step = 0; step < 30; ++step) world.step();
    EXPECT_TRUE(world.isSleeping(cloth));
    if (toCollider) {
      world.setColliderVelocity(collider, {0.5f, 0.0f, 0.0f}, {});
    } else {
      world.moveAttachment(attachment, {{0.01f, 0.0f, 0.0f}, {}});
      EXPECT_FALSE(world.isSleeping(cloth));
    }
    world.step();
    EXPECT_FALSE(world.isSleeping(cloth)) << "to collider " << toCollider;
    // The held row went with the attachment.
    const float moved = world.cloth(cloth).x[0] - (-1.0f);
    EXPECT_GT(moved, 0.005f) << "to collider " << toCollider;
  }
}

// A sheet asleep on the ground wakes when a moving collider comes within reach of it, not while it
// is far away, and is then pushed by it (nothing passes through: no particle is left inside the box).
TEST(Sleeping, AMovingColliderWakesTheClothItComesNear) {
  World world(sleepyWorldDef(true));
  const ClothId sheet = world.addCloth(test::makeSheet(30, 2.0f, 0.2f, PinPattern::None));
  ASSERT_LE(stepUntilAsleep(world, sheet), kMostSteps);
  ColliderDef plough;
  plough.shape = BoxShape{{0.1f, 0.2f, 1.5f}};
  plough.transform.position = {-3.0f, 0.2f, 0.0f};
  plough.linearVelocity = {1.0f, 0.0f, 0.0f};
  const ColliderId box = world.addCollider(plough);  // adding it wakes everything once
  int wokeAt = -1;
  for (int step = 0; step < 150; ++step) {
    world.step();
    if (wokeAt < 0 && !world.isSleeping(sheet) && step > 60) wokeAt = step;
  }
  // It fell asleep again (far from the box, still) and woke as the box came: the box's face was then
  // less than a link and a thickness (about 8 cm) from the sheet's edge at x = -1, plus a step's travel.
  ASSERT_GT(wokeAt, 0);
  const float face = -3.0f + 1.0f * static_cast<float>(wokeAt + 1) / 60.0f + 0.1f;
  EXPECT_GT(face, -1.0f - 0.2f) << "woke too early, the box at " << face;
  EXPECT_LT(face, -1.0f + 0.01f) << "woke too late, the box at " << face;
  const float boxX = world.collider(box).transform.position.x;
  const ClothView view = world.cloth(sheet);
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    const bool inside = std::fabs(view.x[k] - boxX) < 0.1f - 0.02f && view.y[k] < 0.4f && std::fabs(view.z[k]) < 1.5f;
    ASSERT_FALSE(inside) << "particle " << k << " inside the box";
  }
  EXPECT_GT(*std::min_element(view.x.begin(), view.x.end()), -1.0f + 0.3f);  // pushed along
}

// A net held at its corners catches a ball; the two come to rest and fall asleep together. A second
// ball dropped on the first wakes both, and the net still holds them. The library's solver (10 sweeps)
// and sleep settings: with 2 sweeps the edges of a net this taut flicker at 5.5 cm/s for ever, faster
// than the default 5 cm/s, and with 10 at 1.3 cm/s.
TEST(Sleeping, ABallRestingOnASleepingNetSleepsAndWakesWhenHit) {
  WorldDef def = test::makeWorldDef(10, 1, 1e-3f);
  def.ground = GroundDef{};
  def.damping = 2.0f;
  def.sleep.enabled = true;
  World world(def);
  const ClothId net = world.addCloth(test::makeSheet(30, 2.0f, 1.5f, PinPattern::Corners));
  const SphereId first = world.addSphere({{0.0f, 1.8f, 0.0f}, {}, 0.15f, 0.5f});
  ASSERT_LE(stepUntilAsleep(world, net), kMostSteps);
  EXPECT_TRUE(world.isSleeping(first));  // one group: they fell asleep together
  const Vec3 resting = world.sphere(first).position;
  EXPECT_LT(resting.y, 1.5f + 0.15f - 0.05f);  // in the net's sag
  EXPECT_GT(resting.y, 0.5f);                  // held above the ground
  EXPECT_EQ(length(world.sphere(first).velocity), 0.0f);
  for (int step = 0; step < 120; ++step) world.step();
  const Vec3 still = world.sphere(first).position;
  EXPECT_TRUE(still.x == resting.x && still.y == resting.y && still.z == resting.z);
  EXPECT_TRUE(world.isSleeping(first));

  const SphereId second = world.addSphere({{0.0f, resting.y + 1.0f, 0.0f}, {}, 0.15f, 0.5f});
  bool woke = false;
  for (int step = 0; step < 60; ++step) {
    world.step();
    woke = woke || (!world.isSleeping(first) && !world.isSleeping(net));
  }
  EXPECT_TRUE(woke);
  ASSERT_TRUE(world.isActive(first) && world.isActive(second));
  EXPECT_GT(world.sphere(first).position.y, 0.3f);  // still held by the net (0.15 m balls)
  EXPECT_GT(world.sphere(second).position.y, 0.3f);
  EXPECT_LT(world.sphere(first).position.y, resting.y);  // pushed deeper by the second one
}

// A ball at rest on the ground falls asleep after sleep.seconds, and is still culled after
// cullRestSeconds of rest, at the same step as without sleeping.
TEST(Sleeping, ABallAsleepOnTheGroundIsCulledAsItWouldBeAwake) {
  int culledAt[2] = {-1, -1};
  for (const bool sleeping : {false, true}) {
    WorldDef def = sleepyWorldDef(true);
    def.sleep.enabled = sleeping;
    World world(def);
    const SphereId ball = world.addSphere({{0.0f, 0.5f, 0.0f}, {}, 0.1f, 0.5f});
    bool slept = false;
    for (int step = 0; step < 300 && culledAt[sleeping] < 0; ++step) {
      world.step();
      if (!world.isActive(ball)) {
        culledAt[sleeping] = step;
        ASSERT_EQ(world.events().size(), 1u);
        EXPECT_EQ(world.events()[0].reason, CullReason::Resting);
      } else {
        slept = slept || world.isSleeping(ball);
      }
    }
    EXPECT_EQ(slept, sleeping);
  }
  EXPECT_GT(culledAt[0], 120);  // 2 s of rest after a fall of 0.3 s
  EXPECT_EQ(culledAt[1], culledAt[0]);
}

// Sleeping decisions depend on the state only: a cloth split between threads falls asleep on the
// ground at the same step, and a ball dropped on it wakes it, to the same bytes, for every thread count.
std::vector<float> sleepAndWakeOnThreads(int threads, int& sleptAt) {
  WorldDef def = sleepyWorldDef(true);
  def.threads = threads;
  World world(def);
  const ClothId sheet = world.addCloth(test::makeSheet(200, 4.0f, 0.1f, PinPattern::None));
  sleptAt = stepUntilAsleep(world, sheet);
  const SphereId ball = world.addSphere({{0.3f, 0.6f, 0.2f}, {}, 0.2f, 2.0f});
  for (int step = 0; step < 40; ++step) world.step();
  EXPECT_FALSE(world.isSleeping(sheet));
  std::vector<float> state = positionsOf(world, sheet);
  const Vec3 p = world.sphere(ball).position;
  state.insert(state.end(), {p.x, p.y, p.z});
  return state;
}

TEST(Sleeping, EveryThreadCountGivesTheSameBytes) {
  int sleptAt = 0;
  const std::vector<float> one = sleepAndWakeOnThreads(1, sleptAt);
  ASSERT_LE(sleptAt, kMostSteps);
  for (const int threads : {2, 3}) {
    int sleptThreaded = 0;
    const std::vector<float> many = sleepAndWakeOnThreads(threads, sleptThreaded);
    EXPECT_EQ(sleptThreaded, sleptAt) << threads << " threads";
    EXPECT_TRUE(many == one) << threads << " threads";
  }
}

}  // namespace
}  // namespace drape
