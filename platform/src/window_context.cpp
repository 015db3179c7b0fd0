#include "sosvr/platform/window_context.hpp"

#include <utility>

#include <EGL/eglext.h>

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

WindowContext WindowContext::create(const WindowOptions& options, const ContextOptions& contextOptions) {
  WindowContext out;
  out.connection_ = X11Connection::open(options.display);
  out.display_ = EglDisplay::openX11(out.connection_.native());
  const EGLDisplay dpy = out.display_.handle();
  if (!eglBindAPI(EGL_OPENGL_ES_API)) throwEglError("eglBindAPI(EGL_OPENGL_ES_API)");
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_WINDOW_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, configAttribs, &config, 1, &count)) throwEglError("eglChooseConfig");
  if (count == 0) throw EglError("eglChooseConfig: no RGB8 window config with EGL_OPENGL_ES3_BIT on this X display");
  EGLint visual = 0;
  if (!eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &visual)) throwEglError("eglGetConfigAttrib(EGL_NATIVE_VISUAL_ID)");
  out.window_ = X11Window::create(out.connection_, static_cast<unsigned long>(visual), options);

  const bool canAskDebug = out.display_.majorVersion() > 1 || out.display_.minorVersion() >= 5;
  EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE, EGL_NONE, EGL_NONE};
  if (contextOptions.debug && canAskDebug) {
    contextAttribs[4] = EGL_CONTEXT_OPENGL_DEBUG;
    contextAttribs[5] = EGL_TRUE;
  }
  out.context_ = eglCreateContext(dpy, config, EGL_NO_CONTEXT, contextAttribs);
  if (out.context_ == EGL_NO_CONTEXT) throwEglError("eglCreateContext(GLES 3.0)");
  auto createPlatformSurface = reinterpret_cast<PFNEGLCREATEPLATFORMWINDOWSURFACEEXTPROC>(
      eglGetProcAddress("eglCreatePlatformWindowSurfaceEXT"));
  unsigned long nativeWindow = out.window_.native();
  out.surface_ = out.display_.kind() == DisplayKind::X11 && createPlatformSurface
                     ? createPlatformSurface(dpy, config, &nativeWindow, nullptr)
                     : eglCreateWindowSurface(dpy, config, static_cast<EGLNativeWindowType>(nativeWindow), nullptr);
  if (out.surface_ == EGL_NO_SURFACE) throwEglError("eglCreateWindowSurface");
  out.makeCurrent();
  return out;
}

void WindowContext::makeCurrent() const {
  if (!eglMakeCurrent(display_.handle(), surface_, surface_, context_)) throwEglError("eglMakeCurrent(window)");
}

void WindowContext::swapBuffers() const {
  if (!eglSwapBuffers(display_.handle(), surface_)) throwEglError("eglSwapBuffers");
}

void WindowContext::setSwapInterval(int interval) const {
  if (!eglSwapInterval(display_.handle(), interval)) throwEglError("eglSwapInterval");
}

WindowContext::WindowContext(WindowContext&& other) noexcept
    : connection_(std::move(other.connection_)),
      window_(std::move(other.window_)),
      display_(std::move(other.display_)),
      context_(std::exchange(other.context_, EGL_NO_CONTEXT)),
      surface_(std::exchange(other.surface_, EGL_NO_SURFACE)) {}

WindowContext& WindowContext::operator=(WindowContext&& other) noexcept {
  if (this != &other) {
    reset();
    connection_ = std::move(other.connection_);
    window_ = std::move(other.window_);
    display_ = std::move(other.display_);
    context_ = std::exchange(other.context_, EGL_NO_CONTEXT);
    surface_ = std::exchange(other.surface_, EGL_NO_SURFACE);
  }
  return *this;
}

WindowContext::~WindowContext() { reset(); }

void WindowContext::reset() noexcept {
  if (display_) {
    const EGLDisplay dpy = display_.handle();
    if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_) eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(dpy, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(dpy, context_);
  }
  surface_ = EGL_NO_SURFACE;
  context_ = EGL_NO_CONTEXT;
  display_ = EglDisplay();  // eglTerminate before the window and the connection go
  window_ = X11Window();
  connection_ = X11Connection();
}

}  // namespace sosvr::platform
