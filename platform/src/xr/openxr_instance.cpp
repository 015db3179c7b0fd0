#include "sosvr/platform/xr/openxr_instance.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "sosvr/platform/xr/openxr_error.hpp"

namespace sosvr::platform {

namespace {

std::string versionText(XrVersion v) {
  return std::to_string(XR_VERSION_MAJOR(v)) + "." + std::to_string(XR_VERSION_MINOR(v)) + "." + std::to_string(XR_VERSION_PATCH(v));
}

// Where the loader looked, for the one line a user gets when no runtime loads.
std::string runtimeLocation() {
  if (const char* json = std::getenv("XR_RUNTIME_JSON"); json && *json) return std::string("XR_RUNTIME_JSON=") + json;
  return "no XR_RUNTIME_JSON, and no active_runtime.json under $XDG_CONFIG_HOME/openxr/1 or /etc/xdg/openxr/1";
}

}  // namespace

std::vector<std::string> availableOpenXrExtensions() {
  // The loader writes its own lines to stderr (several for a missing runtime); sosvr's one line says what they do,
  // and a user who wants the loader's can still set XR_LOADER_DEBUG.
  setenv("XR_LOADER_DEBUG", "none", 0);
  uint32_t count = 0;
  const XrResult first = xrEnumerateInstanceExtensionProperties(nullptr, 0, &count, nullptr);
  if (XR_FAILED(first))
    throw OpenXrError("no OpenXR runtime could be loaded (" + runtimeLocation() +
                          "; xrEnumerateInstanceExtensionProperties: " + xrResultName(first) + ")",
                      first);
  std::vector<XrExtensionProperties> properties(count, xrStruct<XrExtensionProperties>(XR_TYPE_EXTENSION_PROPERTIES));
  xrCheck(xrEnumerateInstanceExtensionProperties(nullptr, count, &count, properties.data()), "xrEnumerateInstanceExtensionProperties");
  std::vector<std::string> names;
  for (uint32_t i = 0; i < count; ++i) names.emplace_back(properties[i].extensionName);
  return names;
}

OpenXrInstance OpenXrInstance::create(const OpenXrInstanceOptions& options) {
  const std::vector<std::string> available = availableOpenXrExtensions();
  auto offered = [&](const std::string& name) { return std::find(available.begin(), available.end(), name) != available.end(); };
  OpenXrInstance self;
  for (const std::string& name : options.required) {
    if (!offered(name))
      throw OpenXrError("the OpenXR runtime (" + runtimeLocation() + ") does not offer " + name + ", which sosvr needs",
                        XR_ERROR_EXTENSION_NOT_PRESENT);
    self.enabled_.push_back(name);
  }
  for (const std::string& name : options.optional)
    if (offered(name) && std::find(self.enabled_.begin(), self.enabled_.end(), name) == self.enabled_.end()) self.enabled_.push_back(name);

  std::vector<const char*> names;
  for (const std::string& name : self.enabled_) names.push_back(name.c_str());
  auto info = xrStruct<XrInstanceCreateInfo>(XR_TYPE_INSTANCE_CREATE_INFO);
  std::strncpy(info.applicationInfo.applicationName, options.applicationName.c_str(), XR_MAX_APPLICATION_NAME_SIZE - 1);
  std::strncpy(info.applicationInfo.engineName, "sosvr", XR_MAX_ENGINE_NAME_SIZE - 1);
  info.applicationInfo.applicationVersion = 1;
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, 0);  // the 1.0 core: what every runtime since 2019 offers
  info.enabledExtensionCount = static_cast<uint32_t>(names.size());
  info.enabledExtensionNames = names.data();
  xrCheck(xrCreateInstance(&info, &self.instance_), "xrCreateInstance");

  auto instanceProperties = xrStruct<XrInstanceProperties>(XR_TYPE_INSTANCE_PROPERTIES);
  xrCheck(xrGetInstanceProperties(self.instance_, &instanceProperties), "xrGetInstanceProperties");
  self.runtimeName_ = std::string(instanceProperties.runtimeName) + " " + versionText(instanceProperties.runtimeVersion);

  auto systemInfo = xrStruct<XrSystemGetInfo>(XR_TYPE_SYSTEM_GET_INFO);
  systemInfo.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  const XrResult system = xrGetSystem(self.instance_, &systemInfo, &self.system_);
  if (system == XR_ERROR_FORM_FACTOR_UNAVAILABLE)
    throw OpenXrError("the OpenXR runtime " + self.runtimeName_ + " has no headset connected (XR_ERROR_FORM_FACTOR_UNAVAILABLE)", system);
  xrCheck(system, "xrGetSystem(HEAD_MOUNTED_DISPLAY)");
  auto systemProperties = xrStruct<XrSystemProperties>(XR_TYPE_SYSTEM_PROPERTIES);
  xrCheck(xrGetSystemProperties(self.instance_, self.system_, &systemProperties), "xrGetSystemProperties");
  self.systemName_ = systemProperties.systemName;

  uint32_t viewCount = 0;
  xrCheck(
      xrEnumerateViewConfigurationViews(self.instance_, self.system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 0, &viewCount, nullptr),
      "xrEnumerateViewConfigurationViews(PRIMARY_STEREO)");
  if (viewCount != 2)
    throw OpenXrError("the headset " + self.systemName_ + " has " + std::to_string(viewCount) + " stereo views, not 2",
                      XR_ERROR_VALIDATION_FAILURE);
  self.views_.fill(xrStruct<XrViewConfigurationView>(XR_TYPE_VIEW_CONFIGURATION_VIEW));
  xrCheck(xrEnumerateViewConfigurationViews(self.instance_, self.system_, XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO, 2, &viewCount,
                                            self.views_.data()),
          "xrEnumerateViewConfigurationViews(PRIMARY_STEREO)");
  return self;
}

void OpenXrInstance::checkGlesRequirements() const {
  auto get = function<PFN_xrGetOpenGLESGraphicsRequirementsKHR>("xrGetOpenGLESGraphicsRequirementsKHR");
  auto requirements = xrStruct<XrGraphicsRequirementsOpenGLESKHR>(XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_ES_KHR);
  xrCheck(get(instance_, system_, &requirements), "xrGetOpenGLESGraphicsRequirementsKHR");
  const XrVersion ours = XR_MAKE_VERSION(3, 0, 0);
  // The maximum is a "highest known tested" version, compared by major and minor only.
  const XrVersion highest = XR_MAKE_VERSION(XR_VERSION_MAJOR(requirements.maxApiVersionSupported),
                                            XR_VERSION_MINOR(requirements.maxApiVersionSupported), 0xffffffffu);
  if (ours < requirements.minApiVersionSupported || ours > highest)
    throw OpenXrError("the OpenXR runtime " + runtimeName_ + " takes GLES " + versionText(requirements.minApiVersionSupported) + " to " +
                          versionText(requirements.maxApiVersionSupported) + ", not sosvr's GLES 3.0",
                      XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
}

bool OpenXrInstance::enabled(std::string_view extension) const {
  return std::find(enabled_.begin(), enabled_.end(), extension) != enabled_.end();
}

PFN_xrVoidFunction OpenXrInstance::lookup(const char* name) const {
  PFN_xrVoidFunction function = nullptr;
  xrCheck(xrGetInstanceProcAddr(instance_, name, &function), name);
  if (!function) throw OpenXrError(std::string("the OpenXR runtime gives no ") + name, XR_ERROR_FUNCTION_UNSUPPORTED);
  return function;
}

OpenXrInstance::OpenXrInstance(OpenXrInstance&& other) noexcept
    : instance_(std::exchange(other.instance_, XR_NULL_HANDLE)),
      system_(std::exchange(other.system_, XR_NULL_SYSTEM_ID)),
      enabled_(std::move(other.enabled_)),
      runtimeName_(std::move(other.runtimeName_)),
      systemName_(std::move(other.systemName_)),
      views_(other.views_) {}

OpenXrInstance& OpenXrInstance::operator=(OpenXrInstance&& other) noexcept {
  if (this != &other) {
    reset();
    instance_ = std::exchange(other.instance_, XR_NULL_HANDLE);
    system_ = std::exchange(other.system_, XR_NULL_SYSTEM_ID);
    enabled_ = std::move(other.enabled_);
    runtimeName_ = std::move(other.runtimeName_);
    systemName_ = std::move(other.systemName_);
    views_ = other.views_;
  }
  return *this;
}

OpenXrInstance::~OpenXrInstance() { reset(); }

void OpenXrInstance::reset() noexcept {
  if (instance_ != XR_NULL_HANDLE) xrDestroyInstance(instance_);
  instance_ = XR_NULL_HANDLE;
}

}  // namespace sosvr::platform
