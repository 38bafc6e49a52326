#pragma once
/// \file render_target.h
/// A framebuffer to draw a scene into: colour and depth, multisampled (MSAA) when asked, with a
/// single-sample copy to resolve into. The demo draws into one and copies it to its window, which is
/// how it can switch anti-aliasing while running; OffscreenTarget reads its pixels back.

#include <memory>
#include <string>

#include "drape_render/image.h"

namespace drape_render {

/// Owns GL framebuffer objects of the context current when it was made.
class RenderTarget {
 public:
  RenderTarget();
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  /// Makes the buffers width x height with that many samples per pixel (0 or 1: no MSAA; more is
  /// clamped to what the driver offers), unless they already are. Returns "" or what failed.
  std::string resize(int width, int height, int samples);
  int width() const;    ///< pixels
  int height() const;   ///< pixels
  int samples() const;  ///< samples per pixel in use (0: no MSAA)

  /// Binds the framebuffer for drawing and sets the viewport to it.
  void bind();
  /// Copies the image (resolving the samples) into another framebuffer of the same size: 0 is the
  /// window's. Leaves that framebuffer bound for drawing.
  void copyTo(unsigned framebuffer);
  /// Resolves the samples and reads the image, top row first, into out (resized only when its size
  /// differs). Leaves this target bound for drawing.
  void read(Image& out);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace drape_render
