#include "sosvr/gles/shader_sources.hpp"

#include <set>

#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

namespace {

void expand(std::string_view name, std::string& out, std::set<std::string, std::less<>>& included, int depth) {
  if (depth > 8) throw GlError("shader " + std::string(name) + ": includes nested too deeply");
  if (!included.insert(std::string(name)).second) return;
  const std::string_view source = embeddedShaderSource(name);
  size_t pos = 0;
  int lineNumber = 1;
  while (pos < source.size()) {
    const size_t end = std::min(source.find('\n', pos), source.size());
    const std::string_view line = source.substr(pos, end - pos);
    if (line.starts_with("#include \"")) {
      const size_t close = line.find('"', 10);
      if (close == std::string_view::npos)
        throw GlError("shader " + std::string(name) + ":" + std::to_string(lineNumber) + ": malformed #include");
      expand(line.substr(10, close - 10), out, included, depth + 1);
    } else {
      out.append(line);
      out.push_back('\n');
    }
    pos = end + 1;
    ++lineNumber;
  }
}

}  // namespace

std::string_view embeddedShaderSource(std::string_view name) {
  for (const auto& shader : embeddedShaders())
    if (shader.name == name) return shader.source;
  throw GlError("no embedded shader named '" + std::string(name) + "'");
}

std::string composeShader(std::string_view name, const std::vector<std::string>& defines) {
  std::string out = "#version 300 es\n";
  for (const auto& d : defines) out += "#define " + d + "\n";
  // highp everywhere: the SOS inverse map loses whole pixels in mediump.
  out += "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
  std::set<std::string, std::less<>> included;
  expand(name, out, included, 0);
  return out;
}

}  // namespace sosvr::gles
