#include "sosvr/gles/program.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/shader_sources.hpp"

namespace sosvr::gles {

namespace {

std::string trimmed(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == ' ' || log.back() == '\0')) log.pop_back();
  constexpr size_t kMax = 4000;
  if (log.size() > kMax) log = log.substr(0, kMax) + " …";
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return trimmed(log);
}

std::string hex(GLenum value) {
  char text[16];
  std::snprintf(text, sizeof text, "%04X", value);
  return text;
}

bool isSamplerType(GLenum type) {
  switch (type) {
    case GL_SAMPLER_2D: case GL_SAMPLER_3D: case GL_SAMPLER_CUBE: case GL_SAMPLER_2D_SHADOW: case GL_SAMPLER_2D_ARRAY:
    case GL_INT_SAMPLER_2D: case GL_UNSIGNED_INT_SAMPLER_2D: case GL_SAMPLER_2D_ARRAY_SHADOW: case GL_SAMPLER_CUBE_SHADOW:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::vector<std::string> declaredUniforms(const std::vector<std::string>& sources) {
  // `uniform [precision] Type name[N];` at file scope; block comments are not used around declarations here.
  static const std::regex declaration(R"(^\s*uniform\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+))");
  std::vector<std::string> names;
  for (const std::string& source : sources) {
    std::istringstream lines(source);
    std::string line;
    std::smatch match;
    while (std::getline(lines, line))
      if (std::regex_search(line, match, declaration)) names.push_back(match[1]);
  }
  return names;
}

Shader::Shader(GLenum stage) : handle_(glCreateShader(stage)) {}

bool Shader::compile(const std::string& source, std::string& log) {
  const char* text = source.c_str();
  glShaderSource(id(), 1, &text, nullptr);
  glCompileShader(id());
  GLint ok = GL_FALSE;
  glGetShaderiv(id(), GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return true;
  GLint length = 0;
  glGetShaderiv(id(), GL_INFO_LOG_LENGTH, &length);
  log.assign(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(id(), length, nullptr, log.data());
  log = trimmed(log);
  return false;
}

Program::Program() : handle_(glCreateProgram()) {}

void uploadUniform(GLint location, int value) { glUniform1i(location, value); }
void uploadUniform(GLint location, float value) { glUniform1f(location, value); }
void uploadUniform(GLint location, const glm::vec2& v) { glUniform2fv(location, 1, glm::value_ptr(v)); }
void uploadUniform(GLint location, const glm::vec3& v) { glUniform3fv(location, 1, glm::value_ptr(v)); }
void uploadUniform(GLint location, const glm::vec4& v) { glUniform4fv(location, 1, glm::value_ptr(v)); }
void uploadUniform(GLint location, const glm::ivec2& v) { glUniform2iv(location, 1, glm::value_ptr(v)); }
void uploadUniform(GLint location, const glm::mat3& m) { glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(m)); }
void uploadUniform(GLint location, const glm::mat4& m) { glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(m)); }

void Program::set(std::string_view name, int value) const { uploadUniform(uniformLocation(name, GL_INT), value); }
void Program::set(std::string_view name, float value) const { uploadUniform(uniformLocation(name, GL_FLOAT), value); }
void Program::set(std::string_view name, const glm::vec2& v) const { uploadUniform(uniformLocation(name, GL_FLOAT_VEC2), v); }
void Program::set(std::string_view name, const glm::vec3& v) const { uploadUniform(uniformLocation(name, GL_FLOAT_VEC3), v); }
void Program::set(std::string_view name, const glm::vec4& v) const { uploadUniform(uniformLocation(name, GL_FLOAT_VEC4), v); }
void Program::set(std::string_view name, const glm::ivec2& v) const { uploadUniform(uniformLocation(name, GL_INT_VEC2), v); }
void Program::set(std::string_view name, const glm::mat3& m) const { uploadUniform(uniformLocation(name, GL_FLOAT_MAT3), m); }
void Program::set(std::string_view name, const glm::mat4& m) const { uploadUniform(uniformLocation(name, GL_FLOAT_MAT4), m); }

void Program::describeUniforms(std::string_view label, const std::vector<std::string>& sources) {
  label_ = label;
  declared_ = declaredUniforms(sources);
  active_.clear();
  GLint count = 0, longest = 0;
  glGetProgramiv(id(), GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  std::string name(static_cast<size_t>(std::max(longest, 1)), '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(id(), static_cast<GLuint>(i), longest, &length, &size, &type, name.data());
    std::string key = name.substr(0, static_cast<size_t>(length));
    if (key.ends_with("[0]")) key.resize(key.size() - 3);
    active_[key] = ActiveUniform{type};
  }
}

GLint Program::uniformLocation(std::string_view name, GLenum glType) const {
  std::string_view element = name;  // "uPanorama[2]" -> "uPanorama"
  if (element.ends_with(']')) element = element.substr(0, element.rfind('['));
  const std::string_view base = element.substr(0, element.find_first_of(".["));
  if (std::find(declared_.begin(), declared_.end(), base) == declared_.end())
    throw GlError("uniform '" + std::string(name) + "' is not declared in " + label_);
  if (const auto it = active_.find(element); it != active_.end()) {
    const GLenum type = it->second.type;
    const bool fits = type == glType || (glType == GL_INT && (type == GL_BOOL || isSamplerType(type)));
    if (!fits)
      throw GlError("uniform '" + std::string(name) + "' of " + label_ + " has GL type 0x" + hex(type) + ", set as 0x" + hex(glType));
  }
  return glGetUniformLocation(id(), std::string(name).c_str());
}

Program& Program::setLabel(std::string_view label) {
  setObjectLabel(GL_PROGRAM_KHR, id(), label);
  return *this;
}

ProgramBuild tryBuildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                             const std::vector<std::string>& defines) {
  ProgramBuild out;
  ComposedShader vertexSource, fragmentSource;
  try {
    vertexSource = composeShaderWithLines(vertexFile, defines);
    fragmentSource = composeShaderWithLines(fragmentFile, defines);
  } catch (const GlError& e) {
    out.message = e.what();
    return out;
  }
  Shader vertex(GL_VERTEX_SHADER), fragment(GL_FRAGMENT_SHADER);
  std::string log;
  // One line for the user (file:line: the driver's words); the full log follows for the developer.
  if (!vertex.compile(vertexSource.source, log)) {
    out.message = "shader does not compile: " + shaderLogLine(log, vertexSource);
    out.log = log;
    return out;
  }
  if (!fragment.compile(fragmentSource.source, log)) {
    out.message = "shader does not compile: " + shaderLogLine(log, fragmentSource);
    out.log = log;
    return out;
  }
  Program program;
  glAttachShader(program.id(), vertex.id());
  glAttachShader(program.id(), fragment.id());
  glLinkProgram(program.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    out.log = programLog(program.id());
    const size_t start = out.log.find_first_not_of("\n ");
    out.message = "shaders do not link: " + std::string(vertexFile) + " + " + std::string(fragmentFile) + ": " +
                  (start == std::string::npos ? std::string("(no log)") : out.log.substr(start, out.log.find('\n', start) - start));
    return out;
  }
  glDetachShader(program.id(), vertex.id());
  glDetachShader(program.id(), fragment.id());
  const std::string label = std::string(vertexFile) + " + " + std::string(fragmentFile);
  program.setLabel(label);
  program.describeUniforms(label, {vertexSource.source, fragmentSource.source});
  out.program = std::move(program);
  out.ok = true;
  return out;
}

Program buildProgram(std::string_view vertexFile, std::string_view fragmentFile, const std::vector<std::string>& defines) {
  ProgramBuild build = tryBuildProgram(vertexFile, fragmentFile, defines);
  if (!build.ok) throw GlError(build.message);
  return std::move(build.program);
}

}  // namespace sosvr::gles
