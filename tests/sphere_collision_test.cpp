// Sphere-sphere contacts: momentum is conserved and the spheres end apart.

#include <gtest/gtest.h>

#include "test_support.h"

namespace drape {
namespace {

struct Collision {
  Vec3 momentumBefore, momentumAfter;
  float gap = 0.0f;           // distance between surfaces at the end
  float closingSpeed = 0.0f;  // rate at which the centres approach at the end (<= 0: not approaching)
};

Collision collide(Vec3 velocityA, Vec3 velocityB, float massA, float massB, Vec3 offsetB) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  World world(def);
  const SphereId a = world.addSphere({{0, 0, 0}, velocityA, 0.2f, massA});
  const SphereId b = world.addSphere({offsetB, velocityB, 0.3f, massB});
  Collision result;
  result.momentumBefore = velocityA * massA + velocityB * massB;
  for (int step = 0; step < 90; ++step) world.step();
  const SphereState sa = world.sphere(a), sb = world.sphere(b);
  result.momentumAfter = sa.velocity * sa.mass + sb.velocity * sb.mass;
  const Vec3 between = sb.position - sa.position;
  result.gap = length(between) - (sa.radius + sb.radius);
  result.closingSpeed = -dot(sb.velocity - sa.velocity, normalize(between));
  return result;
}

void expectConservedAndApart(const Collision& c) {
  const float scale = length(c.momentumBefore) + 1.0f;
  EXPECT_NEAR(c.momentumAfter.x, c.momentumBefore.x, 1e-4f * scale);
  EXPECT_NEAR(c.momentumAfter.y, c.momentumBefore.y, 1e-4f * scale);
  EXPECT_NEAR(c.momentumAfter.z, c.momentumBefore.z, 1e-4f * scale);
  EXPECT_GE(c.gap, -1e-4f);
  EXPECT_LE(c.closingSpeed, 1e-3f);
}

TEST(SphereCollision, HeadOnCollisionOfUnequalMassesConservesMomentumAndLeavesThemApart) {
  expectConservedAndApart(collide({4, 0, 0}, {-1, 0, 0}, 1.0f, 3.0f, {2, 0, 0}));
}

TEST(SphereCollision, GlancingCollisionConservesMomentum) {
  expectConservedAndApart(collide({5, 0, 1}, {0, 0, 0}, 2.0f, 1.0f, {2, 0.35f, 0}));
}

TEST(SphereCollision, OverlappingSpheresArePushedApartInOneStep) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  World world(def);
  const SphereId a = world.addSphere({{0, 0, 0}, {}, 0.5f, 1.0f});
  const SphereId b = world.addSphere({{0.5f, 0, 0}, {}, 0.5f, 1.0f});
  world.step();
  EXPECT_GE(length(world.sphere(b).position - world.sphere(a).position), 1.0f - 1e-4f);
}

TEST(SphereCollision, StackOfSpheresOnTheGroundStaysApart) {
  WorldDef def = test::makeWorldDef(20);
  def.ground = GroundDef{0.0f, 0.5f};
  def.cullRestSeconds = 1000.0f;
  World world(def);
  std::vector<SphereId> spheres;
  for (float k = 0; k < 4; ++k) spheres.push_back(world.addSphere({{0.01f * k, 0.2f + 0.45f * k, 0}, {}, 0.2f, 1.0f}));
  for (int step = 0; step < 240; ++step) world.step();
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    for (std::size_t j = i + 1; j < spheres.size(); ++j) {
      const float d = length(world.sphere(spheres[j]).position - world.sphere(spheres[i]).position);
      EXPECT_GE(d, 0.4f - 0.01f) << i << "," << j;
    }
  }
}

}  // namespace
}  // namespace drape
