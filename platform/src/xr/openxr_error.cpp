#include "sosvr/platform/xr/openxr_error.hpp"

#include <openxr/openxr_reflection.h>

namespace sosvr::platform {

std::string xrResultName(XrResult result) {
  // clang-format off
  switch (result) {
#define SOSVR_XR_RESULT_CASE(name, value) \
  case name:                              \
    return #name;
    XR_LIST_ENUM_XrResult(SOSVR_XR_RESULT_CASE)
#undef SOSVR_XR_RESULT_CASE
    default:
      return "XrResult(" + std::to_string(static_cast<int>(result)) + ")";
  }
  // clang-format on
}

XrResult xrCheck(XrResult result, const char* call) {
  if (XR_FAILED(result)) throw OpenXrError(std::string(call) + " failed: " + xrResultName(result), result);
  return result;
}

}  // namespace sosvr::platform
