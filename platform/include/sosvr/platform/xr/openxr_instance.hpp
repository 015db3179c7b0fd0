#pragma once
// An OpenXR instance and its head-mounted system, move-only: the extensions a binding needs (a runtime without one is
// refused with one line naming it), the optional ones sosvr uses where offered, the stereo view configuration and
// the runtime's GLES requirements, asked before any session (the specification requires it).
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::platform {

struct OpenXrInstanceOptions {
  std::string applicationName = "sosvr";
  std::vector<std::string> required;  ///< e.g. OpenXrGlesBinding::instanceExtensions(), or XR_MND_headless
  std::vector<std::string> optional;  ///< enabled where the runtime offers them
};

class OpenXrInstance {
 public:
  /// Loads the runtime, creates the instance and finds the HMD system; throws OpenXrError with one line saying what
  /// is missing (no runtime, a required extension, no headset, no stereo views).
  static OpenXrInstance create(const OpenXrInstanceOptions& options);

  OpenXrInstance(const OpenXrInstance&) = delete;
  OpenXrInstance& operator=(const OpenXrInstance&) = delete;
  OpenXrInstance(OpenXrInstance&& other) noexcept;
  OpenXrInstance& operator=(OpenXrInstance&& other) noexcept;
  ~OpenXrInstance();

  XrInstance handle() const { return instance_; }
  XrSystemId system() const { return system_; }
  bool enabled(std::string_view extension) const;
  const std::string& runtimeName() const { return runtimeName_; }  ///< e.g. "Monado(XRT) by Collabora et al ... 21.0.0"
  const std::string& systemName() const { return systemName_; }    ///< e.g. "Monado: Simulated HMD"
  /// The two views of XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO (recommended and largest sizes).
  const std::array<XrViewConfigurationView, 2>& views() const { return views_; }

  /// xrGetOpenGLESGraphicsRequirementsKHR; throws OpenXrError when GLES 3.0 is outside the runtime's range.
  void checkGlesRequirements() const;

  /// An extension's entry point (xrGetInstanceProcAddr); throws OpenXrError when the runtime does not give it.
  template <typename Function>
  Function function(const char* name) const {
    return reinterpret_cast<Function>(lookup(name));
  }

 private:
  OpenXrInstance() = default;
  PFN_xrVoidFunction lookup(const char* name) const;
  void reset() noexcept;

  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  std::vector<std::string> enabled_;
  std::string runtimeName_, systemName_;
  std::array<XrViewConfigurationView, 2> views_{};
};

/// The instance extensions the runtime offers (throws OpenXrError, saying where the loader looked, when no runtime loads).
std::vector<std::string> availableOpenXrExtensions();

}  // namespace sosvr::platform
