// GL object wrappers on a real context: creation, deletion, labels, framebuffer checks, shader failures.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "require.hpp"
#include "scratch_folder.hpp"
#include "gl_test_context.hpp"
#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/extensions.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/query.hpp"
#include "sosvr/gles/shader_sources.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {
namespace {

// The ray maps of sos_geometry.glsl are compiled for one radius profile.
const std::string kCosine = sosProfileDefine(RadiusProfile::Cosine);

TEST(GlObjects, CreateAndDeleteRealNames) {
  GLuint textureId = 0;
  {
    Texture2D texture;
    texture.allocate(GL_RGBA8, 8, 4).setFilter(GL_NEAREST, GL_NEAREST).setLabel("test texture");
    textureId = texture.id();
    EXPECT_NE(textureId, 0u);
    EXPECT_TRUE(glIsTexture(textureId));
    Texture2D moved = std::move(texture);
    EXPECT_EQ(moved.id(), textureId);
    EXPECT_EQ(moved.width(), 8);
  }
  EXPECT_FALSE(glIsTexture(textureId));  // deleted exactly when its owner went away
  Buffer buffer;
  const std::vector<std::byte> bytes(64);
  buffer.setData(GL_ARRAY_BUFFER, bytes);
  VertexArray vao;
  vao.setLabel("test vao");
  Query query;
  EXPECT_TRUE(buffer && vao && query);
  EXPECT_NO_GL_ERROR();
}

TEST(GlObjects, LabelsReachTheDriverWhenKhrDebugIsPresent) {
  if (isExtensionMasked("GL_KHR_debug")) GTEST_SKIP() << "GL_KHR_debug masked (the fallback run)";
  if (!debugOutputAvailable()) SOSVR_SKIP_UNLESS_REQUIRED("GL_KHR_debug missing");
  Texture2D texture;
  texture.allocate(GL_R32F, 2, 2).setLabel("labelled");
  auto getLabel = reinterpret_cast<PFNGLGETOBJECTLABELKHRPROC>(eglGetProcAddress("glGetObjectLabelKHR"));
  ASSERT_NE(getLabel, nullptr);
  char label[32] = {};
  GLsizei length = 0;
  getLabel(GL_TEXTURE, texture.id(), sizeof label, &length, label);
  EXPECT_STREQ(label, "labelled");
}

TEST(GlObjects, DebugCallbackReceivesDriverMessages) {
  if (isExtensionMasked("GL_KHR_debug")) GTEST_SKIP() << "GL_KHR_debug masked (the fallback run)";
  if (!debugOutputAvailable()) SOSVR_SKIP_UNLESS_REQUIRED("GL_KHR_debug missing");
  std::vector<std::string> messages;
  ASSERT_TRUE(setDebugCallback([&](const DebugMessage& m) { messages.emplace_back(m.text); }));
  glEnable(0xFFFF);  // GL_INVALID_ENUM, which Mesa also reports through KHR_debug
  setDebugCallback({});
  takeGlErrors();
  EXPECT_FALSE(messages.empty());
}

TEST(GlObjects, FramebufferCompletenessIsCheckedAndNamed) {
  Texture2D colour;
  colour.allocate(GL_R32F, 16, 16);
  Framebuffer fbo;
  fbo.attach(GL_COLOR_ATTACHMENT0, colour);
  EXPECT_NO_THROW(fbo.requireComplete("r32f target"));
  Framebuffer empty;
  try {
    empty.requireComplete("empty target");
    FAIL();
  } catch (const GlError& e) {
    EXPECT_STREQ(e.what(), "empty target: framebuffer GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_NO_GL_ERROR();
}

TEST(GlObjects, ShaderBuildsFromEmbeddedFiles) {
  const ProgramBuild build = tryBuildProgram("fullscreen.vert", "geometry_check.frag", {kCosine});
  EXPECT_TRUE(build.ok) << build.message;
  EXPECT_TRUE(build.program);
}

TEST(GlObjects, CompileFailureNamesTheFileAndCarriesTheDriverLog) {
  // A define that breaks the source (vec4 becomes int): the error is named at the line of fullscreen.vert that uses
  // it, with the driver's words, on one line; the whole log is kept.
  const ProgramBuild build = tryBuildProgram("fullscreen.vert", "geometry_check.frag", {kCosine, "vec4 int"});
  EXPECT_FALSE(build.ok);
  EXPECT_FALSE(build.program);
  EXPECT_EQ(build.message, "shader does not compile: fullscreen.vert:7: too many parameters to `int' constructor");
  EXPECT_EQ(build.message.find('\n'), std::string::npos) << build.message;
  EXPECT_FALSE(build.log.empty());
  EXPECT_THROW(buildProgram("fullscreen.vert", "no_such.frag"), GlError);
}

// Uniforms are checked when a pass locates them: a misspelt name fails then, with the program named, rather than
// setting nothing at draw time; so does a value of the wrong type. A declared uniform that a variant leaves unused
// (compiled out) is fine and ignored.
TEST(GlObjects, UniformsAreCheckedWhenLocated) {
  const Program program = buildProgram("fullscreen.vert", "geometry_check.frag", {kCosine});
  EXPECT_GE(Uniform<int>(program, "uDirection").location(), 0);
  EXPECT_GE(Uniform<float>(program, "uSos.radius").location(), 0);
  EXPECT_GE(Uniform<int>(program, "uInput").location(), 0);  // a sampler takes a texture unit
  try {
    Uniform<int>(program, "uDirecton");
    ADD_FAILURE() << "a misspelt uniform was accepted";
  } catch (const GlError& e) {
    EXPECT_EQ(std::string(e.what()), "uniform 'uDirecton' is not declared in fullscreen.vert + geometry_check.frag");
  }
  EXPECT_THROW(Uniform<float>(program, "uDirection"), GlError);   // an int set as a float
  EXPECT_THROW(Uniform<glm::vec3>(program, "uPanorama"), GlError);  // a vec2 set as a vec3
  EXPECT_THROW(program.set("uNoSuchThing", 1), GlError);           // the by-name setter checks the same way

  // depth_decoding.glsl declares uInverseDepth only for DEPTH_U16; with float depth it is compiled out.
  const Program floatDepth = buildProgram("fullscreen.vert", "lookup_merge.frag", {kCosine, "MERGE_CLASS kClassFar"});
  EXPECT_EQ(Uniform<glm::vec2>(floatDepth, "uInverseDepth").location(), -1);
  EXPECT_EQ(Uniform<int>(floatDepth, "uHypotheses").location(), -1);  // the far-field class never reads it
  EXPECT_GE(Uniform<glm::vec2>(floatDepth, "uPanorama[3]").location(), 0);
  EXPECT_THROW(Uniform<glm::vec2>(floatDepth, "uPanoramas[3]"), GlError);
  EXPECT_NO_GL_ERROR();
}

TEST(GlObjects, DeclaredUniformsAreReadFromTheSources) {
  EXPECT_EQ(declaredUniforms({"uniform highp sampler2D uA;\n  uniform SosGeometry uSos;\nuniform vec2 uP[4];\n// uniform int uNot\n"}),
            (std::vector<std::string>{"uA", "uSos", "uP"}));
}

// A mistake in a shader file, edited in SOSVR_SHADER_DIR without a rebuild, is reported at its own file and line,
// also when it sits in an included file.
TEST(GlObjects, CompileFailureIsTracedToTheFileAndLineThroughIncludes) {
  const sosvr::test::ScratchFolder scratch;
  const auto& dir = scratch.path();
  std::string geometry(embeddedShaderSource("sos_geometry.glsl"));
  const size_t line19 = [&] { size_t at = 0; for (int k = 1; k < 19; ++k) at = geometry.find('\n', at) + 1; return at; }();
  geometry.insert(line19, "float sosBroken() { return undeclaredThing; }\n");  // becomes line 19, after the struct
  std::ofstream(dir / "sos_geometry.glsl") << geometry;
  ::setenv("SOSVR_SHADER_DIR", dir.c_str(), 1);
  const ProgramBuild build = tryBuildProgram("fullscreen.vert", "geometry_check.frag", {kCosine});
  ::unsetenv("SOSVR_SHADER_DIR");
  EXPECT_FALSE(build.ok);
  EXPECT_EQ(build.message, "shader does not compile: sos_geometry.glsl:19: `undeclaredThing' undeclared (and 1 more error)") << build.log;
}

TEST(GlObjects, ExtensionMaskHidesExtensions) {
  if (isExtensionMasked("GL_KHR_debug")) GTEST_SKIP() << "GL_KHR_debug masked already (the fallback run)";
  if (!hasGlExtension("GL_KHR_debug")) SOSVR_SKIP_UNLESS_REQUIRED("GL_KHR_debug missing");
  ::setenv("SOSVR_DISABLE_GL_EXTENSIONS", "GL_OES_texture_float_linear,GL_KHR_debug", 1);
  EXPECT_FALSE(hasGlExtension("GL_KHR_debug"));
  EXPECT_FALSE(debugOutputAvailable());  // the fallback path: labels and callbacks become no-ops
  EXPECT_FALSE(setDebugCallback([](const DebugMessage&) {}));
  ::unsetenv("SOSVR_DISABLE_GL_EXTENSIONS");
  EXPECT_TRUE(hasGlExtension("GL_KHR_debug"));
  EXPECT_FALSE(hasGlExtension("GL_SOSVR_not_an_extension"));
}

}  // namespace
}  // namespace sosvr::gles
