#include "sosvr/platform/window_context.hpp"

#include <utility>

#include <EGL/eglext.h>

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

WindowContext WindowContext::create(const WindowOptions& options, const ContextOptions& contextOptions) {
  WindowContext out;
  out.connection_ = X11Connection::open(options.display);
  EglDisplay display = EglDisplay::openX11(out.connection_.native());
  const bool platformX11 = display.kind() == DisplayKind::X11;
  const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_WINDOW_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  const EGLConfig config = out.createContext(std::move(display), configAttribs,
                                             "no RGB8 window config with EGL_OPENGL_ES3_BIT on this X display", contextOptions);
  const EGLDisplay dpy = out.display().handle();
  EGLint visual = 0;
  if (!eglGetConfigAttrib(dpy, config, EGL_NATIVE_VISUAL_ID, &visual)) throwEglError("eglGetConfigAttrib(EGL_NATIVE_VISUAL_ID)");
  out.window_ = X11Window::create(out.connection_, static_cast<unsigned long>(visual), options);
  auto createPlatformSurface = reinterpret_cast<PFNEGLCREATEPLATFORMWINDOWSURFACEEXTPROC>(
      eglGetProcAddress("eglCreatePlatformWindowSurfaceEXT"));
  unsigned long nativeWindow = out.window_.native();
  out.adoptSurface(platformX11 && createPlatformSurface
                       ? createPlatformSurface(dpy, config, &nativeWindow, nullptr)
                       : eglCreateWindowSurface(dpy, config, static_cast<EGLNativeWindowType>(nativeWindow), nullptr),
                   "eglCreateWindowSurface");
  out.makeCurrent();
  return out;
}

void WindowContext::swapBuffers() const {
  if (!eglSwapBuffers(display().handle(), surface())) throwEglError("eglSwapBuffers");
}

void WindowContext::setSwapInterval(int interval) const {
  if (!eglSwapInterval(display().handle(), interval)) throwEglError("eglSwapInterval");
}

WindowContext& WindowContext::operator=(WindowContext&& other) noexcept {
  if (this != &other) {
    release();  // our EGL objects, before the window and the connection they were made on
    connection_ = std::move(other.connection_);
    window_ = std::move(other.window_);
    EglContext::operator=(std::move(other));
  }
  return *this;
}

// The base's destructor would run after the members': eglTerminate must come before the window and the connection go.
WindowContext::~WindowContext() { release(); }

}  // namespace sosvr::platform
