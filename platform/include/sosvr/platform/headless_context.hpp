#pragma once
// A GLES 3.0 context on a headless display, current on the creating thread, with a pbuffer only where the display
// cannot make a context current without a surface.
#include "sosvr/platform/egl_context.hpp"

namespace sosvr::platform {

class HeadlessContext : public EglContext {
 public:
  HeadlessContext() = default;  ///< the empty state: no context

  /// Opens a headless display, creates a GLES 3.0 context and makes it current; throws EglError naming the failed call.
  static HeadlessContext create(const ContextOptions& options = {});

  bool usesPbuffer() const { return surface() != EGL_NO_SURFACE; }
};

}  // namespace sosvr::platform
