// Restitution of spheres: a ball dropped on the ground or a box bounces to e^2 of its height, two
// balls meeting head on leave with -e times their closing speed and their momentum, and a resting
// ball stays at rest however bouncy.

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace drape {
namespace {

// Highest point of a ball dropped from 1 m (its lowest point) after its first bounce.
float bounceHeight(float sphereRestitution, float groundRestitution, bool onBox, int substeps) {
  WorldDef def = test::makeWorldDef(10, substeps);
  def.cullRestSeconds = 1000.0f;
  float floor = 0.0f;
  if (onBox) {
    floor = 0.5f;
  } else {
    def.ground = GroundDef{0.0f, 0.5f, groundRestitution};
  }
  World world(def);
  if (onBox) {
    ColliderDef box;
    box.shape = BoxShape{{1.0f, 0.25f, 1.0f}};
    box.transform.position = {0.0f, 0.25f, 0.0f};
    box.restitution = groundRestitution;
    world.addCollider(box);
  }
  const float radius = 0.1f;
  SphereDef ball{{0.0f, floor + 1.0f + radius, 0.0f}, {}, radius, 1.0f};
  ball.restitution = sphereRestitution;
  const SphereId id = world.addSphere(ball);
  bool bounced = false;
  float highest = 0.0f;
  for (int step = 0; step < 120; ++step) {
    world.step();
    const SphereState s = world.sphere(id);
    if (!bounced && s.velocity.y > 0.0f) bounced = true;
    if (bounced) {
      highest = std::fmax(highest, s.position.y - radius - floor);
      if (s.velocity.y < 0.0f) break;
    }
  }
  return highest;
}

// The bounce happens at the end of the substep the ball lands in, so it may start up to one
// substep's travel at the bounce speed (e v dt) off; beyond that, 5 %.
TEST(Restitution, ABallBouncesToTheSquareOfItsCoefficientTimesItsHeight) {
  const float impactSpeed = std::sqrt(2.0f * 9.81f * 1.0f);
  for (float e : {0.3f, 0.6f, 0.9f}) {
    for (int substeps : {1, 4}) {
      const float tolerance = 0.05f * e * e + e * impactSpeed / (60.0f * static_cast<float>(substeps));
      // The ball's, the ground's or the box's coefficient: the larger applies.
      EXPECT_NEAR(bounceHeight(e, 0.0f, false, substeps), e * e, tolerance) << e << ", " << substeps;
      EXPECT_NEAR(bounceHeight(0.0f, e, false, substeps), e * e, tolerance) << e << ", " << substeps;
      EXPECT_NEAR(bounceHeight(0.0f, e, true, substeps), e * e, tolerance) << e << ", " << substeps;
    }
  }
  // Without restitution the contact is perfectly inelastic, as it always was.
  EXPECT_LT(bounceHeight(0.0f, 0.0f, false, 1), 1e-3f);
}

TEST(Restitution, BallsMeetingHeadOnKeepMomentumAndLeaveAtMinusETimesTheirClosingSpeed) {
  for (float e : {0.0f, 0.5f, 1.0f}) {
    WorldDef def = test::makeWorldDef(10, 1);
    def.gravity = {};
    World world(def);
    SphereDef a{{-0.5f, 1.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, 0.1f, 1.0f};
    SphereDef b{{0.5f, 1.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, 0.1f, 3.0f};
    a.restitution = b.restitution = e;
    const SphereId ia = world.addSphere(a), ib = world.addSphere(b);
    for (int step = 0; step < 30; ++step) world.step();
    const SphereState sa = world.sphere(ia), sb = world.sphere(ib);
    const float momentumBefore = 1.0f * 3.0f + 3.0f * -1.0f;
    EXPECT_NEAR(1.0f * sa.velocity.x + 3.0f * sb.velocity.x, momentumBefore, 1e-4f) << e;
    EXPECT_NEAR(sb.velocity.x - sa.velocity.x, e * 4.0f, 0.02f * 4.0f) << e;
  }
}

TEST(Restitution, ABouncyBallAtRestStaysAtRest) {
  WorldDef def = test::makeWorldDef(10, 1);
  def.ground = GroundDef{0.0f, 0.5f, 1.0f};
  def.cullRestSeconds = 1000.0f;
  World world(def);
  SphereDef ball{{0.0f, 0.1f, 0.0f}, {}, 0.1f, 1.0f};
  ball.restitution = 1.0f;
  const SphereId id = world.addSphere(ball);
  for (int step = 0; step < 120; ++step) {
    world.step();
    ASSERT_LT(std::fabs(world.sphere(id).position.y - 0.1f), 1e-3f) << "step " << step;
  }
  EXPECT_LT(length(world.sphere(id).velocity), def.restSpeed);
}

}  // namespace
}  // namespace drape
