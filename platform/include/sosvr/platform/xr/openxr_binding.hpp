#pragma once
// How an OpenXR session reaches sosvr's GLES 3 context. The session, swapchain and frame code is the same for every
// binding; only the XrSessionCreateInfo chain and the instance extensions it needs differ: XR_MNDX_egl_enable over
// any EGL display on Linux (surfaceless, X11, GBM), and on Android XR_KHR_opengl_es_enable's own
// XrGraphicsBindingOpenGLESAndroidKHR over the same display, config and context (not built here: no NDK).
#include <string>
#include <vector>

#include "sosvr/platform/egl_context.hpp"
#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::platform {

class OpenXrGlesBinding {
 public:
  /// XR_MNDX_egl_enable over `context`'s display, config and context, which must outlive the session.
  static OpenXrGlesBinding egl(const EglContext& context);

  /// The instance extensions this binding needs (XR_KHR_opengl_es_enable for the swapchain images and the
  /// graphics requirements, plus the platform's binding extension).
  const std::vector<std::string>& instanceExtensions() const { return extensions_; }
  /// What XrSessionCreateInfo::next points at.
  const void* sessionChain() const { return &egl_; }

 private:
  std::vector<std::string> extensions_;
  XrGraphicsBindingEGLMNDX egl_{XR_TYPE_GRAPHICS_BINDING_EGL_MNDX, nullptr, nullptr, EGL_NO_DISPLAY, nullptr, EGL_NO_CONTEXT};
};

}  // namespace sosvr::platform
