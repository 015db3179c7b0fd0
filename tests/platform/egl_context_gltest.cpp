// The headless EGL path: surfaceless Mesa on this machine, no environment variable needed.
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/gles/gl.hpp"
#include "sosvr/platform/egl_error.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::platform {
namespace {

TEST(HeadlessContext, OpensAGles3ContextWithoutASurface) {
  const HeadlessContext& context = test::glContext();
  ASSERT_TRUE(context);
  EXPECT_EQ(context.display().kind(), DisplayKind::MesaSurfaceless);  // the first path, available on Mesa
  EXPECT_FALSE(context.usesPbuffer());
  EXPECT_EQ(eglGetCurrentContext(), context.context());
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_GE(major, 3);
}

TEST(HeadlessContext, IsMoveOnlyAndASecondOneCanCoexist) {
  HeadlessContext second = HeadlessContext::create();
  EXPECT_TRUE(second);
  HeadlessContext moved(std::move(second));
  EXPECT_FALSE(second);  // NOLINT(bugprone-use-after-move)
  EXPECT_TRUE(moved);
  moved = HeadlessContext();  // destroys it; the shared context must survive
  test::glContext().makeCurrent();
  EXPECT_EQ(eglGetCurrentContext(), test::glContext().context());
}

TEST(EglError, NamesTheCallAndTheError) {
  EXPECT_EQ(eglErrorName(EGL_BAD_DISPLAY), "EGL_BAD_DISPLAY");
  EXPECT_EQ(eglErrorName(0x1234), "0x1234");
  eglInitialize(EGL_NO_DISPLAY, nullptr, nullptr);  // sets EGL_BAD_DISPLAY
  try {
    throwEglError("eglInitialize");
    FAIL();
  } catch (const EglError& e) {
    EXPECT_STREQ(e.what(), "eglInitialize failed: EGL_BAD_DISPLAY");
  }
}

TEST(EglDisplay, ReportsExtensions) {
  const EglDisplay& display = test::glContext().display();
  EXPECT_TRUE(display.hasExtension("EGL_KHR_surfaceless_context"));
  EXPECT_FALSE(display.hasExtension("EGL_KHR_surfaceless"));  // a prefix is not a match
  EXPECT_TRUE(hasClientExtension("EGL_MESA_platform_surfaceless"));
  EXPECT_TRUE(extensionListHas("A B C", "C"));
  EXPECT_FALSE(extensionListHas("AB C", "A"));
}

}  // namespace
}  // namespace sosvr::platform
