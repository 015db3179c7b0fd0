// `sosvr view`: look around an SOS in a desktop window before putting on a headset. The mouse or the arrow keys turn
// the head, W/A/S/D/Q/E move it, and the readout says what a frame costs; P keeps a screenshot with its pose.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "head_source.hpp"
#include "render_knobs.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/render/free_look.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_presets.hpp"
#include "sosvr/core/render/text_panel.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "viewer_window.hpp"

namespace sosvr::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kRefreshHz = 60.0;    // a desktop monitor's: the readout says when a frame takes longer
constexpr double kVerticalFov = 90.0;  // degrees; the horizontal angle follows the window's aspect

struct ViewOptions {
  std::string sos, scene, sceneSize = "1024x512";
  std::string window = "960x540", monitor, display;
  std::string mode = "6";
  RenderKnobs knobs;
  std::string poseSource;  ///< empty: the mouse and keys
  std::string shots = ".";
};

const char* const kHelp[] = {
    "drag or arrow keys: turn        W/S A/D Q/E: move (forward/back, left/right, down/up)",
    "= / -: faster / slower          R: back to the centre",
    "1-6: render mode                C: next preset        M: mono / stereo side by side",
    "O: holes in magenta             F: readout            P: screenshot and its pose",
    "H: this list                    Escape: quit",
};

std::optional<Hold> holdFor(const platform::WindowEvent& e) {
  using K = platform::Key;
  switch (e.key) {
    case K::Left: return Hold::TurnLeft;
    case K::Right: return Hold::TurnRight;
    case K::Up: return Hold::TurnUp;
    case K::Down: return Hold::TurnDown;
    case K::Character:
      switch (e.character) {
        case 'w': return Hold::Forward;
        case 's': return Hold::Back;
        case 'a': return Hold::Left;
        case 'd': return Hold::Right;
        case 'q': return Hold::Down;
        case 'e': return Hold::Up;
        default: return std::nullopt;
      }
    default: return std::nullopt;
  }
}

// Maps the window system's event times (ms) onto the viewer's clock, so a hold lasts exactly as long as the key was
// down; events without a time (some synthetic ones) take the time they were read.
class EventClock {
 public:
  double seconds(unsigned long timeMs, double now) {
    if (timeMs == 0) return now;
    if (!first_) first_ = timeMs, base_ = now;
    return base_ + static_cast<double>(static_cast<std::uint32_t>(timeMs - *first_)) * 1e-3;
  }

 private:
  std::optional<unsigned long> first_;
  double base_ = 0.0;
};

std::string fixed(double v, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string shotStem(int number) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "view_%04d", number);
  return stem;
}

// Shots are numbered on from those already in the folder, never over one.
int nextShotNumber(const fs::path& folder) {
  int n = 1;
  while (fs::exists(folder / (shotStem(n) + ".png")) || fs::exists(folder / (shotStem(n) + ".csv"))) ++n;
  return n;
}

// The screenshot and its pose: the window's view (without the readout) and a one-row trajectory with its camera.
// Mono: the view is the head pose's, so `render --trajectory view_NNNN.csv --ipd 0 --eye left` reproduces it; stereo:
// the head pose and the left eye's camera.
void writeShot(const fs::path& folder, int number, const ColorImage& image, const ViewerFrame& frame, const Pose& head) {
  writeColorImage(folder / (shotStem(number) + ".png"), image);
  TrajectorySample row;
  row.pose = head;
  row.camera = TrajectoryCamera{frame.cameras[0].fov, frame.cameras[0].width, frame.cameras[0].height};
  writeTextFile((folder / (shotStem(number) + ".csv")).string(), formatTrajectoryCsv({row}, false));
}

std::vector<std::string> readout(const ViewerFrame& frame, const std::string& preset, const RenderSettings& settings, RenderMode mode,
                                 const Pose& head, const SosParams& params, double fps, double speed, bool stereo) {
  std::vector<std::string> lines;
  const double ms = frame.frameMs(), refreshMs = 1000.0 / kRefreshHz;
  lines.push_back("frame " + fixed(ms, 1) + " ms, " + fixed(fps, 1) + " frames/s" +
                  (ms > refreshMs ? " (over a " + fixed(kRefreshHz, 0) + " Hz refresh: try C for a faster preset)" : ""));
  std::string stages;
  for (const gles::Stage stage : gles::kStages) {
    double sum = 0.0;
    for (const auto& e : frame.eyes) sum += e.stageMsOf(stage);
    stages += std::string(stages.empty() ? "" : "  ") + gles::stageName(stage) + " " + fixed(sum, 1);
  }
  lines.push_back(stages + " ms");
  lines.push_back("holes " + fixed(100.0 * frame.holeFraction(), 2) + " %   mode " + std::string(renderModeName(mode)) + "   " +
                  (stereo ? "stereo side by side" : "mono"));
  lines.push_back("preset " + preset + ", eye scale " + fixed(settings.eyeScale, 2));
  const double radial = std::hypot(head.position.x, head.position.z);
  const bool inside = radial <= params.radius && std::abs(head.position.y) <= params.halfHeight;
  lines.push_back("eye " + fixed(glm::length(head.position) * 100.0, 1) +
                  " cm from the SOS centre: " + (inside ? "inside the viewing volume" : "outside the viewing volume"));
  lines.push_back("moving at " + fixed(speed, 3) + " m/s");
  return lines;
}

// What the window's input sets: the head (where no pose source moves it) and the display's switches.
struct ViewState {
  FreeLook look;
  RenderMode mode = RenderMode::Stereo6Dof;
  RenderKnobs knobs;
  RenderSettings settings;           // knobs.settings(), again only when the preset changes
  std::vector<std::string> presets;  // "" first: the knobs as given (the paper's algorithm unless --preset)
  size_t presetIndex = 0;
  bool stereo = false, markHoles = false, showReadout = false, showHelp = false;
  bool dragging = false, quit = false, shoot = false;
  int lastX = 0, lastY = 0;

  // One event at `t` on the viewer's clock.
  void handle(const platform::WindowEvent& e, double t) {
    using T = platform::WindowEvent::Type;
    if (e.type == T::CloseRequested) quit = true;
    if (e.type == T::PointerPressed && e.button == 1) dragging = true, lastX = e.x, lastY = e.y;
    if (e.type == T::PointerReleased && e.button == 1) dragging = false;
    if (e.type == T::PointerMoved && dragging) {
      look.drag(e.x - lastX, e.y - lastY, t);
      lastX = e.x, lastY = e.y;
    }
    const std::optional<Hold> hold = holdFor(e);
    if (e.type == T::KeyReleased && hold) look.release(*hold, t);
    if (e.type != T::KeyPressed) return;
    if (hold) look.press(*hold, t);
    if (e.key == platform::Key::Escape) quit = true;
    if (e.key != platform::Key::Character || hold) return;
    const char c = e.character;
    if (c >= '1' && c <= '6') mode = static_cast<RenderMode>(c - '0');
    if (c == 'c') {
      knobs.preset = presets[presetIndex = (presetIndex + 1) % presets.size()];
      settings = knobs.settings();
    }
    if (c == 'm') stereo = !stereo;
    if (c == 'o') markHoles = !markHoles;
    if (c == 'f') showReadout = !showReadout;
    if (c == 'h') showHelp = !showHelp;
    if (c == 'r') look.reset();
    if (c == 'p') shoot = true;
    if (c == '=' || c == '+') look.scaleSpeed(2.0, t);
    if (c == '-') look.scaleSpeed(0.5, t);
  }
  std::string presetName() const { return knobs.preset.empty() ? "none" : knobs.preset; }
};

int runView(const ViewOptions& o) {
  if (o.sos.empty() == o.scene.empty()) throw Error("give exactly one of --sos DIR or --scene NAME");
  ViewState state;
  state.knobs = o.knobs;
  state.settings = state.knobs.settings();
  state.mode = parseRenderMode(o.mode);
  const fs::path shots(o.shots);
  std::error_code ec;
  if (!fs::is_directory(shots, ec)) throw Error("--shots " + o.shots + ": not a folder");
  requireWritableOutput((shots / "view_0001.png").string());

  platform::WindowOptions window;
  std::tie(window.width, window.height) = parseSize(o.window);
  window.monitor = o.monitor;
  window.display = o.display;
  window.title = "sosvr view";
  if (o.monitor.empty()) {  // a desktop window must fit the screen
    const auto monitors = platform::X11Connection::open(o.display).monitors();
    int screenWidth = 0, screenHeight = 0;
    for (const auto& m : monitors)
      screenWidth = std::max(screenWidth, m.x + m.width), screenHeight = std::max(screenHeight, m.y + m.height);
    if (!monitors.empty() && (window.width > screenWidth || window.height > screenHeight))
      throw Error("--window " + o.window + " is larger than the screen (" + std::to_string(screenWidth) + "x" +
                  std::to_string(screenHeight) + ")");
  }
  std::optional<HeadSource> head;
  if (!o.poseSource.empty()) head = openHeadSource(o.poseSource);

  SosSourceRequest request;
  request.folder = o.sos;
  request.scene = o.scene;
  std::tie(request.width, request.height) = parseSize(o.sceneSize);
  const SosSource source = openSosSource(request);
  ViewerWindow view(window, source.texels, state.settings, kVerticalFov);
  std::printf("sosvr view: %s in a %dx%d window; H lists the keys\n", o.sos.empty() ? o.scene.c_str() : o.sos.c_str(), view.width(),
              view.height());

  state.presets = {""};
  for (const RenderPreset& p : renderPresets()) state.presets.emplace_back(p.name);
  for (size_t k = 0; k < state.presets.size(); ++k)
    if (state.presets[k] == state.knobs.preset) state.presetIndex = k;

  EventClock eventClock;
  const Clock::time_point start = Clock::now();
  auto now = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  int shotNumber = nextShotNumber(shots);
  double lastFrameEnd = now(), fps = 0.0;
  ViewerWindow::Panel readoutPanel, helpPanel;
  int helpFontSize = 0;
  std::string shownTitle;
  double readoutAt = -1.0;
  for (;;) {
    state.shoot = false;
    for (const platform::WindowEvent& e : view.events()) state.handle(e, eventClock.seconds(e.timeMs, now()));
    if (state.quit) return 0;
    // The pose at the moment this frame is drawn.
    const double t = now();
    const Pose pose = head ? head->poses->estimate(head->now ? head->now() : t).pose : state.look.pose(t);
    const RenderSettings& settings = state.settings;
    const ViewerFrame frame = view.draw(pose, state.mode, settings, state.stereo, state.markHoles);
    if (state.shoot) {
      writeShot(shots, shotNumber, view.readWindow(), frame, pose);
      std::printf("screenshot %s.png and its pose %s.csv in %s\n", shotStem(shotNumber).c_str(), shotStem(shotNumber).c_str(),
                  o.shots.c_str());
      std::fflush(stdout);
      ++shotNumber;
    }
    const double end = now();
    fps = 1.0 / std::max(1e-6, end - lastFrameEnd);
    lastFrameEnd = end;
    // The title says what is being drawn, for the taskbar (and for whoever cannot see the readout).
    const std::string title = "sosvr view: " + std::string(renderModeName(state.mode)) + (state.stereo ? " stereo" : " mono") +
                              ", preset " + state.presetName() + (state.markHoles ? ", holes marked" : "") + ", " +
                              fixed(frame.frameMs(), 0) + " ms";
    if (title != shownTitle) view.setTitle(shownTitle = title);
    const int fontSize = std::max(10, view.height() / 40);
    if (state.showReadout) {
      if (end - readoutAt > 0.25) {  // the text changes four times a second, not every frame: drawing it costs too
        const auto lines = readout(frame, state.knobs.preset.empty() ? "none (the paper's algorithm)" : state.knobs.preset, settings,
                                   state.mode, pose, view.params(), fps, state.look.metresPerSecond(), state.stereo);
        readoutPanel = view.uploadPanel(drawTextPanel(lines, std::min(view.width(), fontSize * 40), fontSize));
        readoutAt = end;
      }
      view.drawPanel(readoutPanel, 0, 0);
    }
    if (state.showHelp) {
      if (helpFontSize != fontSize) {
        const std::vector<std::string> lines(std::begin(kHelp), std::end(kHelp));
        helpPanel = view.uploadPanel(drawTextPanel(lines, std::min(view.width(), fontSize * 44), fontSize));
        helpFontSize = fontSize;
      }
      view.drawPanel(helpPanel, 0, std::max(0, view.height() - helpPanel.height));
    }
    view.present();
  }
}

}  // namespace

Command addViewCommand(CLI::App& parent) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = parent.add_subcommand("view", "Look around an SOS in a window: drag or arrows turn, W/A/S/D/Q/E move, H lists the keys");
  auto* sos = sub->add_option("--sos", o->sos, "SOS dataset folder")->check(CLI::ExistingDirectory);
  sub->add_option("--scene", o->scene, "A built-in scene, traced in memory instead of --sos")->excludes(sos);
  sub->add_option("--scene-size", o->sceneSize, "Panorama size WxH for --scene")
      ->capture_default_str()
      ->check(validatorFrom(parseSize, "WxH"));
  auto* window = sub->add_option("--window", o->window, "Window size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--monitor", o->monitor, "Fullscreen on this RandR monitor instead")->excludes(window);
  sub->add_option("--display", o->display, "X display (default $DISPLAY)");
  sub->add_option("--mode", o->mode, "Render mode 1-6 (mono/stereo x 3/5/6-DoF)")
      ->capture_default_str()
      ->check(validatorFrom([](const std::string& v) { parseRenderMode(v); }, "MODE"));
  addRenderKnobs(*sub, o->knobs);
  sub->add_option("--pose-source", o->poseSource, "Head poses from device[:PATH], replay:FILE or openxr instead of the mouse and keys");
  sub->add_option("--shots", o->shots, "Folder for screenshots (P): view_NNNN.png and view_NNNN.csv")->capture_default_str();
  return {sub, [o] { return runView(*o); }};
}

}  // namespace sosvr::app
