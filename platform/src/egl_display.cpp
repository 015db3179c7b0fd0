#include "sosvr/platform/egl_display.hpp"

#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <EGL/eglext.h>

#include "sosvr/platform/egl_error.hpp"

namespace sosvr::platform {

namespace {

struct Attempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string failure;
};

Attempt initialize(EGLDisplay display, const char* how, int& major, int& minor) {
  if (display == EGL_NO_DISPLAY) return {EGL_NO_DISPLAY, std::string(how) + ": no display (" + eglErrorName(eglGetError()) + ")"};
  EGLint ma = 0, mi = 0;
  if (!eglInitialize(display, &ma, &mi))
    return {EGL_NO_DISPLAY, std::string(how) + ": eglInitialize failed: " + eglErrorName(eglGetError())};
  major = ma;
  minor = mi;
  return {display, {}};
}

// eglGetPlatformDisplayEXT returns the same EGLDisplay for the same arguments, and eglTerminate is not reference counted:
// without this count, destroying one EglDisplay would kill every other context on that display.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayOwners;

void acquireDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  ++gDisplayOwners[display];
}

bool releaseDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  auto it = gDisplayOwners.find(display);
  if (it == gDisplayOwners.end() || --it->second > 0) return false;
  gDisplayOwners.erase(it);
  return true;
}

}  // namespace

std::string_view displayKindName(DisplayKind kind) {
  switch (kind) {
    case DisplayKind::None: return "none";
    case DisplayKind::MesaSurfaceless: return "EGL_MESA_platform_surfaceless";
    case DisplayKind::Device: return "EGL_EXT_platform_device";
    case DisplayKind::DefaultWithPbuffer: return "default display with pbuffer";
    case DisplayKind::X11: return "EGL_KHR_platform_x11";
  }
  return "unknown";
}

bool extensionListHas(std::string_view list, std::string_view name) {
  size_t pos = 0;
  while (pos < list.size()) {
    const size_t end = std::min(list.find(' ', pos), list.size());
    if (list.substr(pos, end - pos) == name) return true;
    pos = end + 1;
  }
  return false;
}

bool hasClientExtension(std::string_view name) {
  const char* list = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!list) {
    eglGetError();  // EGL_BAD_DISPLAY when client extensions are unsupported: not an error for us
    return false;
  }
  return extensionListHas(list, name);
}

EglDisplay EglDisplay::openHeadless() {
  std::vector<std::string> failures;
  int major = 0, minor = 0;
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));

  if (getPlatformDisplay && hasClientExtension("EGL_MESA_platform_surfaceless")) {
    Attempt a = initialize(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                           "EGL_MESA_platform_surfaceless", major, minor);
    if (a.display != EGL_NO_DISPLAY) return EglDisplay(a.display, DisplayKind::MesaSurfaceless, major, minor);
    failures.push_back(a.failure);
  } else {
    failures.emplace_back("EGL_MESA_platform_surfaceless: not offered");
  }

  if (getPlatformDisplay && hasClientExtension("EGL_EXT_platform_device")) {
    const std::vector<EGLDeviceEXT> devices = queryEglDevices();
    for (EGLDeviceEXT device : devices) {
      Attempt a = initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr), "EGL_EXT_platform_device", major, minor);
      if (a.display != EGL_NO_DISPLAY) return EglDisplay(a.display, DisplayKind::Device, major, minor);
      failures.push_back(a.failure);
    }
    if (devices.empty()) failures.emplace_back("EGL_EXT_platform_device: no devices");
  } else {
    failures.emplace_back("EGL_EXT_platform_device: not offered");
  }

  Attempt a = initialize(eglGetDisplay(EGL_DEFAULT_DISPLAY), "eglGetDisplay(EGL_DEFAULT_DISPLAY)", major, minor);
  if (a.display != EGL_NO_DISPLAY) return EglDisplay(a.display, DisplayKind::DefaultWithPbuffer, major, minor);
  failures.push_back(a.failure);

  std::string message = "no headless EGL display could be opened";
  for (const auto& f : failures) message += "; " + f;
  message += " (on Debian, is libgl1-mesa-dri installed?)";
  throw EglError(message);
}

EglDisplay EglDisplay::openDevice(int index) {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const std::vector<EGLDeviceEXT> devices = queryEglDevices();
  if (!getPlatformDisplay || !hasClientExtension("EGL_EXT_platform_device"))
    throw EglError("EGL device " + std::to_string(index) + ": this EGL offers no EGL_EXT_platform_device");
  if (index < 0 || index >= static_cast<int>(devices.size()))
    throw EglError("EGL device " + std::to_string(index) + ": this EGL lists " + std::to_string(devices.size()) +
                   (devices.size() == 1 ? " device" : " devices") +
                   (devices.empty() ? "" : " (0 to " + std::to_string(static_cast<int>(devices.size()) - 1) + ")"));
  int major = 0, minor = 0;
  Attempt a = initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr),
                         ("EGL device " + std::to_string(index)).c_str(), major, minor);
  if (a.display == EGL_NO_DISPLAY) throw EglError(a.failure);
  return EglDisplay(a.display, DisplayKind::Device, major, minor);
}

std::vector<EGLDeviceEXT> queryEglDevices() {
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  // EGL_EXT_device_base is enumeration and query in one; some drivers list only it.
  if (!queryDevices || !(hasClientExtension("EGL_EXT_device_enumeration") || hasClientExtension("EGL_EXT_device_base"))) return {};
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (!queryDevices(count, devices.data(), &count)) return {};
  devices.resize(static_cast<size_t>(count));
  return devices;
}

EglDisplay EglDisplay::openX11(void* xDisplay) {
  int major = 0, minor = 0;
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  // Named explicitly: a plain eglGetDisplay would guess the platform from the pointer, and Mesa may guess wrong.
  const bool platform = getPlatformDisplay && (hasClientExtension("EGL_KHR_platform_x11") || hasClientExtension("EGL_EXT_platform_x11"));
  const EGLDisplay display = platform ? getPlatformDisplay(EGL_PLATFORM_X11_KHR, xDisplay, nullptr)
                                      : eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(xDisplay));
  Attempt a = initialize(display, platform ? "EGL_KHR_platform_x11" : "eglGetDisplay(X11 display)", major, minor);
  if (a.display == EGL_NO_DISPLAY) throw EglError("no EGL display on this X server: " + a.failure);
  return EglDisplay(a.display, DisplayKind::X11, major, minor);
}

EglDisplay::EglDisplay(EGLDisplay display, DisplayKind kind, int major, int minor)
    : display_(display), kind_(kind), major_(major), minor_(minor) {
  acquireDisplay(display_);
}

EglDisplay::EglDisplay(EglDisplay&& other) noexcept
    : display_(std::exchange(other.display_, EGL_NO_DISPLAY)),
      kind_(std::exchange(other.kind_, DisplayKind::None)),
      major_(other.major_),
      minor_(other.minor_) {}

EglDisplay& EglDisplay::operator=(EglDisplay&& other) noexcept {
  if (this != &other) {
    reset();
    display_ = std::exchange(other.display_, EGL_NO_DISPLAY);
    kind_ = std::exchange(other.kind_, DisplayKind::None);
    major_ = other.major_;
    minor_ = other.minor_;
  }
  return *this;
}

EglDisplay::~EglDisplay() { reset(); }

void EglDisplay::reset() noexcept {
  if (display_ != EGL_NO_DISPLAY && releaseDisplay(display_)) eglTerminate(display_);
  display_ = EGL_NO_DISPLAY;
  kind_ = DisplayKind::None;
}

std::string EglDisplay::vendor() const {
  const char* v = eglQueryString(display_, EGL_VENDOR);
  return v ? v : "";
}

std::string EglDisplay::extensions() const {
  const char* v = eglQueryString(display_, EGL_EXTENSIONS);
  return v ? v : "";
}

bool EglDisplay::hasExtension(std::string_view name) const { return extensionListHas(extensions(), name); }

}  // namespace sosvr::platform
