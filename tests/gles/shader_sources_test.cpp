// Embedded shader files and their composition, without a GL context.
#include <gtest/gtest.h>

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
