// Coulomb friction between cloths (self-collision's contacts, src/self_collision.h): a small cloth
// laid on a tilted net pinned round its border (held flat by its tethers, so it is a slope) slides
// as g (sin - mu cos) t^2 / 2 says with the kinetic coefficient, stays put where the static one
// holds it, and slides as g sin t^2 / 2 with none. A pair's coefficients are the geometric means of
// its cloths'; both cloths here have the same.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <tuple>

#include "test_support.h"

namespace drape {
namespace {

struct Settings {
  int substeps, iterations;
  friend void PrintTo(Settings s, std::ostream* out) { *out << s.substeps << " x " << s.iterations; }
};

constexpr float kDegree = 3.14159265f / 180.0f;
constexpr float kG = 9.81f;
constexpr float kSeconds = 0.8f;

// How far the centre of a 0.5 m, 16 x 16 cloth of 0.1 kg laid at rest on a 3 m net (N x N, pinned
// round its border) tilted by `angle` slides down the slope in kSeconds.
float slideOfClothOnTiltedNet(float angle, float friction, float staticFriction, int resolution, Settings s) {
  World world(test::makeWorldDef(s.iterations, s.substeps));
  const Vec3 down{0.0f, -std::sin(angle), std::cos(angle)};  // along the slope
  const Vec3 centre{0.0f, 1.5f, 0.0f};
  ClothDef net = test::makeSheet(resolution, 3.0f, 1.5f, PinPattern::None);
  net.pinned = test::borderParticles(resolution);
  net.axisV = down;
  net.origin = centre - net.axisU * 1.5f - down * 1.5f;
  net.friction = friction;
  net.staticFriction = staticFriction;
  net.selfCollision = true;
  world.addCloth(net);
  const Vec3 up = cross(down, net.axisU);
  ClothDef rag = test::makeSheet(16, 0.5f, 0.0f, PinPattern::None);
  rag.axisV = down;
  rag.origin = centre + up * net.thickness - rag.axisU * 0.25f - down * 0.25f;  // resting on the net
  rag.mass = 0.1f;
  rag.friction = friction;
  rag.staticFriction = staticFriction;
  rag.selfCollision = true;
  const ClothId id = world.addCloth(rag);
  const auto middle = [&] {
    const ClothView v = world.cloth(id);
    Vec3 sum{};
    for (std::size_t k = 0; k < v.x.size(); ++k) sum += Vec3{v.x[k], v.y[k], v.z[k]};
    return sum * (1.0f / static_cast<float>(v.x.size()));
  };
  const Vec3 start = middle();
  for (int step = 0; step < static_cast<int>(std::lround(kSeconds * 60.0f)); ++step) world.step();
  return dot(middle() - start, down);
}

float coulombSlide(float angle, float friction) {
  return 0.5f * kG * (std::sin(angle) - friction * std::cos(angle)) * kSeconds * kSeconds;
}

class ClothOnCloth : public ::testing::TestWithParam<std::tuple<int, Settings>> {};

// Kinetic friction: with 0.3 (static 0.8) at 45 degrees and 0.5 at 35 degrees, both past where the
// static coefficient holds, the cloth slides as Coulomb says within 5 % (measured -2.8 to +3.2 %);
// with none it slides as on ice (within 2 %; measured +0.4 to +1.1 %, Verlet from rest running one
// step ahead).
TEST_P(ClothOnCloth, SlidesDownASlopeAsKineticFrictionSays) {
  const auto [resolution, settings] = GetParam();
  const float steep = 45.0f * kDegree, middling = 35.0f * kDegree, gentle = 30.0f * kDegree;
  EXPECT_NEAR(slideOfClothOnTiltedNet(steep, 0.3f, 0.8f, resolution, settings), coulombSlide(steep, 0.3f),
              0.05f * coulombSlide(steep, 0.3f));
  EXPECT_NEAR(slideOfClothOnTiltedNet(middling, 0.5f, -1.0f, resolution, settings), coulombSlide(middling, 0.5f),
              0.05f * coulombSlide(middling, 0.5f));
  EXPECT_NEAR(slideOfClothOnTiltedNet(gentle, 0.0f, -1.0f, resolution, settings), coulombSlide(gentle, 0.0f),
              0.02f * coulombSlide(gentle, 0.0f));
}

INSTANTIATE_TEST_SUITE_P(ResolutionsAndSettings, ClothOnCloth,
                         ::testing::Combine(::testing::Values(32, 64),
                                            ::testing::Values(Settings{1, 10}, Settings{2, 5}, Settings{4, 4},
                                                              Settings{4, 2})));

// Static friction: with 0.8 (kinetic 0.3) the cloth stays put at 30 degrees (tan 30 = 0.58), where
// the kinetic coefficient alone would let it slide 0.75 m, at the defaults (1 x 10) and at 2 x 5.
// (At 2 sweeps a substep the net's tethers give back the pull of the cloth a substep late, and the
// cloth creeps at the kinetic rate: docs/physics.md, "Friction between cloths".)
TEST(ClothOnCloth, StaticFrictionHoldsItOnTheSlope) {
  for (const int resolution : {32, 64}) {
    for (const Settings settings : {Settings{1, 10}, Settings{2, 5}}) {
      EXPECT_LT(std::fabs(slideOfClothOnTiltedNet(30.0f * kDegree, 0.3f, 0.8f, resolution, settings)), 1e-3f)
          << resolution << ", " << settings.substeps << " x " << settings.iterations;
    }
  }
}

}  // namespace
}  // namespace drape
