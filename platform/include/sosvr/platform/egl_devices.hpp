#pragma once
// The EGL devices a headless program can render on (EGL_EXT_device_enumeration, EGL_EXT_platform_device), described
// for a person choosing one: a machine with a GPU also lists Mesa's software device, and the GPU is the one to time.
#include <optional>
#include <string>
#include <vector>

namespace sosvr::platform {

struct EglDeviceInfo {
  int index = 0;           ///< in eglQueryDevicesEXT's order: what ContextOptions::eglDevice takes
  std::string extensions;  ///< the device's own extensions (EGL_EXT_device_query)
  std::string drmFile;     ///< its DRM device file (EGL_EXT_device_drm), or ""
  std::string vendor;      ///< EGL_VENDOR of a display opened on it, or "" where none opened
  std::string failure;     ///< why no display opened on it, or ""
  bool software() const;   ///< Mesa's software device (EGL_MESA_device_software)
};

/// Every device, each opened once to read its vendor; empty where EGL cannot enumerate devices.
std::vector<EglDeviceInfo> listEglDevices();

/// The device to time when none is named: the first one that is not software and opened; none where every device is
/// software (then the headless order of EglDisplay::openHeadless applies).
std::optional<int> preferredEglDevice(const std::vector<EglDeviceInfo>& devices);

}  // namespace sosvr::platform
