// `sosvr study run` with a display, end to end: the real tool on a private Xvfb, a subject answering the rating
// screen with the keyboard, the recorded session on disk; and the operator stopping a session part-way.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "require.hpp"
#include "xvfb_server.hpp"

extern char** environ;

namespace sosvr {
namespace {

namespace fs = std::filesystem;

class StudyWindow : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new test::XvfbServer(1280, 720);
    dir_ = fs::temp_directory_path() / ("sosvr_study_window_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    if (!server_->display().empty()) run({"make-scene", "--out", (dir_ / "sos").string(), "--size", "128x64"});
    // Two trials, 0.4 s stimuli and 0.2 s rests: the paper's sequence, short.
    std::ofstream(dir_ / "plan.csv") << "subject,trial,first_mode,second_mode,first_start_s,second_start_s,rating_at_s\n"
                                         "1,1,1,6,0,0.6,1\n1,2,5,2,0,0.6,1\n";
  }
  static void TearDownTestSuite() {
    delete server_;
    fs::remove_all(dir_);
  }
  void SetUp() override {
    if (server_->display().empty()) SOSVR_SKIP_UNLESS_REQUIRED(server_->why());
    fs::remove(dir_ / "log.txt");  // each test reads only its own run's words
  }

  static pid_t spawn(const std::vector<std::string>& args) {
    std::vector<std::string> all = {SOSVR_TOOL};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (dir_ / "log.txt").string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn(&pid, SOSVR_TOOL, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
  }
  static int wait(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static int run(const std::vector<std::string>& args) { return wait(spawn(args)); }
  static std::string log() {
    std::ostringstream s;
    s << std::ifstream(dir_ / "log.txt").rdbuf();
    return s.str();
  }
  // Waits (30 s at most) for the session window's title to reach `state`; returns the window.
  unsigned long waitForTitle(const std::string& state) const {
    for (int k = 0; k < 3000; ++k) {
      const auto [window, title] = server_->findWindow("sosvr study");
      if (window && title.find(state) != std::string::npos) return window;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "no window titled '" << state << "'; the tool said: " << log();
    return 0;
  }
  std::vector<std::string> session(const std::string& out) const {
    return {"study", "run", "--plan", (dir_ / "plan.csv").string(), "--subject", "1", "--sos", (dir_ / "sos").string(),
            "--display", server_->display(), "--window", "320x180", "--eye-scale", "0.5", "--out", (dir_ / out).string()};
  }

  static test::XvfbServer* server_;
  static fs::path dir_;
};
test::XvfbServer* StudyWindow::server_ = nullptr;
fs::path StudyWindow::dir_;

std::string readText(const fs::path& p) {
  std::ostringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

TEST_F(StudyWindow, ASubjectRatesWithTheKeyboardAndTheSessionIsRecorded) {
  const pid_t tool = spawn(session("answered"));
  unsigned long window = waitForTitle("trial 1 of 2: rating");
  server_->sendKey(window, "Right");  // 0 -> +1 -> +2
  server_->sendKey(window, "Right");
  server_->sendKey(window, "Return");
  window = waitForTitle("trial 2 of 2: rating");
  server_->sendKey(window, "Left");
  server_->sendKey(window, "Return");
  ASSERT_EQ(wait(tool), 0) << log();
  EXPECT_EQ(readText(dir_ / "answered" / "ratings.csv"), "subject,trial,first_mode,second_mode,rating\n1,1,1,6,2\n1,2,5,2,-1\n");
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir_ / "answered" / "trajectories")) {
    ++files;
    const std::string text = readText(f.path());
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 36) << f.path();  // header + 0.4 s at 90 Hz
  }
  EXPECT_EQ(files, 4);
}

TEST_F(StudyWindow, EscapeStopsTheSessionAndKeepsTheCompletedTrials) {
  const pid_t tool = spawn(session("stopped"));
  unsigned long window = waitForTitle("trial 1 of 2: rating");
  server_->sendKey(window, "Return");  // "the same"
  window = waitForTitle("trial 2 of 2: ");
  server_->sendKey(window, "Escape");
  EXPECT_EQ(wait(tool), 1);
  EXPECT_NE(log().find("stopped by the operator after 1 of 2 trials; the completed trials are in "), std::string::npos) << log();
  EXPECT_EQ(readText(dir_ / "stopped" / "ratings.csv"), "subject,trial,first_mode,second_mode,rating\n1,1,1,6,0\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "stopped" / "trajectories"), fs::directory_iterator()), 2);
}

TEST_F(StudyWindow, NoDisplayIsOneClearLine) {
  std::vector<std::string> args = session("none");
  args[9] = ":4095";  // --display
  EXPECT_EQ(run(args), 1);
  EXPECT_NE(log().find("cannot open X display ':4095'"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(dir_ / "none"));
}

}  // namespace
}  // namespace sosvr
