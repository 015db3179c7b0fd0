#pragma once
// What every GLES 3.0 context of sosvr shares, whatever it draws into (Filament's PlatformEGL is the model): the EGL
// display, a context on the config its flavour asked for, and the surface it is current with, if any, destroyed in
// reverse order. The flavours: HeadlessContext (headless_context.hpp) and WindowContext (window_context.hpp).
#include <EGL/egl.h>

#include "sosvr/platform/egl_display.hpp"

namespace sosvr::platform {

struct ContextOptions {
  bool debug = false;  ///< request a debug context (KHR_debug messages) where EGL 1.5 / EGL_KHR_create_context allow
  int eglDevice = -1;  ///< headless only: ≥ 0 opens this EGL device (listEglDevices) instead of trying the headless paths
};

/// Move-only owner of a display, a GLES 3 context and its surface.
class EglContext {
 public:
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  EglContext(EglContext&& other) noexcept;
  EglContext& operator=(EglContext&& other) noexcept;
  ~EglContext();

  /// Throws EglError when the context cannot be made current (with its surface, or none).
  void makeCurrent() const;
  const EglDisplay& display() const { return display_; }
  EGLContext context() const { return context_; }
  EGLConfig config() const { return config_; }  ///< the config the context was created on (OpenXR's EGL binding)
  explicit operator bool() const { return context_ != EGL_NO_CONTEXT; }

 protected:
  EglContext() = default;  ///< the empty state: no context

  /// Takes `display`, binds GLES, picks the first config matching `configAttribs` and creates a GLES 3.0 context on
  /// it (a debug one where asked and EGL allows). Throws EglError naming the failed call, or `noConfig` when no config
  /// matches. Returns the config, for the flavour's surface.
  EGLConfig createContext(EglDisplay display, const EGLint* configAttribs, const char* noConfig, const ContextOptions& options);
  /// Owns `surface` from now on; throws EglError naming `call` when it is EGL_NO_SURFACE.
  void adoptSurface(EGLSurface surface, const char* call);
  EGLSurface surface() const { return surface_; }
  /// Destroys the surface, the context and the display (eglTerminate), in that order; a flavour whose native window
  /// must outlive them calls it first.
  void release() noexcept;

 private:
  EglDisplay display_;
  EGLConfig config_ = nullptr;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

/// eglGetProcAddress, for GL extension entry points (KHR_debug, EXT_disjoint_timer_query).
void* getProcAddress(const char* name);

}  // namespace sosvr::platform
