// sosvr as an OpenXR application against a real runtime: Monado (built from ../shared/third_party by
// scripts/build-monado.sh), its null compositor and simulated HMD, headless on lavapipe. The tool runs as a user runs
// it; what it submitted is checked through --record and --json, since the null compositor discards the layers.
// Without Monado the tests skip, saying why; with SOSVR_REQUIRE_XR=1 (CI) they fail instead.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "require.hpp"
#include "scratch_folder.hpp"
#include "tool_process.hpp"
#include "sosvr/core/data/csv.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/gles/openxr_pose_source.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;

// SOSVR_MONADO_MANIFEST from the environment when set (for checking what a machine without Monado does), else the
// build tree's.
const std::string kMonado = std::getenv("SOSVR_MONADO_MANIFEST") ? std::getenv("SOSVR_MONADO_MANIFEST") : SOSVR_MONADO_MANIFEST;

// One row of views.csv, by column name.
using ViewRow = std::map<std::string, double>;

std::vector<ViewRow> readViews(const fs::path& csv) {
  std::ostringstream text;
  text << std::ifstream(csv).rdbuf();
  std::vector<std::string> header;
  std::vector<ViewRow> rows;
  forEachCsvRow(text.str(), [&](int line, const std::vector<std::string_view>& fields) {
    if (line == 1) {
      for (auto f : fields) header.emplace_back(f);
      return;
    }
    ViewRow row;
    for (size_t i = 0; i < fields.size() && i < header.size(); ++i) row[header[i]] = std::stod(std::string(fields[i]));
    rows.push_back(row);
  });
  return rows;
}

glm::dquat orientationOf(const ViewRow& r) { return glm::dquat(r.at("qw"), r.at("qx"), r.at("qy"), r.at("qz")); }
glm::dvec3 positionOf(const ViewRow& r) { return {r.at("px"), r.at("py"), r.at("pz")}; }

ColorImage readPng(const fs::path& path) { return toColorImage(decodeImage(readFileBytes(path), path.string()), path.string()); }

class OpenXr : public testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kMonado)) {
      const char* require = std::getenv("SOSVR_REQUIRE_XR");
      if (require && std::string(require) == "1")
        FAIL() << "SOSVR_REQUIRE_XR=1 but there is no Monado at " << kMonado << " (scripts/build-monado.sh)";
      SOSVR_SKIP_UNLESS_REQUIRED("no OpenXR runtime to test against: " + kMonado + " is missing (scripts/build-monado.sh builds it)");
    }
  }

  // The tool against Monado (its log quietened to errors), `extra` environment over that.
  test::ToolRun xr(const std::vector<std::string>& args, std::vector<std::string> env = {}) {
    env.insert(env.begin(), {"XR_RUNTIME_JSON=" + kMonado, "XRT_LOG=error"});
    std::vector<std::string> all = {"xr"};
    all.insert(all.end(), args.begin(), args.end());
    return test::runTool(SOSVR_TOOL, all, env, scratch_.path());
  }
  nlohmann::json readJson(const fs::path& path) { return nlohmann::json::parse(std::ifstream(path)); }

  test::ScratchFolder scratch_;
};

TEST_F(OpenXr, SessionReachesFocusedSubmitsFramesAndEndsCleanlyOnRequest) {
  const fs::path json = scratch_.path() / "report.json", record = scratch_.path() / "record";
  const test::ToolRun run =
      xr({"--scene", "room", "--scene-size", "128x64", "--frames", "8", "--json", json.string(), "--record", record.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json r = readJson(json);
  const std::vector<std::string> states = r["states"];
  ASSERT_FALSE(states.empty());
  EXPECT_EQ(states.front(), "idle");
  EXPECT_NE(std::find(states.begin(), states.end(), "focused"), states.end()) << r["states"].dump();
  // xrRequestExitSession after the 8th frame: the runtime takes the session down through stopping to exiting.
  EXPECT_NE(std::find(states.begin(), states.end(), "stopping"), states.end());
  EXPECT_EQ(states.back(), "exiting");
  EXPECT_EQ(r["frames_submitted"], 8);
  EXPECT_GE(r["frames_waited"].get<int>(), 8);
  // Lateness is a count of the submitted frames, measured as late_measure says; how many are late on a shared
  // 2-core machine is a benchmark's figure, not a test's (the bound of 8 of 8 could not fail).
  EXPECT_GE(r["frames_late"].get<int>(), 0);
  EXPECT_LE(r["frames_late"].get<int>(), r["frames_submitted"].get<int>());
  EXPECT_FALSE(r["late_measure"].get<std::string>().empty());
  EXPECT_FALSE(r["lost"].get<bool>());
  EXPECT_EQ(r["end_reason"], "exit requested");
  EXPECT_GT(r["display_period_ms"].get<double>(), 0.0);
  EXPECT_GT(r["render_ms_median"].get<double>(), 0.0);
  EXPECT_TRUE(r["stages_ms_median"].contains("splat"));
  EXPECT_EQ(r["color_format"], "GL_SRGB8_ALPHA8");  // the runtime lists it; an sRGB format is the only kind taken
  EXPECT_FALSE(r["depth_format"].get<std::string>().empty()) << "Monado enables XR_KHR_composition_layer_depth";
  EXPECT_EQ(r["system"], "Monado: Simulated HMD");

  const std::vector<ViewRow> views = readViews(record / "views.csv");
  ASSERT_EQ(views.size(), 16u);
  for (size_t k = 0; k < views.size(); ++k) {
    EXPECT_EQ(views[k].at("frame"), static_cast<double>(k / 2));
    EXPECT_EQ(views[k].at("view"), static_cast<double>(k % 2));
    char name[48];
    std::snprintf(name, sizeof name, "frame_%05zu_view_%zu.png", k / 2, k % 2);
    const ColorImage image = readPng(record / name);
    EXPECT_EQ(image.width, r["view_width"].get<int>());
    EXPECT_EQ(image.height, r["view_height"].get<int>());
    EXPECT_EQ(views[k].at("width"), image.width);
  }
  // Display times advance frame by frame.
  for (size_t k = 2; k < views.size(); k += 2) EXPECT_GT(views[k].at("display_time_ns"), views[k - 2].at("display_time_ns"));
}

// Monado's simulated HMD with SIMULATED_ROTATE (drivers/simulated/simulated_hmd.c): the head stays at its centre and
// turns about +y at 1/4 rad per second of display time. The views must do exactly that, about the SOS centre.
TEST_F(OpenXr, ViewsFollowTheSimulatedHeadsRotation) {
  const fs::path record = scratch_.path() / "record";
  const test::ToolRun run =
      xr({"--scene", "room", "--scene-size", "128x64", "--frames", "10", "--record", record.string()}, {"SIMULATED_ROTATE=1"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::vector<ViewRow> views = readViews(record / "views.csv");
  ASSERT_EQ(views.size(), 20u);
  double ipd = -1.0;
  for (size_t k = 0; k < views.size(); k += 2) {
    const glm::dquat q0 = orientationOf(views[k]), q1 = orientationOf(views[k + 1]);
    EXPECT_NEAR(std::abs(glm::dot(q0, q1)), 1.0, 1e-6);  // both eyes look the same way
    EXPECT_NEAR(q0.x, 0.0, 1e-5);
    EXPECT_NEAR(q0.z, 0.0, 1e-5);
    // The head does not move: the eyes' midpoint is the SOS centre (the head's first position), their offset is
    // the runtime's IPD along the head's +x.
    const glm::dvec3 p0 = positionOf(views[k]), p1 = positionOf(views[k + 1]);
    EXPECT_LT(glm::length(0.5 * (p0 + p1)), 1e-5);
    const glm::dvec3 offset = glm::inverse(q0) * (p1 - p0);
    EXPECT_NEAR(offset.y, 0.0, 1e-5);
    EXPECT_NEAR(offset.z, 0.0, 1e-5);
    if (ipd < 0) ipd = offset.x;
    EXPECT_NEAR(offset.x, ipd, 1e-5);
    if (k == 0) continue;
    const double dt = (views[k].at("display_time_ns") - views[k - 2].at("display_time_ns")) * 1e-9;
    const double turned = 2.0 * std::atan2(glm::dot(glm::dvec3(q0.x, q0.y, q0.z), glm::dvec3(0, 1, 0)), q0.w) -
                          2.0 * std::atan2(orientationOf(views[k - 2]).y, orientationOf(views[k - 2]).w);
    EXPECT_NEAR(std::remainder(turned, 2 * M_PI), dt / 4.0, 2e-5) << "frame " << k / 2;
  }
  EXPECT_GT(ipd, 0.05);  // a human IPD (Monado's default is 63 mm)
  EXPECT_LT(ipd, 0.08);
}

// The default movement (a wobble in x and y): the head translates, and sosvr follows it in six degrees of freedom.
TEST_F(OpenXr, ViewsTranslateWithTheSimulatedHeadFromTheSosCentre) {
  const fs::path record = scratch_.path() / "record";
  const test::ToolRun run = xr({"--scene", "room", "--scene-size", "128x64", "--frames", "8", "--record", record.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::vector<ViewRow> views = readViews(record / "views.csv");
  ASSERT_EQ(views.size(), 16u);
  const glm::dvec3 first = 0.5 * (positionOf(views[0]) + positionOf(views[1]));
  EXPECT_LT(glm::length(first), 0.02) << "the SOS centre is the head's position when the runtime first tracked it";
  double moved = 0.0;
  for (size_t k = 2; k < views.size(); k += 2)
    moved = std::max(moved, glm::length(0.5 * (positionOf(views[k]) + positionOf(views[k + 1])) - first));
  EXPECT_GT(moved, 0.005) << "the simulated head wobbles by centimetres";
}

// The same renderer behind `sosvr render`: a recorded view equals render at the recorded pose and FOV.
TEST_F(OpenXr, RecordedViewEqualsRenderAtTheSamePoseAndFov) {
  const fs::path record = scratch_.path() / "record";
  const test::ToolRun run = xr({"--scene", "room", "--scene-size", "256x128", "--frames", "3", "--record", record.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::vector<ViewRow> views = readViews(record / "views.csv");
  ASSERT_EQ(views.size(), 6u);
  for (size_t k : {size_t{3}, size_t{4}}) {
    const ViewRow& v = views[k];
    char pose[256], fov[128], size[32], name[48];
    std::snprintf(pose, sizeof pose, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", v.at("px"), v.at("py"), v.at("pz"), v.at("qx"), v.at("qy"),
                  v.at("qz"), v.at("qw"));
    std::snprintf(fov, sizeof fov, "%.12g,%.12g,%.12g,%.12g", v.at("fov_left"), v.at("fov_right"), v.at("fov_up"), v.at("fov_down"));
    std::snprintf(size, sizeof size, "%dx%d", static_cast<int>(v.at("width")), static_cast<int>(v.at("height")));
    std::snprintf(name, sizeof name, "frame_%05d_view_%d.png", static_cast<int>(v.at("frame")), static_cast<int>(v.at("view")));
    const fs::path reference = scratch_.path() / ("render_" + std::string(name));
    // --ipd 0: the eye at the pose given, which is the eye's own.
    const test::ToolRun render = test::runTool(SOSVR_TOOL,
                                               {"render", "--scene", "room", "--scene-size", "256x128", "--pose", pose, "--ipd", "0",
                                                "--fov", fov, "--size", size, "--eye", "left", "--out", reference.string()},
                                               {}, scratch_.path());
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const double db = psnr(readPng(reference), readPng(record / name));
    // The pose crosses as float32 and the CSV at 9 digits, exactly; the FOV through degrees at 9 digits (1e-9
    // relative): the images are the same but for a pixel whose ray sits on a splat or filter boundary.
    EXPECT_GT(db, 60.0) << name;
  }
}

// A known grey through the swapchain: the sRGB image encodes the renderer's linear output once, so the recorded
// code is the dataset's code (double encoding would turn code 100 into 170).
TEST_F(OpenXr, SrgbSwapchainKeepsAKnownGreyLevel) {
  SosDataset dataset = traceSos(makeBuiltinScene("room"), SosParams{}, 64, 32);
  const float grey = srgb8ToLinear(100);
  for (auto& p : dataset.panoramas) std::fill(p.color.rgb.begin(), p.color.rgb.end(), grey);
  const fs::path sos = scratch_.path() / "grey", record = scratch_.path() / "record";
  writeSosDataset(sos, dataset);
  const test::ToolRun run = xr({"--sos", sos.string(), "--frames", "2", "--record", record.string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* name : {"frame_00001_view_0.png", "frame_00001_view_1.png"}) {
    const ColorImage image = readPng(record / name);
    int off = 0;
    for (float c : image.rgb) off += linearToSrgb8(c) != 100;
    EXPECT_EQ(off, 0) << name;
  }
}

TEST_F(OpenXr, NoRuntimeIsOneLineAndExit1) {
  const test::ToolRun run = xr({"--scene", "room", "--frames", "1"}, {"XR_RUNTIME_JSON=" + (scratch_.path() / "nowhere.json").string()});
  EXPECT_EQ(run.exitCode, 1);
  const std::vector<std::string> lines = test::nonEmptyLines(run.err);
  ASSERT_EQ(lines.size(), 1u) << run.err;
  EXPECT_NE(lines[0].find("sosvr xr: no OpenXR runtime could be loaded"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("nowhere.json"), std::string::npos) << lines[0];
}

TEST_F(OpenXr, RuntimeWithoutTheEglExtensionIsOneLineNamingIt) {
  const test::ToolRun run = xr({"--scene", "room", "--frames", "1"}, {"XR_RUNTIME_JSON=" SOSVR_NO_EGL_RUNTIME_MANIFEST});
  EXPECT_EQ(run.exitCode, 1);
  const std::vector<std::string> lines = test::nonEmptyLines(run.err);
  ASSERT_EQ(lines.size(), 1u) << run.err;
  EXPECT_NE(lines[0].find("does not offer XR_MNDX_egl_enable"), std::string::npos) << lines[0];
}

TEST_F(OpenXr, UnwritableRecordingIsRefusedBeforeTheSession) {
  std::ofstream(scratch_.path() / "file") << "x";
  const fs::path record = scratch_.path() / "file" / "record";
  const test::ToolRun run = xr({"--scene", "room", "--frames", "1", "--record", record.string()});
  EXPECT_EQ(run.exitCode, 1);
  ASSERT_EQ(test::nonEmptyLines(run.err).size(), 1u) << run.err;
  EXPECT_EQ(run.out.find("OpenXR runtime"), std::string::npos) << "refused before connecting";
}

// SIGINT mid-session: the session is ended, nothing is written, exit 130 with one line of sosvr's. Sent once the
// recording's staging folder holds a submitted frame (the session is running, whatever the machine's load), or after
// 120 s, which only a hang reaches.
TEST_F(OpenXr, InterruptEndsTheSessionAndLeavesNothing) {
  const fs::path record = scratch_.path() / "record", json = scratch_.path() / "report.json";
  const std::string folder = scratch_.path().string();
  const std::string script = "XR_RUNTIME_JSON='" + kMonado + "' '" SOSVR_TOOL "' xr --scene room --scene-size 128x64 --record '" +
                             record.string() + "' --json '" + json.string() + "' & pid=$!; n=0; " +
                             "until [ -n \"$(find '" + folder + "' -path '*/.record*/*' -type f 2>/dev/null | head -1)\" ] || [ $n -ge 1200 ]; " +
                             "do sleep 0.1; n=$((n + 1)); done; kill -INT $pid; wait $pid";
  const test::ToolRun run = test::runTool("/bin/sh", {"-c", script}, {}, scratch_.path());
  EXPECT_EQ(run.exitCode, 130) << run.err;
  const std::vector<std::string> lines = test::nonEmptyLines(run.err);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "sosvr xr: interrupted by SIGINT; nothing half-written was kept");
  EXPECT_FALSE(fs::exists(record));
  EXPECT_FALSE(fs::exists(json));
  for (const auto& entry : fs::directory_iterator(scratch_.path()))
    EXPECT_EQ(entry.path().filename().string().find(".record"), std::string::npos) << "a staging folder was left: " << entry.path();
}

// The pose source `study run --pose-source openxr` takes: a headless session's head, in the same world frame.
TEST_F(OpenXr, PoseSourceGivesTheRuntimesHeadFromTheSosCentre) {
  setenv("XR_RUNTIME_JSON", kMonado.c_str(), 1);
  setenv("XRT_LOG", "error", 1);
  const auto source = gles::OpenXrPoseSource::open();
  EXPECT_NE(source->description().find("Simulated HMD"), std::string::npos);
  const PoseEstimate first = source->estimate(0.0);
  EXPECT_FALSE(first.stale);
  EXPECT_LT(glm::length(first.pose.position), 1e-5) << "centred on the head's first tracked position";
  const PoseEstimate later = source->estimate(0.5);
  EXPECT_FALSE(later.stale);
  EXPECT_GT(glm::length(later.pose.position - first.pose.position), 1e-3) << "the simulated head wobbles";
  EXPECT_GE(source->elapsedSeconds(), 0.0);
}

// `render --hmd openxr`: frames rendered from the runtime's head as it moves, none of them stale.
TEST_F(OpenXr, RenderTakesTheRuntimesHead) {
  const fs::path out = scratch_.path() / "frames";
  const test::ToolRun run = test::runTool(SOSVR_TOOL,
                                          {"render", "--scene", "room", "--scene-size", "128x64", "--hmd", "openxr", "--hmd-seconds", "0.3",
                                           "--hmd-rate", "10", "--size", "48x48", "--out", out.string()},
                                          {"XR_RUNTIME_JSON=" + kMonado}, scratch_.path());
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("head poses: OpenXR Monado: Simulated HMD"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("0 of 4 frames had a stale head pose"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out / "frame_00003_left.png")) << run.out;
}

}  // namespace
}  // namespace sosvr
