#pragma once
// OpenXR failures become OpenXrError carrying the call's name and the XrResult, so that a lost session or instance
// can be told from a real failure.
#include <stdexcept>
#include <string>

#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::platform {

class OpenXrError : public std::runtime_error {
 public:
  OpenXrError(const std::string& message, XrResult result) : std::runtime_error(message), result_(result) {}
  XrResult result() const { return result_; }
  /// The runtime ended the session or the instance (XR_ERROR_SESSION_LOST, XR_ERROR_INSTANCE_LOST): not a bug here.
  bool lost() const { return result_ == XR_ERROR_SESSION_LOST || result_ == XR_ERROR_INSTANCE_LOST; }

 private:
  XrResult result_;
};

/// "XR_ERROR_SESSION_LOST" etc. (from the headers' reflection list, no instance needed); "XrResult(…)" otherwise.
std::string xrResultName(XrResult result);

/// Throws OpenXrError("<call> failed: <result name>") when `result` is a failure; returns it otherwise (success codes
/// such as XR_SESSION_LOSS_PENDING or XR_FRAME_DISCARDED are the caller's to act on).
XrResult xrCheck(XrResult result, const char* call);

}  // namespace sosvr::platform
