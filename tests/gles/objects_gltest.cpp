// GL object wrappers on a real context: creation, deletion, labels, framebuffer checks, shader failures.
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/extensions.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/query.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {
namespace {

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
  if (!debugOutputAvailable()) GTEST_SKIP() << "GL_KHR_debug missing or masked";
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
  if (!debugOutputAvailable()) GTEST_SKIP() << "GL_KHR_debug missing or masked";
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
  const ProgramBuild build = tryBuildProgram("fullscreen.vert", "geometry_check.frag");
  EXPECT_TRUE(build.ok) << build.message;
  EXPECT_TRUE(build.program);
}

TEST(GlObjects, CompileFailureNamesTheFileAndCarriesTheDriverLog) {
  // A define that breaks the source: the message must say which file failed and include the driver's words.
  const ProgramBuild build = tryBuildProgram("fullscreen.vert", "geometry_check.frag", {"vec4 int"});
  EXPECT_FALSE(build.ok);
  EXPECT_FALSE(build.program);
  EXPECT_EQ(build.message.rfind("compiling fullscreen.vert failed:\n", 0), 0u) << build.message;
  EXPECT_GT(build.message.size(), std::string("compiling fullscreen.vert failed:\n").size());
  EXPECT_THROW(buildProgram("fullscreen.vert", "no_such.frag"), GlError);
}

TEST(GlObjects, ExtensionMaskHidesExtensions) {
  if (isExtensionMasked("GL_KHR_debug") || !hasGlExtension("GL_KHR_debug")) GTEST_SKIP() << "GL_KHR_debug missing or masked already";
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
