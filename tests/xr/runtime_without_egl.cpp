// A stand-in OpenXR runtime for one test: it offers XR_KHR_opengl_es_enable but not XR_MNDX_egl_enable, as a
// runtime built without EGL does (Monado's extension list is fixed at its build, so Monado cannot be that runtime
// here). It answers the loader's negotiation and the extension enumeration; it creates no instance.
#include <cstring>

#include <openxr/openxr.h>

namespace {

// The loader's negotiation structures (OpenXR loader interface 1, "loader_interfaces.h", not installed by Debian).
enum LoaderInterfaceStruct { kUninitialized = 0, kLoaderInfo = 1, kApiLayerRequest = 2, kRuntimeRequest = 3 };
struct NegotiateLoaderInfo {
  LoaderInterfaceStruct structType;
  uint32_t structVersion;
  size_t structSize;
  uint32_t minInterfaceVersion, maxInterfaceVersion;
  XrVersion minApiVersion, maxApiVersion;
};
struct NegotiateRuntimeRequest {
  LoaderInterfaceStruct structType;
  uint32_t structVersion;
  size_t structSize;
  uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;
};

XrResult XRAPI_CALL enumerateExtensions(const char* layer, uint32_t capacity, uint32_t* count, XrExtensionProperties* properties) {
  if (layer) return XR_ERROR_API_LAYER_NOT_PRESENT;
  const char* names[] = {"XR_KHR_opengl_es_enable", "XR_KHR_convert_timespec_time"};
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  for (int i = 0; i < 2; ++i) {
    std::strncpy(properties[i].extensionName, names[i], XR_MAX_EXTENSION_NAME_SIZE - 1);
    properties[i].extensionVersion = 1;
  }
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createInstance(const XrInstanceCreateInfo*, XrInstance*) { return XR_ERROR_RUNTIME_FAILURE; }

XrResult XRAPI_CALL getInstanceProcAddr(XrInstance, const char* name, PFN_xrVoidFunction* function) {
  *function = nullptr;
  if (std::strcmp(name, "xrEnumerateInstanceExtensionProperties") == 0)
    *function = reinterpret_cast<PFN_xrVoidFunction>(enumerateExtensions);
  else if (std::strcmp(name, "xrCreateInstance") == 0) *function = reinterpret_cast<PFN_xrVoidFunction>(createInstance);
  return *function ? XR_SUCCESS : XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(const NegotiateLoaderInfo* info,
                                                                                             NegotiateRuntimeRequest* request) {
  if (!info || !request || info->structType != kLoaderInfo || request->structType != kRuntimeRequest) return XR_ERROR_INITIALIZATION_FAILED;
  if (info->minInterfaceVersion > 1 || info->maxInterfaceVersion < 1) return XR_ERROR_INITIALIZATION_FAILED;
  request->runtimeInterfaceVersion = 1;
  request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  request->getInstanceProcAddr = getInstanceProcAddr;
  return XR_SUCCESS;
}
