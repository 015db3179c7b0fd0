#include "sosvr/gles/gl_error.hpp"

#include <cstdio>

namespace sosvr::gles {

std::string glErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, "0x%04X", error);
      return buffer;
    }
  }
}

std::string takeGlErrors() {
  std::string out;
  // Bounded: a lost context can report errors forever.
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!out.empty()) out += ", ";
    out += glErrorName(e);
  }
  return out;
}

void checkGlErrors(const char* where) {
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError(std::string(where) + ": " + errors);
}

}  // namespace sosvr::gles
