#pragma once
// The OpenXR headers with the platform parts sosvr uses: EGL contexts (XR_MNDX_egl_enable), GLES swapchain images
// (XR_KHR_opengl_es_enable) and timespec clocks (XR_KHR_convert_timespec_time). An Android build would add
// XR_USE_PLATFORM_ANDROID (and jni.h) for XrGraphicsBindingOpenGLESAndroidKHR; nothing else here changes.
#include <ctime>

#include <EGL/egl.h>

#ifndef XR_USE_PLATFORM_EGL
#define XR_USE_PLATFORM_EGL
#endif
#ifndef XR_USE_GRAPHICS_API_OPENGL_ES
#define XR_USE_GRAPHICS_API_OPENGL_ES
#endif
#ifndef XR_USE_TIMESPEC
#define XR_USE_TIMESPEC
#endif
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

namespace sosvr::platform {

/// An OpenXR input or output structure, zeroed, with its type set (the specification requires both).
template <typename T>
T xrStruct(XrStructureType type) {
  T value{};
  value.type = type;
  return value;
}

}  // namespace sosvr::platform
