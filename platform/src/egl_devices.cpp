#include "sosvr/platform/egl_devices.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "sosvr/platform/egl_display.hpp"
#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

bool EglDeviceInfo::software() const { return extensionListHas(extensions, "EGL_MESA_device_software"); }

std::vector<EglDeviceInfo> listEglDevices() {
  auto queryString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  const std::vector<EGLDeviceEXT> devices = queryEglDevices();
  std::vector<EglDeviceInfo> out;
  for (size_t i = 0; i < devices.size(); ++i) {
    EglDeviceInfo info;
    info.index = static_cast<int>(i);
    if (queryString) {
      const char* extensions = queryString(devices[i], EGL_EXTENSIONS);
      info.extensions = extensions ? extensions : "";
      if (extensionListHas(info.extensions, "EGL_EXT_device_drm")) {
        const char* file = queryString(devices[i], EGL_DRM_DEVICE_FILE_EXT);
        info.drmFile = file ? file : "";
      }
      eglGetError();  // a string a device lacks is not an error here
    }
    try {
      const EglDisplay display = EglDisplay::openDevice(info.index);
      info.vendor = display.vendor();
    } catch (const EglError& e) {
      info.failure = e.what();
    }
    out.push_back(info);
  }
  return out;
}

std::optional<int> preferredEglDevice(const std::vector<EglDeviceInfo>& devices) {
  for (const auto& d : devices)
    if (!d.software() && d.failure.empty()) return d.index;
  return std::nullopt;
}

}  // namespace sosvr::platform
