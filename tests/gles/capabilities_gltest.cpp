// The headless conformance test for the target driver: the same checks as `sosvr probe`.
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/gles/capabilities.hpp"

namespace sosvr::gles {
namespace {

TEST(Capabilities, DriverMeetsEveryRequirementOfTheRenderer) {
  const CapabilityReport report = probeCapabilities();
  for (const auto& c : report.checks)
    if (c.required) {
      EXPECT_TRUE(c.ok) << c.name << " = " << c.value;
    }
  EXPECT_TRUE(report.meetsRequirements());
  EXPECT_EQ(report.version.rfind("OpenGL ES 3.", 0), 0u) << report.version;
  EXPECT_FALSE(report.extensions.empty());
  EXPECT_NO_GL_ERROR();
}

TEST(Capabilities, ThisMachineRunsLlvmpipe) {
  // CI and the README's figures assume Mesa's software rasterizer; a different driver here means a changed machine.
  EXPECT_NE(probeCapabilities().renderer.find("llvmpipe"), std::string::npos);
}

}  // namespace
}  // namespace sosvr::gles
