#pragma once
// Runs the real `sosvr` tool from a test, as a user would: arguments, extra environment, its stdout and stderr kept
// apart (in files of the test's own folder), its exit code; killed (and reported as -1) past a time limit. A test
// that talks to the tool while it runs (a window's keys) starts a ToolProcess and waits for it later.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sosvr::test {

struct ToolRun {
  int exitCode = -1;  ///< -1: killed by a signal or by the time limit
  std::string out, err;
};

class ToolProcess {
 public:
  /// Starts `tool`; `env` holds NAME=VALUE entries that replace or add to the test's environment (a later entry over
  /// an earlier one).
  ToolProcess(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& env,
              const std::filesystem::path& folder);
  ToolProcess(const ToolProcess&) = delete;
  ToolProcess& operator=(const ToolProcess&) = delete;
  ~ToolProcess();  ///< kills the tool if it still runs

  /// Waits for the exit, killing the tool after `timeoutSeconds`.
  ToolRun wait(int timeoutSeconds = 120);

 private:
  pid_t pid_ = -1;
  std::string outPath_, errPath_, spawnError_;
};

/// Starts the tool and waits for it.
ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& env,
                const std::filesystem::path& folder, int timeoutSeconds = 120);

/// The lines of `text` that are not empty.
std::vector<std::string> nonEmptyLines(const std::string& text);

}  // namespace sosvr::test
