#include "sosvr/platform/egl_context.hpp"

#include <string>
#include <utility>

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

EGLConfig EglContext::createContext(EglDisplay display, const EGLint* configAttribs, const char* noConfig,
                                    const ContextOptions& options) {
  release();
  display_ = std::move(display);
  const EGLDisplay dpy = display_.handle();
  if (!eglBindAPI(EGL_OPENGL_ES_API)) throwEglError("eglBindAPI(EGL_OPENGL_ES_API)");
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, configAttribs, &config, 1, &count)) throwEglError("eglChooseConfig");
  if (count == 0) throw EglError(std::string("eglChooseConfig: ") + noConfig);
  // EGL 1.4 without EGL_KHR_create_context rejects the debug attribute: ask for it only where EGL knows it.
  const bool canAskDebug = display_.majorVersion() > 1 || display_.minorVersion() >= 5;
  EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE, EGL_NONE, EGL_NONE};
  if (options.debug && canAskDebug) {
    contextAttribs[4] = EGL_CONTEXT_OPENGL_DEBUG;
    contextAttribs[5] = EGL_TRUE;
  }
  context_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, contextAttribs);
  if (context_ == EGL_NO_CONTEXT) throwEglError("eglCreateContext(GLES 3.0)");
  config_ = config;
  return config;
}

void EglContext::adoptSurface(EGLSurface surface, const char* call) {
  if (surface == EGL_NO_SURFACE) throwEglError(call);
  surface_ = surface;
}

void EglContext::makeCurrent() const {
  if (!eglMakeCurrent(display_.handle(), surface_, surface_, context_)) throwEglError("eglMakeCurrent");
}

EglContext::EglContext(EglContext&& other) noexcept
    : display_(std::move(other.display_)),
      config_(std::exchange(other.config_, nullptr)),
      context_(std::exchange(other.context_, EGL_NO_CONTEXT)),
      surface_(std::exchange(other.surface_, EGL_NO_SURFACE)) {}

EglContext& EglContext::operator=(EglContext&& other) noexcept {
  if (this != &other) {
    release();
    display_ = std::move(other.display_);
    config_ = std::exchange(other.config_, nullptr);
    context_ = std::exchange(other.context_, EGL_NO_CONTEXT);
    surface_ = std::exchange(other.surface_, EGL_NO_SURFACE);
  }
  return *this;
}

EglContext::~EglContext() { release(); }

void EglContext::release() noexcept {
  if (display_) {
    const EGLDisplay dpy = display_.handle();
    if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_)
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(dpy, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(dpy, context_);
  }
  surface_ = EGL_NO_SURFACE;
  context_ = EGL_NO_CONTEXT;
  config_ = nullptr;
  display_ = EglDisplay();
}

void* getProcAddress(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

}  // namespace sosvr::platform
