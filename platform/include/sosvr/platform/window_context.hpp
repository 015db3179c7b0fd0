#pragma once
// A GLES 3.0 context drawing into a window: the X connection, its EGL display, a window with the config's visual,
// the window surface and the context, destroyed in reverse order. The default framebuffer (0) is the window;
// swapBuffers shows it.
#include "sosvr/platform/egl_context.hpp"
#include "sosvr/platform/x11_window.hpp"

namespace sosvr::platform {

class WindowContext : public EglContext {
 public:
  WindowContext() = default;
  WindowContext(WindowContext&& other) noexcept = default;
  WindowContext& operator=(WindowContext&& other) noexcept;
  ~WindowContext();

  /// Opens the display, creates the window and a GLES 3.0 context current on this thread. Throws WindowError or
  /// EglError naming what failed.
  static WindowContext create(const WindowOptions& options, const ContextOptions& context = {});

  /// Presents the back buffer; throws EglError when the surface is gone (the window was destroyed).
  void swapBuffers() const;
  /// 1: wait for the display's vertical blank (a headset's 90 Hz paces the session); 0: do not wait.
  void setSwapInterval(int interval) const;
  X11Window& window() { return window_; }
  const X11Window& window() const { return window_; }
  const X11Connection& connection() const { return connection_; }

 private:
  // The EGL objects (the base) go first, before the window and the connection they live on: see release().
  X11Connection connection_;
  X11Window window_;
};

}  // namespace sosvr::platform
