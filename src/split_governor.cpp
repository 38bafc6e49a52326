#include "split_governor.h"

#include <algorithm>

namespace drape {
namespace {

// The mean of the chosen mode follows the last few dozen sweeps: the plain mean of the first
// kWindow, then an exponential mean of weight 1 / kWindow.
constexpr std::uint32_t kWindow = 16;

}  // namespace

void SplitGovernor::record(double seconds) {
  if (trialLeft_ > 0) {
    if (--trialLeft_ < kTrialSweeps - kTrialWarmup) {
      trialSeconds_ += seconds;
      ++trialSamples_;
    }
    if (trialLeft_ == 0) endTrial();
    return;
  }
  samples_ = std::min(samples_ + 1, kWindow);
  meanSeconds_ += (seconds - meanSeconds_) / samples_;
  if (--untilTrial_ == 0) {
    trialLeft_ = kTrialSweeps;
    trialSeconds_ = 0.0;
    trialSamples_ = 0;
  }
}

void SplitGovernor::endTrial() {
  const double trialMean = trialSeconds_ / trialSamples_;
  if (trialMean < kSwitchBelow * meanSeconds_) {
    split_ = !split_;
    meanSeconds_ = trialMean;
    samples_ = static_cast<std::uint32_t>(trialSamples_);
    interval_ = kFirstInterval;
  } else {
    interval_ = std::min(2 * interval_, kLongestInterval);
  }
  untilTrial_ = interval_;
}

}  // namespace drape
