#include "sosvr/gles/program.hpp"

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

}  // namespace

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

GLint Program::uniform(std::string_view name) const { return glGetUniformLocation(id(), std::string(name).c_str()); }

void Program::set(std::string_view name, int value) const { glUniform1i(uniform(name), value); }
void Program::set(std::string_view name, float value) const { glUniform1f(uniform(name), value); }
void Program::set(std::string_view name, const glm::vec2& v) const { glUniform2fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(std::string_view name, const glm::vec3& v) const { glUniform3fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(std::string_view name, const glm::vec4& v) const { glUniform4fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(std::string_view name, const glm::ivec2& v) const { glUniform2iv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(std::string_view name, const glm::mat3& m) const {
  glUniformMatrix3fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(std::string_view name, const glm::mat4& m) const {
  glUniformMatrix4fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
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
  program.setLabel(std::string(vertexFile) + "+" + std::string(fragmentFile));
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
