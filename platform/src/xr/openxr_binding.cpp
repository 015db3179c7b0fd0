#include "sosvr/platform/xr/openxr_binding.hpp"

namespace sosvr::platform {

OpenXrGlesBinding OpenXrGlesBinding::egl(const EglContext& context) {
  OpenXrGlesBinding binding;
  binding.extensions_ = {XR_KHR_OPENGL_ES_ENABLE_EXTENSION_NAME, XR_MNDX_EGL_ENABLE_EXTENSION_NAME};
  binding.egl_.getProcAddress = eglGetProcAddress;
  binding.egl_.display = context.display().handle();
  binding.egl_.config = context.config();
  binding.egl_.context = context.context();
  return binding;
}

}  // namespace sosvr::platform
