// Aerodynamic drag and lift on cloth triangles (WorldDef::air) and the gusts of the wind: what a
// flag, a falling sheet and a sheet moving through air do, against the formula's own numbers; the
// gusts' mean, amplitude and seed; the same bytes for every thread count.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

constexpr float kPi = 3.14159265f;

AirDef steadyWind(Vec3 wind) {
  AirDef air;
  air.wind = wind;
  return air;
}

// A flag 1.2 m long (along +x from its pole at x = 0) and 0.8 m high, 0.2 kg (about a light nylon
// flag's 0.2 kg/m^2), pinned along its pole edge; it starts facing +z.
ClothDef makeFlag() {
  ClothDef def;
  def.origin = {0.0f, 2.0f, 0.0f};
  def.axisU = {1, 0, 0};
  def.axisV = {0, -1, 0};
  def.sizeU = 1.2f;
  def.sizeV = 0.8f;
  def.resolutionU = 24;
  def.resolutionV = 16;
  def.mass = 0.2f;
  for (int j = 0; j < def.resolutionV; ++j) def.pinned.push_back({0, j});
  return def;
}

// A cloth's mean velocity (equal particle masses), m/s.
Vec3 meanVelocity(const World& world, ClothId cloth) {
  const ClothView view = world.cloth(cloth);
  Vec3 sum;
  for (std::size_t k = 0; k < view.x.size(); ++k) sum += test::particleVelocity(world, view, k);
  return sum / static_cast<float>(view.x.size());
}

// Area-weighted mean over the triangles of |n . direction|: 0 when every triangle is edge-on to
// the direction, 1 when every one faces it.
float meanFacing(const ClothView& view, Vec3 direction) {
  double facing = 0.0, area = 0.0;
  for (std::size_t t = 0; t + 2 < view.triangles.size(); t += 3) {
    const Vec3 a = test::particle(view, view.triangles[t]);
    const Vec3 normal =
        cross(test::particle(view, view.triangles[t + 1]) - a, test::particle(view, view.triangles[t + 2]) - a);
    facing += std::fabs(dot(normal, direction));
    area += length(normal);
  }
  return static_cast<float>(facing / area);
}

std::vector<float> positionsAfter(World& world, int steps) {
  for (int step = 0; step < steps; ++step) world.step();
  std::vector<float> state;
  for (int c = 0; c < world.clothCount(); ++c) test::appendPositions(world.cloth(world.clothId(c)), state);
  return state;
}

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// A flag that starts facing a steady 8 m/s wind swings round its pole until it is edge-on to it,
// its free edge downwind: there, and only there, the air's force on it vanishes (drag and lift go
// as cos(theta)), and any turn out of that plane makes a force that turns it back (the pole is
// upwind). A flag flutters in its wake, so the facing is averaged over the last second, and the
// bound, 0.25 (a mean tilt of 14 degrees), leaves room for its ripples; a flag left facing the wind
// would read near 1, and one hanging still in the air 0.7 or more against a wind along the x axis.
TEST(Aerodynamics, AFlagAlignsWithASteadyWindItsFreeEdgeDownwind) {
  WorldDef def = test::makeWorldDef(10, 4, 0.0f);
  def.air = steadyWind({0.0f, 0.0f, 8.0f});
  World world(def);
  const ClothDef flagDef = makeFlag();
  const ClothId flag = world.addCloth(flagDef);
  for (int step = 0; step < 180; ++step) world.step();
  double facing = 0.0;
  constexpr int kAveraged = 60;
  for (int step = 0; step < kAveraged; ++step) {
    world.step();
    facing += meanFacing(world.cloth(flag), {0, 0, 1});
  }
  EXPECT_LT(facing / kAveraged, 0.25);
  // The free edge (the last column) lies downwind of the pole, most of the flag's length away.
  const ClothView view = world.cloth(flag);
  float downwind = 0.0f;
  for (int j = 0; j < flagDef.resolutionV; ++j) downwind += view.z[j * flagDef.resolutionU + flagDef.resolutionU - 1];
  EXPECT_GT(downwind / static_cast<float>(flagDef.resolutionV), 0.8f * flagDef.sizeU);
}

// A 1 m^2 sheet of 50 g dropped flat meets the air face on (cos(theta) = 1): it falls towards the
// speed at which drag holds its weight, sqrt(2 m g / (rho A Cd)) = 0.83 m/s, while a ball (spheres
// feel no air) falls freely. The sheet's speed after 1.5 s must be within 15 % of that speed (its
// edges curl up a little under the drag, which tilts their triangles out of the flow), and far
// below the ball's 14.7 m/s. Dropped edge-on it meets the air along its plane (cos(theta) = 0) and
// falls as the ball does.
TEST(Aerodynamics, ASheetDroppedFlatFallsSlowerThanABallAndEdgeOnFaster) {
  WorldDef def = test::makeWorldDef(10, 2, 0.0f);
  def.air = AirDef{};
  World world(def);
  ClothDef flatDef = test::makeSheet(20, 1.0f, 50.0f, PinPattern::None);
  flatDef.mass = 0.05f;
  const ClothId flat = world.addCloth(flatDef);
  ClothDef edgeOnDef = test::makeCurtain(20, 1.0f, 50.0f, PinPattern::None, 5.0f);
  edgeOnDef.mass = 0.05f;
  const ClothId edgeOn = world.addCloth(edgeOnDef);
  const SphereId ball = world.addSphere({{-5.0f, 50.0f, 0.0f}, {}, 0.1f, 0.05f});
  for (int step = 0; step < 90; ++step) world.step();
  const AirDef& air = *world.def().air;
  const float terminal = std::sqrt(2.0f * flatDef.mass * 9.81f / (air.density * 1.0f * air.dragCoefficient));
  const float flatSpeed = -meanVelocity(world, flat).y;
  EXPECT_NEAR(flatSpeed, terminal, 0.15f * terminal);
  // A velocity is the mean over the last substep: that of half a substep before the end.
  const float ballSpeed = -world.sphere(ball).velocity.y;
  EXPECT_NEAR(ballSpeed, 9.81f * (1.5f - 0.5f * world.substepSeconds()), 1e-3f);
  EXPECT_LT(flatSpeed, 0.1f * ballSpeed);
  EXPECT_NEAR(-meanVelocity(world, edgeOn).y, ballSpeed, 0.01f * ballSpeed);
}

// Air moving with a sheet exerts nothing on it: a sheet facing z set moving at 2 m/s along z (by
// gravity along z for 1 s, then none) in a wind of 2 m/s along z keeps its speed for a second, to
// the float rounding of its velocity (1e-5 m/s). In still air the same sheet slows.
TEST(Aerodynamics, ASheetMovingWithTheWindFeelsNoDrag) {
  for (const float wind : {2.0f, 0.0f}) {
    WorldDef def = test::makeWorldDef(10, 1, 0.0f);
    def.gravity = {0.0f, 0.0f, 2.0f};
    World world(def);
    const ClothId sheet = world.addCloth(test::makeCurtain(10, 1.0f, 1.0f, PinPattern::None));  // normal -z
    for (int step = 0; step < 60; ++step) world.step();
    world.setGravity({});
    world.setAir(steadyWind({0.0f, 0.0f, wind}));
    const float before = meanVelocity(world, sheet).z;
    ASSERT_NEAR(before, 2.0f, 1e-3f);
    for (int step = 0; step < 60; ++step) world.step();
    const float after = meanVelocity(world, sheet).z;
    if (wind == 2.0f) {
      EXPECT_NEAR(after, before, 1e-5f);
    } else {
      EXPECT_LT(after, before - 0.01f) << "still air";
    }
  }
}

// A sheet moving through still air at 3 m/s, tilted 30 degrees from facing its motion, with no
// gravity: over one step its momentum changes against its velocity by the drag of the formula,
// 1/2 rho |v|^2 A Cd cos(theta) dt, and across it by the lift, 1/2 rho |v|^2 A Cl cos(theta)
// sin(theta) dt, towards the side its normal points downwind. Within 2 %: the step's velocity
// changes by 2 % of itself, and the forces follow it.
TEST(Aerodynamics, DragOnAMovingSheetOpposesItsVelocityAndLiftIsAcrossIt) {
  WorldDef def = test::makeWorldDef(10, 1, 0.0f);
  const float tilt = 30.0f * kPi / 180.0f;
  const Vec3 motion{0.0f, 0.0f, -1.0f};  // the sheet moves along -z
  def.gravity = motion * 3.0f;           // for one second, then none
  World world(def);
  ClothDef sheetDef = test::makeCurtain(12, 1.0f, 1.0f, PinPattern::None);
  sheetDef.axisU = {std::cos(tilt), 0.0f, std::sin(tilt)};  // normal axisU x axisV = (sin, 0, -cos)
  sheetDef.mass = 0.5f;
  const ClothId sheet = world.addCloth(sheetDef);
  for (int step = 0; step < 60; ++step) world.step();
  world.setGravity({});
  world.setAir(AirDef{});
  const Vec3 before = meanVelocity(world, sheet);
  world.step();
  const Vec3 change = (meanVelocity(world, sheet) - before) * sheetDef.mass;  // impulse, N s
  const AirDef& air = *world.def().air;
  const float speed = length(before);
  const float pressureTimesStep = 0.5f * air.density * speed * speed * 1.0f * def.timestep;
  const float cosine = std::cos(tilt), sine = std::sin(tilt);
  const Vec3 along = normalize(before);
  EXPECT_NEAR(dot(change, along), -pressureTimesStep * air.dragCoefficient * cosine,
              0.02f * pressureTimesStep * air.dragCoefficient * cosine);
  const Vec3 across = change - along * dot(change, along);
  EXPECT_NEAR(length(across), pressureTimesStep * air.liftCoefficient * cosine * sine,
              0.02f * pressureTimesStep * air.liftCoefficient * cosine * sine);
  // The air flows past the sheet along +z: the lift is along the part of the normal across that
  // flow, on the side the air flows towards, -(sin, 0, -cos) there: along -x.
  EXPECT_LT(across.x, 0.0f);
  EXPECT_LT(std::fabs(across.y), 1e-3f * length(across));
}

// The gusts at a point of the lattice, sampled over 4,000 periods: each component's mean is the mean
// wind's (the lattice values are uniform in [-1, 1], so their mean is 0; the mean of ~4,000
// independent ones is within 0.03 of it, 3.5 standard errors), and each component's largest
// deviation is the amplitude times the mean speed, reached within 5 % (the lattice values come
// within 1/4,000 of +-1, and a lattice point at a whole period takes its value) and never exceeded
// (the blend is convex).
TEST(Aerodynamics, GustsHaveTheMeanWindAndTheirAmplitude) {
  AirDef air = steadyWind({6.0f, 0.0f, 2.0f});
  air.gust = {0.4f, 3.0f, 0.5f, 7};
  const float largest = air.gust.amplitude * length(air.wind);
  Vec3 sum, most;
  constexpr int kSamples = 40000;
  for (int k = 0; k < kSamples; ++k) {
    const double seconds = 0.05 * k;
    const Vec3 deviation = windVelocityAt(air, {3.0f, 6.0f, -3.0f}, seconds) - air.wind;
    sum += deviation;
    most = {std::max(most.x, std::fabs(deviation.x)), std::max(most.y, std::fabs(deviation.y)),
            std::max(most.z, std::fabs(deviation.z))};
  }
  const Vec3 mean = sum / static_cast<float>(kSamples);
  for (const float component : {mean.x, mean.y, mean.z}) EXPECT_LT(std::fabs(component), 0.03f * largest);
  for (const float component : {most.x, most.y, most.z}) {
    EXPECT_LE(component, largest * (1.0f + 1e-6f));
    EXPECT_GT(component, 0.95f * largest);
  }
}

// Gusts are a function of the seed, the place and the time: the same seed, the same wind; another
// seed, another wind; places many length scales apart blow differently; a steady wind (amplitude 0)
// is the mean everywhere.
TEST(Aerodynamics, GustsAreDeterministicPerSeed) {
  AirDef air = steadyWind({5.0f, 0.0f, 0.0f});
  air.gust = {0.3f, 2.0f, 1.0f, 11};
  AirDef other = air;
  other.gust.seed = 12;
  int differ = 0, differInSpace = 0;
  for (int k = 0; k < 100; ++k) {
    const Vec3 here{0.1f * static_cast<float>(k), 1.0f, 0.0f};
    const double seconds = 0.37 * k;
    const Vec3 wind = windVelocityAt(air, here, seconds);
    EXPECT_EQ(wind, windVelocityAt(air, here, seconds));
    differ += wind == windVelocityAt(other, here, seconds) ? 0 : 1;
    differInSpace += wind == windVelocityAt(air, here + Vec3{40.0f, 0.0f, 0.0f}, seconds) ? 0 : 1;
  }
  EXPECT_EQ(differ, 100);
  EXPECT_EQ(differInSpace, 100);
  air.gust.amplitude = 0.0f;
  EXPECT_EQ(windVelocityAt(air, {3, 4, 5}, 12.5), air.wind);
}

// A world in gusting wind gives the same bytes twice, and other bytes with another seed.
TEST(Aerodynamics, AFlagInGustsIsTheSameBytesForTheSameSeed) {
  const auto run = [](std::uint32_t seed) {
    WorldDef def = test::makeWorldDef(4, 2, 0.0f);
    AirDef air = steadyWind({0.0f, 0.0f, 6.0f});
    air.gust = {0.5f, 1.0f, 0.5f, seed};
    def.air = air;
    World world(def);
    world.addCloth(makeFlag());
    return positionsAfter(world, 60);
  };
  const std::vector<float> first = run(3);
  EXPECT_TRUE(sameBytes(first, run(3)));
  EXPECT_FALSE(sameBytes(first, run(4)));
}

// A cloth large enough to be split between 2 and 3 threads (integration, triangles and particles of
// the aerodynamics each split in shares), in gusts: every count gives the bytes of one thread.
TEST(Aerodynamics, SplitBetweenThreadsIsTheSameBytes) {
  const auto run = [](int threads) {
    WorldDef def = test::makeWorldDef(2, 1, 0.0f);
    def.threads = threads;
    AirDef air = steadyWind({0.0f, 0.0f, 5.0f});
    air.gust = {0.5f, 0.7f, 0.3f, 5};
    def.air = air;
    World world(def);
    world.addCloth(test::makeCurtain(200, 4.0f, 2.0f, PinPattern::FirstRow));
    return positionsAfter(world, 8);
  };
  const std::vector<float> one = run(1);
  EXPECT_TRUE(sameBytes(one, run(2)));
  EXPECT_TRUE(sameBytes(one, run(3)));
}

// Pinned particles stay where they are in any wind.
TEST(Aerodynamics, PinnedParticlesAreNotMovedByTheAir) {
  WorldDef def = test::makeWorldDef();
  def.air = steadyWind({0.0f, 0.0f, 30.0f});
  World world(def);
  const ClothId flag = world.addCloth(makeFlag());
  const ClothView start = world.cloth(flag);
  const std::vector<float> z0(start.z.begin(), start.z.end());
  for (int step = 0; step < 30; ++step) world.step();
  const ClothView view = world.cloth(flag);
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    if (view.inverseMass[k] == 0.0f) {
      EXPECT_EQ(view.z[k], z0[k]);
    }
  }
}

// At the edges of every range (the densest air, the fastest wind, the largest coefficients and
// gusts, the lightest cloth) the step stays finite: a force that would overshoot the relative wind
// in one substep is cut to what stops the triangle relative to the air.
TEST(Aerodynamics, TheLimitsStayFinite) {
  WorldDef def = test::makeWorldDef(4, 1, 0.0f);
  AirDef air = steadyWind({kMaxSpeed, 0.0f, 0.0f});
  air.density = kMaxAirDensity;
  air.dragCoefficient = air.liftCoefficient = kMaxAeroCoefficient;
  air.gust = {kMaxGustAmplitude, kMinGustScale, kMinGustScale, 1};
  def.air = air;
  World world(def);
  ClothDef light = makeFlag();
  light.mass = kMinMass;
  world.addCloth(light);
  for (int step = 0; step < 20; ++step) {
    ASSERT_EQ(world.step().flags & kStepNonFinite, 0u) << "step " << step;
  }
}

// Every field is checked, and the message names it.
TEST(Aerodynamics, BadAirIsRefusedNamingTheField) {
  const auto problem = [](void (*change)(AirDef&)) {
    WorldDef def;
    AirDef air;
    change(air);
    def.air = air;
    return std::string(checkWorldDef(def));
  };
  EXPECT_EQ(problem([](AirDef&) {}), "");
  EXPECT_NE(problem([](AirDef& a) { a.wind = {2 * kMaxSpeed, 0, 0}; }).find("air.wind"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.wind = {NAN, 0, 0}; }).find("air.wind"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.density = -1.0f; }).find("air.density"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.dragCoefficient = NAN; }).find("air.dragCoefficient"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.liftCoefficient = 1e9f; }).find("air.liftCoefficient"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.gust.amplitude = -0.1f; }).find("air.gust.amplitude"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.gust.lengthScale = 0.0f; }).find("air.gust.lengthScale"), std::string::npos);
  EXPECT_NE(problem([](AirDef& a) { a.gust.period = INFINITY; }).find("air.gust.period"), std::string::npos);
}

}  // namespace
}  // namespace drape
