/// \file offscreen.cpp
/// EGL surfaceless context (Mesa's EGL_PLATFORM_SURFACELESS_MESA) and a multisampled framebuffer.
/// The platform display needs no X server or GPU: Mesa picks llvmpipe when there is no device.

#include "drape_render/offscreen.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace drape_render {

struct OffscreenTarget::State {
  std::string error;
  int width = 0;
  int height = 0;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint multisampled = 0;  // framebuffer drawn into
  GLuint colour = 0, depth = 0;
  GLuint resolved = 0;  // single-sample framebuffer read from
  GLuint resolvedColour = 0;
  std::vector<std::uint8_t> rows;  // bottom-up pixels as GL returns them

  bool createContext();
  bool createFramebuffers(int samples);
};

bool OffscreenTarget::State::createContext() {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay == nullptr) {
    error = "EGL has no eglGetPlatformDisplayEXT (install libegl-dev and libgl1-mesa-dri)";
    return false;
  }
  display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || eglInitialize(display, &major, &minor) == EGL_FALSE) {
    error = "cannot open Mesa's surfaceless EGL display (is libgl1-mesa-dri installed?)";
    display = EGL_NO_DISPLAY;
    return false;
  }
  if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
    error = "EGL cannot bind the desktop OpenGL API";
    return false;
  }
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  // EGL_KHR_no_config_context: a surfaceless context needs no framebuffer configuration.
  context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    error = "EGL cannot create an OpenGL 3.3 core context";
    return false;
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) == EGL_FALSE) {
    error = "EGL cannot make the OpenGL context current";
    return false;
  }
  return true;
}

bool OffscreenTarget::State::createFramebuffers(int samples) {
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  samples = std::clamp(samples, 0, static_cast<int>(maxSamples));

  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &multisampled);
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the multisampled framebuffer is incomplete";
    return false;
  }

  glGenRenderbuffers(1, &resolvedColour);
  glBindRenderbuffer(GL_RENDERBUFFER, resolvedColour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &resolved);
  glBindFramebuffer(GL_FRAMEBUFFER, resolved);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolvedColour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    error = "the resolve framebuffer is incomplete";
    return false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled);
  glViewport(0, 0, width, height);
  return true;
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples) : state_(std::make_unique<State>()) {
  state_->width = width;
  state_->height = height;
  if (width <= 0 || height <= 0) {
    state_->error = "the image size must be positive";
    return;
  }
  if (!state_->createContext()) return;
  if (epoxy_gl_version() < 33) {
    state_->error = "OpenGL 3.3 is needed; the context has " + std::to_string(epoxy_gl_version() / 10) + "." +
                    std::to_string(epoxy_gl_version() % 10);
    return;
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width > maxSize || height > maxSize) {
    state_->error = "the image is larger than the renderer's limit of " + std::to_string(maxSize) + " pixels";
    return;
  }
  state_->createFramebuffers(samples);
}

OffscreenTarget::~OffscreenTarget() {
  State& s = *state_;
  if (s.context != EGL_NO_CONTEXT) {
    glDeleteFramebuffers(1, &s.multisampled);
    glDeleteFramebuffers(1, &s.resolved);
    const GLuint buffers[] = {s.colour, s.depth, s.resolvedColour};
    glDeleteRenderbuffers(3, buffers);
    eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(s.display, s.context);
  }
  if (s.display != EGL_NO_DISPLAY) eglTerminate(s.display);
}

const std::string& OffscreenTarget::error() const { return state_->error; }
int OffscreenTarget::width() const { return state_->width; }
int OffscreenTarget::height() const { return state_->height; }

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, state_->multisampled);
  glViewport(0, 0, state_->width, state_->height);
}

void OffscreenTarget::read(Image& out) {
  State& s = *state_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.multisampled);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.resolved);
  glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.resolved);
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
  glBindFramebuffer(GL_FRAMEBUFFER, s.multisampled);
}

}  // namespace drape_render
