#pragma once
/// \file render_job.h
/// Rendering a scene offscreen to PNG frames or an MP4 file: what `drape render` does, also used by
/// `drape demo` when there is no display.

#include <string>

namespace drape_cli {

/// One offscreen rendering of a scene.
struct RenderJob {
  std::string scenePath;  ///< scene file (JSON)
  int frames = 300;       ///< frames to render; the simulation advances one frame time between them
  int width = 1280;       ///< pixels
  int height = 720;       ///< pixels
  /// FILE.mp4 (encoded by ffmpeg), FILE.png (the last frame) or DIR/ (frame_00000.png, ...).
  std::string out;
};

/// Validates the job (scene, size, output path: exit status 2 with a message naming the field) and
/// renders it. Returns the exit status.
int runRenderJob(const RenderJob& job);

}  // namespace drape_cli
