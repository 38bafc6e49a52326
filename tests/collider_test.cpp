// Colliders: nothing ends a step inside one, balls come to rest on every shape, a fast ball does not
// cross a thin mesh, cloth drapes over a table, slides on a slope exactly above the friction angle,
// and a moving collider carries or pushes what touches it.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

constexpr float kDegree = std::numbers::pi_v<float> / 180.0f;

WorldDef worldForColliders(int iterations = 10, int substeps = 1) {
  WorldDef def = test::makeWorldDef(iterations, substeps);
  def.cullRestSeconds = 1000.0f;
  return def;
}

ColliderDef boxAt(Vec3 centre, Vec3 halfExtents, float friction = 0.5f) {
  ColliderDef def;
  def.shape = BoxShape{halfExtents};
  def.transform.position = centre;
  def.friction = friction;
  return def;
}

// The 12 triangles of a box's surface, as a mesh collider.
TriangleMeshShape boxMesh(Vec3 h, float thickness) {
  TriangleMeshShape mesh;
  for (int k = 0; k < 8; ++k) mesh.vertices.push_back({k & 1 ? h.x : -h.x, k & 2 ? h.y : -h.y, k & 4 ? h.z : -h.z});
  const std::uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                     {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces) mesh.triangles.insert(mesh.triangles.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  mesh.thickness = thickness;
  return mesh;
}

// Signed distance of p from a box centred at c (negative inside).
float boxDistance(Vec3 p, Vec3 c, Vec3 h) {
  const Vec3 d{std::fabs(p.x - c.x) - h.x, std::fabs(p.y - c.y) - h.y, std::fabs(p.z - c.z) - h.z};
  const Vec3 outside{std::fmax(d.x, 0.0f), std::fmax(d.y, 0.0f), std::fmax(d.z, 0.0f)};
  return length(outside) + std::fmin(std::fmax(d.x, std::fmax(d.y, d.z)), 0.0f);
}

struct RestingCase {
  const char* name;
  ColliderShape shape;
  Quat rotation;
  float top;  // height of the shape's top above its origin, under the drop point
};

class BallOnShape : public ::testing::TestWithParam<RestingCase> {};

// A ball dropped from 1.5 m onto the top of a shape comes to rest on it: never more than rounding
// inside it, and at rest with its lowest point on the top within 1 mm.
TEST_P(BallOnShape, ComesToRestOnItsTopAndNeverSinksIn) {
  const RestingCase& param = GetParam();
  World world(worldForColliders());
  ColliderDef def;
  def.shape = param.shape;
  def.transform = {{0.0f, 1.0f, 0.0f}, param.rotation};
  world.addCollider(def);
  const float radius = 0.1f, top = 1.0f + param.top;
  const SphereId ball = world.addSphere({{0.0f, top + 1.5f, 0.0f}, {}, radius, 1.0f});
  for (int step = 0; step < 180; ++step) {
    world.step();
    ASSERT_GE(world.sphere(ball).position.y - radius, top - 1e-4f) << "step " << step;
  }
  const SphereState s = world.sphere(ball);
  EXPECT_NEAR(s.position.y - radius, top, 1e-3f);
  EXPECT_LT(length(s.velocity), 0.02f);
  EXPECT_NEAR(s.position.x, 0.0f, 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(
    EveryShape, BallOnShape,
    ::testing::Values(RestingCase{"plane", PlaneShape{}, {}, 0.0f}, RestingCase{"sphere", SphereShape{0.5f}, {}, 0.5f},
                      RestingCase{"lying_capsule", CapsuleShape{0.3f, 0.5f}, axisAngle({0, 0, 1}, 90 * kDegree), 0.3f},
                      RestingCase{"standing_capsule", CapsuleShape{0.3f, 0.5f}, {}, 0.8f},
                      RestingCase{"box", BoxShape{{0.5f, 0.25f, 0.5f}}, {}, 0.25f},
                      RestingCase{"turned_box", BoxShape{{0.5f, 0.25f, 0.5f}}, axisAngle({0, 1, 0}, 30 * kDegree),
                                  0.25f},
                      RestingCase{"mesh_box", boxMesh({0.5f, 0.25f, 0.5f}, 0.01f), {}, 0.26f}),
    [](const ::testing::TestParamInfo<RestingCase>& shape) { return std::string(shape.param.name); });

// A thin mesh (one quad, no thickness) is not crossed by a ball much faster than its radius per
// substep: the contact plane comes from where the ball was before the substep.
TEST(Colliders, AFastBallDoesNotCrossAThinMeshPlate) {
  for (float speed : {10.0f, 100.0f, 1000.0f}) {
    World world(worldForColliders());
    ColliderDef plate;
    TriangleMeshShape quad;
    quad.vertices = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}};
    quad.triangles = {0, 1, 2, 0, 2, 3};
    quad.thickness = 0.0f;
    plate.shape = quad;
    plate.transform.position = {0.0f, 1.0f, 0.0f};
    world.addCollider(plate);
    const SphereId ball = world.addSphere({{0.2f, 3.0f, 0.1f}, {0.0f, -speed, 0.0f}, 0.05f, 1.0f});
    for (int step = 0; step < 60; ++step) {
      world.step();
      ASSERT_GE(world.sphere(ball).position.y, 1.05f - 1e-4f) << speed << " m/s, step " << step;
    }
  }
}

// A tablecloth dropped onto a table (a box) drapes over it: no particle ever ends a step inside the
// table by more than rounding (a particle's plane is a supporting plane of the convex box, so being
// in front of it is being outside), and the corners hang down its sides.
TEST(Colliders, ATableclothDrapesOverABoxWithoutEnteringIt) {
  World world(worldForColliders(10, 2));
  const Vec3 centre{0.0f, 0.5f, 0.0f}, half{0.4f, 0.5f, 0.4f};
  world.addCollider(boxAt(centre, half));
  ClothDef def = test::makeSheet(32, 1.6f, 1.2f, PinPattern::None);
  const ClothId cloth = world.addCloth(def);
  for (int step = 0; step < 240; ++step) {
    world.step();
    const ClothView view = world.cloth(cloth);
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      ASSERT_GE(boxDistance(test::particle(view, k), centre, half), def.thickness - 1e-4f) << "step " << step;
    }
  }
  const ClothView view = world.cloth(cloth);
  EXPECT_LT(test::lowestParticle(view), 1.0f - 0.25f);             // the corners hang down the sides
  EXPECT_NEAR(view.y[16 * 32 + 16], 1.0f + def.thickness, 2e-3f);  // the middle lies on the top
}

// A square of cloth lying on a box tilted by `angle`: returns how far its centre moved in 2 s.
float slideOnTiltedBox(float angle, float friction, float staticFriction, int steps = 120) {
  World world(worldForColliders(10, 2));
  ColliderDef box = boxAt({0.0f, 0.0f, 0.0f}, {4.0f, 0.5f, 1.0f}, friction);
  box.staticFriction = staticFriction;
  const Quat tilt = axisAngle({0, 0, 1}, angle);
  box.transform.rotation = tilt;
  world.addCollider(box);
  ClothDef def = test::makeSheet(8, 0.3f, 0.0f, PinPattern::None);
  def.thickness = 0.01f;
  // Lay it on the top face, in the face's plane.
  def.origin = rotate(tilt, {-0.15f, 0.5f + def.thickness, -0.15f});
  def.axisU = rotate(tilt, {1, 0, 0});
  def.axisV = rotate(tilt, {0, 0, 1});
  const ClothId cloth = world.addCloth(def);
  // Down the slope, along the face.
  const Vec3 downhill = rotate(tilt, {-1, 0, 0});
  const auto centre = [&] {
    const ClothView view = world.cloth(cloth);
    Vec3 sum{};
    for (std::size_t k = 0; k < view.x.size(); ++k) sum += test::particle(view, k);
    return sum / static_cast<float>(view.x.size());
  };
  const Vec3 start = centre();
  for (int step = 0; step < steps; ++step) world.step();
  return dot(centre() - start, downhill);
}

// Coulomb: a cloth on a slope stays where tan(angle) < mu and slides where it is above, with the
// acceleration g (sin - mu cos) (checked 1 degree either side of the friction angle: it stays within
// 0.1 mm below, and slides 0.36 to 0.49 m in 2 s above, within 3 % of the law; measured 0.5 %).
TEST(Colliders, ClothOnATiltedBoxSlidesExactlyAboveTheFrictionAngle) {
  for (float mu : {0.3f, 0.5f, 1.0f}) {
    const float critical = std::atan(mu);
    EXPECT_LT(std::fabs(slideOnTiltedBox(critical - 1.0f * kDegree, mu, -1.0f)), 1e-4f) << "mu " << mu;
    const float above = critical + 1.0f * kDegree;
    const float acceleration = 9.81f * (std::sin(above) - mu * std::cos(above));
    const float expected = 0.5f * acceleration * 2.0f * 2.0f;
    EXPECT_NEAR(slideOnTiltedBox(above, mu, -1.0f), expected, 0.03f * expected) << "mu " << mu;
  }
}

// Static friction holds a cloth at rest on a slope where kinetic friction alone would not (30
// degrees: tan = 0.58, between mu_k = 0.3 and mu_s = 0.8), and once it slides (40 degrees, above the
// static angle) only the kinetic coefficient brakes it.
TEST(Colliders, StaticFrictionHoldsAndKineticFrictionBrakesTheSlide) {
  EXPECT_LT(std::fabs(slideOnTiltedBox(30.0f * kDegree, 0.3f, 0.8f)), 1e-4f);
  const float angle = 40.0f * kDegree;
  const float expected = 0.5f * 9.81f * (std::sin(angle) - 0.3f * std::cos(angle)) * 1.0f;  // in 1 s
  EXPECT_NEAR(slideOnTiltedBox(angle, 0.3f, 0.8f, 60), expected, 0.05f * expected);
}

// A ball sliding on a box top stops after v^2 / (2 mu g).
TEST(Colliders, ABallSlidingOnABoxStopsAtTheCoulombDistance) {
  const float mu = 0.5f, speed = 2.0f, radius = 0.1f;
  World world(worldForColliders());
  world.addCollider(boxAt({0.0f, 0.5f, 0.0f}, {3.0f, 0.5f, 1.0f}, mu));
  const SphereId ball = world.addSphere({{0.0f, 1.0f + radius, 0.0f}, {speed, 0.0f, 0.0f}, radius, 1.0f});
  for (int step = 0; step < 120; ++step) world.step();
  const SphereState s = world.sphere(ball);
  EXPECT_LT(length(s.velocity), 1e-3f);
  const float expected = speed * speed / (2.0f * mu * 9.81f);
  EXPECT_NEAR(s.position.x, expected, 0.05f * expected);
}

// A platform moving sideways carries the cloth lying on it by friction, and a frictionless one
// slides out from under it.
TEST(Colliders, AMovingPlatformCarriesItsClothByFriction) {
  for (float mu : {1.0f, 0.0f}) {
    World world(worldForColliders(10, 2));
    const ColliderId platform = world.addCollider(boxAt({0.0f, 0.5f, 0.0f}, {2.0f, 0.5f, 2.0f}, mu));
    const float speed = 0.5f;
    world.setColliderVelocity(platform, {speed, 0.0f, 0.0f}, {});
    ClothDef def = test::makeSheet(8, 0.4f, 1.0f + 0.01f, PinPattern::None);
    const ClothId cloth = world.addCloth(def);
    for (int step = 0; step < 60; ++step) world.step();
    const ClothView view = world.cloth(cloth);
    float meanX = 0.0f, meanVx = 0.0f;
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      meanX += view.x[k] / static_cast<float>(view.x.size());
      meanVx += test::particleVelocity(world, view, k).x / static_cast<float>(view.x.size());
    }
    EXPECT_NEAR(world.collider(platform).transform.position.x, speed * 1.0f, 1e-4f);
    if (mu > 0.0f) {
      EXPECT_NEAR(meanVx, speed, 0.02f * speed);
      // It lags by the distance friction takes to bring it to speed, v^2 / (2 mu g) = 1.3 cm.
      EXPECT_NEAR(meanX, speed * 1.0f - speed * speed / (2.0f * mu * 9.81f), 5e-3f);
    } else {
      EXPECT_LT(std::fabs(meanX), 1e-4f);
      EXPECT_LT(std::fabs(meanVx), 1e-4f);
    }
  }
}

// moveCollider puts a collider at its target at the end of the next step, turning it too, and what
// rests on a rising box rises with it.
TEST(Colliders, MoveColliderReachesItsTargetAndLiftsWhatRestsOnIt) {
  World world(worldForColliders());
  const ColliderId lift = world.addCollider(boxAt({0.0f, 0.5f, 0.0f}, {1.0f, 0.5f, 1.0f}));
  const float radius = 0.1f;
  const SphereId ball = world.addSphere({{0.0f, 1.0f + radius, 0.0f}, {}, radius, 1.0f});
  for (int step = 1; step <= 60; ++step) {
    const Transform target{{0.0f, 0.5f + 0.01f * static_cast<float>(step), 0.0f},
                           axisAngle({0, 1, 0}, 0.01f * static_cast<float>(step))};
    world.moveCollider(lift, target);
    world.step();
    const ColliderState state = world.collider(lift);
    ASSERT_LT(length(state.transform.position - target.position), 1e-5f);
    ASSERT_LT(length(rotationVectorOf(state.transform.rotation * conjugate(target.rotation))), 1e-4f);
    ASSERT_GE(world.sphere(ball).position.y, target.position.y + 0.5f + radius - 1e-4f) << "step " << step;
  }
  EXPECT_NEAR(world.sphere(ball).position.y, 0.5f + 0.6f + 0.5f + radius, 2e-3f);
  EXPECT_NEAR(world.sphere(ball).velocity.y, 0.01f * 60.0f, 0.05f);
}

// A box driven into a ball on frictionless ground pushes it ahead: the ball never ends a step
// inside the box, and leaves at least as fast as the box.
TEST(Colliders, AMovingBoxPushesABallAhead) {
  WorldDef def = worldForColliders();
  def.ground = GroundDef{0.0f, 0.0f};
  World world(def);
  const ColliderId pusher = world.addCollider(boxAt({-1.0f, 0.25f, 0.0f}, {0.25f, 0.25f, 0.5f}, 0.0f));
  world.setColliderVelocity(pusher, {2.0f, 0.0f, 0.0f}, {});
  const float radius = 0.1f;
  const SphereId ball = world.addSphere({{0.0f, radius, 0.0f}, {}, radius, 1.0f});
  for (int step = 0; step < 60; ++step) {
    world.step();
    const float face = world.collider(pusher).transform.position.x + 0.25f;
    ASSERT_GE(world.sphere(ball).position.x - radius, face - 1e-4f) << "step " << step;
  }
  EXPECT_GE(world.sphere(ball).velocity.x, 2.0f - 1e-3f);
}

// A spinning capsule keeps cloth off: a sheet dropped across a turning bar never enters it.
TEST(Colliders, ClothStaysOutOfATurningCapsule) {
  World world(worldForColliders(10, 2));
  ColliderDef bar;
  bar.shape = CapsuleShape{0.1f, 0.6f};
  bar.transform = {{0.0f, 1.0f, 0.0f}, axisAngle({0, 0, 1}, 90 * kDegree)};
  bar.angularVelocity = {0.0f, 2.0f, 0.0f};
  const ColliderId id = world.addCollider(bar);
  const ClothDef def = test::makeSheet(24, 1.0f, 1.3f, PinPattern::None);
  const ClothId cloth = world.addCloth(def);
  for (int step = 0; step < 120; ++step) {
    world.step();
    const Transform pose = world.collider(id).transform;
    const ClothView view = world.cloth(cloth);
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      const Vec3 local = pose.applyInverse(test::particle(view, k));
      const float along = std::fmax(-0.6f, std::fmin(local.y, 0.6f));
      const float distance = length(local - Vec3{0.0f, along, 0.0f}) - 0.1f;
      ASSERT_GE(distance, def.thickness - 2e-3f) << "step " << step << " particle " << k;
    }
  }
  // The pose follows the angular velocity: 2 rad/s for 2 s about y.
  const Quat expected = axisAngle({0, 1, 0}, 4.0f) * bar.transform.rotation;
  EXPECT_LT(length(rotationVectorOf(world.collider(id).transform.rotation * conjugate(expected))), 1e-3f);
}

// A ball dropped on a free cloth lying on a box rests on it, whatever its weight: the cloth between
// them is held by the box (a corner the ball would push into it does not move, as on the ground), so
// the cloth stays out of the box, and the ball, squeezing nothing, is not thrown sideways (before,
// the cloth sank 5 to 9 mm into the box and a 0.3 kg ball left at 0.95 m/s). It lies at the box's
// top plus the cloth's thickness twice (under the cloth, and between cloth and ball) plus its radius.
TEST(Colliders, ABallDroppedOnClothLyingOnABoxRestsThere) {
  for (float mass : {0.3f, 3.0f, 30.0f}) {
    for (auto [substeps, iterations] : {std::pair{1, 10}, std::pair{4, 2}}) {
      WorldDef def = worldForColliders(iterations, substeps);
      def.ground = GroundDef{};
      World world(def);
      world.addCollider(boxAt({0.0f, 0.4f, 0.0f}, {0.6f, 0.4f, 0.6f}));
      const ClothDef clothDef = test::makeSheet(32, 1.6f, 0.85f, PinPattern::None);
      const ClothId cloth = world.addCloth(clothDef);
      for (int step = 0; step < 90; ++step) world.step();
      const float radius = 0.1f;
      const SphereId ball = world.addSphere({{0.1f, 1.3f, 0.05f}, {}, radius, mass});
      for (int step = 0; step < 240; ++step) {
        world.step();
        const SphereState s = world.sphere(ball);
        ASSERT_LT(std::hypot(s.velocity.x, s.velocity.z), 0.1f) << mass << " kg, step " << step;
        const ClothView view = world.cloth(cloth);
        for (std::size_t k = 0; k < view.x.size(); ++k) {
          const Vec3 p = test::particle(view, k);
          if (std::fabs(p.x) < 0.6f && std::fabs(p.z) < 0.6f) {
            ASSERT_GE(p.y, 0.8f + clothDef.thickness - 1e-4f) << mass << " kg, step " << step;
          }
        }
      }
      EXPECT_NEAR(world.sphere(ball).position.y, 0.8f + 2.0f * clothDef.thickness + radius, 1e-3f) << mass << " kg";
      EXPECT_LT(length(world.sphere(ball).velocity), 0.05f) << mass << " kg";
    }
  }
}

// A ball set sliding at 2 m/s on a free cloth lying on a box (the box's friction holds the cloth)
// stops where the cloth's Coulomb friction says, v^2 / (2 mu g), within 2 % at 4 x 2, 2 x 5 and
// 1 x 10, whatever its mass (measured within 0.1 %). With the contact planes from the start of the
// substep it stopped 4.7, 14 and 25 % short: the planes of the triangles just ahead of the ball
// were tilted back against it, braked it and threw it up (sphere_cloth.h, retakeContactPlanes).
TEST(Colliders, ABallSlidingOnClothOnABoxStopsAtTheCoulombDistance) {
  const float mu = 0.5f, speed = 2.0f, radius = 0.1f;
  const float expected = speed * speed / (2.0f * mu * 9.81f);
  for (auto [substeps, iterations, tolerance] :
       {std::tuple{4, 2, 0.02f}, std::tuple{2, 5, 0.02f}, std::tuple{1, 10, 0.02f}}) {
    float first = 0.0f;
    for (float mass : {0.1f, 1.0f, 10.0f}) {
      World world(worldForColliders(iterations, substeps));
      world.addCollider(boxAt({0.0f, 0.4f, 0.0f}, {2.0f, 0.4f, 2.0f}, 1.0f));
      ClothDef clothDef = test::makeSheet(32, 2.0f, 0.82f, PinPattern::None);
      clothDef.friction = mu;
      world.addCloth(clothDef);
      for (int step = 0; step < 30; ++step) world.step();
      const Vec3 start{-0.5f, 0.8f + 2.0f * clothDef.thickness + radius, 0.0f};
      const SphereId ball = world.addSphere({start, {speed, 0.0f, 0.0f}, radius, mass});
      for (int step = 0; step < 180; ++step) world.step();
      const SphereState s = world.sphere(ball);
      EXPECT_LT(length(s.velocity), 0.01f) << substeps << " x " << iterations << ", " << mass << " kg";
      const float slid = s.position.x - start.x;
      EXPECT_NEAR(slid, expected, tolerance * expected) << substeps << " x " << iterations << ", " << mass << " kg";
      if (first == 0.0f) first = slid;
      EXPECT_NEAR(slid, first, 0.01f * first) << "the stop does not depend on the mass";
    }
  }
}

// The same scene with colliders gives the same bytes on 1, 2 and 3 threads.
TEST(Colliders, TheSameBytesOnEveryThreadCount) {
  std::vector<float> reference;
  for (int threads : {1, 2, 3}) {
    WorldDef def = worldForColliders(4, 2);
    def.threads = threads;
    def.ground = GroundDef{};
    World world(def);
    world.addCollider(boxAt({0.0f, 0.4f, 0.0f}, {0.5f, 0.4f, 0.5f}));
    ColliderDef pole;
    pole.shape = CapsuleShape{0.1f, 0.5f};
    pole.transform.position = {0.7f, 0.5f, 0.0f};
    pole.linearVelocity = {-0.2f, 0.0f, 0.0f};
    world.addCollider(pole);
    const ClothId cloth = world.addCloth(test::makeSheet(160, 2.0f, 1.0f, PinPattern::None));
    world.addSphere({{0.2f, 2.0f, 0.1f}, {0.0f, -3.0f, 0.0f}, 0.1f, 1.0f});
    for (int step = 0; step < 20; ++step) world.step();
    std::vector<float> state;
    test::appendPositions(world.cloth(cloth), state);
    if (threads == 1) {
      reference = state;
    } else {
      EXPECT_TRUE(state == reference) << threads << " threads";
    }
  }
}

// Every field of a collider is checked, with a message naming it.
TEST(Colliders, BadDefinitionsAreRefusedWithAMessage) {
  const auto refused = [](auto change, const char* word) {
    ColliderDef def = boxAt({}, {1, 1, 1});
    change(def);
    const std::string error = checkColliderDef(def);
    EXPECT_NE(error.find(word), std::string::npos) << "'" << error << "' should name " << word;
  };
  refused([](ColliderDef& d) { d.shape = SphereShape{0.0f}; }, "radius");
  refused([](ColliderDef& d) { d.shape = CapsuleShape{0.1f, -1.0f}; }, "halfHeight");
  refused([](ColliderDef& d) { d.shape = BoxShape{{1.0f, NAN, 1.0f}}; }, "halfExtents");
  refused([](ColliderDef& d) { d.shape = TriangleMeshShape{{{0, 0, 0}}, {0, 0, 1}, 0.0f}; }, "index");
  refused([](ColliderDef& d) { d.shape = TriangleMeshShape{{{0, 0, 0}}, {0, 0}, 0.0f}; }, "triangles");
  refused([](ColliderDef& d) { d.transform.position.x = INFINITY; }, "position");
  refused([](ColliderDef& d) { d.transform.rotation = {0, 0, 0, 2}; }, "rotation");
  refused([](ColliderDef& d) { d.linearVelocity = {1e9f, 0, 0}; }, "linearVelocity");
  refused([](ColliderDef& d) { d.angularVelocity = {0, NAN, 0}; }, "angularVelocity");
  refused([](ColliderDef& d) { d.friction = -1.0f; }, "friction");
  refused([](ColliderDef& d) { d.staticFriction = NAN; }, "staticFriction");
  EXPECT_STREQ(checkColliderDef(boxAt({}, {1, 1, 1})), "");
}

}  // namespace
}  // namespace drape
