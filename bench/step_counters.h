#pragma once
/// \file step_counters.h
/// The counters every benchmark of drape_curtain_bench reports. Google Benchmark's CSV writer needs
/// the same counters in every run, so the curtain reports the sphere and contact counters (as 0) and
/// the nets report the memory counters too.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "curtain.h"
#include "drape/drape.h"

/// What a benchmark measured, before it becomes counters.
struct StepFigures {
  int particles = 0;                   ///< cloth particles
  double constraints = 0.0;            ///< distance constraints (tethers not counted)
  int threads = 1;                     ///< threads the world stepped with
  double seconds = 0.0;                ///< wall time of all the timed steps
  double sweepsPerStep = 1.0;          ///< relaxation sweeps per step (substeps x iterations)
  double bytesPerParticle = 0.0;       ///< ClothCounts::bytes over particles: what the library counts
  double heapBytesPerParticle = -1.0;  ///< heap bytes the cloth added (mallinfo2) over particles; -1: unknown
  int spheresFired = 0;                ///< projectiles fired during the timed steps
  int spheresLiveMax = 0;              ///< most live spheres after a step
  double spheresLiveMean = 0.0;        ///< mean live spheres after a step
  int spheresLiveEnd = 0;              ///< live spheres after the last step
  double contactsMean = 0.0;           ///< mean candidate contacts (sphere pairs and sphere-triangle) per step
};

/// The figures of one cloth of a world that took `seconds` for the timed steps of `sweepsPerStep`
/// relaxation sweeps each: counts, threads, time and the library's bytes per particle (the rest,
/// heap and spheres, stay unknown or 0 for the caller to fill in).
inline StepFigures clothStepFigures(const drape::World& world, drape::ClothId cloth, double seconds,
                                    double sweepsPerStep) {
  const drape::ClothCounts counts = world.clothCounts(cloth);
  StepFigures figures;
  figures.particles = counts.particles;
  figures.constraints = curtain::constraintCount(counts);
  figures.threads = world.threadCount();
  figures.seconds = seconds;
  figures.sweepsPerStep = sweepsPerStep;
  figures.bytesPerParticle = static_cast<double>(counts.bytes) / counts.particles;
  return figures;
}

/// Sets the counters from figures of a loop of state.iterations() steps timed by hand (wall time:
/// the step may use several threads). ns_per_constraint_iteration is the whole step divided by
/// constraints x sweeps, so it includes everything else the step does.
inline void setStepCounters(benchmark::State& state, const StepFigures& figures) {
  const double secondsPerStep = figures.seconds / static_cast<double>(state.iterations());
  state.counters["particles"] = figures.particles;
  state.counters["constraints"] = figures.constraints;
  state.counters["threads"] = figures.threads;
  state.counters["ms_per_step"] = 1e3 * secondsPerStep;
  state.counters["steps_per_s"] = 1.0 / secondsPerStep;
  state.counters["ns_per_constraint_iteration"] = 1e9 * secondsPerStep / (figures.constraints * figures.sweepsPerStep);
  state.counters["bytes_per_particle"] = figures.bytesPerParticle;
  state.counters["heap_bytes_per_particle"] = figures.heapBytesPerParticle;
  state.counters["spheres_fired"] = figures.spheresFired;
  state.counters["spheres_live_max"] = figures.spheresLiveMax;
  state.counters["spheres_live_mean"] = figures.spheresLiveMean;
  state.counters["spheres_live_end"] = figures.spheresLiveEnd;
  state.counters["contacts"] = figures.contactsMean;
}
