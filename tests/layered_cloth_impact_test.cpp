// A heavy, fast ball dropped on cloth lying in layers on the ground, with self-collision on: it
// comes to rest on the top layer (the stack below holds it: src/self_collision.h findStackSupport),
// no layer is driven through another, and the cloth it hits is not thrown (a cloth lying on a
// collider is not carried along as one body: src/sphere_cloth.h carryFreeClothAlong). Over the
// issue's range of balls, 0.1 to 10 kg at 5 to 40 m/s, at the default 1 x 10 and at 4 x 4.

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include "cloth_pile.h"
#include "test_support.h"
#include "triangle_intersection.h"

namespace drape {
namespace {

using testing::intersectingTrianglePairs;

struct Settings {
  int substeps;
  int iterations;
};
constexpr Settings kSettings[] = {{1, 10}, {4, 4}};

constexpr float kBallRadius = 0.08f;

// ---------------------------------------------------------------------------------------------
// Four separate sheets, 16 x 16 over 0.6 m and 1 cm thick (the default), dropped a little apart
// onto the ground: they come to rest one on another, each a thickness above the one below. Settled
// once per setting; each case starts from their positions at rest.

constexpr int kLayers = 4;

World stackWorld(Settings settings) {
  WorldDef def = test::makeWorldDef(settings.iterations, settings.substeps, 1e-3f);
  def.ground = GroundDef{};
  World world(def);
  for (int layer = 0; layer < kLayers; ++layer) {
    ClothDef sheet = test::makeSheet(16, 0.6f, 0.012f + 0.011f * static_cast<float>(layer), PinPattern::None);
    sheet.mass = 0.1f;
    sheet.selfCollision = true;
    world.addCloth(sheet);
  }
  return world;
}

// Each cloth's positions in `world`, one after another.
std::vector<Vec3> positionsOf(const World& world) {
  std::vector<Vec3> positions;
  for (int c = 0; c < world.clothCount(); ++c) {
    const ClothView view = world.cloth(world.clothId(c));
    for (std::size_t k = 0; k < view.x.size(); ++k) positions.push_back(test::particle(view, k));
  }
  return positions;
}

// Puts every particle of `world` at rest where positionsOf listed it.
void placeAtRest(World& world, const std::vector<Vec3>& positions) {
  std::size_t next = 0;
  for (int c = 0; c < world.clothCount(); ++c) {
    const ClothId cloth = world.clothId(c);
    const int count = static_cast<int>(world.cloth(cloth).x.size());
    for (int k = 0; k < count; ++k) world.setParticle(cloth, k, positions[next++], false);
  }
}

// Where the particles of the world `make` gives for the setting lie after `steps` steps, kept in
// `cache` (a settled world is made once per setting).
const std::vector<Vec3>& settle(std::vector<Vec3>& cache, World (*make)(Settings), int setting, int steps) {
  if (cache.empty()) {
    World world = make(kSettings[setting]);
    for (int step = 0; step < steps; ++step) world.step();
    cache = positionsOf(world);
  }
  return cache;
}

const std::vector<Vec3>& settledStack(int setting) {
  static std::vector<Vec3> cache[std::size(kSettings)];
  return settle(cache[setting], stackWorld, setting, 60);
}

class BallOnAStackOfCloth : public ::testing::TestWithParam<std::tuple<float, float, int>> {};

// The top layer lies at 4 thicknesses (the lowest keeps one off the ground), so the ball's centre
// rests at 4 thicknesses + thickness + radius = 0.13 m. It may sink by the gap within which a layer
// counts as lying on the next (a quarter thickness): further, it has driven a layer into the one
// below. Without the stack's support the sweeps pushed the top layer down onto the next, which
// gives way as readily, and the ball sank to 0.116 to 0.126 m, with up to 576 triangle pairs left
// crossed (with 32 x 32 sheets, a 10 kg ball at 40 m/s reached the ground through them).
TEST_P(BallOnAStackOfCloth, StopsOnTheTopLayerWithNoLayerDrivenThroughAnother) {
  const auto [kg, speed, setting] = GetParam();
  World world = stackWorld(kSettings[setting]);
  placeAtRest(world, settledStack(setting));
  const float thickness = ClothDef{}.thickness;
  const SphereId ball = world.addSphere({{0.0f, 0.5f, 0.0f}, {0.0f, -speed, 0.0f}, kBallRadius, kg});
  float lowest = 1.0f;
  for (int step = 0; step < 40; ++step) {
    world.step();
    lowest = std::min(lowest, world.sphere(ball).position.y);
  }
  const float resting = static_cast<float>(kLayers + 1) * thickness + kBallRadius;
  EXPECT_GE(lowest, resting - 0.25f * thickness);
  EXPECT_EQ(intersectingTrianglePairs(world), 0);
}

INSTANTIATE_TEST_SUITE_P(AnyBall, BallOnAStackOfCloth,
                         ::testing::Combine(::testing::Values(0.1f, 1.0f, 10.0f), ::testing::Values(5.0f, 40.0f),
                                            ::testing::Values(0, 1)));

// ---------------------------------------------------------------------------------------------
// The 64 x 64 test pile (tests/cloth_pile.h): a 1 m cloth dropped from 0.8 m onto a ball
// collider of radius 0.2 m lying on the ground, settled for 2.5 s. Settled once per setting; each case
// starts from its positions at rest.

World pileWorldWithCloth(Settings settings) {
  World world = test::pileWorld(settings.substeps, settings.iterations);
  world.addCloth(test::flatCloth(64, 0.8f, true));
  return world;
}

const std::vector<Vec3>& settledPile(int setting) {
  static std::vector<Vec3> cache[std::size(kSettings)];
  return settle(cache[setting], pileWorldWithCloth, setting, 150);
}

float heightOfCentre(const ClothView& view) {
  double sum = 0.0;
  for (float y : view.y) sum += y;
  return static_cast<float>(sum / static_cast<double>(view.y.size()));
}

class BallOnAPile : public ::testing::TestWithParam<std::tuple<float, float, int, int>> {};

// Where the ball falls on the side of the heap and where it falls on the cloth lying round it. The
// ball may lift the cloth where it rolls under a fold, and a step cut into many substeps for the hit
// releases as motion the stretch that the settings' sweeps leave in the heap (a settled pile cut
// from 1 x 10 into 45 x 2 with nothing touching it rises 1 m; docs/physics.md): up to 0.27 m in
// these cases. It is not thrown: carried along as one body by the ball, the whole of it rose 0.14
// to 20 m, and up to 989 triangle pairs were left crossed.
TEST_P(BallOnAPile, DoesNotThrowThePileOrDriveItThroughItself) {
  const auto [kg, speed, where, setting] = GetParam();
  World world = pileWorldWithCloth(kSettings[setting]);
  placeAtRest(world, settledPile(setting));
  const ClothId cloth = world.clothId(0);
  const float before = heightOfCentre(world.cloth(cloth));
  const Vec3 above = where == 0 ? Vec3{0.25f, 0.9f, 0.2f} : Vec3{-0.3f, 0.9f, 0.1f};
  world.addSphere({above, {0.0f, -speed, 0.0f}, kBallRadius, kg});
  float highest = before;
  for (int step = 0; step < 60; ++step) {
    world.step();
    highest = std::max(highest, heightOfCentre(world.cloth(cloth)));
  }
  EXPECT_LE(highest - before, 4.0f * kBallRadius);
  EXPECT_EQ(intersectingTrianglePairs(world), 0);
}

INSTANTIATE_TEST_SUITE_P(AnyBall, BallOnAPile,
                         ::testing::Combine(::testing::Values(1.0f, 10.0f), ::testing::Values(10.0f, 40.0f),
                                            ::testing::Values(0, 1), ::testing::Values(0, 1)));

}  // namespace
}  // namespace drape
