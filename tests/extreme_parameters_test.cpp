// Issue 10's extreme but valid parameters: time steps from 1e-5 to 0.1 s, 1 to 1000 sweeps and
// substeps, gravity 0 to 1000 m/s^2, damping 0 to 1000 /s, masses 10^6 apart, everything pinned,
// nothing pinned, shots at 10 km/s, and 10^5 live spheres. Each value at the edge of the range the
// library accepts (limits.h) must step to a state a physicist accepts: finite, nothing below the
// ground, pinned cloth where its pins hold it, and no ball higher than its energy could lift it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

struct Extremes {
  std::string name;
  float timestep = 1.0f / 60.0f;
  int substeps = 2;
  int iterations = 10;
  float gravity = 9.81f;
  float damping = 0.0f;
  float sphereMass = 1.0f;
  float clothMass = 1.0f;
  PinPattern pins = PinPattern::Corners;
  bool everyParticlePinned = false;
  float speed = 3.0f;  // of both balls, straight down
};

std::ostream& operator<<(std::ostream& out, const Extremes& e) { return out << e.name; }

constexpr float kGroundSlop = 1e-5f;  // as tests/ground_test.cpp: the ground is projected exactly
constexpr int kNetResolution = 20;

// A 1 m net 1 m above the ground, pinned as the case says, with a ball dropped on it; beside it a
// free sheet 0.4 m up with a ball dropped on that. Two seconds, or 400 steps of the shortest steps.
class ExtremeParameters : public testing::TestWithParam<Extremes> {};

TEST_P(ExtremeParameters, StayFiniteAboveTheGroundHeldAndWithinTheirEnergy) {
  const Extremes& e = GetParam();
  WorldDef def = test::makeWorldDef(e.iterations, e.substeps);
  def.timestep = e.timestep;
  def.gravity = {0.0f, -e.gravity, 0.0f};
  def.damping = e.damping;
  def.ground = GroundDef{0.0f, 0.5f};
  ASSERT_STREQ(checkWorldDef(def), "");
  World world(def);
  ClothDef net = test::makeSheet(kNetResolution, 1.0f, 1.0f, e.pins);
  net.mass = e.clothMass;
  if (e.everyParticlePinned) {
    net.pinned.clear();
    for (int j = 0; j < kNetResolution; ++j) {
      for (int i = 0; i < kNetResolution; ++i) net.pinned.push_back({i, j});
    }
  }
  ClothDef sheet = test::makeSheet(12, 0.6f, 0.4f, PinPattern::None);
  sheet.origin = {1.5f, 0.4f, -0.3f};
  sheet.mass = e.clothMass;
  const ClothId netId = world.addCloth(net);
  const ClothId sheetId = world.addCloth(sheet);
  const Vec3 dropAt{0.05f, 1.6f, 0.02f};
  const SphereId ball = world.addSphere({dropAt, {0.0f, -e.speed, 0.0f}, 0.12f, e.sphereMass});
  world.addSphere({{1.8f, 1.0f, 0.0f}, {0.0f, -e.speed, 0.0f}, 0.1f, e.sphereMass});
  // The ball on the net can rise no higher than its own energy lifts it (the net, starting at rest
  // and flat, can only take energy). Without gravity that bound is infinite.
  const float highest = e.gravity > 0.0f ? dropAt.y + e.speed * e.speed / (2.0f * e.gravity) + 1e-3f : INFINITY;
  const float diagonal = std::sqrt(2.0f);
  // At most 400 steps and 200,000 sweeps (the most substeps or iterations: a third of a second,
  // long enough for the ball to reach the net).
  const int sweepsPerStep = e.substeps * e.iterations;
  const int steps = std::min({400, static_cast<int>(std::ceil(2.0f / e.timestep)), 200'000 / sweepsPerStep});
  for (int step = 1; step <= steps; ++step) {
    const StepResult result = world.step();
    ASSERT_EQ(result.flags & kStepNonFinite, 0u) << "step " << step;
    SphereId live[4];
    const int count = world.liveSpheres(live);
    for (int k = 0; k < count; ++k) {
      const SphereState s = world.sphere(live[k]);
      ASSERT_GE(s.position.y - s.radius, -kGroundSlop) << "sphere " << k << ", step " << step;
    }
    if (world.isActive(ball)) {
      ASSERT_LE(world.sphere(ball).position.y, highest) << "step " << step;
    }
    for (const ClothId id : {netId, sheetId}) {
      ASSERT_GE(test::lowestParticle(world.cloth(id)), net.thickness - kGroundSlop) << "step " << step;
    }
    if (e.pins == PinPattern::None || step % 20 != 0) continue;
    const ClothView view = world.cloth(netId);
    for (std::size_t k = 0; k < view.x.size(); ++k) {
      float nearest = INFINITY;
      for (const GridIndex& pin : net.pinned) {
        const std::size_t p = static_cast<std::size_t>(pin.j * kNetResolution + pin.i);
        nearest = std::min(nearest, length(test::particle(view, k) - test::particle(view, p)));
      }
      ASSERT_LE(nearest, diagonal) << "particle " << k << ", step " << step;
    }
  }
}

Extremes named(std::string name, void (*change)(Extremes&)) {
  Extremes e;
  e.name = std::move(name);
  change(e);
  return e;
}

INSTANTIATE_TEST_SUITE_P(AtTheLimits, ExtremeParameters,
                         testing::Values(named("defaults", [](Extremes&) {}),
                                         named("ShortestTimestep", [](Extremes& e) { e.timestep = kMinTimestep; }),
                                         named("ShortestTimestepShortestSubsteps",
                                               [](Extremes& e) {
                                                 e.timestep = kMinTimestep;
                                                 e.substeps = 10;
                                               }),
                                         named("LongestTimestep", [](Extremes& e) { e.timestep = kMaxTimestep; }),
                                         named("LongestTimestepOneSubstep",
                                               [](Extremes& e) {
                                                 e.timestep = kMaxTimestep;
                                                 e.substeps = 1;
                                               }),
                                         named("OneIteration", [](Extremes& e) { e.iterations = 1; }),
                                         named("MostIterations", [](Extremes& e) { e.iterations = kMaxSolverCount; }),
                                         named("MostSubsteps", [](Extremes& e) { e.substeps = kMaxSolverCount; }),
                                         named("NoGravity", [](Extremes& e) { e.gravity = 0.0f; }),
                                         named("StrongestGravity", [](Extremes& e) { e.gravity = kMaxAcceleration; }),
                                         named("StrongestGravityLongestTimestep",
                                               [](Extremes& e) {
                                                 e.gravity = kMaxAcceleration;
                                                 e.timestep = kMaxTimestep;
                                               }),
                                         named("MostDamping", [](Extremes& e) { e.damping = kMaxDamping; }),
                                         named("MostDampingLongestTimestep",
                                               [](Extremes& e) {
                                                 e.damping = kMaxDamping;
                                                 e.timestep = kMaxTimestep;
                                               }),
                                         named("BallAMillionTimesTheCloth",
                                               [](Extremes& e) {
                                                 e.sphereMass = 1e3f;
                                                 e.clothMass = 1e-3f;
                                               }),
                                         named("ClothAMillionTimesTheBall",
                                               [](Extremes& e) {
                                                 e.sphereMass = 1e-3f;
                                                 e.clothMass = 1e3f;
                                               }),
                                         named("HeaviestBall", [](Extremes& e) { e.sphereMass = kMaxMass; }),
                                         named("LightestEverything",
                                               [](Extremes& e) {
                                                 e.sphereMass = kMinMass;
                                                 e.clothMass = kMinMass;
                                               }),
                                         named("EveryParticlePinned",
                                               [](Extremes& e) { e.everyParticlePinned = true; }),
                                         named("FirstRowPinned", [](Extremes& e) { e.pins = PinPattern::FirstRow; }),
                                         named("NothingPinned", [](Extremes& e) { e.pins = PinPattern::None; }),
                                         named("FastestShots", [](Extremes& e) { e.speed = kMaxSpeed; })),
                         [](const testing::TestParamInfo<Extremes>& param) { return param.param.name; });

// 10^5 live spheres (a tenth of kMaxSpheresLimit) in a lattice 1 mm apart, with small random
// velocities so that neighbours collide, dropped on the ground: none is lost, none sinks into the
// ground, and no two overlap by more than 1 % of a radius once they have settled.
TEST(ExtremeParameters, AHundredThousandLiveSpheresCollideAndRestOnTheGround) {
  constexpr int kSide = 316;  // 99,856 spheres a layer
  constexpr float kRadius = 0.1f, kPitch = 2.0f * kRadius + 1e-3f;
  WorldDef def = test::makeWorldDef(4, 1);
  def.ground = GroundDef{0.0f, 0.5f};
  def.maxSpheres = 100'000;
  def.maxContacts = 1 << 20;
  World world(def);
  std::uint32_t random = 12345;
  auto jitter = [&random] {
    random = random * 1664525u + 1013904223u;
    return (static_cast<float>(random >> 8) / 16777216.0f - 0.5f) * 0.4f;  // -0.2 .. 0.2 m/s
  };
  for (int i = 0; i < kSide; ++i) {
    for (int k = 0; k < kSide; ++k) {
      const Vec3 at{(static_cast<float>(i) - kSide / 2) * kPitch, 0.3f, (static_cast<float>(k) - kSide / 2) * kPitch};
      ASSERT_TRUE(world.addSphere({at, {jitter(), 0.0f, jitter()}, kRadius, 1.0f}).isValid());
    }
  }
  for (int step = 1; step <= 40; ++step) {
    const StepResult result = world.step();
    ASSERT_EQ(result.flags & (kStepNonFinite | kStepContactCapacity), 0u) << "step " << step;
  }
  std::vector<SphereId> live(100'000);
  ASSERT_EQ(world.liveSpheres(live), kSide * kSide);
  // Neighbours through a grid of cells one diameter wide.
  std::unordered_map<long long, std::vector<Vec3>> cells;
  auto cellOf = [](Vec3 p) {
    return std::pair{static_cast<long long>(std::floor(p.x / (2 * kRadius))),
                     static_cast<long long>(std::floor(p.z / (2 * kRadius)))};
  };
  for (int k = 0; k < kSide * kSide; ++k) {
    const Vec3 p = world.sphere(live[static_cast<std::size_t>(k)]).position;
    ASSERT_GE(p.y - kRadius, -kGroundSlop);
    const auto [cx, cz] = cellOf(p);
    cells[cx * 1'000'003 + cz].push_back(p);
  }
  float deepest = 0.0f;
  for (const auto& [key, members] : cells) {
    for (const Vec3& p : members) {
      const auto [cx, cz] = cellOf(p);
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find((cx + dx) * 1'000'003 + (cz + dz));
          if (found == cells.end()) continue;
          for (const Vec3& q : found->second) {
            const float gap = length(p - q);
            if (gap > 0.0f) deepest = std::max(deepest, 2.0f * kRadius - gap);
          }
        }
      }
    }
  }
  EXPECT_LE(deepest, 0.01f * kRadius) << "two spheres overlap by " << deepest << " m";
}

}  // namespace
}  // namespace drape
