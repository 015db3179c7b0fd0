#pragma once
// OpenXR failures become OpenXrError carrying the call's name and the XrResult (XR_ERROR_SESSION_LOST and the like
// by name in the message, which is the one line a command prints).
#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::platform {

class OpenXrError : public std::runtime_error {
 public:
  OpenXrError(const std::string& message, XrResult result) : std::runtime_error(message), result_(result) {}
  XrResult result() const { return result_; }

 private:
  XrResult result_;
};

/// "XR_ERROR_SESSION_LOST" etc. (from the headers' reflection list, no instance needed); "XrResult(…)" otherwise.
std::string xrResultName(XrResult result);

/// Throws OpenXrError("<call> failed: <result name>") when `result` is a failure; returns it otherwise (success codes
/// such as XR_SESSION_LOSS_PENDING or XR_FRAME_DISCARDED are the caller's to act on).
XrResult xrCheck(XrResult result, const char* call);

/// OpenXR's two-call idiom: `call(capacity, &count, items)` once for the count, once to fill `blank`-initialised
/// items (a structure type's `type` set, where the items are structures). Throws OpenXrError naming `name`.
template <typename T, typename Call>
std::vector<T> xrEnumerate(const char* name, Call call, const T& blank = T{}) {
  uint32_t count = 0;
  xrCheck(call(0u, &count, static_cast<T*>(nullptr)), name);
  std::vector<T> items(count, blank);
  xrCheck(call(count, &count, items.data()), name);
  if (count < items.size()) items.erase(items.begin() + count, items.end());
  return items;
}

}  // namespace sosvr::platform
