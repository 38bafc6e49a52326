// A net pinned round its border is taut: with rigid links it cannot sag, so a ball lies on it as on
// a table and slides to where Coulomb friction stops it, v^2 / (2 mu g), whatever its weight, the
// net's resolution and the relaxation's settings (issue 12, item 3). What makes that hold at few
// sweeps: the tethers to the pins on either side of each particle (cloth_topology.cpp), which hold
// the net flat in every sweep, and contact planes re-taken where the sphere is in each sweep
// (sphere_cloth.h, retakeContactPlanes), which keep the planes ahead of a sliding ball from braking
// it; and friction bounded by the normal push of the whole substep.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <tuple>

#include "mesh_shapes.h"
#include "test_support.h"

namespace drape {
namespace {

struct Settings {
  int substeps, iterations;
  friend void PrintTo(Settings s, std::ostream* out) { *out << s.substeps << " x " << s.iterations; }
};

// A 2 m net, 1 kg, N x N, pinned round its border at y = 1, no ground.
ClothDef tautNet(int resolution, float friction) {
  ClothDef def = test::makeSheet(resolution, 2.0f, 1.0f, PinPattern::None);
  def.pinned = test::borderParticles(resolution);
  def.friction = friction;
  return def;
}

class TautNet : public testing::TestWithParam<std::tuple<int, float, Settings>> {};

// A ball of radius 0.1 m set sliding at 2 m/s on the net stops where Coulomb says (0.408 m for
// mu = 0.5), within 5 % (measured -0.2 to +1.9 % over these 36 cases; before, on the 32 x 32 net at
// 1 x 10: 35 % short, ploughing a 13 cm dimple along, and still 32 % short on a net held flat, braked
// by the contact planes from the start of the substep). The ball weighs from 25 to 2,500 times the
// particles it lies on.
TEST_P(TautNet, ABallSlidingOnItStopsWhereCoulombSays) {
  const auto [resolution, mass, settings] = GetParam();
  const float mu = 0.5f, speed = 2.0f, radius = 0.1f;
  World world(test::makeWorldDef(settings.iterations, settings.substeps));
  const ClothDef net = tautNet(resolution, mu);
  world.addCloth(net);
  const Vec3 start{-0.4f, 1.0f + net.thickness + radius, 0.0f};
  const SphereId ball = world.addSphere({start, {speed, 0.0f, 0.0f}, radius, mass});
  for (int step = 0; step < 120; ++step) world.step();  // 2 s; Coulomb stops it in 0.41 s
  const SphereState end = world.sphere(ball);
  const float expected = speed * speed / (2.0f * mu * 9.81f);
  EXPECT_NEAR(end.position.x - start.x, expected, 0.05f * expected);
  EXPECT_LT(length(end.velocity), 1e-3f);
  EXPECT_NEAR(end.position.y, start.y, 1e-3f) << "on the net, which does not sag";
}

INSTANTIATE_TEST_SUITE_P(AnyResolutionWeightAndSettings, TautNet,
                         testing::Combine(testing::Values(16, 32, 64), testing::Values(0.1f, 1.0f, 10.0f),
                                          testing::Values(Settings{1, 10}, Settings{2, 5}, Settings{4, 2},
                                                          Settings{8, 10})));

class TautMeshNet : public testing::TestWithParam<std::tuple<int, float, Settings>> {};

// The same on a net made from a mesh: a disc 2 m across of 8 to 32 jittered rings (valences 4 to 8,
// no rows), pinned at its rim. A flat, convex mesh pinned in one group is tethered across too, to
// the pair of pins whose line passes nearest each particle (mesh_topology.cpp, isFlatConvexSheet and
// thinnestLensPins): the ball stops within 5 % of where Coulomb says (measured -1.3 to +0.5 %) and
// lies within 2 mm of the net's plane (measured 0.3 to 1.6 mm); at 4 x 2 the net still breathes
// under it after 2 s (up to 9 mm/s, 1.4 mm/s after 8 s). With tethers along the surface alone, the
// disc sagged 13 to 18 cm under its weight and the ball, which slid 4 to 10 % past Coulomb's stop;
// tethered to its nearest pin and the best across from that one, it sagged 2 to 9 mm and the ball
// stopped up to 5.8 % short (a particle of a mesh seldom lies on the line from its nearest pin).
TEST_P(TautMeshNet, ABallSlidingOnItStopsWhereCoulombSays) {
  const auto [rings, mass, settings] = GetParam();
  const float mu = 0.5f, speed = 2.0f, radius = 0.1f;
  World world(test::makeWorldDef(settings.iterations, settings.substeps));
  MeshClothDef net = mesh_shapes::discMesh(rings, 1.0f, 1.0f);
  net.pinned = mesh_shapes::discRim(rings);
  net.mass = 1.0f;
  net.friction = mu;
  world.addCloth(net);
  const Vec3 start{-0.4f, 1.0f + net.thickness + radius, 0.0f};
  const SphereId ball = world.addSphere({start, {speed, 0.0f, 0.0f}, radius, mass});
  float lowest = start.y;
  for (int step = 0; step < 120; ++step) {
    world.step();
    lowest = std::min(lowest, world.sphere(ball).position.y);
  }
  const SphereState end = world.sphere(ball);
  const float expected = speed * speed / (2.0f * mu * 9.81f);
  EXPECT_NEAR(end.position.x - start.x, expected, 0.05f * expected);
  EXPECT_LT(length(end.velocity), 0.02f);
  EXPECT_LT(start.y - lowest, 0.002f) << "on the net, which hardly sags";
}

INSTANTIATE_TEST_SUITE_P(AnyResolutionWeightAndSettings, TautMeshNet,
                         testing::Combine(testing::Values(8, 16, 32), testing::Values(0.1f, 10.0f),
                                          testing::Values(Settings{1, 10}, Settings{4, 2})));

// Faster slides, 5 and 10 m/s (2.55 and 10.2 m to Coulomb's stop), on a 24 m net (96 x 96, a 25 cm
// mesh) at 1 x 10 and 4 x 2, 1 and 10 kg: within 5 % too (measured -0.1 to +0.3 %; when re-taking a
// plane required the motion along the contact's tilted normal to be small, 31 and 71 % short).
TEST(TautNet, AFasterBallSlidesWhereCoulombSaysToo) {
  const float mu = 0.5f, radius = 0.1f;
  for (const float speed : {5.0f, 10.0f}) {
    for (const Settings settings : {Settings{1, 10}, Settings{4, 2}}) {
      for (const float mass : {1.0f, 10.0f}) {
        World world(test::makeWorldDef(settings.iterations, settings.substeps));
        ClothDef net = test::makeSheet(96, 24.0f, 1.0f, PinPattern::None);
        net.pinned = test::borderParticles(96);
        net.mass = 144.0f;
        net.friction = mu;
        world.addCloth(net);
        const float expected = speed * speed / (2.0f * mu * 9.81f);
        const Vec3 start{-0.5f * expected, 1.0f + net.thickness + radius, 0.0f};
        const SphereId ball = world.addSphere({start, {speed, 0.0f, 0.0f}, radius, mass});
        const int steps = static_cast<int>(speed / (mu * 9.81f) * 60.0f) + 30;
        for (int step = 0; step < steps; ++step) world.step();
        const SphereState end = world.sphere(ball);
        EXPECT_NEAR(end.position.x - start.x, expected, 0.05f * expected)
            << speed << " m/s, " << mass << " kg, " << settings.substeps << " x " << settings.iterations;
        EXPECT_LT(length(end.velocity), 1e-3f);
      }
    }
  }
}

// A 10 kg ball resting on the net for 2 s: no particle leaves the net's plane by more than a
// tenth of a millimetre, at 1 x 10 and at 8 x 10 (before: 13 cm and 3 cm under a 1 kg ball, and at 8
// substeps the net jittered by 0.25 mm in the lens that rounding left round each particle).
TEST(TautNet, StaysFlatUnderAHeavyBall) {
  for (const Settings settings : {Settings{1, 10}, Settings{8, 10}}) {
    World world(test::makeWorldDef(settings.iterations, settings.substeps));
    const ClothDef net = tautNet(32, 0.5f);
    const ClothId cloth = world.addCloth(net);
    const float radius = 0.1f;
    const SphereId ball = world.addSphere({{0.1f, 1.0f + net.thickness + radius, 0.0f}, {}, radius, 10.0f});
    float farthest = 0.0f;
    for (int step = 0; step < 120; ++step) {
      world.step();
      const ClothView view = world.cloth(cloth);
      for (float y : view.y) farthest = std::max(farthest, std::fabs(y - 1.0f));
    }
    EXPECT_LT(farthest, 1e-4f) << settings.substeps << " x " << settings.iterations;
    EXPECT_NEAR(world.sphere(ball).position.y, 1.0f + net.thickness + radius, 1e-4f);
    EXPECT_LT(length(world.sphere(ball).velocity), 1e-3f) << "at rest: nothing for it to jitter in";
  }
}

// How far a ball of radius 0.1 m set down at rest on a 3 m net pinned round its border and tilted
// by `angle` about the x axis slides down the slope in `seconds`.
float slideDownTiltedNet(float angle, float friction, float staticFriction, int resolution, Settings settings,
                         float seconds) {
  World world(test::makeWorldDef(settings.iterations, settings.substeps));
  ClothDef net = test::makeSheet(resolution, 3.0f, 1.5f, PinPattern::None);
  net.pinned = test::borderParticles(resolution);
  const Vec3 down{0.0f, -std::sin(angle), std::cos(angle)};  // along the slope, axisV
  net.axisV = down;
  net.origin = Vec3{0.0f, 1.5f, 0.0f} - net.axisU * 1.5f - down * 1.5f;
  net.friction = friction;
  net.staticFriction = staticFriction;
  world.addCloth(net);
  const Vec3 up = cross(down, net.axisU);  // the net's normal on the ball's side
  const float radius = 0.1f;
  const Vec3 start = Vec3{0.0f, 1.5f, 0.0f} + up * (radius + net.thickness);
  const SphereId ball = world.addSphere({start, {}, radius, 1.0f});
  const int steps = static_cast<int>(std::lround(seconds * 60.0f));
  for (int step = 0; step < steps; ++step) world.step();
  return dot(world.sphere(ball).position - start, down);
}

// Static and kinetic friction between a sphere and cloth, on a tilted taut net: with mu_static 0.8
// and mu_kinetic 0.3 a ball set down at rest stays put at 30 degrees (tan 0.58) and at 40 degrees
// slides as g (sin - 0.3 cos) t^2 / 2 says; with one coefficient of 0.5 it slides at 30 degrees.
TEST(TautNet, StaticFrictionHoldsABallOnTheSlopeAndKineticFrictionBrakesItsSlide) {
  const float degree = 3.14159265f / 180.0f, g = 9.81f, t = 0.8f;
  for (const int resolution : {32, 64}) {
    for (const Settings settings : {Settings{1, 10}, Settings{4, 2}}) {
      EXPECT_LT(std::fabs(slideDownTiltedNet(30.0f * degree, 0.3f, 0.8f, resolution, settings, t)), 1e-3f)
          << resolution << ", " << settings.substeps << " x " << settings.iterations;
      const float steep = 40.0f * degree;
      const float kinetic = 0.5f * g * (std::sin(steep) - 0.3f * std::cos(steep)) * t * t;
      EXPECT_NEAR(slideDownTiltedNet(steep, 0.3f, 0.8f, resolution, settings, t), kinetic, 0.05f * kinetic)
          << resolution << ", " << settings.substeps << " x " << settings.iterations;
      const float gentle = 30.0f * degree;
      const float single = 0.5f * g * (std::sin(gentle) - 0.5f * std::cos(gentle)) * t * t;
      EXPECT_NEAR(slideDownTiltedNet(gentle, 0.5f, -1.0f, resolution, settings, t), single, 0.05f * single)
          << resolution << ", " << settings.substeps << " x " << settings.iterations;
    }
  }
}

// The library checks the static coefficient at its boundary, for grids and meshes alike.
TEST(TautNet, StaticFrictionIsCheckedAtTheBoundary) {
  ClothDef grid = tautNet(8, 0.5f);
  EXPECT_STREQ(checkClothDef(grid), "");  // -1 by default: the same as friction
  for (const float bad : {std::nanf(""), kMaxFriction * 2.0f}) {
    grid.staticFriction = bad;
    EXPECT_NE(std::string(checkClothDef(grid)).find("staticFriction"), std::string::npos) << bad;
    MeshClothDef mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    mesh.triangles = {0, 1, 2};
    EXPECT_STREQ(checkMeshClothDef(mesh), "");
    mesh.staticFriction = bad;
    EXPECT_NE(std::string(checkMeshClothDef(mesh)).find("staticFriction"), std::string::npos) << bad;
  }
}

// A curtain pinned along its top has no pin across: it still swings and hangs as before, a particle
// free to move round its pin (here: pushed sideways by a ball, the curtain gives).
TEST(TautNet, ACurtainPinnedAlongItsTopStillGives) {
  World world(test::makeWorldDef(10, 1));
  world.setGravity({});
  const ClothId cloth = world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  world.addSphere({{0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, -5.0f}, 0.1f, 1.0f});
  float deepest = 0.0f;
  for (int step = 0; step < 30; ++step) {
    world.step();
    const ClothView view = world.cloth(cloth);
    deepest = std::min(deepest, *std::min_element(view.z.begin(), view.z.end()));
  }
  EXPECT_LT(deepest, -0.1f) << "the ball pushed the curtain back";
}

}  // namespace
}  // namespace drape
