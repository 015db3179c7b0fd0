// `sosvr play`: a sequence through the renderer at the display's rate, the content at its own (the content clock),
// headless: offscreen display frames along a head trajectory, with the pacing counts and timings.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_values.hpp"
#include "command.hpp"
#include "render_knobs.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/sequence_player.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

namespace fs = std::filesystem;

struct PlayOptions {
  std::string sos;
  std::string trajectory;
  int synthetic = 0;
  double displayHz = 90.0;
  int frames = 0;
  bool headless = false;
  std::string out;
  std::string json;
  std::string size = "1344x1600";
  std::string fov = kDefaultEyeFovDegrees;
  std::string eye = "both";
  std::string mode = "6";
  double ipd = 0.064;
  bool realtime = false;
  bool noLoop = false;
  double start = 0.0;
  int queue = 3;
  int decodeThreads = 0;
  RenderKnobs knobs;
};

std::vector<TrajectorySample> displayFrames(const PlayOptions& o) {
  std::vector<TrajectorySample> rows;
  if (!o.trajectory.empty()) {
    rows = parseTrajectoryCsv(readFileBytes(o.trajectory), o.trajectory);
    if (rows.empty()) throw Error(o.trajectory + ": trajectory has no poses");
    if (o.frames > 0 && static_cast<size_t>(o.frames) < rows.size()) rows.resize(static_cast<size_t>(o.frames));
    const double t0 = rows.front().t;
    for (auto& r : rows) r.t -= t0;  // display time from the first row
    return rows;
  }
  rows = syntheticTrajectory(o.synthetic > 0 ? o.synthetic : 90, 0.2, 0.1, o.displayHz);
  if (o.frames > 0 && static_cast<size_t>(o.frames) < rows.size()) rows.resize(static_cast<size_t>(o.frames));
  return rows;
}

// Display frame k's time in whole nanoseconds, rounded up: a display frame on a content frame's start (30 Hz display,
// 30 fps content) shows that frame, not the one before.
std::int64_t displayNs(const PlayOptions& o, const TrajectorySample& row, size_t k) {
  if (!o.trajectory.empty()) return std::llround(row.t * 1e9);
  const double hz = o.displayHz;
  if (hz == std::floor(hz)) {
    const auto h = static_cast<std::int64_t>(hz);
    return (static_cast<std::int64_t>(k) * 1'000'000'000 + h - 1) / h;
  }
  return static_cast<std::int64_t>(std::ceil(static_cast<double>(k) * 1e9 / hz));
}

void addPercentiles(const std::string& name, const std::vector<double>& values, nlohmann::json& doc) {
  doc[name + "_ms_p50"] = values.empty() ? 0.0 : percentileNearestRank(values, 0.5);
  doc[name + "_ms_p99"] = values.empty() ? 0.0 : percentileNearestRank(values, 0.99);
}

int runPlay(const PlayOptions& o) {
  if (!o.headless) throw Error("sosvr play needs --headless for now (offscreen display frames); a window is `sosvr view`'s and the study's");
  const RenderSettings settings = o.knobs.settings();
  const RenderMode mode = parseRenderMode(o.mode);
  // Plain ints, not a structured binding: the draw lambda captures them (clang 14 cannot capture bindings).
  const auto size = parseSize(o.size);
  const int width = size.first, height = size.second;
  const Fov fov = parseFovDegrees(o.fov);
  eyePoses(Pose{}, mode, o.ipd);
  const std::vector<TrajectorySample> rows = displayFrames(o);
  if (!o.json.empty()) requireWritableOutput(o.json);
  std::optional<StagingDirectory> staging;
  if (!o.out.empty()) staging.emplace(o.out);

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  gles::PlaybackOptions playback;
  playback.realtime = o.realtime;
  playback.loop = !o.noLoop;
  playback.startSeconds = o.start;
  playback.queue = o.queue;
  playback.decodeThreads = o.decodeThreads;
  gles::SequencePlayer player(o.sos, settings, playback);
  const SequenceInfo& sequence = *player.manifest().sequence;
  std::printf("%s on %s: %lld frames at %s fps, SOS %dx%d, %zu display frames%s, eye %dx%d, %s\n", o.sos.c_str(), caps.renderer.c_str(),
              static_cast<long long>(sequence.frames), frameRateText(sequence.rate).c_str(), player.dataset().panorama(0).color.width(),
              player.dataset().panorama(0).color.height(), rows.size(), o.realtime ? " (real time)" : "", width, height, o.knobs.describe().c_str());
  std::vector<int> eyes;
  if (o.eye == "left" || o.eye == "both") eyes.push_back(0);
  if (o.eye == "right" || o.eye == "both") eyes.push_back(1);

  // Each display frame takes the head pose of its display time. Deterministic: display frame f is row f, at the row's
  // time. Real time: display time is the wall clock's (a slow frame moves the content on under it), the pose the
  // latest row at or before it, and playback lasts as long as the rows do.
  const auto wallStart = std::chrono::steady_clock::now();
  const std::int64_t lastNs = displayNs(o, rows.back(), rows.size() - 1);
  size_t row = 0;
  for (size_t f = 0; o.realtime || f < rows.size(); ++f) {
    std::int64_t t = 0;
    if (o.realtime) {
      t = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - wallStart).count();
      if (t > lastNs) break;
      while (row + 1 < rows.size() && displayNs(o, rows[row + 1], row + 1) <= t) ++row;
    } else {
      row = f;
      t = displayNs(o, rows[row], row);
    }
    if (player.ended(t)) break;
    const auto poses = eyePoses(rows[row].pose, mode, o.ipd);
    const gles::PlaybackFrame shown = player.step(t, [&](gles::SosRenderer& renderer) {
      for (int e : eyes) {
        renderer.renderEye(EyeCamera{poses[static_cast<size_t>(e)], fov, width, height}, settings);
        if (staging) {
          char name[64];
          std::snprintf(name, sizeof name, "frame_%05zu_%s.png", f, e == 0 ? "left" : "right");
          writeColorImage(staging->path() / name, renderer.readColor());
        }
      }
    });
    if ((!o.realtime && rows.size() <= 20) || f % 90 == 0)
      std::printf("display %zu at %.3f s: content frame %lld%s%s\n", f, static_cast<double>(t) * 1e-9, static_cast<long long>(shown.index), shown.paced.held ? " (held)" : "",
                  shown.paced.dropped ? (", " + std::to_string(shown.paced.dropped) + " dropped").c_str() : "");
  }
  if (staging) staging->commit();
  const PacingCounts& counts = player.counts();
  const gles::PlaybackTimes times = player.times();
  std::printf("%lld display frames, %lld content frames shown, %lld held, %lld dropped; decode %.1f ms, upload %.1f ms, render %.1f ms (medians)\n",
              static_cast<long long>(counts.displayFrames), static_cast<long long>(counts.contentFramesShown), static_cast<long long>(counts.held),
              static_cast<long long>(counts.dropped), times.decodeMs.empty() ? 0.0 : median(times.decodeMs),
              times.uploadMs.empty() ? 0.0 : median(times.uploadMs), times.renderMs.empty() ? 0.0 : median(times.renderMs));
  if (!o.json.empty()) {
    nlohmann::json doc;
    doc["display_frames"] = counts.displayFrames;
    doc["content_frames_shown"] = counts.contentFramesShown;
    doc["held"] = counts.held;
    doc["dropped"] = counts.dropped;
    addPercentiles("decode", times.decodeMs, doc);
    addPercentiles("upload", times.uploadMs, doc);
    addPercentiles("render", times.renderMs, doc);
    doc["realtime"] = o.realtime;
    doc["renderer"] = caps.renderer;
    writeJsonFile(o.json, doc);
  }
  if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

Command addPlayCommand(CLI::App& parent) {
  auto o = std::make_shared<PlayOptions>();
  CLI::App* sub = parent.add_subcommand("play", "Play an SOS sequence at the display's rate with the content clock (headless)");
  sub->add_option("--sos", o->sos, "Sequence dataset folder (video streams or image patterns)")->required()->check(CLI::ExistingDirectory);
  auto* trajectory = sub->add_option("--trajectory", o->trajectory, "Head poses per display frame, CSV (t,px,py,pz,qx,qy,qz,qw; t is display time)")
                         ->check(CLI::ExistingFile);
  sub->add_option("--synthetic", o->synthetic, "N frames of the built-in seated head sway at --display-hz (the default, 90 frames)")
      ->check(CLI::Range(1, 10000000))->excludes(trajectory);
  sub->add_option("--display-hz", o->displayHz, "Display rate of the synthetic motion (its poses are sampled at it)")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
  sub->add_option("--frames", o->frames, "Display frames to play (at most; default the trajectory's or 90)")->check(CLI::Range(1, 10000000));
  sub->add_flag("--headless", o->headless, "Render offscreen (EGL surfaceless)");
  sub->add_option("--out", o->out, "Folder of display frames' eye images (replaced only when complete)");
  sub->add_option("--json", o->json, "Counts and timings: display_frames, content_frames_shown, held, dropped, decode/upload/render_ms_p50/p99");
  sub->add_option("--size", o->size, "Eye image size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--fov", o->fov, "Field of view L,R,U,D in degrees")->capture_default_str()->check(validatorFrom(parseFovDegrees, "L,R,U,D"));
  sub->add_option("--eye", o->eye, "Which eyes")->capture_default_str()->check(CLI::IsMember({"left", "right", "both"}));
  sub->add_option("--mode", o->mode, "Render mode 1-6")->capture_default_str()->check(validatorFrom([](const std::string& v) { parseRenderMode(v); }, "MODE"));
  sub->add_option("--ipd", o->ipd, "Interpupillary distance (m)")->capture_default_str();
  sub->add_flag("--realtime", o->realtime,
                "Display time is the wall clock, for as long as the head motion lasts: a late decoder or renderer holds and drops frames (else every due frame is waited for)");
  sub->add_flag("--no-loop", o->noLoop, "Stop at the last content frame instead of looping");
  sub->add_option("--start", o->start, "Content time at the first display frame (s)")->capture_default_str()->check(CLI::NonNegativeNumber);
  sub->add_option("--queue", o->queue, "Decoded frames queued ahead at most")->capture_default_str()->check(CLI::Range(1, 64));
  sub->add_option("--decode-threads", o->decodeThreads, "Video streams decoded at a time (0: one per core)")->capture_default_str()->check(CLI::Range(0, 64));
  addRenderKnobs(*sub, o->knobs);
  return {sub, [o] { return runPlay(*o); }};
}

}  // namespace sosvr::app
