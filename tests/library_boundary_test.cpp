// The library's own boundary (issue 10): every public function that takes a user's value checks it
// (NaN, infinities, vectors too long to normalise, stale handles, out-of-range indices and enums,
// thread counts) and fails through the assert handler with a message, never with undefined
// behaviour. Each call below is refused, and the world is still usable afterwards.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_support.h"

namespace drape {
namespace {

std::string g_message;

class LibraryBoundary : public testing::Test {
 protected:
  void SetUp() override {
    previous_ = setAssertHandler([](const char*, const char* what, const char*, int) {
      g_message = what;
      throw std::runtime_error("assert");
    });
  }
  void TearDown() override { setAssertHandler(previous_); }

  // The message the call failed with ("" when it did not fail).
  template <class Call>
  static std::string refusal(Call&& call) {
    g_message.clear();
    try {
      call();
    } catch (const std::runtime_error&) {
      return g_message.empty() ? "(no message)" : g_message;
    }
    return "";
  }

 private:
  AssertHandler previous_ = nullptr;
};

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInfinity = std::numeric_limits<float>::infinity();

CannonDef cannonAt(Vec3 position, Vec3 direction) {
  CannonDef def;
  def.position = position;
  def.direction = direction;
  return def;
}

#define EXPECT_REFUSED(call, words) \
  EXPECT_NE(refusal([&] { (void)(call); }).find(words), std::string::npos) << #call << ": " << g_message

TEST_F(LibraryBoundary, WorldFunctionsRefuseBadValues) {
  World world(test::makeWorldDef());
  const ClothId cloth = world.addCloth(test::makeCurtain(8, 1.0f, 1.0f, PinPattern::FirstRow));
  const CannonId cannon = world.addCannon(cannonAt({0.0f, 1.0f, 3.0f}, {0.0f, 0.0f, -1.0f}));
  const SphereId sphere = world.addSphere({{0.0f, 3.0f, 0.0f}, {}, 0.1f, 1.0f});

  ClothDef badCloth = test::makeCurtain(8, 1.0f, 1.0f, PinPattern::None);
  badCloth.origin.x = kNaN;
  EXPECT_REFUSED(world.addCloth(badCloth), "origin");
  badCloth = test::makeCurtain(8, 1.0f, 1.0f, PinPattern::None);
  badCloth.axisU = {1e20f, 0.0f, 0.0f};  // its squared length overflows: normalised, it was zero
  EXPECT_REFUSED(world.addCloth(badCloth), "axisU");
  MeshClothDef badMesh;
  badMesh.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
  badMesh.triangles = {0, 1, 7};
  EXPECT_REFUSED(world.addCloth(badMesh), "triangles");
  badMesh.triangles = {0, 1, 2};
  badMesh.positions[1].y = kNaN;
  EXPECT_REFUSED(world.addCloth(badMesh), "positions");
  badMesh.positions[1].y = 0.0f;
  badMesh.pinned = {3};
  EXPECT_REFUSED(world.addCloth(badMesh), "pinned");
  badMesh.pinned.clear();
  badMesh.bendModel = static_cast<BendModel>(7);
  EXPECT_REFUSED(world.addCloth(badMesh), "bendModel");
  EXPECT_REFUSED(world.addSphere({{kNaN, 1.0f, 0.0f}, {}, 0.1f, 1.0f}), "position");
  EXPECT_REFUSED(world.addSphere({{0.0f, 1.0f, 0.0f}, {0.0f, kInfinity, 0.0f}, 0.1f, 1.0f}), "speed");
  EXPECT_REFUSED(world.addCannon(cannonAt({0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f})), "direction");
  EXPECT_REFUSED(world.addCannon(cannonAt({0.0f, 1.0f, 0.0f}, {0.0f, 1e20f, 0.0f})), "direction");

  EXPECT_REFUSED(world.fire(CannonId{7}), "no such cannon");
  EXPECT_REFUSED(world.aimCannon(CannonId{7}, {0.0f, 0.0f, -1.0f}), "no such cannon");
  EXPECT_REFUSED(world.aimCannon(cannon, {kNaN, 0.0f, -1.0f}), "aim");
  EXPECT_REFUSED(world.aimCannon(cannon, {0.0f, 0.0f, 0.0f}), "aim");
  EXPECT_REFUSED(world.aimCannon(cannon, {-3e19f, 0.0f, 0.0f}), "aim");
  EXPECT_REFUSED(world.setLaunchParams(CannonId{7}, {}), "no such cannon");
  EXPECT_REFUSED(world.setLaunchParams(cannon, {kNaN, 0.1f, 1.0f}), "speed");
  EXPECT_REFUSED(world.setLaunchParams(cannon, {10.0f, 0.1f, 0.0f}), "mass");
  EXPECT_REFUSED(world.cannon(CannonId{7}), "no such cannon");

  world.removeSphere(sphere);
  EXPECT_FALSE(world.isActive(sphere));
  EXPECT_REFUSED(world.removeSphere(sphere), "live sphere");  // stale: removed already
  EXPECT_REFUSED(world.sphere(sphere), "live sphere");
  EXPECT_REFUSED(world.sphere(SphereId{}), "live sphere");  // never valid
  const SphereId reused = world.addSphere({{0.0f, 3.0f, 0.0f}, {}, 0.1f, 1.0f});
  ASSERT_EQ(reused.index, sphere.index) << "the freed slot is reused";
  EXPECT_REFUSED(world.sphere(sphere), "live sphere");  // the old handle names the slot, not its sphere

  SolverSettings solver;
  solver.iterations = 0;
  EXPECT_REFUSED(world.setSolverSettings(solver), "iterations");
  solver = {};
  solver.tolerance = kNaN;
  EXPECT_REFUSED(world.setSolverSettings(solver), "tolerance");
  solver = {};
  solver.substeps = -3;
  EXPECT_REFUSED(world.setSolverSettings(solver), "substeps");

  EXPECT_REFUSED(world.setConstraintParams(ClothId{9, 0}, ConstraintKind::Structural, {}), "no such cloth");
  EXPECT_REFUSED(world.setConstraintParams(cloth, static_cast<ConstraintKind>(7), {}), "constraint kind");
  EXPECT_REFUSED(world.setConstraintParams(cloth, ConstraintKind::Shear, {true, kNaN, 0.0f}), "stiffness");
  EXPECT_REFUSED(world.setConstraintParams(cloth, ConstraintKind::Shear, {true, 1.0f, 1e30f}), "kMaxCompliance");
  EXPECT_REFUSED(world.setGravity({0.0f, kNaN, 0.0f}), "gravity");
  EXPECT_REFUSED(world.setWind({kInfinity, 0.0f, 0.0f}), "wind");
  AirDef air;
  air.density = kNaN;
  EXPECT_REFUSED(world.setAir(air), "air.density");
  air = {};
  air.gust.period = 0.0f;
  EXPECT_REFUSED(world.setAir(air), "air.gust.period");
  EXPECT_REFUSED(world.setDamping(kNaN), "damping");
  EXPECT_REFUSED(world.setDamping(-1.0f), "damping");
  EXPECT_REFUSED(world.setThreads(-1), "threads");
  EXPECT_REFUSED(world.setThreads(kMaxThreads + 1), "threads");

  EXPECT_REFUSED(world.setParticle(ClothId{9, 0}, 0, {}, true), "no such cloth");
  EXPECT_REFUSED(world.setParticle(cloth, -1, {}, true), "particle index");
  EXPECT_REFUSED(world.setParticle(cloth, 64, {}, true), "particle index");
  EXPECT_REFUSED(world.setParticle(cloth, 3, {0.0f, kNaN, 0.0f}, true), "finite");
  EXPECT_REFUSED(world.clothId(-1), "cloth index");
  EXPECT_REFUSED(world.clothId(1), "cloth index");
  EXPECT_REFUSED(world.cloth(ClothId{1, 0}), "no such cloth");
  EXPECT_REFUSED(world.clothCounts(ClothId{}), "no such cloth");
  EXPECT_EQ(world.liveSpheres({}), 0) << "an empty span is written nothing";

  // After all of that the world steps as before.
  EXPECT_EQ(world.step().flags & kStepNonFinite, 0u);
  EXPECT_EQ(world.liveSphereCount(), 1);
}

TEST_F(LibraryBoundary, FreeFunctionsRefuseBadValues) {
  EXPECT_REFUSED(pinnedParticles(PinPattern::Corners, 0, 5), "resolution");
  EXPECT_REFUSED(pinnedParticles(PinPattern::FirstRow, 1 << 20, 1 << 20), "kMaxClothParticles");
  EXPECT_REFUSED(pinnedParticles(static_cast<PinPattern>(9), 4, 4), "pin pattern");
  EXPECT_EQ(pinnedParticles(PinPattern::Corners, 1, 1).size(), 4u) << "a 1 x 1 grid is one particle, four times";
  EXPECT_REFUSED(aimDirection(kNaN, 0.0f), "finite");
  EXPECT_REFUSED(aimDirection(0.0f, kInfinity), "finite");
  EXPECT_REFUSED(setSimdLevel(static_cast<SimdLevel>(7)), "SIMD level");
  EXPECT_REFUSED(setSimdLevel(static_cast<SimdLevel>(-1)), "SIMD level");
  EXPECT_REFUSED(simdLevelName(static_cast<SimdLevel>(5)), "SIMD level");
  EXPECT_STRNE(checkConstraintParams({true, 0.0f, 0.0f}), "");
  EXPECT_STREQ(checkConstraintParams({true, 1.0f, kMaxCompliance}), "");
  EXPECT_STRNE(checkConstraintParams({true, 1.0f, kMaxCompliance * 2.0f}), "");
}

}  // namespace
}  // namespace drape
