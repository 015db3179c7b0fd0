// main() for GL test programs: one headless EGL context (surfaceless llvmpipe here) shared by every test, as Magnum's GL
// tests do; a driver without GLES 3 makes every test fail with the EGL error rather than skip silently. The driver is
// chosen by environment (GALLIUM_DRIVER=softpipe on Mesa) and printed first; SOSVR_EXPECT_GL_DRIVER=NAME (CI's driver
// matrix) fails the program when the driver's GL_RENDERER does not start with NAME, so that a driver the environment
// failed to select never passes as the one asked for.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::test {

namespace {
platform::HeadlessContext* gContext = nullptr;
}

const platform::HeadlessContext& glContext() { return *gContext; }

}  // namespace sosvr::test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (GTEST_FLAG_GET(list_tests)) return RUN_ALL_TESTS();  // CTest discovery needs no context
  try {
    static sosvr::platform::HeadlessContext context = sosvr::platform::HeadlessContext::create({.debug = true});
    sosvr::test::gContext = &context;
    const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::printf("GL driver: %s, %s\n", renderer.c_str(), reinterpret_cast<const char*>(glGetString(GL_VERSION)));
    const char* expected = std::getenv("SOSVR_EXPECT_GL_DRIVER");
    if (expected && *expected && renderer.rfind(expected, 0) != 0) {
      std::fprintf(stderr, "GL tests: the driver is '%s', but SOSVR_EXPECT_GL_DRIVER asks for '%s'\n", renderer.c_str(), expected);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "GL tests need a headless GLES 3 context: %s\n", e.what());
    return 1;
  }
  return RUN_ALL_TESTS();
}
