/// \file render_command.cpp
/// `drape render`: renders a scene offscreen (no display needed) to an MP4, a PNG or PNG frames.

#include <memory>
#include <string>

#include "command.h"
#include "image_size.h"
#include "number_options.h"
#include "render_job.h"

namespace drape_cli {
namespace {

/// Most frames one render may take: an hour of video at 60 fps.
constexpr int kMaxFrames = 60 * 60 * 60;

}  // namespace

Command addRenderCommand(CLI::App& program) {
  auto job = std::make_shared<RenderJob>();
  auto size = std::make_shared<std::string>("1280x720");
  CLI::App* parser = program.add_subcommand(
      "render", "Render a scene offscreen to FILE.mp4 (ffmpeg), FILE.png (the last frame) or DIR/ (PNG frames)");
  parser->add_option("scene", job->scenePath, "Scene file (JSON)")->required();
  parser->add_option("--frames", job->frames, "Frames to render, one 60 fps frame apart (default 300)")
      ->check(wholeNumberValidator(kMaxFrames, "COUNT"));
  parser->add_option("--size", *size, "Image size WxH in pixels (default 1280x720)")->check(imageSizeValidator());
  parser->add_option("--out", job->out, "FILE.mp4, FILE.png or DIR/")->required();
  return {parser, [job, size] {
            parseImageSize(*size, job->width, job->height);
            return runRenderJob(*job);
          }};
}

}  // namespace drape_cli
