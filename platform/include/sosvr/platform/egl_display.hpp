#pragma once
// An initialized EGL display, opened headless: EGL_MESA_platform_surfaceless first, then EGL_EXT_platform_device,
// then the default display (which then needs a pbuffer). No environment variable is needed to reach llvmpipe.
#include <string>
#include <string_view>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace sosvr::platform {

/// How a display was obtained; the context needs a pbuffer only for DefaultWithPbuffer without surfaceless contexts.
enum class DisplayKind { None, MesaSurfaceless, Device, DefaultWithPbuffer, X11 };
std::string_view displayKindName(DisplayKind kind);

/// True when the EGL client extension string (EGL_NO_DISPLAY) lists `name`.
bool hasClientExtension(std::string_view name);

/// Move-only owner of an initialized EGLDisplay; the last owner of a display handle terminates it.
class EglDisplay {
 public:
  EglDisplay() = default;  ///< the empty state: no display
  EglDisplay(const EglDisplay&) = delete;
  EglDisplay& operator=(const EglDisplay&) = delete;
  EglDisplay(EglDisplay&& other) noexcept;
  EglDisplay& operator=(EglDisplay&& other) noexcept;
  ~EglDisplay();

  /// Tries the headless paths in order; throws EglError listing every attempt's failure when none works.
  static EglDisplay openHeadless();
  /// The display on EGL device `index` of eglQueryDevicesEXT's list (EGL_EXT_platform_device); throws EglError naming
  /// the index and how many devices there are.
  static EglDisplay openDevice(int index);
  /// The EGL display of an X11 connection (`xDisplay` is the Xlib Display*), for window surfaces; throws EglError.
  static EglDisplay openX11(void* xDisplay);

  EGLDisplay handle() const { return display_; }
  DisplayKind kind() const { return kind_; }
  int majorVersion() const { return major_; }
  int minorVersion() const { return minor_; }
  std::string vendor() const;
  std::string extensions() const;
  bool hasExtension(std::string_view name) const;
  explicit operator bool() const { return display_ != EGL_NO_DISPLAY; }

 private:
  EglDisplay(EGLDisplay display, DisplayKind kind, int major, int minor);
  void reset() noexcept;

  EGLDisplay display_ = EGL_NO_DISPLAY;
  DisplayKind kind_ = DisplayKind::None;
  int major_ = 0;
  int minor_ = 0;
};

/// The EGL devices (EGL_EXT_device_enumeration or _base) in eglQueryDevicesEXT's order; empty where EGL cannot enumerate them.
std::vector<EGLDeviceEXT> queryEglDevices();

/// Whether a space-separated extension list holds exactly `name`.
bool extensionListHas(std::string_view list, std::string_view name);

}  // namespace sosvr::platform
