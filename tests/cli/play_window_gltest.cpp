// `sosvr play` in a window: the real tool on a private Xvfb plays a video sequence in real time along the head
// motion (the synthetic sway, or a recorded headset's) until the motion ends, or until the viewer presses Escape or
// closes the window, with its pacing counts.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scratch_folder.hpp"
#include "tool_process.hpp"
#include "require.hpp"
#include "xvfb_server.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

class PlayWindow : public testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new test::XvfbServer(1280, 720); }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override {
    if (server_->display().empty()) SOSVR_SKIP_UNLESS_REQUIRED(server_->why());
    // Three frames of the moving room at 30 fps, encoded: the smallest real video sequence.
    const fs::path images = scratch_.path() / "images";
    const test::ToolRun made = test::runTool(SOSVR_TOOL,
                                             {"make-scene", "--scene", "room", "--frames", "3", "--size", "128x64", "--samples", "1",
                                              "--depth-encoding", "inverse_u16", "--near", "0.3", "--out", images.string()},
                                             {}, scratch_.path());
    ASSERT_EQ(made.exitCode, 0) << made.err;
    const test::ToolRun encoded = test::runTool(SOSVR_TOOL, {"encode", images.string(), "--out", video().string()}, {}, scratch_.path());
    ASSERT_EQ(encoded.exitCode, 0) << encoded.err;
  }
  fs::path video() const { return scratch_.path() / "video"; }

  // The head from `motion`: {"--synthetic", "N"} or {"--pose-source", SPEC}.
  std::unique_ptr<test::ToolProcess> start(const std::vector<std::string>& motion) {
    std::vector<std::string> args = {"play",        "--sos", video().string(), "--display", server_->display(), "--window", "160x80",
                                     "--no-vsync", "--preset", "fast",         "--json",    json().string()};
    args.insert(args.end(), motion.begin(), motion.end());
    return std::make_unique<test::ToolProcess>(SOSVR_TOOL, args, std::vector<std::string>{}, scratch_.path());
  }
  std::unique_ptr<test::ToolProcess> startSynthetic(const std::string& frames) {
    return start(std::vector<std::string>{"--synthetic", frames, "--display-hz", "90"});
  }
  fs::path json() const { return scratch_.path() / "play.json"; }

  static test::XvfbServer* server_;
  test::ScratchFolder scratch_;
};
test::XvfbServer* PlayWindow::server_ = nullptr;

TEST_F(PlayWindow, PlaysInRealTimeUntilTheMotionEnds) {
  // 180 poses at 90 Hz: two seconds of wall-clock playback.
  const auto started = std::chrono::steady_clock::now();
  const test::ToolRun run = startSynthetic("180")->wait(120);
  const double ranSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("window 160x80"), std::string::npos) << run.out;
  const nlohmann::json doc = readJson(json());
  EXPECT_TRUE(doc["realtime"].get<bool>());
  EXPECT_GE(doc["display_frames"].get<int>(), 1);
  EXPECT_GE(doc["content_frames_shown"].get<int>(), 1);
  // The content followed the wall clock, however few display frames the driver managed (no speed assumed): each
  // content frame due by the last display frame was shown or dropped, that frame is the one due at its time on the
  // steady clock at 30 fps, and the 2 s of motion kept the player running for at least 2 s of the test's own clock.
  const int passed = doc["content_frames_shown"].get<int>() + doc["dropped"].get<int>();
  const int lastDue = doc["last_due_frame"].get<int>();
  const double lastAt = doc["last_display_s"].get<double>();
  EXPECT_EQ(passed, lastDue + 1) << doc.dump();
  EXPECT_EQ(lastDue, static_cast<int>(std::floor(lastAt * 30.0))) << doc.dump();
  EXPECT_LE(lastAt, 2.0) << doc.dump();
  EXPECT_GE(ranSeconds, 2.0);
}

// A recorded headset (the Rift DK2 capture of a head turn) drives the head, for the capture's length.
TEST_F(PlayWindow, ARecordedHeadsetDrivesTheHead) {
  const test::ToolRun run = start(std::vector<std::string>{"--pose-source", "replay:" SOSVR_SOURCE_DIR "/tests/data/rift_turn.soshid"})->wait(120);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("head from rift replay of"), std::string::npos) << run.out;
  EXPECT_GE(readJson(json())["display_frames"].get<int>(), 1);
}

TEST_F(PlayWindow, EscapeOrClosingTheWindowStopsItWithItsCounts) {
  for (const bool close : {false, true}) {
    auto tool = startSynthetic("100000");  // 18 minutes of head motion: only the viewer ends it
    unsigned long id = 0;
    for (int k = 0; k < 6000 && !id; ++k) {
      id = server_->findWindow("sosvr play: ").first;
      if (!id) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_NE(id, 0u) << "no play window";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    if (close) server_->sendClose(id);
    else server_->sendKey(id, "Escape");
    const test::ToolRun run = tool->wait(60);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("content frames shown"), std::string::npos) << run.out;
    EXPECT_GE(readJson(json())["display_frames"].get<int>(), 1);
  }
}

}  // namespace
}  // namespace sosvr
