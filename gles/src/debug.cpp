#include "sosvr/gles/debug.hpp"

#include <string>

#include "sosvr/gles/extensions.hpp"
#include "sosvr/platform/egl_context.hpp"

namespace sosvr::gles {

namespace {

DebugCallback& installedCallback() {
  static DebugCallback callback;
  return callback;
}

void GL_APIENTRY forwardMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                const GLchar* message, const void*) {
  const auto& callback = installedCallback();
  if (!callback) return;
  const std::string_view text = length >= 0 ? std::string_view(message, static_cast<size_t>(length)) : message;
  callback(DebugMessage{source, type, severity, id, text});
}

template <typename Fn>
Fn entryPoint(const char* name) {
  return reinterpret_cast<Fn>(platform::getProcAddress(name));
}

}  // namespace

bool debugOutputAvailable() { return hasGlExtension("GL_KHR_debug"); }

void setObjectLabel(GLenum identifier, GLuint name, std::string_view label) {
  if (name == 0 || !debugOutputAvailable()) return;
  static const auto objectLabel = entryPoint<PFNGLOBJECTLABELKHRPROC>("glObjectLabelKHR");
  if (!objectLabel) return;
  const std::string copy(label);
  objectLabel(identifier, name, static_cast<GLsizei>(copy.size()), copy.c_str());
}

bool setDebugCallback(DebugCallback callback) {
  if (!debugOutputAvailable()) return false;
  static const auto messageCallback = entryPoint<PFNGLDEBUGMESSAGECALLBACKKHRPROC>("glDebugMessageCallbackKHR");
  if (!messageCallback) return false;
  installedCallback() = std::move(callback);
  if (installedCallback()) {
    glEnable(GL_DEBUG_OUTPUT_KHR);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS_KHR);
    messageCallback(forwardMessage, nullptr);
  } else {
    messageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT_KHR);
  }
  return true;
}

}  // namespace sosvr::gles
