// The demo's step clock: whole fixed steps for wall-clock frame times, capped, without drift.

#include "step_clock.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using drape_demo::StepClock;

constexpr double kStep = 1.0 / 60.0;

StepClock makeClock(int maxSteps = 4, double maxBacklog = 0.25, int fixed = 0) {
  return StepClock(StepClock::Settings{kStep, maxSteps, maxBacklog, fixed});
}

TEST(StepClock, FramesAsLongAsTheStepTakeOneStepEach) {
  StepClock clock = makeClock();
  for (int frame = 0; frame < 10000; ++frame) ASSERT_EQ(clock.advance(kStep), 1) << "frame " << frame;
  EXPECT_EQ(clock.totalSteps(), 10000);
  EXPECT_EQ(clock.droppedSeconds(), 0.0);
}

TEST(StepClock, FastFramesShareSteps) {
  // 120 Hz frames: one step every second frame.
  StepClock clock = makeClock();
  for (int frame = 0; frame < 1000; ++frame) ASSERT_EQ(clock.advance(kStep / 2), frame % 2 == 1 ? 1 : 0) << frame;
  EXPECT_EQ(clock.totalSteps(), 500);
}

TEST(StepClock, SlowFramesTakeSeveralSteps) {
  StepClock clock = makeClock();
  EXPECT_EQ(clock.advance(3 * kStep), 3);
  EXPECT_EQ(clock.advance(2.5 * kStep), 2);
  EXPECT_EQ(clock.advance(0.5 * kStep), 1);  // the half step left over
  EXPECT_NEAR(clock.backlogSeconds(), 0.0, 1e-12);
}

TEST(StepClock, ASlowFrameIsCappedAndItsBacklogBounded) {
  StepClock clock = makeClock(4, 0.25);
  EXPECT_EQ(clock.advance(2.0), 4);  // not 120 steps
  EXPECT_LE(clock.backlogSeconds(), 0.25);
  EXPECT_NEAR(clock.droppedSeconds(), 2.0 - 4 * kStep - 0.25, 1e-9);
  // The bounded backlog is worked off at the cap, then the clock is back to one step per frame.
  int catchUpSteps = 0;
  for (int frame = 0; frame < 10; ++frame) catchUpSteps += clock.advance(kStep);
  EXPECT_EQ(catchUpSteps, 10 + 15);  // 0.25 s of backlog is 15 steps
  EXPECT_EQ(clock.advance(kStep), 1);
}

TEST(StepClock, NoSpiralWhenEveryFrameIsSlow) {
  // A machine that needs 0.2 s per frame: the simulation runs slow, but no frame takes more than the cap.
  StepClock clock = makeClock(4, 0.25);
  for (int frame = 0; frame < 1000; ++frame) {
    ASSERT_LE(clock.advance(0.2), 4);
    ASSERT_LE(clock.backlogSeconds(), 0.25);
  }
}

TEST(StepClock, NoDriftOverIrregularFrames) {
  // Frame times that are not multiples of the step: the total steps follow the total time exactly.
  StepClock clock = makeClock(8, 1.0);
  const double frameTimes[] = {0.013, 0.021, 0.0169, 0.0071, 0.033};
  double elapsed = 0.0;
  for (int frame = 0; frame < 100000; ++frame) {
    const double seconds = frameTimes[frame % 5];
    elapsed += seconds;
    clock.advance(seconds);
    const double expected = std::floor(elapsed / kStep);
    ASSERT_LE(std::fabs(double(clock.totalSteps()) - expected), 1.0) << "frame " << frame;
  }
  EXPECT_EQ(clock.droppedSeconds(), 0.0);
}

TEST(StepClock, FixedStepsPerFrameIgnoreTheWallClock) {
  StepClock clock = makeClock(4, 0.25, 3);
  EXPECT_EQ(clock.advance(0.0), 3);
  EXPECT_EQ(clock.advance(10.0), 3);  // not capped: deterministic mode is exact
  EXPECT_EQ(clock.totalSteps(), 6);
}

TEST(StepClock, BadFrameTimesCountAsNothing) {
  StepClock clock = makeClock();
  EXPECT_EQ(clock.advance(-1.0), 0);
  EXPECT_EQ(clock.advance(std::nan("")), 0);
  EXPECT_EQ(clock.advance(INFINITY), 0);
  EXPECT_EQ(clock.backlogSeconds(), 0.0);
}

TEST(StepClock, DiscardingTheBacklogAvoidsACatchUpBurst) {
  StepClock clock = makeClock(4, 0.25);
  clock.advance(0.9 * kStep);
  clock.discardBacklog();
  EXPECT_EQ(clock.advance(0.5 * kStep), 0);
}

TEST(StepClock, RestartingForANewSceneForgetsEverything) {
  StepClock clock = makeClock(4, 0.25);
  clock.advance(2.0);
  ASSERT_GT(clock.droppedSeconds(), 0.0);
  clock.restart(0.01);
  EXPECT_EQ(clock.backlogSeconds(), 0.0);
  EXPECT_EQ(clock.droppedSeconds(), 0.0);
  EXPECT_EQ(clock.totalSteps(), 0);
  EXPECT_EQ(clock.advance(0.025), 2);  // the new step
}

TEST(StepClock, ABacklogCapBelowOneStepStillLetsFastFramesStep) {
  StepClock clock = makeClock(4, 0.0);
  int steps = 0;
  for (int frame = 0; frame < 100; ++frame) steps += clock.advance(kStep / 4);
  EXPECT_EQ(steps, 25);
}

}  // namespace
