#include "sosvr/platform/egl_context.hpp"

#include <utility>

#include <EGL/eglext.h>

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

HeadlessContext HeadlessContext::create(const ContextOptions& options) {
  HeadlessContext out;
  out.display_ = EglDisplay::openHeadless();
  const EGLDisplay dpy = out.display_.handle();
  const bool surfaceless = out.display_.hasExtension("EGL_KHR_surfaceless_context");

  if (!eglBindAPI(EGL_OPENGL_ES_API)) throwEglError("eglBindAPI(EGL_OPENGL_ES_API)");
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
                                  EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, configAttribs, &config, 1, &count)) throwEglError("eglChooseConfig");
  if (count == 0) throw EglError("eglChooseConfig: no RGBA8 config with EGL_OPENGL_ES3_BIT on this display");

  const bool canAskDebug = out.display_.majorVersion() > 1 || out.display_.minorVersion() >= 5;
  EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                             EGL_NONE, EGL_NONE, EGL_NONE};
  if (options.debug && canAskDebug) {
    contextAttribs[4] = EGL_CONTEXT_OPENGL_DEBUG;
    contextAttribs[5] = EGL_TRUE;
  }
  out.context_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, contextAttribs);
  if (out.context_ == EGL_NO_CONTEXT) throwEglError("eglCreateContext(GLES 3.0)");

  if (!surfaceless) {
    const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    out.surface_ = eglCreatePbufferSurface(dpy, config, pbufferAttribs);
    if (out.surface_ == EGL_NO_SURFACE) throwEglError("eglCreatePbufferSurface");
  }
  out.makeCurrent();
  return out;
}

void HeadlessContext::makeCurrent() const {
  if (!eglMakeCurrent(display_.handle(), surface_, surface_, context_)) throwEglError("eglMakeCurrent");
}

HeadlessContext::HeadlessContext(HeadlessContext&& other) noexcept
    : display_(std::move(other.display_)),
      context_(std::exchange(other.context_, EGL_NO_CONTEXT)),
      surface_(std::exchange(other.surface_, EGL_NO_SURFACE)) {}

HeadlessContext& HeadlessContext::operator=(HeadlessContext&& other) noexcept {
  if (this != &other) {
    reset();
    display_ = std::move(other.display_);
    context_ = std::exchange(other.context_, EGL_NO_CONTEXT);
    surface_ = std::exchange(other.surface_, EGL_NO_SURFACE);
  }
  return *this;
}

HeadlessContext::~HeadlessContext() { reset(); }

void HeadlessContext::reset() noexcept {
  if (!display_) return;
  const EGLDisplay dpy = display_.handle();
  if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_)
    eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(dpy, surface_);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(dpy, context_);
  surface_ = EGL_NO_SURFACE;
  context_ = EGL_NO_CONTEXT;
  display_ = EglDisplay();
}

void* getProcAddress(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

}  // namespace sosvr::platform
