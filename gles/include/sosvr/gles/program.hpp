#pragma once
// Shaders and programs built from embedded files. A failed compile or link comes back with the file's name and the
// driver's trimmed log. Uniforms are found by name once, when a pass builds its program: a name that neither shader
// declares, or a value of the wrong type, throws there (Uniform<T>), never a silent no-op at draw time.
#include <map>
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

  /// The location of uniform `name` ("uSos.radius", "uPanorama[2]"), checked against the program: throws GlError when
  /// neither shader declares it (a misspelt name) or when it is active with a GL type other than `glType` (an int
  /// also fits a bool or a sampler). A declared uniform the compiler dropped (unused in this variant) gives -1, which
  /// GL ignores.
  GLint uniformLocation(std::string_view name, GLenum glType) const;

  /// Sets a uniform looked up by name now (checked as uniformLocation): for one-off uses; a pass keeps Uniform<T>s.
  void set(std::string_view name, int value) const;
  void set(std::string_view name, float value) const;
  void set(std::string_view name, const glm::vec2& value) const;
  void set(std::string_view name, const glm::vec3& value) const;
  void set(std::string_view name, const glm::vec4& value) const;
  void set(std::string_view name, const glm::ivec2& value) const;
  void set(std::string_view name, const glm::mat3& value) const;
  void set(std::string_view name, const glm::mat4& value) const;
  Program& setLabel(std::string_view label);

  /// Records what uniformLocation checks against: the base names the sources declare and the linked program's
  /// active uniforms. tryBuildProgram calls it after linking.
  void describeUniforms(std::string_view label, const std::vector<std::string>& sources);

 private:
  struct ActiveUniform {
    GLenum type = 0;
  };
  Handle<ProgramDeleter> handle_;
  std::string label_;
  std::vector<std::string> declared_;              // base names of `uniform` declarations in the sources
  std::map<std::string, ActiveUniform, std::less<>> active_;  // by name, "[0]" of arrays dropped
};

/// The GL type a uniform of C++ type T has.
template <class T>
constexpr GLenum uniformGlType();
template <> constexpr GLenum uniformGlType<int>() { return GL_INT; }
template <> constexpr GLenum uniformGlType<float>() { return GL_FLOAT; }
template <> constexpr GLenum uniformGlType<glm::vec2>() { return GL_FLOAT_VEC2; }
template <> constexpr GLenum uniformGlType<glm::vec3>() { return GL_FLOAT_VEC3; }
template <> constexpr GLenum uniformGlType<glm::vec4>() { return GL_FLOAT_VEC4; }
template <> constexpr GLenum uniformGlType<glm::ivec2>() { return GL_INT_VEC2; }
template <> constexpr GLenum uniformGlType<glm::mat3>() { return GL_FLOAT_MAT3; }
template <> constexpr GLenum uniformGlType<glm::mat4>() { return GL_FLOAT_MAT4; }

/// Uploads `value` to `location` of the program in use.
void uploadUniform(GLint location, int value);
void uploadUniform(GLint location, float value);
void uploadUniform(GLint location, const glm::vec2& value);
void uploadUniform(GLint location, const glm::vec3& value);
void uploadUniform(GLint location, const glm::vec4& value);
void uploadUniform(GLint location, const glm::ivec2& value);
void uploadUniform(GLint location, const glm::mat3& value);
void uploadUniform(GLint location, const glm::mat4& value);

/// A uniform of type T in one program, located once (Program::uniformLocation's checks apply then); set() uploads to
/// the program in use.
template <class T>
class Uniform {
 public:
  Uniform() = default;
  Uniform(const Program& program, std::string_view name) : location_(program.uniformLocation(name, uniformGlType<T>())) {}
  void set(const T& value) const { uploadUniform(location_, value); }
  GLint location() const { return location_; }

 private:
  GLint location_ = -1;
};

/// The base names of the file-scope `uniform` declarations in GLSL sources ("uSos" for `uniform SosGeometry uSos;`).
std::vector<std::string> declaredUniforms(const std::vector<std::string>& sources);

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
