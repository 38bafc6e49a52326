// The scene manager: culling, handles, capacity, scripted cannons, events, determinism, errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "test_support.h"

namespace drape {
namespace {

TEST(World, SphereLeavingTheBoundsIsCulledAndItsHandleGoesStale) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  def.bounds = {{-1, -1, -1}, {1, 1, 1}};
  World world(def);
  const SphereId sphere = world.addSphere({{0, 0, 0}, {30, 0, 0}, 0.1f, 1.0f});
  bool culled = false;
  for (int step = 0; step < 10 && !culled; ++step) {
    world.step();
    for (const SphereEvent& event : world.events()) {
      if (event.kind == SphereEvent::Kind::Culled && event.sphere == sphere) {
        culled = true;
        EXPECT_EQ(event.reason, CullReason::OutOfBounds);
        EXPECT_GT(event.position.x, 1.0f);
      }
    }
  }
  ASSERT_TRUE(culled);
  EXPECT_FALSE(world.isActive(sphere));
  EXPECT_EQ(world.liveSphereCount(), 0);
  // The slot is reused with a new generation: the old handle does not name the new sphere.
  const SphereId next = world.addSphere({{0, 0, 0}, {}, 0.1f, 1.0f});
  EXPECT_EQ(next.index, sphere.index);
  EXPECT_NE(next.generation, sphere.generation);
  EXPECT_FALSE(world.isActive(sphere));
  EXPECT_TRUE(world.isActive(next));
}

TEST(World, SphereRestingOnTheGroundIsCulledAfterTheRestTimeAndStopsBeingSimulated) {
  WorldDef def = test::makeWorldDef();
  def.ground = GroundDef{0.0f, 0.8f};
  def.cullRestSeconds = 1.0f;
  World world(def);
  const SphereId sphere = world.addSphere({{0, 0.1f, 0}, {}, 0.1f, 1.0f});
  const SphereId other = world.addSphere({{0.3f, 0.1f, 0}, {}, 0.1f, 1.0f});
  int culledAtStep = -1;
  for (int step = 0; step < 120 && culledAtStep < 0; ++step) {
    world.step();
    if (!world.isActive(sphere)) culledAtStep = step;
  }
  // 1 s of rest at 60 Hz: culled on step 60 (index 59), give or take the step it takes to settle.
  EXPECT_NEAR(culledAtStep, 59, 1);
  EXPECT_FALSE(world.isActive(other));  // it rested as long
  const StepResult result = world.step();
  EXPECT_EQ(result.liveSpheres, 0);
  EXPECT_EQ(result.contacts, 0);
}

TEST(World, SphereInTheAirIsNotCulledForBeingSlow) {
  WorldDef def = test::makeWorldDef();
  def.gravity = {};
  def.ground = GroundDef{0.0f, 0.5f};
  def.cullRestSeconds = 0.5f;
  World world(def);
  const SphereId sphere = world.addSphere({{0, 1, 0}, {}, 0.1f, 1.0f});
  for (int step = 0; step < 120; ++step) world.step();
  EXPECT_TRUE(world.isActive(sphere));
}

TEST(World, ShotsBeyondTheCapacityAreRefused) {
  WorldDef def = test::makeWorldDef();
  def.maxSpheres = 2;
  World world(def);
  CannonDef cannonDef;
  cannonDef.fireTimes = {0.0f};
  const CannonId cannon = world.addCannon(cannonDef);
  EXPECT_TRUE(world.fire(cannon).isValid());
  EXPECT_TRUE(world.fire(cannon).isValid());
  EXPECT_FALSE(world.fire(cannon).isValid());
  EXPECT_NE(world.step().flags & kStepSphereCapacity, 0u);  // the scripted shot found no slot
}

TEST(World, ScriptedCannonFiresAtItsTimesWithShotNumbers) {
  World world(test::makeWorldDef());
  CannonDef cannonDef;
  cannonDef.position = {0, 10, 0};
  cannonDef.fireTimes = {0.5f, 1.0f, 1.0f};
  world.addCannon(cannonDef);
  std::vector<std::pair<std::int64_t, int>> spawns;  // (step, shot)
  for (int step = 0; step < 90; ++step) {
    world.step();
    for (const SphereEvent& event : world.events()) {
      if (event.kind == SphereEvent::Kind::Spawned) spawns.push_back({step, event.shot});
    }
  }
  const std::vector<std::pair<std::int64_t, int>> expected = {{30, 0}, {60, 1}, {60, 2}};
  EXPECT_EQ(spawns, expected);
}

TEST(World, EventsOfCallsBetweenStepsAreReportedWithTheNextStep) {
  World world(test::makeWorldDef());
  const CannonId cannon = world.addCannon(CannonDef{});
  world.step();
  const SphereId shot = world.fire(cannon);
  world.step();
  ASSERT_EQ(world.events().size(), 1u);
  EXPECT_EQ(world.events()[0].sphere, shot);
  world.step();
  EXPECT_TRUE(world.events().empty());
}

// Builds and steps a busy scene: two cloths, a ground, a cannon, spheres colliding.
std::vector<float> simulateBusyScene() {
  WorldDef def = test::makeWorldDef(10, 2, 1e-3f);
  def.ground = GroundDef{0.0f, 0.5f};
  World world(def);
  const ClothId left = world.addCloth(test::makeCurtain(30, 2.0f, 3.0f, PinPattern::FirstRow));
  ClothDef rightDef = test::makeCurtain(30, 2.0f, 3.0f, PinPattern::FirstRowEnds, -0.5f);
  rightDef.origin.x += 1.0f;
  const ClothId right = world.addCloth(rightDef);
  CannonDef cannonDef;
  cannonDef.position = {0, 1.5f, 5};
  cannonDef.direction = {0.05f, 0.1f, -1};
  cannonDef.launch = {12.0f, 0.15f, 0.5f};
  cannonDef.fireTimes = {0.1f, 0.3f, 0.5f, 0.7f, 0.9f};
  world.addCannon(cannonDef);
  for (int step = 0; step < 180; ++step) world.step();
  std::vector<float> state;
  for (ClothId cloth : {left, right}) {
    const ClothView view = world.cloth(cloth);
    test::appendPositions(view, state);
  }
  std::vector<SphereId> live(64);
  live.resize(static_cast<std::size_t>(world.liveSpheres(live)));
  for (SphereId sphere : live) {
    const Vec3 p = world.sphere(sphere).position;
    state.insert(state.end(), {p.x, p.y, p.z});
  }
  return state;
}

TEST(World, SameSceneSteppedTheSameWayGivesIdenticalBytes) {
  const std::vector<float> first = simulateBusyScene();
  const std::vector<float> second = simulateBusyScene();
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(float)), 0);
}

enum class LinkLawCase { Rigid, SqrtApproximation, Compliant };

// A large cloth of awkward size (rows not whole vectors, every run kind long enough for the vector
// kernels) hit by a ball, its links projected by one law: rigid, the square-root approximation, or
// compliant (XPBD, with multipliers) shear and bend links beside rigid structural ones.
std::vector<float> simulateLargeCloth(LinkLawCase law) {
  WorldDef worldDef = test::makeWorldDef(10, 1);
  worldDef.solver.sqrtApproximation = law == LinkLawCase::SqrtApproximation;
  World world(worldDef);
  ClothDef def = test::makeCurtain(61, 3.0f, 3.0f, PinPattern::FirstRowEnds);
  def.resolutionV = 47;
  if (law == LinkLawCase::Compliant) {
    def.shear.compliance = 1e-5f;
    def.bend.compliance = 1e-3f;
  }
  const ClothId cloth = world.addCloth(def);
  world.addSphere({{0.1f, 1.5f, 2.0f}, {0.0f, 0.0f, -10.0f}, 0.2f, 0.3f});
  for (int step = 0; step < 40; ++step) world.step();
  const ClothView view = world.cloth(cloth);
  std::vector<float> state;
  test::appendPositions(view, state);
  return state;
}

TEST(World, EverySimdLevelGivesTheSameBytes) {
  const SimdLevel detected = detectedSimdLevel();
  const auto large = [](LinkLawCase law) { return [law] { return simulateLargeCloth(law); }; };
  const std::function<std::vector<float>()> simulations[] = {simulateBusyScene, large(LinkLawCase::Rigid),
                                                             large(LinkLawCase::SqrtApproximation),
                                                             large(LinkLawCase::Compliant)};
  for (const auto& simulate : simulations) {
    setSimdLevel(SimdLevel::Scalar);
    const std::vector<float> scalar = simulate();
    for (SimdLevel level : {SimdLevel::Avx2, SimdLevel::Avx512}) {
      if (static_cast<int>(level) > static_cast<int>(detected)) continue;  // not on this processor
      ASSERT_EQ(setSimdLevel(level), level);
      const std::vector<float> vector = simulate();
      ASSERT_EQ(vector.size(), scalar.size());
      EXPECT_EQ(std::memcmp(vector.data(), scalar.data(), scalar.size() * sizeof(float)), 0) << simdLevelName(level);
    }
  }
  setSimdLevel(detected);
}

// A cloth large enough that its sweep, integration and bounds are split between 2 and 3 threads (at
// least kMinParticlesPerThread particles each; 9 tiles, so 3 regions meet at a diverging and a
// converging seam), ragged so that shares end inside vectors and runs, with rigid structural links,
// compliant shear links, a ball and the ground.
std::vector<float> simulateThreadedCloth(int threads, bool sqrtApproximation) {
  WorldDef worldDef = test::makeWorldDef(4, 2);
  worldDef.solver.sqrtApproximation = sqrtApproximation;
  worldDef.ground = GroundDef{0.0f, 0.5f};
  worldDef.threads = threads;
  World world(worldDef);
  ClothDef def = test::makeCurtain(203, 4.0f, 4.2f, PinPattern::FirstRowEnds);
  def.resolutionV = 187;
  def.shear.compliance = 1e-6f;
  const ClothId cloth = world.addCloth(def);
  EXPECT_EQ(world.threadCount(), threads);
  world.addSphere({{0.1f, 2.5f, 2.0f}, {0.0f, 0.0f, -12.0f}, 0.3f, 0.5f});
  for (int step = 0; step < 12; ++step) world.step();
  const ClothView view = world.cloth(cloth);
  std::vector<float> state;
  test::appendPositions(view, state);
  state.insert(state.end(), view.previousX.begin(), view.previousX.end());
  return state;
}

// At the scalar level too: the thread sanitizer (scripts/test.sh) sees plain loads and stores, not
// the vector kernels' gathers and scatters, so only there does it check the seams between workers.
TEST(World, EveryThreadCountGivesTheSameBytes) {
  const SimdLevel detected = detectedSimdLevel();
  for (const SimdLevel level : {SimdLevel::Scalar, detected}) {
    setSimdLevel(level);
    for (const bool sqrtApproximation : {false, true}) {
      const std::vector<float> one = simulateThreadedCloth(1, sqrtApproximation);
      for (const int threads : {2, 3}) {
        const std::vector<float> many = simulateThreadedCloth(threads, sqrtApproximation);
        ASSERT_EQ(many.size(), one.size());
        EXPECT_EQ(std::memcmp(many.data(), one.data(), one.size() * sizeof(float)), 0)
            << threads << " threads, sqrt approximation " << sqrtApproximation << ", " << simdLevelName(level);
      }
    }
  }
  setSimdLevel(detected);
}

TEST(World, WorldWithThreadsThatNeverSteppedShutsDown) {
  // A worker that had not started when the world was made once missed the first wake-up and the
  // destructor waited for it forever.
  for (int k = 0; k < 20; ++k) {
    WorldDef def = test::makeWorldDef();
    def.threads = 2;
    World world(def);
    EXPECT_EQ(world.threadCount(), 2);
  }
}

TEST(World, ThreadCountCanChangeBetweenSteps) {
  World world(test::makeWorldDef());
  EXPECT_EQ(world.threadCount(), 1);
  world.setThreads(2);
  EXPECT_EQ(world.threadCount(), 2);
  world.addCloth(test::makeCurtain(10, 1.0f, 1.0f, PinPattern::FirstRow));
  world.step();
  world.setThreads(0);  // all hardware threads
  EXPECT_GE(world.threadCount(), 1);
  world.step();
  world.setThreads(1);
  EXPECT_EQ(world.threadCount(), 1);
  EXPECT_EQ(world.stepCount(), 2);
}

TEST(World, ClothCountsReportTheMemoryOfEveryArray) {
  World world(test::makeWorldDef());
  const ClothId id = world.addCloth(test::makeCurtain(64, 2.0f, 2.0f, PinPattern::FirstRowEnds));
  const ClothCounts counts = world.clothCounts(id);
  const std::size_t particles = static_cast<std::size_t>(counts.particles);
  std::size_t constraints = 0;
  for (const int c : counts.constraints) constraints += static_cast<std::size_t>(c);
  // At least: 11 float arrays per particle (position, previous position, carry, inverse mass and
  // base inverse mass) plus 3 tether anchor components, tether length and anchor index; per
  // constraint two indices (a batch has one rest length); two triangles of 3 indices per cell.
  const std::size_t floor = particles * (11 + 3 + 2) * 4 + constraints * 2 * 4 + 63 * 63 * 2 * 3 * 4;
  EXPECT_GE(counts.bytes, floor);
  EXPECT_LT(counts.bytes, floor + floor / 4) << "nothing large is left out of the floor";
}

// A rigid cloth has no XPBD multipliers; making a family compliant between steps must create them
// (under AddressSanitizer a missing array is an out-of-bounds write) and change the motion.
TEST(World, RigidClothMadeCompliantBetweenStepsGetsItsMultipliers) {
  auto simulate = [](bool makeCompliant) {
    World world(test::makeWorldDef(10, 1));
    const ClothId cloth = world.addCloth(test::makeCurtain(12, 1.0f, 2.0f, PinPattern::FirstRow));
    const std::size_t rigidBytes = world.clothCounts(cloth).bytes;
    for (int step = 0; step < 30; ++step) world.step();
    if (makeCompliant) {
      world.setConstraintParams(cloth, ConstraintKind::Shear, {true, 1.0f, 1e-2f});
      EXPECT_EQ(world.clothCounts(cloth).bytes,
                rigidBytes + sizeof(float) * static_cast<std::size_t>(world.clothCounts(cloth).constraints[0] +
                                                                      world.clothCounts(cloth).constraints[1] +
                                                                      world.clothCounts(cloth).constraints[2]));
    }
    for (int step = 0; step < 60; ++step) EXPECT_EQ(world.step().flags & kStepNonFinite, 0u);
    const ClothView view = world.cloth(cloth);
    return std::vector<float>(view.x.begin(), view.x.end());
  };
  EXPECT_NE(simulate(true), simulate(false));
}

TEST(World, NonFiniteStateIsReportedNotHidden) {
  // A cloth placed 3e38 m under the ground: the ground lifts it in one substep, and the velocity that
  // leaves overflows the next positions. (Gravity near the float limit did it before the library
  // refused accelerations beyond kMaxAcceleration; positions are only required to be finite.)
  WorldDef def = test::makeWorldDef();
  def.ground = GroundDef{};
  World world(def);
  world.addCloth(test::makeCurtain(5, 1.0f, -3e38f, PinPattern::None));
  bool reported = false;
  for (int step = 0; step < 200 && !reported; ++step) reported = (world.step().flags & kStepNonFinite) != 0;
  EXPECT_TRUE(reported);
}

TEST(World, DraggedParticleIsHeldAndReleased) {
  World world(test::makeWorldDef());
  const ClothId cloth = world.addCloth(test::makeCurtain(10, 1.0f, 2.0f, PinPattern::FirstRow));
  const int index = 9 * 10 + 5;  // bottom row, middle
  world.setParticle(cloth, index, {0.0f, 1.5f, 0.5f}, true);
  for (int step = 0; step < 30; ++step) world.step();
  EXPECT_EQ(test::particle(world.cloth(cloth), index), (Vec3{0.0f, 1.5f, 0.5f}));
  world.setParticle(cloth, index, {0.0f, 1.5f, 0.5f}, false);
  world.step();
  EXPECT_LT(world.cloth(cloth).y[index], 1.5f);  // falls again once released
}

TEST(World, MovingAPinnedParticleTakesItsTetheredClothAlong) {
  World world(test::makeWorldDef(10));
  const ClothDef def = test::makeCurtain(10, 1.0f, 2.0f, PinPattern::FirstRowEnds);
  const ClothId cloth = world.addCloth(def);
  for (int step = 0; step < 60; ++step) world.step();
  // Drag both pins 3 m to the left: after one step every particle is again near its rest distance of
  // both pins (it is tethered to each), however far that is from where it was. Each sweep projects
  // the nearer pin's tether first and the farther one's last, so the nearer may be left over by a
  // few centimetres while the cloth swings after the pins; 10 cm is a thirtieth of the drag.
  const Vec3 shift{-3.0f, 0.0f, 0.0f};
  const Vec3 pins[2] = {test::particle(world.cloth(cloth), 0) + shift, test::particle(world.cloth(cloth), 9) + shift};
  world.setParticle(cloth, 0, pins[0], true);
  world.setParticle(cloth, 9, pins[1], true);
  world.step();
  const ClothView view = world.cloth(cloth);
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      const Vec3 rest{def.origin.x + static_cast<float>(i) / 9.0f, def.origin.y - 2.0f * static_cast<float>(j) / 9.0f,
                      0.0f};
      const Vec3 restPins[2] = {def.origin, def.origin + Vec3{1.0f, 0, 0}};
      for (int pin = 0; pin < 2; ++pin) {
        const float allowed = length(rest - restPins[pin]) + 0.1f;
        EXPECT_LE(length(test::particle(view, static_cast<std::size_t>(j * 10 + i)) - pins[pin]), allowed)
            << "particle (" << i << ", " << j << "), pin " << pin;
      }
    }
  }
}

TEST(World, AssertHandlerCatchesProgrammerErrors) {
  static bool called = false;
  const AssertHandler previous = setAssertHandler([](const char*, const char*, const char*, int) {
    called = true;
    throw std::runtime_error("assert");
  });
  World world(test::makeWorldDef());
  ClothDef bad = test::makeCurtain(1, 1.0f, 1.0f, PinPattern::None);  // resolution 1 is invalid
  EXPECT_THROW(world.addCloth(bad), std::runtime_error);
  EXPECT_TRUE(called);
  setAssertHandler(previous);
}

// Denormal floats are read and written as zero during a step (they took x86's slow path as a cloth
// came to rest), on every thread alike, and the caller's own floating-point mode comes back after it.
TEST(World, AStepTreatsDenormalsAsZeroAndRestoresTheCallersMode) {
  for (const int threads : {1, 2}) {
    WorldDef def = test::makeWorldDef();
    def.gravity = {};
    def.threads = threads;
    World world(def);
    const ClothId cloth = world.addCloth(test::makeCurtain(64, 1.0f, 1.0f, PinPattern::None));  // in z = 0
    for (int k = 0; k < 64 * 64; k += 7) {
      const Vec3 at = test::particle(world.cloth(cloth), static_cast<std::size_t>(k));
      world.setParticle(cloth, k, {at.x, at.y, 1e-39f}, false);  // a denormal height
    }
    world.step();
    const ClothView view = world.cloth(cloth);
    for (std::size_t k = 0; k < view.z.size(); ++k) {
      ASSERT_NE(std::fpclassify(view.z[k]), FP_SUBNORMAL) << "particle " << k << ", " << threads << " threads";
    }
    volatile float tiny = 1e-38f;
    const float quarter = tiny * 0.25f;
    EXPECT_EQ(std::fpclassify(quarter), FP_SUBNORMAL);  // the caller still computes denormals
  }
}

// Resident memory of this process, in bytes (Linux: /proc/self/statm, in pages).
std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t total = 0, resident = 0;
  statm >> total >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// A world of the largest contact capacity used to fill 1.3 GB of contact buffers when it was built
// (max_contacts 2^24 made the seed net take seconds for 120 steps): the buffers are reserved, and
// memory is used only as contacts are gathered.
TEST(World, ALargeContactCapacityCostsMemoryOnlyAsContactsUseIt) {
  const std::size_t before = residentBytes();
  WorldDef def = test::makeWorldDef();
  def.maxContacts = kMaxContactsLimit;
  World world(def);
  world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  world.addSphere({{0.0f, 1.0f, 0.5f}, {0.0f, 0.0f, -5.0f}, 0.1f, 1.0f});
  for (int step = 0; step < 30; ++step) world.step();
  EXPECT_LT(residentBytes() - std::min(before, residentBytes()), std::size_t{64} << 20);
}

// Stepping (or asking anything of) a World that was moved from dereferenced null; it fails through the
// assert handler, and the World it moved into works.
TEST(World, AMovedFromWorldFailsThroughTheAssertHandler) {
  static std::string message;
  const AssertHandler previous = setAssertHandler([](const char*, const char* what, const char*, int) {
    message = what;
    throw std::runtime_error("assert");
  });
  World first(test::makeWorldDef());
  first.addCloth(test::makeCurtain(4, 1.0f, 1.0f, PinPattern::FirstRow));
  World second(std::move(first));
  EXPECT_THROW(first.step(), std::runtime_error);  // NOLINT(bugprone-use-after-move): what is tested
  EXPECT_NE(message.find("moved from"), std::string::npos) << message;
  EXPECT_THROW((void)first.clothCount(), std::runtime_error);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(second.clothCount(), 1);
  EXPECT_EQ(second.step().flags, 0u);
  setAssertHandler(previous);
}

// Values beyond the limits of drape/limits.h fail through the assert handler with a message, at the
// library's boundary (issue 10): a time step of 1e30 hung the step, INT_MAX capacities took minutes
// and gigabytes to allocate, and the other values made the first step non-finite.
TEST(World, ValuesBeyondTheLimitsFailThroughTheAssertHandler) {
  static std::string message;
  const AssertHandler previous = setAssertHandler([](const char*, const char* what, const char*, int) {
    message = what;
    throw std::runtime_error("assert");
  });
  const auto refusedWorld = [](auto change) {
    WorldDef def = test::makeWorldDef();
    change(def);
    message.clear();
    EXPECT_THROW(World{def}, std::runtime_error);
    return message;
  };
  EXPECT_NE(refusedWorld([](WorldDef& d) { d.timestep = 1e30f; }).find("kMaxTimestep"), std::string::npos);
  EXPECT_NE(refusedWorld([](WorldDef& d) { d.maxSpheres = std::numeric_limits<int>::max(); }).find("kMaxSpheresLimit"),
            std::string::npos);
  EXPECT_NE(
      refusedWorld([](WorldDef& d) { d.maxContacts = std::numeric_limits<int>::max(); }).find("kMaxContactsLimit"),
      std::string::npos);
  EXPECT_NE(refusedWorld([](WorldDef& d) {
              d.gravity = {0.0f, -1e30f, 0.0f};
            }).find("kMaxAcceleration"),
            std::string::npos);
  EXPECT_NE(refusedWorld([](WorldDef& d) { d.solver.iterations = 1 << 30; }).find("kMaxSolverCount"),
            std::string::npos);
  EXPECT_NE(refusedWorld([](WorldDef& d) {
              d.timestep = kMinTimestep;
              d.solver.substeps = 11;
            }).find("kMinSubstep"),
            std::string::npos);

  World world(test::makeWorldDef());
  EXPECT_THROW(world.setGravity({0.0f, -1e30f, 0.0f}), std::runtime_error);
  EXPECT_THROW(world.setDamping(1e30f), std::runtime_error);
  ClothDef cloth = test::makeCurtain(4, 1.0f, 1.0f, PinPattern::None);
  cloth.mass = 1e-40f;
  EXPECT_THROW(world.addCloth(cloth), std::runtime_error);
  cloth.mass = 1.0f;
  cloth.structural.compliance = 3e38f;
  EXPECT_THROW(world.addCloth(cloth), std::runtime_error);
  EXPECT_THROW(world.addSphere({{0.0f, 1.0f, 0.0f}, {}, 1e30f, 1.0f}), std::runtime_error);
  EXPECT_THROW(world.addSphere({{0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1e30f}, 0.1f, 1.0f}), std::runtime_error);
  EXPECT_EQ(world.clothCount(), 0);
  EXPECT_EQ(world.liveSphereCount(), 0);
  setAssertHandler(previous);
}

}  // namespace
}  // namespace drape
