#include "step_clock.h"

#include <algorithm>
#include <cmath>

namespace drape_demo {
namespace {

/// A backlog this close below a whole step (relative to the step) counts as the whole step: frame
/// times that equal the step, summed in floating point, would otherwise land a hair short and give
/// 0 steps on one frame and 2 on the next.
constexpr double kStepRoundingSlack = 1e-6;

}  // namespace

StepClock::StepClock(const Settings& settings) : settings_(settings) {
  settings_.maxStepsPerFrame = std::max(1, settings_.maxStepsPerFrame);
  keepBacklogCapAboveOneStep();
}

void StepClock::keepBacklogCapAboveOneStep() {
  // A cap below one step would drop every frame's fraction of a step, and fast frames would never step.
  settings_.maxBacklogSeconds = std::max(settings_.maxBacklogSeconds, settings_.stepSeconds);
}

int StepClock::advance(double frameSeconds) {
  if (settings_.fixedStepsPerFrame > 0) {
    totalSteps_ += settings_.fixedStepsPerFrame;
    return settings_.fixedStepsPerFrame;
  }
  if (!std::isfinite(frameSeconds) || frameSeconds < 0.0) frameSeconds = 0.0;
  backlog_ += frameSeconds;
  const double step = settings_.stepSeconds;
  const double wholeSteps = std::floor(backlog_ / step + kStepRoundingSlack);
  const int steps = static_cast<int>(std::min(wholeSteps, double(settings_.maxStepsPerFrame)));
  // The remainder may be a hair below zero after the rounding slack; it is paid back next frame, so
  // the step count never drifts from the wall clock.
  backlog_ -= steps * step;
  if (backlog_ > settings_.maxBacklogSeconds) {
    dropped_ += backlog_ - settings_.maxBacklogSeconds;
    backlog_ = settings_.maxBacklogSeconds;
  }
  totalSteps_ += steps;
  return steps;
}

void StepClock::discardBacklog() { backlog_ = 0.0; }

void StepClock::restart(double stepSeconds) {
  settings_.stepSeconds = stepSeconds;
  keepBacklogCapAboveOneStep();
  backlog_ = 0.0;
  dropped_ = 0.0;
  totalSteps_ = 0;
}

}  // namespace drape_demo
