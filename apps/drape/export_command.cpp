/// \file export_command.cpp
/// `drape export`: simulates a scene headless and writes its cloths' animation for other tools: an
/// OBJ file per frame, or a PC2 point cache with its rest mesh (drape_mesh/animation_export.h).

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "command.h"
#include "drape/world.h"
#include "drape_mesh/animation_export.h"
#include "drape_scene/output_file.h"
#include "drape_scene/scene_file.h"
#include "drape_scene/scene_world.h"
#include "number_options.h"

namespace drape_cli {
namespace {

constexpr std::int64_t kDefaultSteps = 600;
constexpr std::int64_t kMaxSteps = std::int64_t{1} << 32;
/// Most frames kept in memory before writing (the whole animation is written at the end, so a
/// failed run leaves nothing half-written).
constexpr std::int64_t kMaxFrames = 100000;

enum class ExportFormat { ObjSequence, PointCache, Gltf };

struct ExportOptions {
  std::string scenePath;
  std::string outPath;
  std::int64_t steps = 0;  // 0: not given
  double seconds = 0.0;    // 0: not given
  double fps = 0.0;        // 0: one frame per step
  double from = 0.0;       // seconds
  double to = -1.0;        // seconds; < 0: the end
  int threads = 0;
  bool stepped = false;  // glTF: hold each frame instead of blending to the next
};

/// The spheres' paths, frame by frame (for glTF): a track per sphere that was ever live.
class SphereTracks {
 public:
  void record(const drape::World& world, std::size_t frame) {
    live_.resize(static_cast<std::size_t>(world.liveSphereCount()));
    live_.resize(static_cast<std::size_t>(world.liveSpheres(live_)));
    for (const drape::SphereId id : live_) {
      const std::uint64_t key = (std::uint64_t{id.index} << 32) | id.generation;
      auto [it, added] = trackOf_.emplace(key, tracks_.size());
      const drape::SphereState state = world.sphere(id);
      if (added) {
        drape_mesh::SphereTrack& track = tracks_.emplace_back();
        track.radius = state.radius;
        for (std::size_t k = 0; k < frame; ++k) {  // hidden where it will appear
          track.positions.insert(track.positions.end(), {state.position.x, state.position.y, state.position.z});
          track.present.push_back(0);
        }
      }
      drape_mesh::SphereTrack& track = tracks_[it->second];
      track.positions.insert(track.positions.end(), {state.position.x, state.position.y, state.position.z});
      track.present.push_back(1);
    }
    // A track not live now stays hidden where it was last.
    for (drape_mesh::SphereTrack& track : tracks_) {
      if (track.present.size() == frame + 1) continue;
      const std::size_t last = track.positions.size() - 3;
      track.positions.insert(track.positions.end(),
                             {track.positions[last], track.positions[last + 1], track.positions[last + 2]});
      track.present.push_back(0);
    }
  }
  std::vector<drape_mesh::SphereTrack> tracks() && { return std::move(tracks_); }

 private:
  std::vector<drape::SphereId> live_;
  std::map<std::uint64_t, std::size_t> trackOf_;
  std::vector<drape_mesh::SphereTrack> tracks_;
};

/// Whether a cloth of the scene can tear (some family has a tear threshold).
bool canTear(const drape_scene::NamedCloth& cloth) {
  for (const drape::ConstraintKind kind :
       {drape::ConstraintKind::Structural, drape::ConstraintKind::Shear, drape::ConstraintKind::Bend}) {
    const drape::ConstraintParams& params = cloth.params(kind);
    if (params.enabled && params.tears()) return true;
  }
  return false;
}

/// A cloth that can tear changes its triangles and particles as it runs, and the formats keep one
/// topology for all frames: its surface has three vertices of its own per triangle as built
/// (`torn[c]`, the world's triangles before the first step), each following its corner's particle
/// or the copy of it that the triangle has now; a dropped triangle shrinks to a point. A grid's
/// corners have its UVs; a mesh cloth that can tear has none.
void tornSurface(const drape::ClothView& view, std::vector<std::uint32_t>& built, drape_mesh::Surface& surface) {
  built.assign(view.triangles.begin(), view.triangles.end());
  surface.vertexCount = static_cast<std::uint32_t>(built.size());
  surface.triangles.resize(built.size());
  std::iota(surface.triangles.begin(), surface.triangles.end(), 0u);
  if (view.resolutionU == 0) return;
  const auto nu = static_cast<std::uint32_t>(view.resolutionU);
  for (std::uint32_t v : built) {
    surface.cornerUvs.push_back(static_cast<float>(v % nu) / static_cast<float>(view.resolutionU - 1));
    surface.cornerUvs.push_back(1.0f - static_cast<float>(v / nu) / static_cast<float>(view.resolutionV - 1));
  }
}

/// Each cloth as an export surface: a mesh cloth in its file's vertex order with its file's UVs; a
/// grid in its particle order, with UVs (i / (nu - 1), 1 - j / (nv - 1)); a cloth that can tear as
/// tornSurface says, with its triangles as built in torn[c] (empty for the others).
std::vector<drape_mesh::Surface> surfacesOf(const drape_scene::Scene& scene, const drape_scene::SceneWorld& built,
                                            std::vector<std::vector<std::uint32_t>>& torn) {
  std::vector<drape_mesh::Surface> surfaces;
  torn.assign(scene.cloths.size(), {});
  for (std::size_t c = 0; c < scene.cloths.size(); ++c) {
    const drape_scene::NamedCloth& cloth = scene.cloths[c];
    const drape::ClothView view = built.world.cloth(built.cloths[c]);
    drape_mesh::Surface& surface = surfaces.emplace_back();
    surface.name = cloth.name;
    if (canTear(cloth)) {
      tornSurface(view, torn[c], surface);
      continue;
    }
    surface.vertexCount = static_cast<std::uint32_t>(view.vertexParticle.size());
    if (cloth.mesh) {
      surface.triangles = cloth.mesh->def.triangles;
      surface.cornerUvs = cloth.mesh->cornerUvs;
      continue;
    }
    surface.triangles.assign(view.triangles.begin(), view.triangles.end());
    const auto nu = static_cast<std::uint32_t>(view.resolutionU);
    for (std::uint32_t v : surface.triangles) {
      surface.cornerUvs.push_back(static_cast<float>(v % nu) / static_cast<float>(view.resolutionU - 1));
      surface.cornerUvs.push_back(1.0f - static_cast<float>(v / nu) / static_cast<float>(view.resolutionV - 1));
    }
  }
  return surfaces;
}

/// Where the corners of a cloth that can tear are now (tornSurface): each triangle as built at its
/// corners' particles now, or, dropped, at its first corner's particle as built.
void tornPositions(const drape::ClothView& view, const std::vector<std::uint32_t>& built,
                   std::vector<float>& positions) {
  positions.resize(built.size() * 3);
  for (std::size_t c = 0; c < built.size(); ++c) {
    const std::uint32_t k = built[c - c % 3];
    positions[3 * c] = view.x[k], positions[3 * c + 1] = view.y[k], positions[3 * c + 2] = view.z[k];
  }
  const bool torn = !view.originalTriangle.empty();
  for (std::size_t t = 0; t * 3 < view.triangles.size(); ++t) {
    const std::size_t o = torn ? view.originalTriangle[t] : t;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::uint32_t k = view.triangles[3 * t + corner];
      float* p = &positions[3 * (3 * o + corner)];
      p[0] = view.x[k], p[1] = view.y[k], p[2] = view.z[k];
    }
  }
}

/// Where every cloth's vertices are now; a vertex the library left out stays where it was defined.
drape_mesh::Frame frameOf(const drape_scene::Scene& scene, const drape_scene::SceneWorld& built,
                          const std::vector<std::vector<std::uint32_t>>& torn) {
  drape_mesh::Frame frame;
  for (std::size_t c = 0; c < scene.cloths.size(); ++c) {
    const drape::ClothView view = built.world.cloth(built.cloths[c]);
    std::vector<float>& positions = frame.emplace_back();
    if (!torn[c].empty()) {
      tornPositions(view, torn[c], positions);
      continue;
    }
    for (std::size_t v = 0; v < view.vertexParticle.size(); ++v) {
      const std::uint32_t k = view.vertexParticle[v];
      if (k == drape::kNoParticle) {
        const drape::Vec3 rest = scene.cloths[c].mesh->def.positions[v];
        positions.insert(positions.end(), {rest.x, rest.y, rest.z});
      } else {
        positions.insert(positions.end(), {view.x[k], view.y[k], view.z[k]});
      }
    }
  }
  return frame;
}

/// A progress bar on stderr, drawn only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(std::int64_t total) : total_(total), shown_(isatty(STDERR_FILENO) == 1) {}
  void update(std::int64_t done) {
    if (!shown_) return;
    const int percent = static_cast<int>(100 * done / std::max<std::int64_t>(1, total_));
    if (percent == last_) return;
    last_ = percent;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\rexport: [%s%s] %3d%%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), ' ').c_str(), percent);
    if (done >= total_) std::fputc('\n', stderr);
  }

 private:
  std::int64_t total_;
  bool shown_;
  int last_ = -1;
};

/// "DIR/name_0042.obj" for frame 42 of DIR/name.obj.
std::string sequencePath(const std::filesystem::path& out, std::int64_t frame) {
  char number[32];
  std::snprintf(number, sizeof number, "_%04lld", static_cast<long long>(frame));
  return (out.parent_path() / (out.stem().string() + number + out.extension().string())).string();
}

int writeFiles(const ExportOptions& options, ExportFormat format, drape_mesh::AnimationScene& animation,
               std::int64_t firstFrame, double fps) {
  const std::vector<drape_mesh::Surface>& surfaces = animation.surfaces;
  const std::vector<drape_mesh::Frame>& frames = animation.frames;
  auto write = [](const std::string& path, const std::string& bytes) {
    const std::string error = drape_scene::writeFileAtomically(path, bytes);
    if (!error.empty()) printError(error);
    return error.empty();
  };
  const std::filesystem::path out(options.outPath);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps);
  if (format == ExportFormat::Gltf) {
    if (!write(options.outPath, drape_mesh::glbBytes(animation))) return kExitRunFailed;
    std::printf("export: %zu frames at %s fps, %zu spheres, to %s\n", frames.size(), rate, animation.spheres.size(),
                options.outPath.c_str());
    return kExitOk;
  }
  if (format == ExportFormat::PointCache) {
    const std::string rest = (out.parent_path() / (out.stem().string() + ".obj")).string();
    if (!write(rest, drape_mesh::objText(surfaces, frames.front(),
                                         "rest mesh of " + out.filename().string() + " (drape export)")) ||
        !write(options.outPath, drape_mesh::pc2Bytes(frames, static_cast<float>(firstFrame))))
      return kExitRunFailed;
    std::printf("export: %zu frames at %s fps to %s and %s\n", frames.size(), rate, options.outPath.c_str(),
                rest.c_str());
    return kExitOk;
  }
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::int64_t frame = firstFrame + static_cast<std::int64_t>(k);
    const std::string comment = "frame " + std::to_string(frame) + " at " + rate + " fps (drape export)";
    if (!write(sequencePath(out, frame), drape_mesh::objText(surfaces, frames[k], comment))) return kExitRunFailed;
  }
  std::printf("export: %zu frames at %s fps to %s .. %s\n", frames.size(), rate, sequencePath(out, firstFrame).c_str(),
              sequencePath(out, firstFrame + static_cast<std::int64_t>(frames.size()) - 1).c_str());
  return kExitOk;
}

int exportScene(const ExportOptions& options) {
  const std::string extension = std::filesystem::path(options.outPath).extension().string();
  if (extension != ".obj" && extension != ".pc2" && extension != ".glb") {
    printError("--out: expected a file ending in .obj (one file per frame), .pc2 (a point cache) or .glb (glTF), got " +
               options.outPath);
    return kExitBadInput;
  }
  const ExportFormat format = extension == ".obj"   ? ExportFormat::ObjSequence
                              : extension == ".pc2" ? ExportFormat::PointCache
                                                    : ExportFormat::Gltf;
  const drape_scene::SceneResult loaded = drape_scene::loadSceneFile(options.scenePath);
  if (!loaded.ok()) {
    printError(loaded.error);
    return kExitBadInput;
  }
  const drape_scene::Scene& scene = *loaded.scene;
  if (scene.cloths.empty()) {
    printError(options.scenePath + ": the scene has no cloth to export");
    return kExitBadInput;
  }
  if (!outputPathUsable("--out", options.outPath)) return kExitBadInput;
  const double timestep = scene.world.timestep;
  const std::int64_t steps = options.steps > 0     ? options.steps
                             : options.seconds > 0 ? stepsForSeconds(options.seconds, timestep, kMaxSteps)
                                                   : kDefaultSteps;
  if (steps > kMaxSteps) {
    printError("--seconds: more than " + std::to_string(kMaxSteps) + " steps");
    return kExitBadInput;
  }
  const double fps = options.fps > 0.0 ? options.fps : 1.0 / timestep;
  const double end = options.to >= 0.0 ? options.to : static_cast<double>(steps) * timestep;
  if (end < options.from) {
    printError("--to: expected a time >= --from");
    return kExitBadInput;
  }
  // Frame k is the state at the first step at or after time k / fps (frame 0: the start).
  const auto firstFrame = static_cast<std::int64_t>(std::ceil(options.from * fps - 1e-9));
  const auto lastFrame =
      static_cast<std::int64_t>(std::floor(std::min(end, static_cast<double>(steps) * timestep) * fps + 1e-9));
  if (lastFrame < firstFrame) {
    printError("--from: no frame falls between --from and the end of the run");
    return kExitBadInput;
  }
  if (lastFrame - firstFrame + 1 > kMaxFrames) {
    printError("--fps: more than " + std::to_string(kMaxFrames) + " frames; export fewer, or a shorter range");
    return kExitBadInput;
  }
  drape_scene::SceneWorld built = drape_scene::buildWorld(scene);
  built.world.setThreads(options.threads);
  drape_mesh::AnimationScene animation;
  std::vector<std::vector<std::uint32_t>> torn;  // the triangles as built of each cloth that can tear
  animation.surfaces = surfacesOf(scene, built, torn);
  animation.hasGround = scene.world.ground.has_value();
  if (scene.world.ground) animation.groundHeight = scene.world.ground->height;
  animation.stepped = options.stepped;
  std::vector<drape_mesh::Frame>& frames = animation.frames;
  SphereTracks spheres;
  std::int64_t next = firstFrame;
  Progress progress(steps);
  for (std::int64_t step = 0; step <= steps && next <= lastFrame; ++step) {
    if (step > 0 && (drape_scene::stepScene(built).flags & drape::kStepNonFinite) != 0) {
      printError("step " + std::to_string(step) + ": the simulation state became non-finite; nothing written");
      return kExitRunFailed;
    }
    const double now = static_cast<double>(step) * timestep;
    while (next <= lastFrame && static_cast<double>(next) / fps <= now + 1e-9 * std::max(1.0, now)) {
      frames.push_back(frameOf(scene, built, torn));
      animation.times.push_back(static_cast<float>(static_cast<double>(next) / fps));
      if (format == ExportFormat::Gltf) spheres.record(built.world, frames.size() - 1);
      ++next;
    }
    progress.update(step);
  }
  progress.update(steps);
  animation.spheres = std::move(spheres).tracks();
  return writeFiles(options, format, animation, firstFrame, fps);
}

}  // namespace

Command addExportCommand(CLI::App& program) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* parser = program.add_subcommand(
      "export", "Simulate a scene and write its animation: FILE.obj (a file per frame), FILE.pc2 or FILE.glb");
  parser->add_option("scene", options->scenePath, "Scene file (JSON) or mesh file")->required();
  parser
      ->add_option("--out", options->outPath,
                   "FILE.obj: FILE_0000.obj, FILE_0001.obj, ...; FILE.pc2: FILE.pc2 and FILE.obj")
      ->required();
  CLI::Option* steps = parser->add_option("--steps", options->steps, "Steps to simulate (default 600)")
                           ->check(wholeNumberValidator(kMaxSteps, "COUNT"));
  CLI::Option* seconds =
      parser->add_option("--seconds", options->seconds, "Seconds to simulate")->check(secondsValidator());
  steps->excludes(seconds);
  parser->add_option("--fps", options->fps, "Frames per second (default: one per step)")
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            const bool whole = end != text.c_str() && *end == '\0';
            return whole && std::isfinite(value) && value > 0.0 && value <= 1e6
                       ? ""
                       : "expected a frame rate from 0 (excluded) to 1e6 frames per second, got '" + text + "'";
          },
          "FPS"));
  parser->add_option("--from", options->from, "First time exported, seconds (default 0)")->check(CLI::Range(0.0, 1e9));
  parser->add_option("--to", options->to, "Last time exported, seconds (default: the end)")
      ->check(CLI::Range(0.0, 1e9));
  parser
      ->add_option("--threads", options->threads,
                   "Threads that step the world (default 0: all cores); results are identical for every count")
      ->check(wholeNumberValidator(drape::kMaxThreads, "T", 0));
  parser->add_flag("--stepped", options->stepped,
                   "glTF: hold each frame until the next (STEP) instead of blending them (LINEAR)");
  return {parser, [options] { return exportScene(*options); }};
}

}  // namespace drape_cli
