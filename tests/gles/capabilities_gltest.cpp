// The headless conformance test for the target driver: the same checks as `sosvr probe`.
#include <cstdlib>
#include <string>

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

TEST(Capabilities, ThisMachineRunsTheDriverAskedFor) {
  // CI's driver matrix runs Mesa's llvmpipe (the default here, and the README's figures) and softpipe
  // (GALLIUM_DRIVER=softpipe); a driver other than the one asked for means a changed machine, not a second driver.
  const char* gallium = std::getenv("GALLIUM_DRIVER");
  const std::string asked = gallium && *gallium ? gallium : "llvmpipe";
  EXPECT_EQ(probeCapabilities().renderer.rfind(asked, 0), 0u) << probeCapabilities().renderer << " is not " << asked;
}

}  // namespace
}  // namespace sosvr::gles
