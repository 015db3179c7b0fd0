#pragma once
// EGL failures become EglError carrying the failing call's name and the eglGetError name.
#include <stdexcept>
#include <string>

#include <EGL/egl.h>

namespace sosvr::platform {

/// An EGL call failed, or no display could be opened; the message names the call and the EGL error.
class EglError : public std::runtime_error {
 public:
  explicit EglError(const std::string& message) : std::runtime_error(message) {}
};

/// "EGL_BAD_ALLOC" etc.; "0x…" for a code EGL does not define.
std::string eglErrorName(EGLint error);

/// Throws EglError("<call> failed: <eglGetError name>").
[[noreturn]] void throwEglError(const char* call);

}  // namespace sosvr::platform
