#pragma once
// Shaders and programs built from embedded files. A failed compile or link comes back with the file's name and the
// driver's trimmed log.
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "sosvr/gles/handle.hpp"

namespace sosvr::gles {

struct ShaderDeleter {
  static void destroy(GLuint id) { glDeleteShader(id); }
};
struct ProgramDeleter {
  static void destroy(GLuint id) { glDeleteProgram(id); }
};

/// A compiled shader stage, move-only.
class Shader {
 public:
  explicit Shader(NoCreateT) noexcept {}
  explicit Shader(GLenum stage);
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  /// Compiles `source`; false with the driver's log in `log` on failure.
  bool compile(const std::string& source, std::string& log);

 private:
  Handle<ShaderDeleter> handle_;
};

/// A linked program, move-only.
class Program {
 public:
  explicit Program(NoCreateT) noexcept {}
  Program();
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  void use() const { glUseProgram(id()); }
  GLint uniform(std::string_view name) const;

  void set(std::string_view name, int value) const;
  void set(std::string_view name, float value) const;
  void set(std::string_view name, const glm::vec2& value) const;
  void set(std::string_view name, const glm::vec3& value) const;
  void set(std::string_view name, const glm::vec4& value) const;
  void set(std::string_view name, const glm::ivec2& value) const;
  void set(std::string_view name, const glm::mat3& value) const;
  void set(std::string_view name, const glm::mat4& value) const;
  Program& setLabel(std::string_view label);

 private:
  friend struct ProgramBuild;
  Handle<ProgramDeleter> handle_;
};

/// The outcome of building a program: `ok` with the program, or a one-line message ("shader does not compile:
/// splat.vert:12: 'x' undeclared (and 2 more errors)") and the driver's whole log.
struct ProgramBuild {
  Program program{NoCreate};
  bool ok = false;
  std::string message;
  std::string log;
};

/// Compiles `vertexFile` and `fragmentFile` (names in gles/shaders/, or SOSVR_SHADER_DIR's copies) with `defines` and
/// links them. Never throws for a driver failure: the message names the file and line of the first error with the
/// driver's words for it, traced through includes by `#line`.
ProgramBuild tryBuildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                             const std::vector<std::string>& defines = {});

/// tryBuildProgram, throwing GlError with its message on failure.
Program buildProgram(std::string_view vertexFile, std::string_view fragmentFile,
                     const std::vector<std::string>& defines = {});

}  // namespace sosvr::gles
