#pragma once
/// \file step_clock.h
/// How many fixed simulation steps a frame takes: the demo's accumulator, decoupled from the frame
/// rate ("Fix Your Timestep!", Glenn Fiedler, 2004). No GL here, so it is unit-tested on its own.

#include <cstdint>

namespace drape_demo {

/// Turns wall-clock frame times into whole steps of the scene's fixed time step. Leftover time is
/// carried to the next frame, so the simulation keeps pace with the wall clock without drifting; a
/// slow frame is capped, so one hiccup cannot make the next frame slower still (the spiral of death).
class StepClock {
 public:
  /// How the clock turns time into steps.
  struct Settings {
    double stepSeconds = 1.0 / 60.0;  ///< the scene's fixed time step, seconds (> 0)
    int maxStepsPerFrame = 4;         ///< most steps one frame may take (>= 1)
    double maxBacklogSeconds = 0.25;  ///< most unsimulated time carried between frames, seconds (raised to one step)
    /// Deterministic mode: when > 0, every frame takes exactly this many steps whatever its time.
    int fixedStepsPerFrame = 0;
  };

  /// A clock with no backlog. settings.stepSeconds must be > 0.
  explicit StepClock(const Settings& settings);

  /// The steps to take for a frame that lasted frameSeconds of wall time (negative or non-finite
  /// times count as 0). Time beyond the caps is dropped, and counted in droppedSeconds().
  int advance(double frameSeconds);

  /// Forgets the backlog (after a pause or a reset, so the simulation does not race to catch up).
  void discardBacklog();

  /// Starts again for a new scene: its time step, no backlog, nothing dropped, no steps counted.
  void restart(double stepSeconds);

  /// Unsimulated wall time carried to the next frame, seconds (in [0, maxBacklogSeconds]).
  double backlogSeconds() const { return backlog_; }
  /// Wall time dropped by the caps since the start, seconds: how far the simulation fell behind real time.
  double droppedSeconds() const { return dropped_; }
  /// Steps handed out since the start.
  std::int64_t totalSteps() const { return totalSteps_; }
  /// The settings in use.
  const Settings& settings() const { return settings_; }

 private:
  void keepBacklogCapAboveOneStep();

  Settings settings_;
  double backlog_ = 0.0;
  double dropped_ = 0.0;
  std::int64_t totalSteps_ = 0;
};

}  // namespace drape_demo
