#include "sosvr/gles/extensions.hpp"

#include <cstdlib>

#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

std::vector<std::string> glExtensions() {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  std::vector<std::string> out;
  out.reserve(static_cast<size_t>(count));
  for (GLint i = 0; i < count; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (name) out.emplace_back(name);
  }
  return out;
}

bool isExtensionMasked(std::string_view name) {
  const char* mask = std::getenv("SOSVR_DISABLE_GL_EXTENSIONS");
  if (!mask) return false;
  std::string_view list(mask);
  size_t pos = 0;
  while (pos <= list.size()) {
    const size_t end = std::min(list.find(',', pos), list.size());
    if (list.substr(pos, end - pos) == name) return true;
    pos = end + 1;
  }
  return false;
}

bool hasGlExtension(std::string_view name) {
  if (isExtensionMasked(name)) return false;
  for (const auto& e : glExtensions())
    if (e == name) return true;
  return false;
}

}  // namespace sosvr::gles
