/// \file offscreen.cpp
/// EGL surfaceless context (Mesa's EGL_PLATFORM_SURFACELESS_MESA) and a render target in it. The
/// platform display needs no X server or GPU: Mesa picks llvmpipe when there is no device.

#include "drape_render/offscreen.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <string>

#include "drape_render/render_target.h"

namespace drape_render {

struct OffscreenTarget::State {
  std::string error;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::unique_ptr<RenderTarget> target;  // made once the context is current

  bool createContext();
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
  if (epoxy_gl_version() < 33) {
    error = "OpenGL 3.3 is needed; the context has " + std::to_string(epoxy_gl_version() / 10) + "." +
            std::to_string(epoxy_gl_version() % 10);
    return false;
  }
  return true;
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples) : state_(std::make_unique<State>()) {
  if (width <= 0 || height <= 0) {
    state_->error = "the image size must be positive";
    return;
  }
  if (!state_->createContext()) return;
  state_->target = std::make_unique<RenderTarget>();
  state_->error = state_->target->resize(width, height, samples);
}

OffscreenTarget::~OffscreenTarget() {
  State& s = *state_;
  s.target.reset();  // its GL objects go while the context is still current
  if (s.context != EGL_NO_CONTEXT) {
    eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(s.display, s.context);
  }
  if (s.display != EGL_NO_DISPLAY) eglTerminate(s.display);
}

const std::string& OffscreenTarget::error() const { return state_->error; }
int OffscreenTarget::width() const { return state_->target ? state_->target->width() : 0; }
int OffscreenTarget::height() const { return state_->target ? state_->target->height() : 0; }
RenderTarget& OffscreenTarget::target() { return *state_->target; }
void OffscreenTarget::bind() { state_->target->bind(); }
void OffscreenTarget::read(Image& out) { state_->target->read(out); }
void OffscreenTarget::finish() { glFinish(); }

}  // namespace drape_render
