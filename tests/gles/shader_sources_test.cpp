// Embedded shader files and their composition, without a GL context.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "scratch_folder.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/shader_sources.hpp"

namespace sosvr::gles {
namespace {

TEST(ShaderSources, EveryShaderFileIsEmbedded) {
  for (const char* name : {"sos_geometry.glsl", "fullscreen.vert", "geometry_check.frag"})
    EXPECT_FALSE(embeddedShaderSource(name).empty()) << name;
  EXPECT_THROW(embeddedShaderSource("missing.frag"), GlError);
}

TEST(ShaderSources, ComposeStartsWithVersionThenDefinesThenExpandsIncludes) {
  const std::string source = composeShader("geometry_check.frag", {"SOSVR_VARIANT 2", "SOSVR_FLAG"});
  EXPECT_EQ(source.rfind("#version 300 es\n#define SOSVR_VARIANT 2\n#define SOSVR_FLAG\n", 0), 0u);
  EXPECT_EQ(source.find("#include"), std::string::npos);
  EXPECT_NE(source.find("vec4 sosInverseMap("), std::string::npos);
  // The include lands before the code that uses it.
  EXPECT_LT(source.find("vec4 sosInverseMap("), source.find("void main()"));
}

TEST(ShaderSources, EachFileStartsWithALineDirectiveNamingItsIndex) {
  const ComposedShader composed = composeShaderWithLines("geometry_check.frag");
  ASSERT_GE(composed.files.size(), 3u);
  EXPECT_EQ(composed.files[1], "geometry_check.frag");
  EXPECT_EQ(composed.files[2], "sos_geometry.glsl");
  EXPECT_LT(composed.source.find("#line 100001 1\n"), composed.source.find("#line 200001 2\n"));
  // After the include, the includer resumes at the line after its #include.
  const std::string_view raw = embeddedShaderSource("geometry_check.frag");
  const size_t include = raw.find("#include \"sos_geometry.glsl\"");
  ASSERT_NE(include, std::string_view::npos);
  const int includeLine = 1 + static_cast<int>(std::count(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(include), '\n'));
  EXPECT_NE(composed.source.find("#line " + std::to_string(100000 + includeLine + 1) + " 1\n"), std::string::npos);
}

TEST(ShaderSources, DriverLogsBecomeOneLineNamingFileAndLine) {
  ComposedShader composed;
  composed.files = {"(version, defines and precision lines)", "lookup_merge.frag", "sos_geometry.glsl"};
  // Mesa; the file comes from the line number (file K's line n is K * 100000 + n): Mesa's source number can be 0.
  EXPECT_EQ(shaderLogLine("0:200041(12): error: `rayOrign' undeclared\n2:200041(12): error: operands to arithmetic operators must be numeric\n",
                          composed),
            "sos_geometry.glsl:41: `rayOrign' undeclared (and 1 more error)");
  // Adreno, Mali and glslang
  EXPECT_EQ(shaderLogLine("ERROR: 1:100007: 'x' : undeclared identifier\nERROR: 1 compilation errors.  No code generated.\n", composed),
            "lookup_merge.frag:7: 'x' : undeclared identifier");
  // A warning is not the error.
  EXPECT_EQ(shaderLogLine("1:100003(1): warning: unused\n1:100009(2): error: syntax error, unexpected '}'\n", composed),
            "lookup_merge.frag:9: syntax error, unexpected '}'");
  // The preamble keeps the driver's own numbering; a driver that ignored #line falls back to the source number.
  EXPECT_EQ(shaderLogLine("0:3(1): error: bad define\n", composed), "(version, defines and precision lines):3: bad define");
  EXPECT_EQ(shaderLogLine("2:9999999(1): error: odd\n", composed), "sos_geometry.glsl:9999999: odd");
  // A log without locations is passed on as its first line.
  EXPECT_EQ(shaderLogLine("\nout of memory\nsecond\n", composed), "out of memory");
  EXPECT_EQ(shaderLogLine("", composed), "(the driver gave no log)");
}

TEST(ShaderSources, ShaderDirOverridesEmbeddedFilesByName) {
  const sosvr::test::ScratchFolder scratch;
  const auto& dir = scratch.path();
  std::ofstream(dir / "fullscreen.vert") << "// edited\nvoid main() {}\n";
  ::setenv("SOSVR_SHADER_DIR", dir.c_str(), 1);
  EXPECT_EQ(shaderSource("fullscreen.vert"), "// edited\nvoid main() {}\n");
  EXPECT_EQ(shaderSource("splat.frag"), embeddedShaderSource("splat.frag"));  // not in the folder: embedded
  EXPECT_THROW(shaderSource("unknown.frag"), GlError);  // only the project's names
  ::unsetenv("SOSVR_SHADER_DIR");
  EXPECT_EQ(shaderSource("fullscreen.vert"), embeddedShaderSource("fullscreen.vert"));
}

// A shader folder that is not there (a relative path run from elsewhere, a typo) is an error naming it: falling back
// to the embedded files would run, and pass, what the user meant to replace.
TEST(ShaderSources, AShaderDirThatIsNotAFolderIsAnError) {
  ::setenv("SOSVR_SHADER_DIR", "/nonexistent/shaders", 1);
  try {
    shaderSource("splat.frag");
    ADD_FAILURE() << "no error for a missing SOSVR_SHADER_DIR";
  } catch (const GlError& e) {
    EXPECT_STREQ(e.what(), "SOSVR_SHADER_DIR=/nonexistent/shaders: not a folder");
  }
  ::unsetenv("SOSVR_SHADER_DIR");
}

TEST(ShaderSources, NoShaderFileUsesFeaturesBeyondGlslEs300) {
  // The version line is added by composeShader; files must not carry their own or ask for extensions on the
  // required path (glslangValidator checks the rest in its own test).
  for (const auto& shader : embeddedShaders()) {
    EXPECT_EQ(shader.source.find("#version"), std::string_view::npos) << shader.name;
    EXPECT_EQ(shader.source.find("#extension"), std::string_view::npos) << shader.name;
  }
}

}  // namespace
}  // namespace sosvr::gles
