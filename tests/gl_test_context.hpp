#pragma once
// The shared GL context of a GL test program, and a check for GL errors after each step.
#include <gtest/gtest.h>

#include "sosvr/gles/gl_error.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::test {

const platform::HeadlessContext& glContext();

}  // namespace sosvr::test

#define EXPECT_NO_GL_ERROR() EXPECT_EQ(::sosvr::gles::takeGlErrors(), "")
