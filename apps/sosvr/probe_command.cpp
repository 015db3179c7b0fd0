// `sosvr probe`: what this GL driver supports, and whether it meets the renderer's needs.
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct ProbeOptions {
  bool listExtensions = true;
};

int runProbe(const ProbeOptions& options) {
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const auto& display = context.display();
  std::printf("EGL display: %s (EGL %d.%d, %s)%s\n", std::string(platform::displayKindName(display.kind())).c_str(),
              display.majorVersion(), display.minorVersion(), display.vendor().c_str(),
              context.usesPbuffer() ? ", 1x1 pbuffer" : ", no surface");

  const gles::CapabilityReport report = gles::probeCapabilities();
  std::printf("GL_VENDOR:   %s\nGL_RENDERER: %s\nGL_VERSION:  %s\nGLSL:        %s\n\n", report.vendor.c_str(),
              report.renderer.c_str(), report.version.c_str(), report.glslVersion.c_str());
  std::printf("Capabilities the renderer needs:\n");
  for (const auto& c : report.checks) {
    const char* mark = c.required ? (c.ok ? "OK      " : "MISSING ") : (c.ok ? "optional" : "absent  ");
    std::printf("  %s %-46s %s\n", mark, c.name.c_str(), c.value.c_str());
  }
  if (options.listExtensions) {
    std::printf("\nExtensions (%zu):\n", report.extensions.size());
    for (const auto& e : report.extensions) std::printf("  %s\n", e.c_str());
  }
  if (!report.meetsRequirements()) {
    std::fprintf(stderr, "sosvr probe: this GL driver lacks a required capability (marked MISSING above)\n");
    return 1;
  }
  std::printf("\nAll required capabilities present.\n");
  return 0;
}

}  // namespace

Command addProbeCommand(CLI::App& parent) {
  auto options = std::make_shared<ProbeOptions>();
  CLI::App* sub = parent.add_subcommand("probe", "Print what this GL driver supports; exit 1 if a required capability is missing");
  sub->add_flag("!--no-extensions", options->listExtensions, "Do not list the GL extensions");
  return {sub, [options] { return runProbe(*options); }};
}

}  // namespace sosvr::app
