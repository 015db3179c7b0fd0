#pragma once
// KHR_debug object labels and the message callback; each does nothing where the extension is missing or masked.
#include <functional>
#include <string_view>

#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

/// Whether KHR_debug is usable on the current context.
bool debugOutputAvailable();

/// glObjectLabelKHR(identifier, name, label); a no-op without KHR_debug.
void setObjectLabel(GLenum identifier, GLuint name, std::string_view label);

/// One debug message from the driver.
struct DebugMessage {
  GLenum source, type, severity;
  GLuint id;
  std::string_view text;
};
using DebugCallback = std::function<void(const DebugMessage&)>;

/// Routes driver messages to `callback` (synchronous output, so messages arrive at the call that caused them).
/// Returns false, installing nothing, without KHR_debug. Pass an empty callback to uninstall.
bool setDebugCallback(DebugCallback callback);

}  // namespace sosvr::gles
