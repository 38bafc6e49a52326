/// \file run_command.cpp
/// `drape run`: simulates a scene headless, prints statistics and optionally dumps the final state.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "command.h"
#include "drape/world.h"
#include "drape_scene/dump.h"
#include "drape_scene/output_file.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "number_options.h"

namespace drape_cli {
namespace {

constexpr std::int64_t kDefaultSteps = 600;
constexpr std::int64_t kDefaultStatsEvery = 60;
/// Longest accepted run; beyond it a typo in --seconds would run for days.
constexpr std::int64_t kMaxSteps = std::int64_t{1} << 40;

struct RunOptions {
  std::string scenePath;
  std::int64_t steps = 0;  // 0: not given
  double seconds = 0.0;    // 0: not given
  std::int64_t statsEvery = kDefaultStatsEvery;
  int threads = 0;       // 0: all hardware threads
  std::string dumpPath;  // empty: no dump
  bool dumpGiven = false;
};

/// What the statistics line reports about the steps since the previous line.
struct Interval {
  int steps = 0;
  int mostIterations = 0;
  float largestViolation = 0.0f;
  double seconds = 0.0;  // wall time spent in step()
  std::int64_t tornLinks = 0;

  void add(const drape::StepResult& result, double stepSeconds) {
    ++steps;
    tornLinks += result.tornLinks;
    mostIterations = std::max(mostIterations, result.iterations);
    largestViolation = std::max(largestViolation, result.maxViolation);
    seconds += stepSeconds;
  }
};

/// Counts of capacity warnings; the first of each kind is printed when it happens.
struct CapacityWarnings {
  std::int64_t refusedShotSteps = 0;
  std::int64_t droppedContactSteps = 0;

  void note(const drape::StepResult& result, std::int64_t step) {
    if ((result.flags & drape::kStepSphereCapacity) != 0 && refusedShotSteps++ == 0)
      printWarning("step " + std::to_string(step) + ": a scripted shot was refused (max_spheres spheres are live)");
    if ((result.flags & drape::kStepContactCapacity) != 0 && droppedContactSteps++ == 0)
      printWarning("step " + std::to_string(step) + ": more contacts than max_contacts; the extra ones were dropped");
  }

  void summarise() const {
    if (refusedShotSteps > 1) printWarning(std::to_string(refusedShotSteps) + " steps refused shots in all");
    if (droppedContactSteps > 1) printWarning(std::to_string(droppedContactSteps) + " steps dropped contacts in all");
  }
};

std::int64_t stepsToRun(const RunOptions& options, const drape_scene::Scene& scene) {
  if (options.steps > 0) return options.steps;
  if (options.seconds > 0.0) return stepsForSeconds(options.seconds, double{scene.world.timestep}, kMaxSteps);
  return kDefaultSteps;
}

void printStatistics(const drape::World& world, const Interval& interval) {
  const int liveSpheres = world.liveSphereCount();
  std::printf("step=%lld time=%.3f spheres=%d objects=%d iterations=%d max_violation=%.3e step_ms=%.3f\n",
              static_cast<long long>(world.stepCount()), world.time(), liveSpheres, world.clothCount() + liveSpheres,
              interval.mostIterations, double{interval.largestViolation},
              1000.0 * interval.seconds / std::max(1, interval.steps));
  // Only where links tore: the lines of scenes that cannot tear stay as they were.
  if (interval.tornLinks > 0)
    std::printf("step=%lld torn_links=%lld\n", static_cast<long long>(world.stepCount()),
                static_cast<long long>(interval.tornLinks));
}

void printSummary(const drape::World& world, double wallSeconds) {
  const double stepsPerSecond = wallSeconds > 0.0 ? double(world.stepCount()) / wallSeconds : 0.0;
  std::printf("summary: steps=%lld simulated_s=%.3f wall_s=%.3f steps_per_s=%.1f threads=%d\n",
              static_cast<long long>(world.stepCount()), world.time(), wallSeconds, stepsPerSecond,
              world.threadCount());
}

int writeDump(const RunOptions& options, const drape_scene::Scene& scene, const drape_scene::SceneWorld& sceneWorld,
              const drape_scene::SphereHistory& history) {
  const std::string error =
      drape_scene::writeFileAtomically(options.dumpPath, drape_scene::dumpText(scene, sceneWorld, history));
  if (error.empty()) return kExitOk;
  printError(error);
  return kExitRunFailed;
}

/// Steps the world, recording sphere events after every step (they only cover the last step).
int simulate(const RunOptions& options, const drape_scene::Scene& scene) {
  using Clock = std::chrono::steady_clock;
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  sceneWorld.world.setThreads(options.threads);
  drape_scene::SphereHistory history(scene, sceneWorld);
  const std::int64_t steps = stepsToRun(options, scene);
  CapacityWarnings warnings;
  Interval interval;
  const Clock::time_point runStart = Clock::now();
  for (std::int64_t step = 1; step <= steps; ++step) {
    const Clock::time_point stepStart = Clock::now();
    const drape::StepResult result = drape_scene::stepScene(sceneWorld);
    interval.add(result, std::chrono::duration<double>(Clock::now() - stepStart).count());
    if ((result.flags & drape::kStepNonFinite) != 0) {
      std::fflush(stdout);
      char time[32];
      std::snprintf(time, sizeof time, "%.3f", sceneWorld.world.time());
      printError("step " + std::to_string(step) + " (t = " + time +
                 " s): the simulation state became non-finite (NaN or infinity)" +
                 (options.dumpGiven ? "; no dump written" : ""));
      return kExitRunFailed;
    }
    warnings.note(result, step);
    history.recordEvents(sceneWorld.world);
    if (step % options.statsEvery == 0) {
      printStatistics(sceneWorld.world, interval);
      interval = {};
    }
  }
  printSummary(sceneWorld.world, std::chrono::duration<double>(Clock::now() - runStart).count());
  std::fflush(stdout);
  warnings.summarise();
  return options.dumpGiven ? writeDump(options, scene, sceneWorld, history) : kExitOk;
}

int runScene(const RunOptions& options) {
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(options.scenePath);
  if (!loaded.ok()) {
    printError(loaded.error);
    return kExitBadInput;
  }
  // Checked before simulating, so a typo in the path costs nothing.
  if (options.dumpGiven && !outputPathUsable("--dump", options.dumpPath)) return kExitBadInput;
  if (stepsToRun(options, *loaded.scene) > kMaxSteps) {
    printError("--seconds: more than " + std::to_string(kMaxSteps) + " steps");
    return kExitBadInput;
  }
  return simulate(options, *loaded.scene);
}

}  // namespace

Command addRunCommand(CLI::App& program) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* parser = program.add_subcommand("run", "Simulate a scene headless and print statistics");
  parser->add_option("scene", options->scenePath, "Scene file (JSON)")->required();
  CLI::Option* steps = parser->add_option("--steps", options->steps, "Steps to simulate (default 600)")
                           ->check(wholeNumberValidator(kMaxSteps, "COUNT"));
  CLI::Option* seconds =
      parser->add_option("--seconds", options->seconds, "Seconds to simulate, rounded up to whole steps")
          ->check(secondsValidator());
  steps->excludes(seconds);
  parser
      ->add_option("--threads", options->threads,
                   "Threads that step the world (default 0: all cores); results are identical for every count")
      ->check(wholeNumberValidator(drape::kMaxThreads, "T", 0));
  parser->add_option("--stats-every", options->statsEvery, "Print a statistics line every K steps (default 60)")
      ->check(wholeNumberValidator(kMaxSteps, "COUNT"));
  CLI::Option* dump = parser->add_option("--dump", options->dumpPath, "Write the final state to FILE (JSON)");
  return {parser, [options, dump] {
            options->dumpGiven = dump->count() > 0;
            return runScene(*options);
          }};
}

}  // namespace drape_cli
