// `sosvr play`: a sequence through the renderer at the display's rate, the content at its own (the content clock):
// headless, offscreen display frames along a head trajectory; or in a window (a desktop's, or the headset's screen
// predistorted for its lenses, as `study run` shows stimuli) in real time, the head from the trajectory or a device.
// Both report the pacing counts and timings.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cli_values.hpp"
#include "command.hpp"
#include "head_source.hpp"
#include "headset_display.hpp"
#include "render_knobs.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/metrics/duration_histogram.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/sequence_player.hpp"
#include "sosvr/gles/stereo_output.hpp"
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
  // In a window (without --headless):
  std::string window = "1280x720";
  std::string distort;
  std::string monitor;
  std::string display;
  bool vsync = true;
  std::string poseSource;  ///< "device", "device:PATH", "replay:FILE" or "openxr": the head from there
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

void addPercentiles(const std::string& name, const DurationHistogram& times, nlohmann::json& doc) {
  doc[name + "_ms_p50"] = times.percentileMs(0.5);
  doc[name + "_ms_p99"] = times.percentileMs(0.99);
}

// Where the head is at display time `t` (ns from the first display frame): the trajectory row at or before it.
struct RowHead {
  const PlayOptions& o;
  const std::vector<TrajectorySample>& rows;
  size_t row = 0;
  Pose at(std::int64_t t) {
    while (row + 1 < rows.size() && displayNs(o, rows[row + 1], row + 1) <= t) ++row;
    return rows[row].pose;
  }
};

// The counts and timing medians on stdout, and with --json the counts and percentiles.
void report(const PlayOptions& o, const gles::SequencePlayer& player, bool realtime, const std::string& renderer) {
  const PacingCounts& counts = player.counts();
  const gles::PlaybackTimes times = player.times();
  std::printf("%lld display frames, %lld content frames shown, %lld held, %lld dropped; decode %.1f ms, upload %.1f ms, render %.1f ms (medians)\n",
              static_cast<long long>(counts.displayFrames), static_cast<long long>(counts.contentFramesShown), static_cast<long long>(counts.held),
              static_cast<long long>(counts.dropped), times.decodeMs.percentileMs(0.5), times.uploadMs.percentileMs(0.5),
              times.renderMs.percentileMs(0.5));
  if (o.json.empty()) return;
  nlohmann::json doc;
  doc["display_frames"] = counts.displayFrames;
  doc["content_frames_shown"] = counts.contentFramesShown;
  doc["held"] = counts.held;
  doc["dropped"] = counts.dropped;
  doc["last_display_s"] = static_cast<double>(player.lastDisplayNs()) * 1e-9;  // the clock the content follows
  doc["last_due_frame"] = player.lastDueFrame();
  addPercentiles("decode", times.decodeMs, doc);
  addPercentiles("upload", times.uploadMs, doc);
  addPercentiles("render", times.renderMs, doc);
  doc["realtime"] = realtime;
  doc["renderer"] = renderer;
  writeJsonFile(o.json, doc);
}

gles::PlaybackOptions playbackOptions(const PlayOptions& o, bool realtime) {
  gles::PlaybackOptions playback;
  playback.realtime = realtime;
  playback.loop = !o.noLoop;
  playback.startSeconds = o.start;
  playback.queue = o.queue;
  playback.decodeThreads = o.decodeThreads;
  return playback;
}

void printHeader(const PlayOptions& o, const gles::SequencePlayer& player, const std::string& renderer, const std::string& frames,
                 const std::string& eyes) {
  const SequenceInfo& sequence = *player.manifest().sequence;
  std::printf("%s on %s: %lld frames at %s fps, SOS %dx%d, %s, %s, %s\n", o.sos.c_str(), renderer.c_str(),
              static_cast<long long>(sequence.frames), frameRateText(sequence.rate).c_str(), player.dataset().panorama(0).color.width(),
              player.dataset().panorama(0).color.height(), frames.c_str(), eyes.c_str(), o.knobs.describe().c_str());
}

// Every display frame's line for a short deterministic run, else every 90th.
void printShown(bool everyFrame, size_t f, std::int64_t t, const gles::PlaybackFrame& shown) {
  if (everyFrame || f % 90 == 0)
    std::printf("display %zu at %.3f s: content frame %lld%s%s\n", f, static_cast<double>(t) * 1e-9, static_cast<long long>(shown.index),
                shown.paced.held ? " (held)" : "", shown.paced.dropped ? (", " + std::to_string(shown.paced.dropped) + " dropped").c_str() : "");
}

// Offscreen: each display frame's eyes rendered (and written with --out). Deterministic: display frame f is row f, at
// the row's time. Real time: display time is the wall clock's (a slow frame moves the content on under it), the pose
// the latest row at or before it, and playback lasts as long as the rows do.
int playHeadless(const PlayOptions& o, const RenderSettings& settings, RenderMode mode) {
  const auto [width, height] = parseSize(o.size);
  const Fov fov = parseFovDegrees(o.fov);
  if (!o.poseSource.empty()) throw Error("--pose-source " + o.poseSource + " plays in a window: leave out --headless");
  const std::vector<TrajectorySample> rows = displayFrames(o);
  std::optional<StagingDirectory> staging;
  if (!o.out.empty()) staging.emplace(o.out);

  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  gles::SequencePlayer player(o.sos, settings, playbackOptions(o, o.realtime));
  printHeader(o, player, caps.renderer, std::to_string(rows.size()) + " display frames" + (o.realtime ? " (real time)" : ""),
              "eye " + std::to_string(width) + "x" + std::to_string(height));
  gles::StereoLayout layout;
  layout.eyes.assign(2, gles::DisplayEye{fov, width, height, {}, {}});
  layout.ipd = o.ipd;
  gles::StereoOutput output(layout);
  const std::vector<int> eyes = eyesNamed(o.eye);

  const auto wallStart = std::chrono::steady_clock::now();
  const std::int64_t lastNs = displayNs(o, rows.back(), rows.size() - 1);
  RowHead head{o, rows};
  for (size_t f = 0; o.realtime || f < rows.size(); ++f) {
    const std::int64_t t = o.realtime ? std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - wallStart).count()
                                      : displayNs(o, rows[f], f);
    if (o.realtime && t > lastNs) break;
    if (player.ended(t)) break;
    const gles::PlaybackFrame shown = player.step(t, [&](gles::SosRenderer& renderer) {
      output.render(renderer, head.at(t), mode, settings, eyes, [&](int side, const EyeCamera&, const gles::EyeStats&) {
        if (!staging) return;
        char name[64];
        std::snprintf(name, sizeof name, "frame_%05zu_%s.png", f, side == 0 ? "left" : "right");
        writeColorImage(staging->path() / name, renderer.readColor());
      });
    });
    printShown(!o.realtime && rows.size() <= 20, f, t, shown);
  }
  if (staging) staging->commit();
  report(o, player, o.realtime, caps.renderer);
  if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

// In a window, always in real time: display frame after display frame as the window presents them (at its refresh
// with vsync), each with the head at its wall-clock time, until the motion ends (a trajectory's or a replay's
// length; --frames), the content ends (--no-loop), or the viewer closes the window or presses Escape.
int playWindowed(const PlayOptions& o, const RenderSettings& settings, RenderMode mode) {
  if (!o.out.empty()) throw Error("--out writes offscreen display frames: it needs --headless");
  std::unique_ptr<SosFrameSource> source = openSequenceSource(o.sos, o.decodeThreads);  // a bad sequence fails before the window opens
  HeadsetDisplayOptions options;
  std::tie(options.window.width, options.window.height) = parseSize(o.window);
  options.window.title = "sosvr play: " + fs::path(o.sos).filename().string();
  options.window.monitor = o.monitor;
  options.window.display = o.display;
  if (!o.distort.empty()) options.viewer = hmd::readViewerProfile(o.distort);
  options.vsync = o.vsync;
  std::optional<HeadSource> device;
  std::vector<TrajectorySample> rows;
  if (!o.poseSource.empty()) device = openHeadSource(o.poseSource);
  else rows = displayFrames(o);

  HeadsetDisplay display(options);
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  gles::SequencePlayer player(std::move(source), settings, playbackOptions(o, true));
  printHeader(o, player, caps.renderer, device ? "head from " + device->description : std::to_string(rows.size()) + " poses",
              "window " + o.window + (options.viewer ? " (predistorted)" : ""));
  const auto wallStart = std::chrono::steady_clock::now();
  const std::int64_t lastNs = device ? (device->live() ? INT64_MAX : std::llround(device->replaySeconds * 1e9))
                                     : displayNs(o, rows.back(), rows.size() - 1);
  RowHead rowHead{o, rows};
  bool closed = false;
  for (size_t f = 0; !closed && (o.frames == 0 || f < static_cast<size_t>(o.frames)); ++f) {
    for (const auto& e : display.events())
      closed = closed || e.type == platform::WindowEvent::Type::CloseRequested ||
               (e.type == platform::WindowEvent::Type::KeyPressed && e.key == platform::Key::Escape);
    const std::int64_t t = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - wallStart).count();
    if (closed || t > lastNs || player.ended(t)) break;
    const Pose head = !device ? rowHead.at(t) : device->poses->estimate(device->live() ? device->now() : static_cast<double>(t) * 1e-9).pose;
    const gles::PlaybackFrame shown = player.step(t, [&](gles::SosRenderer& renderer) { display.showStimulus(renderer, head, mode, settings); });
    printShown(false, f, t, shown);
  }
  report(o, player, true, caps.renderer);
  return 0;
}

int runPlay(const PlayOptions& o) {
  const RenderSettings settings = o.knobs.settings();
  const RenderMode mode = parseRenderMode(o.mode);
  eyePoses(Pose{}, mode, o.ipd);
  if (!o.json.empty()) requireWritableOutput(o.json);
  return o.headless ? playHeadless(o, settings, mode) : playWindowed(o, settings, mode);
}

}  // namespace

Command addPlayCommand(CLI::App& parent) {
  auto o = std::make_shared<PlayOptions>();
  CLI::App* sub = parent.add_subcommand("play", "Play an SOS sequence at the display's rate with the content clock (a window, or headless)");
  sub->add_option("--sos", o->sos, "Sequence dataset folder (video streams or image patterns)")->required()->check(CLI::ExistingDirectory);
  auto* trajectory = sub->add_option("--trajectory", o->trajectory, "Head poses per display frame, CSV (t,px,py,pz,qx,qy,qz,qw; t is display time)")
                         ->check(CLI::ExistingFile);
  auto* synthetic = sub->add_option("--synthetic", o->synthetic, "N frames of the built-in seated head sway at --display-hz (the default, 90 frames)")
      ->check(CLI::Range(1, 10000000))->excludes(trajectory);
  sub->add_option("--display-hz", o->displayHz, "Display rate of the synthetic motion (its poses are sampled at it)")->capture_default_str()->check(CLI::Range(1.0, 1000.0));
  sub->add_option("--frames", o->frames, "Display frames to play (at most; default the trajectory's or 90)")->check(CLI::Range(1, 10000000));
  sub->add_flag("--headless", o->headless, "Render offscreen (EGL surfaceless) instead of in a window");
  sub->add_option("--out", o->out, "Folder of display frames' eye images (replaced only when complete)");
  sub->add_option("--json", o->json, "Counts and timings: display_frames, content_frames_shown, held, dropped, last_display_s, last_due_frame, decode/upload/render_ms_p50/p99");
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
  sub->add_option("--window", o->window, "Window size WxH without --monitor or --distort (each eye gets half)")->capture_default_str()
      ->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--distort", o->distort, "Viewer profile JSON (profiles/): predistort for the headset's lenses")->check(CLI::ExistingFile);
  sub->add_option("--monitor", o->monitor, "Fullscreen on this monitor (the headset's, e.g. HDMI-1)");
  sub->add_option("--display", o->display, "X display for the window (default: $DISPLAY)");
  sub->add_flag("!--no-vsync", o->vsync, "Do not wait for the display's refresh");
  sub->add_option("--pose-source", o->poseSource, "In a window, the head from: device, device:PATH, replay:CAPTURE or openxr")
      ->check(validatorFrom([](const std::string& v) {
        if (!isHeadSourceSpec(v)) throw Error("'" + v + "' is not device, device:PATH, replay:FILE or openxr");
      }, "SPEC"))->excludes(trajectory)->excludes(synthetic);
  addRenderKnobs(*sub, o->knobs);
  return {sub, [o] { return runPlay(*o); }};
}

}  // namespace sosvr::app
