// main() for GL test programs: one headless EGL context (surfaceless llvmpipe here) shared by every test, as Magnum's GL
// tests do; a driver without GLES 3 makes every test fail with the EGL error rather than skip silently.
#include <cstdio>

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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "GL tests need a headless GLES 3 context: %s\n", e.what());
    return 1;
  }
  return RUN_ALL_TESTS();
}
