/// \file demo_command.cpp
/// `drape demo [SCENE]`: the interactive window (apps/drape/demo/), or, where no window can be opened,
/// the scene rendered offscreen to a video so that the command still shows something.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "command.h"
#include "demo/demo_app.h"
#include "demo/scene_list.h"
#include "drape_scene/scene_file.h"
#include "image_size.h"
#include "number_options.h"
#include "render_job.h"

namespace drape_cli {
namespace {

/// Longest accepted --frames (about 580 years at 60 fps): a bound, so a typo is an error.
constexpr std::int64_t kMaxFrames = std::int64_t{1} << 40;
/// Most steps per frame in deterministic mode; beyond it a frame would take seconds.
constexpr long long kMaxStepsPerFrame = 1000;
/// What the no-display fallback writes, and how many frames it renders without --frames.
constexpr const char* kFallbackVideo = "drape-demo.mp4";
constexpr int kFallbackFrames = 300;

struct DemoCommandOptions {
  std::string scenePath;  // empty: the default scene
  long long frames = 0;   // 0: until the window is closed
  double autofireSeconds = 0.0;
  long long stepsPerFrame = 0;
  std::string dumpPath;
  bool dumpGiven = false;
  std::string size = "1280x720";
  bool noVsync = false;
  bool reportFps = false;
  int msaaSamples = -1;  // -1: the demo's default
};

/// The scene the demo starts with when none is given: hanging.json of the scenes directory.
std::string defaultScenePath(const std::string& scenesDirectory) { return scenesDirectory + "/hanging.json"; }

void printReport(const drape_demo::DemoReport& report) {
  const double fps = report.seconds > 0.0 ? double(report.frames) / report.seconds : 0.0;
  std::printf(
      "demo: scene=%s frames=%lld seconds=%.1f fps=%.1f sim_ms_per_step=%.2f renderer=\"%s\" size=%dx%d msaa=%d\n",
      report.scenePath.c_str(), static_cast<long long>(report.frames), report.seconds, fps, report.simulationMsPerStep,
      report.renderer.c_str(), report.width, report.height, report.msaaSamples);
  std::printf("demo: cloths=%d self_collision=%d tearing=%d air=%s grabs=%lld\n", report.cloths, report.selfColliding,
              report.tearing, report.air ? "yes" : "no", static_cast<long long>(report.grabs));
  std::fflush(stdout);
}

/// No window: the scene goes to a video instead, through the same job as `drape render`.
int renderInstead(const DemoCommandOptions& options, const drape_demo::DemoOptions& demo, const std::string& scenePath,
                  const std::string& why) {
  printWarning("no display: " + why + "; rendering " + scenePath + " to " + kFallbackVideo + " instead");
  if (options.dumpGiven || options.reportFps) printWarning("--dump and --report-fps apply to the window only");
  RenderJob job;
  job.scenePath = scenePath;
  job.frames = options.frames > 0 ? static_cast<int>(std::min<long long>(options.frames, 1 << 30)) : kFallbackFrames;
  job.width = demo.width;
  job.height = demo.height;
  job.out = kFallbackVideo;
  return runRenderJob(job);
}

int runDemoCommand(const DemoCommandOptions& options) {
  drape_demo::DemoOptions demo;
  demo.scenesDirectory = drape_demo::findScenesDirectory(DRAPE_SCENES_DIR).string();
  demo.frames = options.frames;
  demo.autofireSeconds = options.autofireSeconds;
  demo.stepsPerFrame = static_cast<int>(options.stepsPerFrame);
  demo.dumpPath = options.dumpPath;
  demo.vsync = !options.noVsync;
  demo.msaaSamples = options.msaaSamples;
  parseImageSize(options.size, demo.width, demo.height);  // checked by imageSizeValidator

  const std::string scenePath = options.scenePath.empty() ? defaultScenePath(demo.scenesDirectory) : options.scenePath;
  drape_scene::SceneResult loaded = drape_scene::loadSceneFile(scenePath);
  if (!loaded.ok()) {
    printError(loaded.error);
    return kExitBadInput;
  }
  // Checked before the window opens, so a typo in the path costs nothing.
  if (options.dumpGiven && !outputPathUsable("--dump", options.dumpPath)) return kExitBadInput;

  const drape_demo::DemoOutcome outcome = drape_demo::runDemo(demo, std::move(*loaded.scene));
  switch (outcome.end) {
    case drape_demo::DemoEnd::NoDisplay:
      return renderInstead(options, demo, scenePath, outcome.message);
    case drape_demo::DemoEnd::RunFailed:
      if (options.reportFps) printReport(outcome.report);
      printError(outcome.message);
      return kExitRunFailed;
    case drape_demo::DemoEnd::Closed:
      break;
  }
  if (options.reportFps) printReport(outcome.report);
  return kExitOk;
}

}  // namespace

Command addDemoCommand(CLI::App& program) {
  auto options = std::make_shared<DemoCommandOptions>();
  CLI::App* parser = program.add_subcommand(
      "demo", "Open the interactive window on a scene (default scenes/hanging.json); without a display, render it to " +
                  std::string(kFallbackVideo));
  parser->add_option("scene", options->scenePath, "Scene file (JSON); default: hanging.json of the scenes directory");
  parser->add_option("--frames", options->frames, "Exit after N frames (default: when the window is closed)")
      ->check(wholeNumberValidator(kMaxFrames, "N"));
  parser->add_option("--autofire", options->autofireSeconds, "Fire every cannon each SECONDS of simulated time")
      ->check(secondsValidator());
  parser
      ->add_option("--steps-per-frame", options->stepsPerFrame,
                   "Deterministic mode: exactly K steps every frame instead of following the wall clock")
      ->check(wholeNumberValidator(kMaxStepsPerFrame, "K"));
  CLI::Option* dump =
      parser->add_option("--dump", options->dumpPath, "On exit, write the state to FILE (as `drape run --dump`)");
  parser->add_option("--size", options->size, "Window size WxH (default 1280x720)")->check(imageSizeValidator());
  parser
      ->add_option("--msaa", options->msaaSamples,
                   "Anti-aliasing samples per pixel: 0 (off), 2, 4 or 8 (default 4; 0 with a software rasteriser)")
      ->check(CLI::IsMember({0, 2, 4, 8}));
  parser->add_flag("--no-vsync", options->noVsync, "Do not wait for the display's refresh (for benchmarks)");
  parser->add_flag("--report-fps", options->reportFps, "On exit, print one line with frames per second and more");
  return {parser, [options, dump] {
            options->dumpGiven = dump->count() > 0;
            return runDemoCommand(*options);
          }};
}

}  // namespace drape_cli
