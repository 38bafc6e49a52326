#pragma once
// Whether a large cloth is stepped on all of the pool's threads or on the calling thread alone,
// chosen from how long its sweeps take each way.
//
// Splitting a cloth between threads pays only while the threads run at the same time: the
// wavefront (wavefront.h) makes a worker wait at a seam for its neighbour, and the step waits for
// the slowest worker. When other programs keep the cores busy, a worker is descheduled for a whole
// time slice (milliseconds) in the middle of its share, and its neighbours wait for it: the 256 x
// 256 curtain took 6.3 ms a step on 2 threads against 3.3 ms on 1 while another process spun on one
// of the two cores. No choice of threads fixed in advance is right for both a free and a busy
// machine, so the governor measures: it keeps a running mean of the sweep time in the mode it is
// in, and now and then tries the other mode for a few sweeps. It switches when the other mode was
// clearly faster, and tries less often while the answer stays the same, so that a machine whose
// load does not change pays almost nothing for the trials (under 0.5 % of the sweeps).
//
// Results do not depend on it: a cloth gives the same bytes on any number of threads, so the mode
// may change between any two sweeps.

#include <cstdint>

namespace drape {

class SplitGovernor {
 public:
  /// Sweeps in the other mode per trial; the first kTrialWarmup of them are not counted (the workers
  /// wake and the other core's caches fill).
  static constexpr int kTrialSweeps = 6;
  static constexpr int kTrialWarmup = 2;
  /// Sweeps between trials: kFirstInterval after a switch, doubling while trials confirm the mode
  /// chosen, up to kLongestInterval (so a change of load is noticed within about a second of sweeps).
  static constexpr std::uint32_t kFirstInterval = 64;
  static constexpr std::uint32_t kLongestInterval = 2048;
  /// The other mode must be faster than this fraction of the current one's mean to be chosen:
  /// timings on a shared machine drift, and a switch on noise would make the mode flap.
  static constexpr double kSwitchBelow = 0.9;

  /// Whether the next sweep is split between threads.
  bool splitting() const { return trialLeft_ > 0 ? !split_ : split_; }

  /// Records how long the sweep just done took (in the mode splitting() gave), seconds.
  void record(double seconds);

 private:
  void endTrial();

  bool split_ = true;  // the mode chosen: the caller asked for threads, so splitting first
  double meanSeconds_ = 0.0;
  std::uint32_t samples_ = 0;  // in the chosen mode since it was chosen
  std::uint32_t interval_ = kFirstInterval;
  std::uint32_t untilTrial_ = kFirstInterval;
  int trialLeft_ = 0;  // sweeps of the trial still to run (0: not in a trial)
  double trialSeconds_ = 0.0;
  int trialSamples_ = 0;
};

}  // namespace drape
