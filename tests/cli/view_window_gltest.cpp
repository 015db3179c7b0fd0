// `sosvr view` end to end: the real tool in a window on a private Xvfb, driven with keys and the pointer as another
// client sends them; what it shows is checked through its screenshots (P) and their poses.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "scratch_folder.hpp"
#include "tool_process.hpp"
#include "require.hpp"
#include "xvfb_server.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/metrics/metrics.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;
using Pointer = test::XvfbServer::Pointer;

constexpr double kDegree = 3.14159265358979323846 / 180.0;

ColorImage readPng(const fs::path& path) { return toColorImage(decodeImage(readFileBytes(path), path.string()), path.string()); }

TrajectorySample readShotPose(const fs::path& csv) {
  const auto samples = parseTrajectoryCsv(readFileBytes(csv), csv.string());
  EXPECT_EQ(samples.size(), 1u);
  return samples.at(0);
}

class ViewWindow : public testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new test::XvfbServer(1280, 720); }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override {
    if (server_->display().empty()) SOSVR_SKIP_UNLESS_REQUIRED(server_->why());
  }

  // The viewer on a 320x240 window of the room scene, screenshots into the test's folder.
  std::unique_ptr<test::ToolProcess> start(const std::string& size = "320x240", const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"view",      "--scene",          "room",    "--scene-size",          "256x128", "--window", size,
                                     "--display", server_->display(), "--shots", scratch_.path().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<test::ToolProcess>(SOSVR_TOOL, args, std::vector<std::string>{}, scratch_.path());
  }
  // Waits (60 s at most) for the viewer's window, with `part` in its title.
  unsigned long window(const std::string& part = "sosvr view: ") {
    for (int k = 0; k < 6000; ++k) {
      const auto [id, title] = server_->findWindow("sosvr view: ");
      if (id && title.find(part) != std::string::npos) return id;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ADD_FAILURE() << "no viewer window titled '" << part << "'";
    return 0;
  }
  // Presses P and waits for screenshot `number` (PNG and CSV written).
  fs::path shoot(unsigned long id, int number) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "view_%04d", number);
    server_->sendKey(id, "p");
    const fs::path png = scratch_.path() / (std::string(stem) + ".png"), csv = scratch_.path() / (std::string(stem) + ".csv");
    for (int k = 0; k < 6000 && !(fs::exists(png) && fs::exists(csv)); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the write after the file appears
    EXPECT_TRUE(fs::exists(csv)) << stem;
    return scratch_.path() / stem;
  }
  void quit(unsigned long id, test::ToolProcess& tool) {
    server_->sendKey(id, "Escape");
    const test::ToolRun run = tool.wait(60);
    EXPECT_EQ(run.exitCode, 0) << run.err;
  }

  static test::XvfbServer* server_;
  test::ScratchFolder scratch_;
};
test::XvfbServer* ViewWindow::server_ = nullptr;

TEST_F(ViewWindow, AScreenshotEqualsRenderAtThePoseWrittenBesideIt) {
  auto tool = start();
  const unsigned long id = window();
  server_->sendPointer(id, Pointer::Press, 100, 100, 1, 1000);  // turn a little first, so the pose is not the identity
  server_->sendPointer(id, Pointer::Move, 130, 90, 1, 1010);
  server_->sendPointer(id, Pointer::Release, 130, 90, 1, 1020);
  const fs::path shot = shoot(id, 1);
  quit(id, *tool);
  const fs::path reference = scratch_.path() / "render.png";
  const test::ToolRun render = test::runTool(SOSVR_TOOL,
                                             {"render", "--scene", "room", "--scene-size", "256x128", "--trajectory",
                                              shot.string() + ".csv", "--ipd", "0", "--eye", "left", "--out", reference.string()},
                                             {}, scratch_.path());
  ASSERT_EQ(render.exitCode, 0) << render.err;
  const ColorImage rendered = readPng(reference / "frame_00000_left.png");
  const ColorImage shown = readPng(shot.string() + ".png");
  ASSERT_EQ(shown.width, 320);
  ASSERT_EQ(rendered.width, shown.width);
  // The window's copy is the eye image sampled at its texel centres and sRGB-encoded by the shader instead of the
  // table: identical on llvmpipe (infinite PSNR); 60 dB leaves another driver's encoder a code here and there.
  EXPECT_GT(psnr(rendered, shown), 60.0);
}

TEST_F(ViewWindow, ADragTurnsByAQuarterDegreePerPixel) {
  auto tool = start();
  const unsigned long id = window();
  server_->sendPointer(id, Pointer::Press, 200, 120, 1, 5000);
  server_->sendPointer(id, Pointer::Move, 240, 120, 1, 5010);
  server_->sendPointer(id, Pointer::Move, 280, 140, 1, 5020);  // 80 px right, 20 px down in all
  server_->sendPointer(id, Pointer::Release, 280, 140, 1, 5030);
  server_->sendPointer(id, Pointer::Move, 10, 10, 1, 5040);  // not dragging any more: no turn
  const TrajectorySample pose = readShotPose(shoot(id, 1).string() + ".csv");
  quit(id, *tool);
  const glm::dquat expected =
      glm::angleAxis(-80 * 0.25 * kDegree, glm::dvec3(0, 1, 0)) * glm::angleAxis(-20 * 0.25 * kDegree, glm::dvec3(1, 0, 0));
  EXPECT_NEAR(std::abs(glm::dot(pose.pose.orientation, expected)), 1.0, 1e-12);
  EXPECT_EQ(pose.pose.position, glm::dvec3(0.0));
}

TEST_F(ViewWindow, HoldingWForOneSecondMovesByTheSpeed) {
  auto tool = start();
  const unsigned long id = window();
  server_->sendKey(id, "w", false, 20000);
  server_->sendKey(id, "w", false, 20400);  // auto-repeat: presses only
  server_->sendKey(id, "w", true, 21000);   // released one second after the first press
  server_->sendKey(id, "e", false, 21000);
  server_->sendKey(id, "e", true, 21200);  // 0.2 s up
  const TrajectorySample pose = readShotPose(shoot(id, 1).string() + ".csv");
  quit(id, *tool);
  EXPECT_NEAR(glm::length(pose.pose.position - glm::dvec3(0, 0.05, -0.25)), 0.0, 1e-12) << "0.25 m/s forward (-z) for 1 s, up for 0.2 s";
}

TEST_F(ViewWindow, ModeAndPresetKeysChangeTheTitleAndTheImage) {
  // 160x120: the quality preset renders nine times the window's pixels on every frame (softpipe took 80 s at 320x240).
  auto tool = start("160x120");
  unsigned long id = window("stereo-6dof mono, preset none");
  server_->sendKey(id, "w", false, 1000);
  server_->sendKey(id, "w", true, 1600);  // 15 cm forward: 6-DoF shows it, 3-DoF does not
  const ColorImage sixDof = readPng(shoot(id, 1).string() + ".png");
  server_->sendKey(id, "1");
  id = window("mono-3dof mono");
  const ColorImage threeDof = readPng(shoot(id, 2).string() + ".png");
  EXPECT_LT(psnr(sixDof, threeDof), 30.0) << "3-DoF drops the head's translation";
  server_->sendKey(id, "c");
  id = window("preset quality");
  server_->sendKey(id, "c");
  id = window("preset balanced");
  server_->sendKey(id, "o");
  window("holes marked");
  server_->sendKey(id, "m");
  id = window("mono-3dof stereo");
  const ColorImage stereo = readPng(shoot(id, 3).string() + ".png");
  EXPECT_EQ(stereo.width, 160);
  server_->sendKey(id, "f");  // the readout and the key list draw without trouble
  server_->sendKey(id, "h");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  server_->sendClose(id);  // the window manager's close button exits like Escape
  const test::ToolRun run = tool->wait(60);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("screenshot view_0003.png"), std::string::npos) << run.out;
}

// A recorded headset drives the view instead of the mouse: the real Vive capture at rest (tests/data/hid), whose
// fused pose settles within half a second at the orientation and neck-model eye position below (hmd pose).
TEST_F(ViewWindow, APoseSourceDrivesTheViewInsteadOfTheMouse) {
  const fs::path capture = scratch_.path() / "vive.soshid";
  const test::ToolRun imported = test::runTool(
      SOSVR_TOOL,
      {"hmd", "import-usbmon", SOSVR_SOURCE_DIR "/tests/data/hid/vive_cal.pcap.gz", "--out", capture.string(), "--driver", "vive"}, {},
      scratch_.path());
  ASSERT_EQ(imported.exitCode, 0) << imported.err;
  auto tool = start("320x240", {"--pose-source", "replay:" + capture.string()});
  const unsigned long id = window();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // past the fusion's first half second
  server_->sendPointer(id, Pointer::Press, 100, 100, 1, 1000);
  server_->sendPointer(id, Pointer::Move, 180, 100, 1, 1010);
  server_->sendPointer(id, Pointer::Release, 180, 100, 1, 1020);
  const TrajectorySample shot = readShotPose(shoot(id, 1).string() + ".csv");
  quit(id, *tool);
  const glm::dquat atRest(0.6226, -0.7822, -0.0019, -0.0237);  // w, x, y, z
  EXPECT_GT(std::abs(glm::dot(shot.pose.orientation, glm::normalize(atRest))), 0.9999) << "the headset's, not the drag's";
  EXPECT_LT(glm::length(shot.pose.position - glm::dvec3(-0.0004, -0.1703, 0.0255)), 0.002);
}

TEST_F(ViewWindow, AWindowLargerThanTheScreenIsOneLine) {
  auto tool = start("4000x3000");
  const test::ToolRun run = tool->wait(60);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(test::nonEmptyLines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("larger than the screen (1280x720)"), std::string::npos) << run.err;
}

TEST_F(ViewWindow, AnUnknownMonitorIsOneLine) {
  std::vector<std::string> args = {"view",      "--scene", "room",      "--scene-size",    "64x32",
                                   "--monitor", "NOPE-9",  "--display", server_->display()};
  const test::ToolRun run = test::runTool(SOSVR_TOOL, args, {}, scratch_.path());
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_EQ(test::nonEmptyLines(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("NOPE-9"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace sosvr
