#pragma once
// GL error names and checks. checkGlErrors is always compiled (tests rely on it); SOSVR_GL_CHECK compiles out of release
// builds so the per-frame path makes no glGetError round trips.
#include <stdexcept>
#include <string>

#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

/// A GL call failed or a GL object could not be made; the message names the step and the GL error.
class GlError : public std::runtime_error {
 public:
  explicit GlError(const std::string& message) : std::runtime_error(message) {}
};

/// "GL_INVALID_ENUM" etc.
std::string glErrorName(GLenum error);

/// Drains glGetError; returns "" when there was none, else the names joined by ", ".
std::string takeGlErrors();

/// Throws GlError("<where>: GL_…") when glGetError reports anything.
void checkGlErrors(const char* where);

}  // namespace sosvr::gles

#ifdef NDEBUG
#define SOSVR_GL_CHECK(where) ((void)0)
#else
#define SOSVR_GL_CHECK(where) ::sosvr::gles::checkGlErrors(where)
#endif
