// Verlet integration: bodies under gravity follow the exact parabola; damping removes velocity.

#include <gtest/gtest.h>

#include "test_support.h"

namespace drape {
namespace {

// Largest distance, over every step of `seconds`, between the sphere and x0 + v0 t + g t^2 / 2.
float largestParabolaError(World& world, SphereId sphere, Vec3 x0, Vec3 v0, float seconds) {
  const Vec3 g = world.def().gravity;
  float worst = 0.0f;
  while (world.time() < seconds - 1e-9) {
    world.step();
    const auto t = static_cast<float>(world.time());
    const Vec3 expected = x0 + v0 * t + g * (0.5f * t * t);
    worst = std::max(worst, length(world.sphere(sphere).position - expected));
  }
  return worst;
}

TEST(Integration, SphereLaunchedAt20MetresPerSecondFollowsTheBallisticParabolaWithin5mmOver2s) {
  World world(test::makeWorldDef());
  const Vec3 x0{0, 1, 0};
  const Vec3 v0 = normalize(Vec3{1, 1, 0.5f}) * 20.0f;
  const SphereId sphere = world.addSphere({x0, v0, 0.1f, 1.0f});
  EXPECT_LT(largestParabolaError(world, sphere, x0, v0, 2.0f), 0.005f);
}

TEST(Integration, ParabolaIsExactWithSubstepsToo) {
  World world(test::makeWorldDef(10, 4));
  const Vec3 x0{0, 0, 0};
  const Vec3 v0{20, 5, 0};
  const SphereId sphere = world.addSphere({x0, v0, 0.1f, 1.0f});
  EXPECT_LT(largestParabolaError(world, sphere, x0, v0, 2.0f), 0.005f);
}

// A float position holds a displacement only to its rounding step (1.2e-7 m at 1 m): plain Verlet
// rounded the pull of gravity away once g dt^2 fell below it, and a ball with 1,000 substeps of 1/60 s
// fell at its initial speed for ever. The integrator carries what the positions cannot hold
// (integrate.h), so the fall is the parabola's at every substep length the library accepts, down to
// kMinSubstep: within 1 % of the drop and of the speed gained, over 0.2 s (or 200,000 substeps).
TEST(Integration, GravityIsKeptAtEverySubstepLength) {
  struct Case {
    float timestep;
    int substeps;
  };
  for (const Case c : {Case{1e-5f, 10}, Case{1e-5f, 1}, Case{1.0f / 60.0f, 1000}, Case{1e-3f, 10},
                       Case{1.0f / 60.0f, 2}, Case{0.1f, 1}}) {
    for (const float speed : {3.0f, 20.0f}) {
      WorldDef def = test::makeWorldDef(1, c.substeps);
      def.timestep = c.timestep;
      World world(def);
      const Vec3 x0{0.5f, 1.0f, 0.0f}, v0{speed, speed, 0.0f};
      const SphereId sphere = world.addSphere({x0, v0, 0.1f, 1.0f});
      const int steps = static_cast<int>(std::min(0.2f / c.timestep, 200'000.0f / static_cast<float>(c.substeps)));
      for (int step = 0; step < steps; ++step) world.step();
      const double t = world.time(), h = world.substepSeconds(), g = 9.81;
      const SphereState state = world.sphere(sphere);
      const double drop = 0.5 * g * t * t;
      const double fell = x0.y + speed * t - state.position.y;
      // The velocity read back is that of the last substep: the one at t - h / 2.
      const double gained = speed - state.velocity.y;
      EXPECT_NEAR(fell, drop, 0.01 * drop) << c.timestep << " s, " << c.substeps << " substeps, " << speed << " m/s";
      EXPECT_NEAR(gained, g * (t - 0.5 * h), 0.01 * g * t)
          << c.timestep << " s, " << c.substeps << " substeps, " << speed << " m/s";
    }
  }
}

TEST(Integration, CannonShotFollowsTheParabolaFromTheMuzzle) {
  World world(test::makeWorldDef());
  CannonDef cannonDef;
  cannonDef.position = {0, 1.5f, 5};
  cannonDef.direction = {0, 1, -2};
  cannonDef.launch = {20.0f, 0.1f, 1.0f};
  const CannonId cannon = world.addCannon(cannonDef);
  const SphereId shot = world.fire(cannon);
  ASSERT_TRUE(world.isActive(shot));
  EXPECT_LT(largestParabolaError(world, shot, cannonDef.position, normalize(cannonDef.direction) * 20.0f, 2.0f),
            0.005f);
}

TEST(Integration, InitialVelocityIsReadBackAfterOneStepWithoutGravity) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  World world(def);
  const SphereId sphere = world.addSphere({{0, 0, 0}, {3, -2, 1}, 0.1f, 1.0f});
  world.step();
  const Vec3 v = world.sphere(sphere).velocity;
  EXPECT_NEAR(v.x, 3.0f, 1e-4f);
  EXPECT_NEAR(v.y, -2.0f, 1e-4f);
  EXPECT_NEAR(v.z, 1.0f, 1e-4f);
}

TEST(Integration, DampingDecaysSpeedGeometricallyAtTheDocumentedRate) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  def.damping = 0.5f;  // per second: each step keeps 1 - 0.5/60 of the velocity
  World world(def);
  const SphereId sphere = world.addSphere({{0, 0, 0}, {10, 0, 0}, 0.1f, 1.0f});
  for (int step = 0; step < 120; ++step) world.step();
  const float expected = 10.0f * std::pow(1.0f - 0.5f / 60.0f, 120.0f);
  EXPECT_NEAR(world.sphere(sphere).velocity.x, expected, 1e-3f * expected);
}

TEST(Integration, ChangingSubstepsKeepsVelocity) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  World world(def);
  const SphereId sphere = world.addSphere({{0, 0, 0}, {4, 0, 0}, 0.1f, 1.0f});
  world.step();
  SolverSettings settings = world.def().solver;
  settings.substeps = 3;
  world.setSolverSettings(settings);
  world.step();
  EXPECT_NEAR(world.sphere(sphere).velocity.x, 4.0f, 1e-3f);
  EXPECT_NEAR(world.sphere(sphere).position.x, 4.0f * 2.0f / 60.0f, 1e-4f);
}

TEST(Integration, WindPushesAFreeClothAlongTheWind) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  def.wind = {2.0f, 0, 0};  // N/m^2 on a 1 m^2, 1 kg cloth: 2 m/s^2
  World world(def);
  const ClothId cloth = world.addCloth(test::makeCurtain(4, 1.0f, 1.0f, PinPattern::None));
  for (int step = 0; step < 60; ++step) world.step();
  const ClothView view = world.cloth(cloth);
  // After 1 s at 2 m/s^2 every particle moved 1 m along +x (x = x0 + a t^2 / 2).
  EXPECT_NEAR(view.x[0], -0.5f + 1.0f, 0.02f);
}

}  // namespace
}  // namespace drape
