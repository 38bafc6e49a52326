// The split governor (src/split_governor.h) picks between stepping a large cloth on all threads and
// on one from measured sweep times. Fed a machine whose sweep times are chosen here, it must keep
// the faster mode nearly all the time, pay little for its trials, and follow a change of load.

#include "split_governor.h"

#include <gtest/gtest.h>

namespace drape {
namespace {

// Sweep times of a machine, seconds, split and not.
struct Machine {
  double splitSeconds = 0.0;
  double soloSeconds = 0.0;
};

// Runs `sweeps` sweeps; returns how many of them were split.
int sweepsSplit(SplitGovernor& governor, const Machine& machine, int sweeps) {
  int split = 0;
  for (int k = 0; k < sweeps; ++k) {
    const bool splitting = governor.splitting();
    split += splitting ? 1 : 0;
    governor.record(splitting ? machine.splitSeconds : machine.soloSeconds);
  }
  return split;
}

// In the long run a trial of kTrialSweeps comes every kLongestInterval sweeps: 6 / 2048 = 0.29 % of
// the sweeps in the slower mode, plus the first trials (64, 128, ... sweeps apart), 0.04 % of 100,000.
constexpr int kLongRun = 100'000;
constexpr double kMostInSlowerMode = 0.004;

TEST(SplitGovernor, KeepsSplittingWhileThreadsAreFaster) {
  SplitGovernor governor;
  EXPECT_TRUE(governor.splitting()) << "the caller asked for threads: they are tried first";
  const int split = sweepsSplit(governor, {0.001, 0.0018}, kLongRun);
  EXPECT_GE(split, kLongRun * (1.0 - kMostInSlowerMode));
}

TEST(SplitGovernor, StepsOnOneThreadWhenThreadsAreSlower) {
  SplitGovernor governor;
  const Machine busy{0.002, 0.001};  // a worker descheduled by another program holds up the sweep
  // The first trial comes after kFirstInterval sweeps, and it switches.
  EXPECT_EQ(sweepsSplit(governor, busy, SplitGovernor::kFirstInterval), SplitGovernor::kFirstInterval);
  EXPECT_FALSE(governor.splitting());
  const int split = sweepsSplit(governor, busy, kLongRun);
  EXPECT_LE(split, kLongRun * kMostInSlowerMode);
}

TEST(SplitGovernor, FollowsAChangeOfLoadWithinTheLongestInterval) {
  SplitGovernor governor;
  const Machine free{0.001, 0.0018}, busy{0.002, 0.001};
  constexpr int kNotice = SplitGovernor::kLongestInterval + SplitGovernor::kTrialSweeps;
  for (int change = 0; change < 4; ++change) {
    sweepsSplit(governor, change % 2 == 0 ? free : busy, kLongRun);
    const Machine now = change % 2 == 0 ? busy : free;
    int sweeps = 0;
    while (governor.splitting() != (now.splitSeconds < now.soloSeconds) && sweeps <= kNotice) {
      sweepsSplit(governor, now, 1);
      ++sweeps;
    }
    EXPECT_LE(sweeps, kNotice) << "change " << change;
    // Once switched it stays: trials of the other mode come less and less often.
    const int split = sweepsSplit(governor, now, kLongRun);
    const int inFasterMode = now.splitSeconds < now.soloSeconds ? split : kLongRun - split;
    EXPECT_GE(inFasterMode, kLongRun * (1.0 - kMostInSlowerMode)) << "change " << change;
  }
}

TEST(SplitGovernor, DoesNotSwitchForAGainBelowTheMargin) {
  SplitGovernor governor;
  // Solo 5 % faster: inside the margin that timings on a shared machine drift by, so it stays split.
  const int split = sweepsSplit(governor, {0.001, 0.00095}, kLongRun);
  EXPECT_GE(split, kLongRun * (1.0 - kMostInSlowerMode));
}

TEST(SplitGovernor, IgnoresTheSlowFirstSweepsOfATrial) {
  SplitGovernor governor;
  // Solo is faster once warm, but the first kTrialWarmup sweeps after a switch are slow (caches,
  // waking workers): counted, they would keep the governor splitting.
  int sweep = 0, sinceSwitch = 0;
  bool last = governor.splitting();
  for (; sweep < 10'000 && governor.splitting(); ++sweep) {
    const bool splitting = governor.splitting();
    sinceSwitch = splitting == last ? sinceSwitch + 1 : 0;
    last = splitting;
    const double warm = splitting ? 0.0010 : 0.0007;
    governor.record(sinceSwitch < SplitGovernor::kTrialWarmup ? 0.010 : warm);
  }
  EXPECT_FALSE(governor.splitting()) << "still splitting after " << sweep << " sweeps";
  EXPECT_LE(sweep, SplitGovernor::kFirstInterval + SplitGovernor::kTrialSweeps);
}

}  // namespace
}  // namespace drape
