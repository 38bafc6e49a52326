/// \file render_job.cpp
/// Offscreen rendering of a scene: simulate, draw each frame with drape_render into an EGL target, and
/// hand the pixels to a sink (one PNG, a directory of PNGs, or ffmpeg for an MP4). Every sink writes
/// to a temporary name first and renames at the end, so a failed run leaves nothing half-written.

#include "render_job.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "cloth_surfaces.h"
#include "collider_shapes.h"
#include "command.h"
#include "drape/world.h"
#include "drape_render/camera.h"
#include "drape_render/image.h"
#include "drape_render/offscreen.h"
#include "drape_render/renderer.h"
#include "drape_scene/output_file.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"

namespace drape_cli {
namespace {

namespace fs = std::filesystem;

/// Videos play at the scene's rate up to this many frames per second; finer steps are grouped.
constexpr double kVideoFramesPerSecond = 60.0;

/// Where rendered frames go.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Prepares the output; "" or what failed.
  virtual std::string begin() = 0;
  /// Takes frame `index` (from 0); "" or what failed.
  virtual std::string write(const drape_render::Image& frame, int index) = 0;
  /// Puts the output in place; "" or what failed.
  virtual std::string finish() = 0;
  /// Removes whatever begin() and write() left, after a failure.
  virtual void abandon() = 0;
};

std::string temporarySibling(const std::string& path) {
  const fs::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
}

/// FILE.png: the last frame.
class PngFileSink final : public FrameSink {
 public:
  explicit PngFileSink(std::string path) : path_(std::move(path)) {}
  std::string begin() override { return ""; }
  std::string write(const drape_render::Image& frame, int) override {
    last_ = frame;
    return "";
  }
  std::string finish() override {
    const std::string png = drape_render::encodePng(last_);
    if (png.empty()) return path_ + ": cannot encode the PNG image";
    return drape_scene::writeFileAtomically(path_, png);
  }
  void abandon() override {}

 private:
  std::string path_;
  drape_render::Image last_;
};

/// DIR/: frame_00000.png, frame_00001.png, ... written into a temporary sibling directory, which
/// replaces DIR at the end (DIR may exist only if it is empty).
class PngDirectorySink final : public FrameSink {
 public:
  explicit PngDirectorySink(const std::string& directory)
      : directory_(fs::path(directory).lexically_normal().string()) {
    while (!directory_.empty() && directory_.back() == '/' && directory_.size() > 1) directory_.pop_back();
    partial_ = temporarySibling(directory_);
  }
  std::string begin() override {
    std::error_code error;
    if (!fs::create_directory(partial_, error))
      return partial_ + ": cannot create the directory (" + error.message() + ")";
    return "";
  }
  std::string write(const drape_render::Image& frame, int index) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", index);
    const std::string png = drape_render::encodePng(frame);
    if (png.empty()) return std::string(name) + ": cannot encode the PNG image";
    return drape_scene::writeFileAtomically((fs::path(partial_) / name).string(), png);
  }
  std::string finish() override {
    std::error_code error;
    if (fs::is_directory(directory_, error)) fs::remove(directory_, error);  // only succeeds when empty
    fs::rename(partial_, directory_, error);
    if (error) return directory_ + ": cannot put the frames in place (" + error.message() + ")";
    return "";
  }
  void abandon() override {
    std::error_code error;
    fs::remove_all(partial_, error);
  }

 private:
  std::string directory_;
  std::string partial_;
};

/// Quotes a path for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// FILE.mp4: raw RGB frames piped into ffmpeg (H.264, yuv420p so that every player opens it).
class Mp4Sink final : public FrameSink {
 public:
  Mp4Sink(std::string path, int width, int height, double framesPerSecond)
      : path_(std::move(path)),
        partial_(temporarySibling(path_) + ".mp4"),
        width_(width),
        height_(height),
        framesPerSecond_(framesPerSecond) {}
  ~Mp4Sink() override {
    if (pipe_ != nullptr) pclose(pipe_);
  }
  std::string begin() override {
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0)
      return "ffmpeg is not installed (apt-get install ffmpeg)";
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.6g", framesPerSecond_);
    const std::string command = "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(width_) +
                                "x" + std::to_string(height_) + " -r " + rate +
                                " -i - -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p"
                                " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -movflags +faststart -f mp4 " +
                                shellQuoted(partial_);
    pipe_ = popen(command.c_str(), "w");
    if (pipe_ == nullptr) return "cannot start ffmpeg";
    return "";
  }
  std::string write(const drape_render::Image& frame, int) override {
    if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), pipe_) != frame.pixels.size())
      return "ffmpeg stopped taking frames";
    return "";
  }
  std::string finish() override {
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0) return "ffmpeg failed to encode " + path_;
    std::error_code error;
    fs::rename(partial_, path_, error);
    if (error) return path_ + ": cannot put the video in place (" + error.message() + ")";
    return "";
  }
  void abandon() override {
    if (pipe_ != nullptr) pclose(pipe_);
    pipe_ = nullptr;
    std::error_code error;
    fs::remove(partial_, error);
  }

 private:
  std::string path_;
  std::string partial_;
  int width_, height_;
  double framesPerSecond_;
  std::FILE* pipe_ = nullptr;
};

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool namesDirectory(const std::string& out) {
  std::error_code error;
  return endsWith(out, "/") || fs::is_directory(out, error);
}

/// "" when out can take the frames; otherwise what is wrong (reported as "--out: ...").
std::string checkOutput(const std::string& out) {
  if (out.empty()) return "expected FILE.mp4, FILE.png or DIR/, got an empty path";
  if (namesDirectory(out)) {
    std::error_code error;
    const fs::path directory = fs::path(out).lexically_normal();
    if (fs::is_directory(directory, error) && !fs::is_empty(directory, error))
      return out + ": the directory is not empty (frames go into a new or empty directory)";
    std::string trimmed = directory.string();
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    // The frames are first written to a sibling directory, so the parent must accept new entries.
    return drape_scene::checkOutputPath(trimmed + ".probe");
  }
  if (!endsWith(out, ".mp4") && !endsWith(out, ".png"))
    return "expected FILE.mp4, FILE.png or DIR/ (a directory), got '" + out + "'";
  return drape_scene::checkOutputPath(out);
}

std::unique_ptr<FrameSink> makeSink(const RenderJob& job, double framesPerSecond) {
  if (namesDirectory(job.out)) return std::make_unique<PngDirectorySink>(job.out);
  if (endsWith(job.out, ".png")) return std::make_unique<PngFileSink>(job.out);
  return std::make_unique<Mp4Sink>(job.out, job.width, job.height, framesPerSecond);
}

/// Steps per video frame: one, unless the scene's step is much shorter than a 60 fps frame.
int stepsPerFrame(double timestep) { return std::max(1, int(std::lround(1.0 / (kVideoFramesPerSecond * timestep)))); }

/// Simulates and renders every frame into the sink. Returns the exit status.
int renderFrames(const RenderJob& job, const drape_scene::Scene& scene, FrameSink& sink) {
  using Clock = std::chrono::steady_clock;
  drape_render::OffscreenTarget target(job.width, job.height);
  if (!target.error().empty()) {
    printError("cannot render offscreen: " + target.error());
    return kExitRunFailed;
  }
  drape_render::Renderer renderer;
  if (!renderer.error().empty()) {
    printError("cannot render: " + renderer.error());
    return kExitRunFailed;
  }
  renderer.setClothSurfaces(drape_demo::clothSurfaces(scene));
  renderer.setColliderShapes(drape_demo::colliderShapes(scene));
  drape_scene::SceneWorld sceneWorld = drape_scene::buildWorld(scene);
  drape::World& world = sceneWorld.world;
  const drape_render::Camera camera =
      scene.camera ? drape_render::Camera{scene.camera->position, scene.camera->target, scene.camera->fov}
                   : drape_render::frameWorld(world);
  const int steps = stepsPerFrame(double{scene.world.timestep});
  drape_render::Image frame;
  double simulateSeconds = 0.0, renderSeconds = 0.0;
  for (int index = 0; index < job.frames; ++index) {
    const Clock::time_point start = Clock::now();
    for (int s = 0; s < steps; ++s) {
      if ((drape_scene::stepScene(sceneWorld).flags & drape::kStepNonFinite) != 0) {
        printError("frame " + std::to_string(index) + ": the simulation state became non-finite; nothing written");
        return kExitRunFailed;
      }
    }
    const Clock::time_point simulated = Clock::now();
    target.bind();
    renderer.draw(world, camera, job.width, job.height);
    target.read(frame);
    const std::string error = sink.write(frame, index);
    if (!error.empty()) {
      printError(error);
      return kExitRunFailed;
    }
    simulateSeconds += std::chrono::duration<double>(simulated - start).count();
    renderSeconds += std::chrono::duration<double>(Clock::now() - simulated).count();
  }
  std::printf("render: %d frames %dx%d, %.3f s simulated, renderer \"%s\", simulate_s=%.3f render_s=%.3f\n", job.frames,
              job.width, job.height, world.time(), drape_render::Renderer::rendererName().c_str(), simulateSeconds,
              renderSeconds);
  return kExitOk;
}

}  // namespace

int runRenderJob(const RenderJob& job) {
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(job.scenePath);
  if (!loaded.ok()) {
    printError(loaded.error);
    return kExitBadInput;
  }
  const std::string problem = checkOutput(job.out);
  if (!problem.empty()) {
    printError("--out: " + problem);
    return kExitBadInput;
  }
  const double timestep = double{loaded.scene->world.timestep};
  const std::unique_ptr<FrameSink> sink = makeSink(job, 1.0 / (timestep * stepsPerFrame(timestep)));
  // A dead ffmpeg must surface as a write error, not kill the program.
  std::signal(SIGPIPE, SIG_IGN);
  std::string error = sink->begin();
  int status = error.empty() ? renderFrames(job, *loaded.scene, *sink) : kExitRunFailed;
  if (status == kExitOk) error = sink->finish();
  if (!error.empty()) {
    printError(error);
    status = kExitRunFailed;
  }
  if (status != kExitOk) sink->abandon();
  if (status == kExitOk) std::printf("render: wrote %s\n", job.out.c_str());
  return status;
}

}  // namespace drape_cli
