#pragma once
/// \file offscreen.h
/// Rendering with no display: an EGL surfaceless OpenGL 3.3 core context (Mesa) and a render target
/// (multisampled by default) to draw into, read back as RGB pixels.

#include <cstdint>
#include <memory>
#include <string>

#include "drape_render/image.h"
#include "drape_render/render_target.h"

namespace drape_render {

/// An offscreen OpenGL context with a width x height framebuffer (multisampled, resolved on read).
class OffscreenTarget {
 public:
  /// Creates the context, makes it current on this thread and binds the framebuffer. On failure
  /// error() says why (no EGL, no surfaceless platform, no GL 3.3 core).
  OffscreenTarget(int width, int height, int samples = 4);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  /// Empty when the target is usable; otherwise what went wrong.
  const std::string& error() const;
  int width() const;   ///< pixels
  int height() const;  ///< pixels

  /// The framebuffer drawn into (valid when error() is empty).
  RenderTarget& target();
  /// Binds the framebuffer for drawing (the renderer draws into what is bound).
  void bind();
  /// Resolves the samples and reads the image, top row first, into out (resized only when its size
  /// differs). Leaves the framebuffer bound for drawing.
  void read(Image& out);
  /// Waits until everything drawn so far is finished (glFinish): for timing frames.
  void finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace drape_render
