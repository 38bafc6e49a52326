// Self-collision and cloth-cloth collision (ClothDef::selfCollision, src/self_collision.h): cloth
// piled on itself, curtains blown into each other and cloth dropped fast onto cloth never pass
// through (no two triangles intersect, by the exact count of tests/triangle_intersection.h), the
// pushes keep momentum, and the results are the same bytes on any number of threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "cloth_pile.h"
#include "test_support.h"
#include "triangle_intersection.h"

namespace drape {
namespace {

using testing::intersectingTrianglePairs;

using test::flatCloth;
using test::pileWorld;

struct PileCase {
  int resolution;
  int substeps;
  int iterations;
  float thickness;  // metres; the spacing is 1 m / (resolution - 1)
};

class ClothPile : public ::testing::TestWithParam<PileCase> {};

// Dropped onto the ball and the ground, the cloth drapes and folds on itself. At no checked step,
// through the fall, the impact and the settling, does any pair of its triangles intersect, and it
// ends resting on the ground, no deeper in it than the collider contacts allow (a thickness).
TEST_P(ClothPile, PilesUpWithNoTrianglesPassingThroughEachOther) {
  const PileCase c = GetParam();
  World world = pileWorld(c.substeps, c.iterations);
  ClothDef def = flatCloth(c.resolution, 0.8f, true);
  def.thickness = c.thickness;
  const ClothId cloth = world.addCloth(def);
  int worst = 0;
  for (int step = 1; step <= 180; ++step) {
    world.step();
    if (step % 15 == 0) worst = std::max(worst, intersectingTrianglePairs(world));
  }
  EXPECT_EQ(worst, 0);
  EXPECT_GE(test::lowestParticle(world.cloth(cloth)), -1e-4f);
}

// "n64_1x10": a case's resolution and settings, for its test's name.
std::string settingsName(int resolution, int substeps, int iterations) {
  std::string name = "n";
  name += std::to_string(resolution);
  name += "_";
  name += std::to_string(substeps);
  name += "x";
  name += std::to_string(iterations);
  return name;
}

std::string pileCaseName(const ::testing::TestParamInfo<PileCase>& param) {
  return settingsName(param.param.resolution, param.param.substeps, param.param.iterations);
}

INSTANTIATE_TEST_SUITE_P(Settings, ClothPile,
                         ::testing::Values(PileCase{64, 1, 10, 0.01f},   // thickness 0.63 of the spacing
                                           PileCase{48, 4, 4, 0.01f},    // the scenes' settings
                                           PileCase{40, 2, 5, 0.004f}),  // a thin cloth: 0.16 of the spacing
                         pileCaseName);

// The most triangle pairs through each other, at any quarter second of 2 s, of a 48 x 48 cloth dropped
// 25 degrees from upright onto the ball: [0] without self-collision, [1] with it.
std::array<int, 2> foldingDropCrossings(int substeps, int iterations) {
  std::array<int, 2> most{0, 0};
  for (int on = 0; on <= 1; ++on) {
    World world = pileWorld(substeps, iterations);
    ClothDef def = flatCloth(48, 1.2f, on == 1);
    def.origin = {-0.5f, 1.2f, -0.2f};
    def.axisV = {0.0f, -0.906f, 0.423f};  // 25 degrees from the vertical
    world.addCloth(def);
    for (int step = 1; step <= 120; ++step) {
      world.step();
      if (step % 15 == 0) most[on] = std::max(most[on], intersectingTrianglePairs(world));
    }
  }
  return most;
}

// A cloth dropped 25 degrees from upright onto the ball folds onto itself. Without self-collision
// dozens of triangle pairs pass through each other; with it, at the scenes' settings (4 x 4),
// almost none. (Not none: a fold this fast leaves 3 pairs crossed at their edges, which particle-
// triangle contacts do not see; docs/physics.md, "Self-collision", says where it stands.)
TEST(SelfCollision, AFoldingDropCrossesItselfWithoutItAndHardlyWithIt) {
  const std::array<int, 2> most = foldingDropCrossings(4, 4);
  EXPECT_GT(most[0], 40);
  EXPECT_LE(most[1], 5);
}

// The same drop at one substep of 10 sweeps (the defaults): the cloth moves 3 spacings a step as it
// meets the ball. Self-collision cuts the steps in which candidate pairs move fast past each other
// into substeps of at most 3/4 of a thickness of relative motion each (World's planSubsteps), so it
// crosses itself as little as at 4 x 4. (Before, it left 117 pairs crossed; and a 64 x 64 cloth,
// below, tangled into 93,000 crossed pairs with its links at 6 times their length.)
TEST(SelfCollision, AFoldingDropAtOneSubstepHardlyCrossesItselfEither) {
  const std::array<int, 2> most = foldingDropCrossings(1, 10);
  EXPECT_GT(most[0], 400);
  EXPECT_LE(most[1], 5);
}

struct FoldCase {
  int resolution, substeps, iterations;
  float height;  // of the cloth's top edge, metres: 1.2 meets the ball at 3 m/s, 3 at 7 m/s
};

// A 1 m cloth whose top edge is at `height`, 25 degrees from upright over the ball, so that it
// folds onto it.
ClothDef foldingCloth(int resolution, float height) {
  ClothDef def = flatCloth(resolution, height, true);
  def.origin = {-0.5f, height, -0.2f};
  def.axisV = {0.0f, -0.906f, 0.423f};  // 25 degrees from the vertical
  return def;
}

// The longest link along the rows of a grid cloth `resolution` particles wide, metres.
float longestRowLink(const ClothView& v, int resolution) {
  float longest = 0.0f;
  for (int j = 0; j < resolution; ++j) {
    for (int i = 0; i + 1 < resolution; ++i) {
      const std::size_t a = static_cast<std::size_t>(j * resolution + i), b = a + 1;
      longest = std::max(longest, length(Vec3{v.x[a] - v.x[b], v.y[a] - v.y[b], v.z[a] - v.z[b]}));
    }
  }
  return longest;
}

class FastFold : public ::testing::TestWithParam<FoldCase> {};

std::string foldCaseName(const ::testing::TestParamInfo<FoldCase>& param) {
  std::string name = settingsName(param.param.resolution, param.param.substeps, param.param.iterations);
  name += "_from_";
  name += std::to_string(static_cast<int>(param.param.height * 10.0f));
  name += "dm";
  return name;
}

// A 64 x 64 cloth dropped 25 degrees from upright onto the ball, from 1.2 m and from 3 m, at the
// defaults (1 x 10) and the scenes' settings (4 x 4): at no quarter second of 2 s are more than 5
// triangle pairs through each other, no link is stretched to twice its length, and 10 s after the
// drop it lies still (its fastest particle under 10 cm/s). Measured: 0 to 3 pairs, links at most 1.6
// times their length, 0.8 to 3.9 cm/s. Before substeps were planned for self-collision, all four
// tangled (82,000 to 111,000 pairs), tore their links to 6 to 8 times their length and still boiled
// at 2.8 to 18 m/s after 10 s.
TEST_P(FastFold, StaysUntangledAndComesToRest) {
  const FoldCase c = GetParam();
  World world = pileWorld(c.substeps, c.iterations);
  const ClothDef def = foldingCloth(c.resolution, c.height);
  const ClothId id = world.addCloth(def);
  const float spacing = 1.0f / static_cast<float>(c.resolution - 1);
  int most = 0;
  float longest = 0.0f;
  for (int step = 1; step <= 600; ++step) {
    world.step();
    if (step > 120) continue;
    if (step % 15 == 0) most = std::max(most, intersectingTrianglePairs(world));
    longest = std::max(longest, longestRowLink(world.cloth(id), c.resolution) / spacing);
  }
  EXPECT_LE(most, 5);
  EXPECT_LT(longest, 2.0f);
  const ClothView v = world.cloth(id);
  float fastest = 0.0f;
  for (std::size_t k = 0; k < v.x.size(); ++k) {
    const Vec3 d{v.x[k] - v.previousX[k], v.y[k] - v.previousY[k], v.z[k] - v.previousZ[k]};
    fastest = std::max(fastest, length(d) / world.substepSeconds());
  }
  EXPECT_LT(fastest, 0.1f);
}

INSTANTIATE_TEST_SUITE_P(DefaultsAndScenes, FastFold,
                         ::testing::Values(FoldCase{64, 1, 10, 1.2f}, FoldCase{64, 4, 4, 1.2f},
                                           FoldCase{64, 1, 10, 3.0f}, FoldCase{64, 4, 4, 3.0f}),
                         foldCaseName);

class FineFold : public ::testing::TestWithParam<FoldCase> {};

// The same fold of a cloth as fine as its thickness (96 x 96 over 1 m: links of 1.05 cm, 1 cm
// thick), at the defaults and the scenes' settings: a particle of it lies near many more triangles
// (up to about 40 candidates a particle along a fast fold, against room for 16), and a step whose
// candidates do not fit is searched in halves or quarters of it instead, each share at its own
// start. At most 2 steps drop candidates (kStepContactCapacity), at no quarter second of 2 s are
// more than 5 triangle pairs through each other, and no link is stretched to 2.5 times its length
// (without self-collision the same drops stretch links to 2.9 and 3.4 times). Measured: 0, 0 and 1
// steps dropping, 0 to 2 pairs, links at most 1.68, 2.06 and 1.56 times their length. With one
// search a step, candidates were dropped in 6 to 13 steps, 183 to 321 pairs crossed and links
// stretched to 2.5 to 2.9 times.
TEST_P(FineFold, DropsFewCandidatesAndStaysUntangled) {
  const FoldCase c = GetParam();
  World world = pileWorld(c.substeps, c.iterations);
  const ClothDef def = foldingCloth(c.resolution, c.height);
  const ClothId id = world.addCloth(def);
  const float spacing = 1.0f / static_cast<float>(c.resolution - 1);
  ASSERT_GT(def.thickness, 0.9f * spacing) << "not a cloth as fine as its thickness";
  int most = 0, dropping = 0;
  float longest = 0.0f;
  for (int step = 1; step <= 120; ++step) {
    if (world.step().flags & kStepContactCapacity) ++dropping;
    if (step % 15 == 0) most = std::max(most, intersectingTrianglePairs(world));
    longest = std::max(longest, longestRowLink(world.cloth(id), c.resolution) / spacing);
  }
  EXPECT_LE(dropping, 2);
  EXPECT_LE(most, 5);
  EXPECT_LT(longest, 2.5f);
}

INSTANTIATE_TEST_SUITE_P(DefaultsAndScenes, FineFold,
                         ::testing::Values(FoldCase{96, 1, 10, 1.2f}, FoldCase{96, 1, 10, 3.0f},
                                           FoldCase{96, 4, 4, 3.0f}),
                         foldCaseName);

// Only pairs that move fast past each other cut a step into substeps: a cloth falling flat (no
// candidates) keeps the settings' substeps, the fold onto the ball gets more while it folds, and the
// pile lying still is back at the settings'.
TEST(SelfCollision, FastPairsAloneCutTheStepIntoSubsteps) {
  World world = pileWorld(1, 10);
  const ClothDef def = foldingCloth(48, 1.2f);
  world.addCloth(def);
  int most = 0;
  for (int step = 1; step <= 300; ++step) {
    const StepResult result = world.step();
    if (step <= 5 || step > 280) {
      EXPECT_EQ(result.substeps, 1) << "step " << step;
    }
    most = std::max(most, result.substeps);
  }
  EXPECT_GE(most, 4);
}

// Self-collision switched off in the middle of a fast fold leaves no step asking for its substeps.
TEST(SelfCollision, SwitchedOffMidFoldItAsksForNoSubsteps) {
  World world = pileWorld(1, 10);
  const ClothDef def = foldingCloth(48, 1.2f);
  const ClothId cloth = world.addCloth(def);
  int step = 0, cut = 1;
  while (cut == 1 && ++step <= 60) cut = world.step().substeps;
  ASSERT_GT(cut, 1) << "the fold never asked for substeps: nothing was tested";
  world.setSelfCollision(cloth, false);
  const StepResult off = world.step();
  EXPECT_EQ(off.substeps, 1);
  EXPECT_EQ(off.selfSearches, 0);
}

// A search looks as far round each triangle as its pairs may travel over its horizon, so where they
// travel far its candidates grow faster than the horizon: the 64 x 64 pile at the scenes' settings
// is searched whole as it falls flat and once it lies still, and in shares of the step while it
// folds onto the ball (searched whole, its impact found 21,000 candidates a step and needed 8
// substeps; in shares, 4,900 in all and 4 to 5), with room for every candidate throughout.
TEST(SelfCollision, AStepWhosePairsTravelFarIsSearchedInShares) {
  World world = pileWorld(4, 4);
  world.addCloth(flatCloth(64, 0.8f, true));
  int most = 0;
  for (int step = 1; step <= 180; ++step) {
    const StepResult result = world.step();
    EXPECT_EQ(result.flags & kStepContactCapacity, 0u) << "step " << step;
    if (step <= 15 || step > 60) {  // (0: an earlier search that looked ahead serves the step)
      EXPECT_LE(result.selfSearches, 1) << "step " << step;
    }
    most = std::max(most, result.selfSearches);
  }
  EXPECT_GE(most, 2);
}

// A pile lying nearly still moves as its last search predicted, within the skin that search looked
// round each particle's path with: its candidates then serve the next steps, and the pile is searched
// once every few steps; where a fold settling strays from the prediction, the candidates are found
// again round it alone (repairSelfSearch). Through it all the pile moves to the byte as the same pile
// searched every step, also when a ball dropped onto it pushes its cloth off the prediction: the
// candidates held every pair that came near. A call that moves a particle forgets the prediction.
// No triangle pair of the pile crosses.
TEST(SelfCollision, ASettledPileIsSearchedOnceEveryFewStepsUntilSomethingMovesIt) {
  World world = pileWorld(4, 4);
  const ClothId cloth = world.addCloth(flatCloth(64, 0.8f, true));
  // The same pile searched every step: a call setting its solver settings (the same ones) before
  // each step forgets the last search's prediction.
  World everyStep = pileWorld(4, 4);
  everyStep.addCloth(flatCloth(64, 0.8f, true));
  const auto stepBoth = [&](int& served) {
    const StepResult result = world.step();
    if (result.selfSearches == 0) ++served;
    everyStep.setSolverSettings(everyStep.def().solver);
    EXPECT_GE(everyStep.step().selfSearches, 1);
    return result;
  };
  const auto samePositions = [&] {
    std::vector<float> spanned, searched;
    test::appendPositions(world.cloth(cloth), spanned);
    test::appendPositions(everyStep.cloth(cloth), searched);
    return spanned == searched;
  };
  int served = 0;
  for (int step = 1; step <= 300; ++step) stepBoth(served);
  EXPECT_GE(served, 140) << "of 300 steps";
  // (At 1 x 10 it would not quite: a search over several steps asks for a second substep where one
  // over a step does not.)
  EXPECT_TRUE(samePositions());
  EXPECT_EQ(intersectingTrianglePairs(world), 0);
  SphereDef ball;
  ball.position = {0.3f, 0.6f, 0.3f};
  ball.velocity = {0.0f, -3.0f, 0.0f};
  ball.radius = 0.08f;
  ball.mass = 2.0f;
  world.addSphere(ball);
  everyStep.addSphere(ball);
  bool landed = false;
  int servedWithBall = 0;
  for (int step = 1; step <= 120; ++step) {
    landed = stepBoth(servedWithBall).contacts > 0 || landed;
    if (step % 15 == 0) {
      EXPECT_EQ(intersectingTrianglePairs(world), 0) << "step " << step;
    }
  }
  EXPECT_TRUE(landed) << "the ball never touched the pile: nothing was tested";
  EXPECT_GE(servedWithBall, 85) << "of 120 steps";
  EXPECT_TRUE(samePositions());
  // A particle nudged by a millimetre before each step (within the skin, but by a call): every one
  // of those steps searches.
  for (int step = 1; step <= 12; ++step) {
    const ClothView v = world.cloth(cloth);
    world.setParticle(cloth, 0, {v.x[0], v.y[0] + 0.001f, v.z[0]}, false);
    EXPECT_GE(world.step().selfSearches, 1) << "step " << step;
  }
}

// A world at `substeps` x `iterations` with air and a wind of `wind` m/s along z.
World windyWorld(int substeps, int iterations, float wind) {
  WorldDef def = test::makeWorldDef(iterations, substeps, 1e-3f);
  AirDef air;
  air.wind = {0.0f, 0.0f, wind};
  def.air = air;
  return World(def);
}

// Two self-colliding curtains, 32 x 32 over 1 m, hung by their top rows 6 cm apart across the
// wind: a light one of frontMass kg upwind and a heavy one (5 kg) behind it.
struct CurtainPair {
  ClothId front, back;
};
CurtainPair addCurtainPair(World& world, float frontMass) {
  ClothDef front = test::makeCurtain(32, 1.0f, 1.5f, PinPattern::FirstRow, 0.0f);
  front.mass = frontMass;
  front.selfCollision = true;
  ClothDef back = test::makeCurtain(32, 1.0f, 1.5f, PinPattern::FirstRow, 0.06f);
  back.mass = 5.0f;
  back.selfCollision = true;
  const ClothId frontId = world.addCloth(front);
  return {frontId, world.addCloth(back)};
}

// Two curtains 6 cm apart, hung by their top rows in an 8 m/s wind: the light one upwind is blown
// into the heavy one behind it and presses on it, and no triangle of one passes through the other's.
TEST(SelfCollision, CurtainsBlownIntoEachOtherDoNotInterpenetrate) {
  World world = windyWorld(4, 4, 8.0f);
  const auto [frontId, backId] = addCurtainPair(world, 0.5f);
  int worst = 0;
  float closest = 1.0f;  // least gap between the front curtain's farthest point and the back's nearest
  for (int step = 1; step <= 120; ++step) {
    world.step();
    const ClothView f = world.cloth(frontId), b = world.cloth(backId);
    const float frontMost = *std::max_element(f.z.begin(), f.z.end());
    const float backLeast = *std::min_element(b.z.begin(), b.z.end());
    closest = std::min(closest, backLeast - frontMost);
    if (step % 10 == 0) worst = std::max(worst, intersectingTrianglePairs(world));
  }
  EXPECT_EQ(worst, 0);
  EXPECT_LT(closest, 0.0f) << "the front curtain must reach into the back one's folds, or nothing was tested";
}

struct BlownCase {
  int substeps, iterations;
};

class LightCurtainBlownFromRest : public ::testing::TestWithParam<BlownCase> {};

// A light curtain (0.1 kg, 32 x 32, 1 m) hung at rest 6 cm in front of a heavy one (5 kg) in a 12
// m/s wind: the air accelerates it at several hundred m/s^2 from rest, so that it covers 12 cm in its
// first step with no velocity to predict it by. No triangle of one passes through the other's at any
// of 12 checks over 2 s, at the scenes' settings and the defaults. When the search predicted motion
// from velocities alone, 123 to 129 pairs crossed in the first step and stayed crossed.
TEST_P(LightCurtainBlownFromRest, DoesNotGoThroughTheCurtainBehind) {
  const BlownCase c = GetParam();
  World world = windyWorld(c.substeps, c.iterations, 12.0f);
  addCurtainPair(world, 0.1f);
  int worst = 0;
  for (int step = 1; step <= 120; ++step) {
    world.step();
    if (step == 1 || step % 10 == 0) worst = std::max(worst, intersectingTrianglePairs(world));
  }
  EXPECT_EQ(worst, 0);
}

INSTANTIATE_TEST_SUITE_P(ScenesAndDefaults, LightCurtainBlownFromRest,
                         ::testing::Values(BlownCase{4, 4}, BlownCase{1, 10}),
                         [](const ::testing::TestParamInfo<BlownCase>& param) {
                           return settingsName(32, param.param.substeps, param.param.iterations);
                         });

// A cloth dropped from 5 m lands at 10 m/s, 0.17 m a step, on a cloth lying on the ground: 17 times
// the thickness in one step. It stays on top: where it lies over the lower cloth, it is a thickness
// above it (less the solver's tolerance), and no triangles intersect.
TEST(SelfCollision, ClothDroppedFastOntoClothStaysOnTop) {
  WorldDef def = test::makeWorldDef(10, 1, 1e-3f);
  def.ground = GroundDef{};
  World world(def);
  ClothDef lower = flatCloth(24, 0.01f, true);
  ClothDef upper = flatCloth(24, 5.0f, true);
  upper.origin.x += 0.013f;  // not straight above: the particles meet the other cloth's triangles
  upper.origin.z += 0.017f;
  const ClothId lowerId = world.addCloth(lower);
  const ClothId upperId = world.addCloth(upper);
  for (int step = 0; step < 90; ++step) world.step();
  const ClothView l = world.cloth(lowerId), u = world.cloth(upperId);
  const float lowerTop = *std::max_element(l.y.begin(), l.y.end());
  EXPECT_LT(lowerTop, 0.011f);  // the lower cloth was not thrown up
  int over = 0;
  for (std::size_t k = 0; k < u.x.size(); ++k) {
    const bool overLower = std::fabs(u.x[k]) < 0.49f && std::fabs(u.z[k]) < 0.49f;
    if (!overLower) continue;
    ++over;
    EXPECT_GT(u.y[k], lowerTop + 0.009f) << "particle " << k;
  }
  EXPECT_GT(over, 400);
  EXPECT_EQ(intersectingTrianglePairs(world), 0);
}

// A small light cloth dropped from 5 m (10 m/s, 17 cm a step at one substep) onto a heavy net
// pinned by its corners, with no ground to stop it: over the net it stays on it. Its particles are
// carried far through the net's triangles within the substep, and over a face a contact pushes back
// however deep the particle went (a cull of the solve by the triangle's ball once let the whole cloth
// fall through); without self-collision it does fall through.
TEST(SelfCollision, AClothFallingFastOntoANetStaysOnItAtOneSubstep) {
  for (int on = 0; on <= 1; ++on) {
    World world(test::makeWorldDef(10, 1, 1e-3f));
    ClothDef net = test::makeSheet(24, 1.0f, 0.0f, PinPattern::Corners);
    net.mass = 5.0f;
    net.selfCollision = on == 1;
    ClothDef falling = test::makeSheet(12, 0.5f, 5.0f, PinPattern::None);
    falling.origin.x += 0.013f;  // not straight above the net's particles
    falling.origin.z += 0.017f;
    falling.mass = 0.1f;
    falling.selfCollision = on == 1;
    const ClothId netId = world.addCloth(net);
    const ClothId fallingId = world.addCloth(falling);
    // It lands at step 61; a quarter second later it is still over the net, which it then slides off
    // over the edge (no friction between cloths).
    for (int step = 0; step < 76; ++step) world.step();
    const ClothView n = world.cloth(netId), f = world.cloth(fallingId);
    const float netLowest = *std::min_element(n.y.begin(), n.y.end());
    int over = 0, under = 0;  // of its particles within the net's inner part (seen from above)
    for (std::size_t k = 0; k < f.x.size(); ++k) {
      if (std::fabs(f.x[k]) > 0.45f || std::fabs(f.z[k]) > 0.45f) continue;
      ++over;
      under += f.y[k] < netLowest ? 1 : 0;
    }
    if (on == 0) {
      EXPECT_GT(over, 0);
      EXPECT_EQ(under, over) << "without self-collision it falls through";
    } else {
      EXPECT_GT(over, 50);
      EXPECT_EQ(under, 0);
      EXPECT_EQ(intersectingTrianglePairs(world), 0);
    }
  }
}

// Two free cloths, one 5 mm over the other and 1 cm thick, in no gravity: they push apart to a
// thickness, and their total momentum stays zero (the pushes on a particle and the triangle under
// it are equal and opposite, shared by mass).
TEST(SelfCollision, PushesKeepMomentumAndSeparateToTheThickness) {
  WorldDef def = test::makeWorldDef(10, 1, 0.0f);
  def.gravity = {};
  World world(def);
  ClothDef lower = flatCloth(16, 0.0f, true);
  ClothDef upper = flatCloth(16, 0.005f, true);
  upper.origin.x += 0.01f;
  upper.origin.z += 0.01f;
  const ClothId lowerId = world.addCloth(lower);
  const ClothId upperId = world.addCloth(upper);
  for (int step = 0; step < 30; ++step) {
    world.step();
    const Vec3 p = test::clothMomentum(world, lowerId, lower.mass) + test::clothMomentum(world, upperId, upper.mass);
    // Rounding: a velocity is a difference of positions near 1 m, to about 1e-7 m a substep, times
    // 60 / s and 1 kg.
    ASSERT_LT(length(p), 1e-4f) << "step " << step;
  }
  const float gap = test::lowestParticle(world.cloth(upperId)) -
                    *std::max_element(world.cloth(lowerId).y.begin(), world.cloth(lowerId).y.end());
  EXPECT_GT(gap, 0.0099f);  // the thickness, to the solver's tolerance
  EXPECT_GT(test::lowestParticle(world.cloth(upperId)), 0.0f);
}

// A search shares the patches it looks at out between the world's threads, and joins what each
// found in the patches' order; the rest of self-collision runs on the calling thread in a fixed
// order: the same bytes on 1, 2 and 3 threads, through the fall, the impact (searched in shares of
// the step) and the settling (spans, and repairs), and after the thread count changes mid-drop.
TEST(SelfCollision, GivesTheSameBytesOnAnyThreadCount) {
  std::vector<float> states[4];
  for (int threads = 1; threads <= 4; ++threads) {
    World world = pileWorld(4, 4, std::min(threads, 3));
    const ClothId cloth = world.addCloth(flatCloth(48, 0.8f, true));
    for (int step = 0; step < 120; ++step) {
      if (threads == 4) world.setThreads(1 + step % 3);  // (the fourth run: 1, 2, 3, 1, ...)
      world.step();
    }
    test::appendPositions(world.cloth(cloth), states[threads - 1]);
  }
  EXPECT_EQ(states[0], states[1]);
  EXPECT_EQ(states[0], states[2]);
  EXPECT_EQ(states[0], states[3]);
}

// Switched on and off between steps: the setter and the getter agree, and a cloth switched off
// passes through itself again.
TEST(SelfCollision, IsSwitchedOnAndOffBetweenSteps) {
  World world = pileWorld(1, 10);
  const ClothId cloth = world.addCloth(flatCloth(48, 0.8f, false));
  EXPECT_FALSE(world.selfCollision(cloth));
  world.setSelfCollision(cloth, true);
  EXPECT_TRUE(world.selfCollision(cloth));
  int worst = 0;
  for (int step = 1; step <= 120; ++step) {
    world.step();
    if (step % 20 == 0) worst = std::max(worst, intersectingTrianglePairs(world));
  }
  EXPECT_EQ(worst, 0);
  world.setSelfCollision(cloth, false);
  EXPECT_FALSE(world.selfCollision(cloth));
}

// The smallest self-colliding cloth, one patch of one cell: its hashes are sized for it (one once
// wrote past its patch table; the sanitizer build and fuzz/load_and_step_fuzz found it).
TEST(SelfCollision, TheSmallestClothSteps) {
  World world = pileWorld(1, 10);
  ClothDef def = flatCloth(2, 0.3f, true);
  const ClothId cloth = world.addCloth(def);
  for (int step = 0; step < 60; ++step) ASSERT_EQ(world.step().flags & kStepNonFinite, 0u);
  EXPECT_GE(test::lowestParticle(world.cloth(cloth)), 0.0f);
}

}  // namespace
}  // namespace drape
