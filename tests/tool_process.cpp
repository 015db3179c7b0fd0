#include "tool_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace sosvr::test {

namespace {

std::string readText(const std::string& path) {
  std::ostringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

}  // namespace

ToolProcess::ToolProcess(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& env,
                         const std::filesystem::path& folder)
    : outPath_((folder / "tool_stdout.txt").string()), errPath_((folder / "tool_stderr.txt").string()) {
  std::vector<std::string> all = {tool};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The test's environment, then `env` in order: an entry replaces any earlier one of the same name.
  std::vector<std::string> variables;
  auto set = [&](const std::string& entry) {
    const std::string name = entry.substr(0, entry.find('=') + 1);
    std::erase_if(variables, [&](const std::string& v) { return v.compare(0, name.size(), name) == 0; });
    variables.push_back(entry);
  };
  for (char** e = environ; *e; ++e) set(*e);
  for (const std::string& entry : env) set(entry);
  std::vector<char*> envp;
  for (auto& v : variables) envp.push_back(v.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, errPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (posix_spawn(&pid_, tool.c_str(), &actions, nullptr, argv.data(), envp.data()) != 0) {
    pid_ = -1;
    spawnError_ = "posix_spawn " + tool + " failed";
  }
  posix_spawn_file_actions_destroy(&actions);
}

ToolProcess::~ToolProcess() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

ToolRun ToolProcess::wait(int timeoutSeconds) {
  ToolRun run;
  if (pid_ <= 0) {
    run.err = spawnError_.empty() ? "the tool was already waited for" : spawnError_;
    return run;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSeconds);
  int status = 0;
  bool killed = false;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &status, 0);
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pid_ = -1;
  run.exitCode = !killed && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = readText(outPath_);
  run.err = readText(errPath_);
  if (killed) run.err += "\n(killed after " + std::to_string(timeoutSeconds) + " s)";
  return run;
}

ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::vector<std::string>& env,
                const std::filesystem::path& folder, int timeoutSeconds) {
  return ToolProcess(tool, args, env, folder).wait(timeoutSeconds);
}

std::vector<std::string> nonEmptyLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace sosvr::test
