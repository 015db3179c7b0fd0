#pragma once
// Runs the real `sosvr` tool from a test, as a user would: arguments, extra environment, its stdout and stderr kept
// apart (in files of the test's own folder), its exit code; killed (and reported as -1) past a time limit.
#include <filesystem>
#include <string>
#include <vector>

namespace sosvr::test {

struct ToolRun {
  int exitCode = -1;  ///< -1: killed by a signal or by the time limit
  std::string out, err;
};

/// `env` holds NAME=VALUE entries that replace or add to the test's environment (a later entry over an earlier one).
ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& env,
                const std::filesystem::path& folder, int timeoutSeconds = 120);

/// The lines of `text` that are not empty.
std::vector<std::string> nonEmptyLines(const std::string& text);

}  // namespace sosvr::test
