#pragma once
// GL extension queries on the current context. SOSVR_DISABLE_GL_EXTENSIONS (comma-separated names) masks extensions so
// that tests can exercise every fallback path on a driver that has them all.
#include <string>
#include <string_view>
#include <vector>

namespace sosvr::gles {

/// Every extension the current context reports (GL_NUM_EXTENSIONS / glGetStringi), masked ones included.
std::vector<std::string> glExtensions();
/// Whether the current context has `name` and it is not masked.
bool hasGlExtension(std::string_view name);
/// Whether `name` is listed in SOSVR_DISABLE_GL_EXTENSIONS.
bool isExtensionMasked(std::string_view name);

}  // namespace sosvr::gles
