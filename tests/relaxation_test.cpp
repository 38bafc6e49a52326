// Relaxation of distance constraints: convergence, tolerance, rest, pinning, XPBD compliance.

#include <gtest/gtest.h>

#include "test_support.h"

namespace drape {
namespace {

// Violation after the first step of a hanging curtain solved with `iterations` sweeps.
float violationAfterOneStep(int iterations, bool sqrtApproximation = false) {
  WorldDef def = test::makeWorldDef(iterations);
  def.solver.sqrtApproximation = sqrtApproximation;
  def.gravity = {0, -200.0f, 0};  // a hard first step: large stretch to remove
  World world(def);
  world.addCloth(test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow));
  return world.step().maxViolation;
}

TEST(Relaxation, ViolationFallsAsIterationsGrow) {
  float previous = violationAfterOneStep(1);
  for (int iterations : {4, 16, 64}) {
    const float violation = violationAfterOneStep(iterations);
    EXPECT_LT(violation, previous) << iterations << " iterations";
    previous = violation;
  }
}

TEST(Relaxation, SqrtApproximationConvergesToo) {
  EXPECT_LT(violationAfterOneStep(64, true), 0.5f * violationAfterOneStep(4, true));
}

TEST(Relaxation, StopsAtTheToleranceBeforeTheIterationCap) {
  WorldDef def = test::makeWorldDef(kMaxSolverCount, 1, 1e-4f);
  World world(def);
  world.addCloth(test::makeCurtain(20, 1.0f, 2.0f, PinPattern::FirstRowEnds));
  const StepResult result = world.step();
  EXPECT_LE(result.maxViolation, 1e-4f);
  EXPECT_LT(result.iterations, kMaxSolverCount);
  EXPECT_GT(result.iterations, 1);
}

TEST(Relaxation, UnstressedClothNeedsOneSweep) {
  WorldDef def = test::makeWorldDef(10, 1, 1e-3f);
  def.gravity = {};
  World world(def);
  world.addCloth(test::makeCurtain(10, 1.0f, 1.0f, PinPattern::None));
  const StepResult result = world.step();
  EXPECT_EQ(result.iterations, 1);
  EXPECT_LT(result.maxViolation, 1e-5f);
}

TEST(Relaxation, PinnedParticlesNeverMoveAndTheClothComesToRest) {
  WorldDef def = test::makeWorldDef(20);
  def.damping = 2.0f;
  World world(def);
  const ClothDef clothDef = test::makeCurtain(20, 1.0f, 2.0f, PinPattern::FirstRowEnds);
  const ClothId cloth = world.addCloth(clothDef);
  const std::size_t right = static_cast<std::size_t>(clothDef.resolutionU - 1);
  const Vec3 leftStart = test::particle(world.cloth(cloth), 0);
  const Vec3 rightStart = test::particle(world.cloth(cloth), right);
  for (int step = 0; step < 600; ++step) {
    world.step();
    const ClothView view = world.cloth(cloth);
    ASSERT_EQ(test::particle(view, 0), leftStart) << "step " << step;
    ASSERT_EQ(test::particle(view, right), rightStart) << "step " << step;
  }
  const ClothView view = world.cloth(cloth);
  float fastest = 0.0f;
  for (std::size_t k = 0; k < view.x.size(); ++k) {
    fastest = std::max(fastest, length(test::particleVelocity(world, view, k)));
  }
  EXPECT_LT(fastest, 0.01f);  // at rest: below 1 cm/s after 10 s with damping
  // Hanging from two corners, the cloth folds down to its full length below its pins and no further:
  // tethers to both corners keep it from stretching (the bottom edge is 1 m below the pins at rest).
  EXPECT_NEAR(test::lowestParticle(view), 2.0f - 1.0f, 0.01f);
}

// Two pinned particles, two hanging from them by vertical compliant links; no shear or bend. At rest
// each link stretches by m g alpha, whatever the iteration count or time step (XPBD).
float complianceStretch(int iterations, int substeps) {
  WorldDef def = test::makeWorldDef(iterations, substeps);
  def.damping = 5.0f;
  World world(def);
  ClothDef clothDef = test::makeCurtain(2, 1.0f, 2.0f, PinPattern::FirstRow);
  clothDef.mass = 4.0f;                     // 1 kg per particle
  clothDef.structural.compliance = 0.001f;  // m/N: 9.81 N stretches by 9.81 mm
  clothDef.shear.enabled = false;
  clothDef.bend.enabled = false;
  clothDef.tethers = false;  // tethers would forbid the stretch measured here
  const ClothId cloth = world.addCloth(clothDef);
  for (int step = 0; step < 600; ++step) world.step();
  return (2.0f - 1.0f) - world.cloth(cloth).y[2];
}

TEST(Relaxation, CompliantLinkStretchesByWeightTimesComplianceIndependentOfIterationsAndSubsteps) {
  const float expected = 1.0f * 9.81f * 0.001f;
  EXPECT_NEAR(complianceStretch(20, 1), expected, 0.05f * expected);
  EXPECT_NEAR(complianceStretch(5, 4), expected, 0.05f * expected);
}

TEST(Relaxation, RigidLinksBarelyStretch) {
  WorldDef def = test::makeWorldDef(20);
  def.damping = 5.0f;
  World world(def);
  ClothDef clothDef = test::makeCurtain(2, 1.0f, 2.0f, PinPattern::FirstRow);
  clothDef.shear.enabled = false;
  clothDef.bend.enabled = false;
  const ClothId cloth = world.addCloth(clothDef);
  for (int step = 0; step < 300; ++step) world.step();
  EXPECT_NEAR(world.cloth(cloth).y[2], 1.0f, 1e-4f);
}

TEST(Relaxation, LowerStiffnessStretchesMore) {
  auto sag = [](float stiffness) {
    WorldDef def = test::makeWorldDef(10);
    def.damping = 2.0f;
    World world(def);
    ClothDef clothDef = test::makeCurtain(20, 1.0f, 2.0f, PinPattern::FirstRow);
    clothDef.structural.stiffness = stiffness;
    clothDef.tethers = false;  // tethers would cap the stretch measured here
    const ClothId cloth = world.addCloth(clothDef);
    for (int step = 0; step < 300; ++step) world.step();
    return 2.0f - test::lowestParticle(world.cloth(cloth));
  };
  EXPECT_GT(sag(0.2f), sag(1.0f) + 1e-3f);
}

// Sag of the bottom edge below its rest height of a curtain solved with only 2 sweeps per step:
// relaxation alone leaves it stretched; tethers hold every particle within its rest distance of the
// pinned top row.
float bottomStretch(bool tethers) {
  WorldDef def = test::makeWorldDef(2);
  World world(def);
  ClothDef clothDef = test::makeCurtain(30, 2.0f, 2.0f, PinPattern::FirstRow);
  clothDef.tethers = tethers;
  const ClothId cloth = world.addCloth(clothDef);
  float worst = 0.0f;
  for (int step = 0; step < 120; ++step) {
    world.step();
    worst = std::max(worst, 0.0f - test::lowestParticle(world.cloth(cloth)));
  }
  return worst;
}

TEST(Relaxation, TethersKeepAPinnedClothFromStretchingWhateverTheIterationCount) {
  EXPECT_GT(bottomStretch(false), 0.02f);  // 2 sweeps: the 2 m curtain sags more than 2 cm
  EXPECT_LT(bottomStretch(true), 1e-4f);   // tethered: within rounding of its rest length
}

}  // namespace
}  // namespace drape
