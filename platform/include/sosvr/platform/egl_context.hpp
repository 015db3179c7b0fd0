#pragma once
// A GLES 3.0 context on a headless display, current on the creating thread, with a pbuffer only where the display
// cannot make a context current without a surface.
#include <EGL/egl.h>

#include "sosvr/platform/egl_display.hpp"

namespace sosvr::platform {

struct ContextOptions {
  bool debug = false;  ///< request a debug context (KHR_debug messages) where EGL 1.5 / EGL_KHR_create_context allow
};

/// Move-only owner of a display, a GLES 3 context and an optional pbuffer; destroys them in reverse order.
class HeadlessContext {
 public:
  HeadlessContext() = default;  ///< the empty state: no context
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  HeadlessContext(HeadlessContext&& other) noexcept;
  HeadlessContext& operator=(HeadlessContext&& other) noexcept;
  ~HeadlessContext();

  /// Opens a headless display, creates a GLES 3.0 context and makes it current; throws EglError naming the failed call.
  static HeadlessContext create(const ContextOptions& options = {});

  void makeCurrent() const;
  const EglDisplay& display() const { return display_; }
  EGLContext context() const { return context_; }
  bool usesPbuffer() const { return surface_ != EGL_NO_SURFACE; }
  explicit operator bool() const { return context_ != EGL_NO_CONTEXT; }

 private:
  void reset() noexcept;

  EglDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

/// eglGetProcAddress, for GL extension entry points (KHR_debug, EXT_disjoint_timer_query).
void* getProcAddress(const char* name);

}  // namespace sosvr::platform
