// `sosvr selftest`: the conformance check to run first on a device (gles/self_test.hpp): one line per check, PASS or
// FAIL with the figure and its bound, the driver, a summary; exit 0 only when every check passes.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/gles/self_test.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct SelfTestOptions {
  std::string json;
  std::vector<std::string> scenes;
};

int runSelfTest(const SelfTestOptions& o) {
  if (!o.json.empty()) requireWritableOutput(o.json);
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::SelfTestReport report = gles::runSelfTest([&](const gles::SelfTestCheck& c) {
    std::printf("%s  %-10s %s: %s (bound: %s)\n", c.pass ? "PASS" : "FAIL", c.group.c_str(), c.name.c_str(), c.figure.c_str(),
                c.bound.c_str());
    std::fflush(stdout);
  }, o.scenes);
  const int failed = report.failed();
  std::printf("selftest: %s, %s: %zu checks, %zu passed, %d failed in %.1f s\n", report.renderer.c_str(), report.version.c_str(),
              report.checks.size(), report.checks.size() - static_cast<size_t>(failed), failed, report.seconds);
  if (!o.json.empty()) {
    nlohmann::json checks = nlohmann::json::array();
    for (const auto& c : report.checks)
      checks.push_back({{"group", c.group}, {"name", c.name}, {"pass", c.pass}, {"figure", c.figure}, {"bound", c.bound}});
    writeJsonFile(o.json, {{"renderer", report.renderer}, {"version", report.version}, {"checks", checks},
                           {"passed", report.checks.size() - static_cast<size_t>(failed)}, {"failed", failed},
                           {"seconds", report.seconds}});
  }
  std::fflush(stdout);
  if (failed > 0) {
    std::fprintf(stderr, "sosvr selftest: %d of %zu checks failed on %s (marked FAIL above)\n", failed, report.checks.size(),
                 report.renderer.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command addSelfTestCommand(CLI::App& parent) {
  auto o = std::make_shared<SelfTestOptions>();
  CLI::App* sub = parent.add_subcommand(
      "selftest", "Check this GL driver as the test suite does: capabilities, the behaviours the renderer relies on, every built-in "
                  "scene against the CPU reference and ray-traced truth; exit 1 if any check fails");
  sub->add_option("--json", o->json, "Write {renderer, version, checks: [{group, name, pass, figure, bound}], passed, failed, seconds}");
  std::vector<std::string> names;
  for (const auto& info : builtinScenes()) names.emplace_back(info.name);
  sub->add_option("--scene", o->scenes, "Check only these built-in scenes against the reference and truth (repeatable; the capability and "
                                        "behaviour checks always run)")
      ->check(CLI::IsMember(names));
  return {sub, [o] { return runSelfTest(*o); }};
}

}  // namespace sosvr::app
