/// \file render_target.cpp
/// Framebuffer objects: a multisampled one to draw into and a single-sample one to resolve into (when
/// there is no MSAA, the first is single-sample and the second is not needed).

#include "drape_render/render_target.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace drape_render {

struct RenderTarget::State {
  int width = 0, height = 0, samples = -1;
  GLuint drawn = 0, colour = 0, depth = 0;  // drawn into
  GLuint resolved = 0, resolvedColour = 0;  // resolved into (MSAA only)
  std::vector<std::uint8_t> rows;           // bottom-up pixels as GL returns them

  void release() {
    glDeleteFramebuffers(1, &drawn);
    glDeleteFramebuffers(1, &resolved);
    const GLuint buffers[] = {colour, depth, resolvedColour};
    glDeleteRenderbuffers(3, buffers);
    drawn = colour = depth = resolved = resolvedColour = 0;
  }

  /// The framebuffer that holds the single-sample image.
  GLuint image() const { return samples > 0 ? resolved : drawn; }
};

namespace {

GLuint makeRenderbuffer(GLenum format, int width, int height, int samples) {
  GLuint buffer = 0;
  glGenRenderbuffers(1, &buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, buffer);
  if (samples > 0)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return buffer;
}

bool complete() { return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE; }

}  // namespace

RenderTarget::RenderTarget() : state_(std::make_unique<State>()) {}

RenderTarget::~RenderTarget() { state_->release(); }

std::string RenderTarget::resize(int width, int height, int samples) {
  State& s = *state_;
  GLint maxSamples = 0, maxSize = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  samples = samples <= 1 ? 0 : std::min(samples, static_cast<int>(maxSamples));
  if (width <= 0 || height <= 0) return "the image size must be positive";
  if (width > maxSize || height > maxSize)
    return "the image is larger than the renderer's limit of " + std::to_string(maxSize) + " pixels";
  if (width == s.width && height == s.height && samples == s.samples) return "";
  s.release();
  s.width = width;
  s.height = height;
  s.samples = samples;
  s.colour = makeRenderbuffer(GL_RGBA8, width, height, samples);
  s.depth = makeRenderbuffer(GL_DEPTH_COMPONENT24, width, height, samples);
  glGenFramebuffers(1, &s.drawn);
  glBindFramebuffer(GL_FRAMEBUFFER, s.drawn);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.colour);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.depth);
  if (!complete()) return "the framebuffer is incomplete";
  if (samples > 0) {
    s.resolvedColour = makeRenderbuffer(GL_RGBA8, width, height, 0);
    glGenFramebuffers(1, &s.resolved);
    glBindFramebuffer(GL_FRAMEBUFFER, s.resolved);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.resolvedColour);
    if (!complete()) return "the resolve framebuffer is incomplete";
  }
  bind();
  return "";
}

int RenderTarget::width() const { return state_->width; }
int RenderTarget::height() const { return state_->height; }
int RenderTarget::samples() const { return std::max(state_->samples, 0); }

void RenderTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, state_->drawn);
  glViewport(0, 0, state_->width, state_->height);
}

void RenderTarget::copyTo(unsigned framebuffer) {
  const State& s = *state_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.drawn);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

void RenderTarget::read(Image& out) {
  State& s = *state_;
  if (s.samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, s.drawn);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolved);
    glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.image());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const std::size_t rowBytes = std::size_t(s.width) * 3;
  s.rows.resize(rowBytes * s.height);
  glReadPixels(0, 0, s.width, s.height, GL_RGB, GL_UNSIGNED_BYTE, s.rows.data());
  out.width = s.width;
  out.height = s.height;
  out.pixels.resize(s.rows.size());
  // GL's first row is the bottom one; images start at the top.
  for (int y = 0; y < s.height; ++y)
    std::memcpy(out.pixels.data() + rowBytes * y, s.rows.data() + rowBytes * (s.height - 1 - y), rowBytes);
  bind();
}

}  // namespace drape_render
