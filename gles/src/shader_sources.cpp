#include "sosvr/gles/shader_sources.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

namespace {

// Line numbers handed to the driver: file K's line n is K * kLineBlock + n. The file is recovered from the line number
// alone, because drivers do not report source-string numbers reliably (Mesa 22.3 gives 0 for the first error of a
// function in an included file and the right number for the next).
constexpr int kLineBlock = 100000;

std::string lineDirective(int index, int line) {
  return "#line " + std::to_string(index * kLineBlock + line) + " " + std::to_string(index) + "\n";
}

// Appends `name` with its includes expanded. Each file's text is preceded by a #line directive for its first line,
// and the includer resumes with one for the line after its #include (shaderLogLine reads them back).
void expand(std::string_view name, ComposedShader& out, std::set<std::string, std::less<>>& included, int depth) {
  if (depth > 8) throw GlError("shader " + std::string(name) + ": includes nested too deeply");
  if (!included.insert(std::string(name)).second) return;
  const std::string source = shaderSource(name);
  const int index = static_cast<int>(out.files.size());
  out.files.emplace_back(name);
  out.source += lineDirective(index, 1);
  size_t pos = 0;
  int lineNumber = 1;
  while (pos < source.size()) {
    const size_t end = std::min(source.find('\n', pos), source.size());
    const std::string_view line = std::string_view(source).substr(pos, end - pos);
    if (line.starts_with("#include \"")) {
      const size_t close = line.find('"', 10);
      if (close == std::string_view::npos)
        throw GlError("shader " + std::string(name) + ":" + std::to_string(lineNumber) + ": malformed #include");
      expand(line.substr(10, close - 10), out, included, depth + 1);
      out.source += lineDirective(index, lineNumber + 1);
    } else {
      out.source.append(line);
      out.source.push_back('\n');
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

std::string shaderSource(std::string_view name) {
  const std::string_view embedded = embeddedShaderSource(name);  // only the project's file names, also when overridden
  const char* directory = std::getenv("SOSVR_SHADER_DIR");
  if (!directory || !*directory) return std::string(embedded);
  std::error_code ec;
  // A folder that is not there is a slip (a relative path from elsewhere, a typo), not "no overrides": every shader
  // would silently be the embedded one.
  if (!std::filesystem::is_directory(directory, ec)) throw GlError(std::string("SOSVR_SHADER_DIR=") + directory + ": not a folder");
  const std::filesystem::path path = std::filesystem::path(directory) / std::string(name);
  if (!std::filesystem::exists(path, ec)) return std::string(embedded);
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw GlError(path.string() + ": cannot read (SOSVR_SHADER_DIR)");
  return text;
}

ComposedShader composeShaderWithLines(std::string_view name, const std::vector<std::string>& defines) {
  ComposedShader out;
  out.source = "#version 300 es\n";
  for (const auto& d : defines) out.source += "#define " + d + "\n";
  // highp everywhere: the SOS inverse map loses whole pixels in mediump.
  out.source += "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
  out.files.emplace_back("(version, defines and precision lines)");  // source string 0 until the first #line
  std::set<std::string, std::less<>> included;
  expand(name, out, included, 0);
  return out;
}

std::string composeShader(std::string_view name, const std::vector<std::string>& defines) {
  return composeShaderWithLines(name, defines).source;
}

std::string shaderLogLine(const std::string& log, const ComposedShader& composed) {
  // Drivers write "0:12(3): error: …" (Mesa) or "ERROR: 0:12: …" (Adreno, Mali, glslang): source string, line.
  static const std::regex location(R"((\d+):(\d+)(\(\d+\))?:\s*(.*))");
  std::string first, rest;
  int errors = 0;
  size_t pos = 0;
  while (pos < log.size()) {
    const size_t end = std::min(log.find('\n', pos), log.size());
    const std::string line = log.substr(pos, end - pos);
    pos = end + 1;
    std::smatch m;
    if (!std::regex_search(line, m, location)) continue;
    const bool isError = line.find("error") != std::string::npos || line.find("ERROR") != std::string::npos;
    if (!isError) continue;
    ++errors;
    if (!first.empty()) continue;
    const long long reported = std::stoll(m[2].str());
    size_t file = static_cast<size_t>(reported / kLineBlock);
    long long lineInFile = reported % kLineBlock;
    if (file >= composed.files.size()) file = std::stoul(m[1].str()), lineInFile = reported;  // #line ignored
    const std::string where = file < composed.files.size() ? composed.files[file] : "source " + m[1].str();
    std::string message = m[4].str();
    if (message.rfind("error: ", 0) == 0) message.erase(0, 7);
    first = where + ":" + std::to_string(lineInFile) + ": " + message;
  }
  if (first.empty()) {  // no location the format above knows: the log's first non-empty line as it stands
    const size_t start = log.find_first_not_of("\n ");
    return start == std::string::npos ? "(the driver gave no log)" : log.substr(start, log.find('\n', start) - start);
  }
  if (errors > 1) first += " (and " + std::to_string(errors - 1) + " more error" + (errors > 2 ? "s" : "") + ")";
  return first;
}

}  // namespace sosvr::gles
