#include "study_run.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>
#include <tuple>

#include <glm/gtc/quaternion.hpp>

#include "cli_values.hpp"
#include "dataset_warnings.hpp"
#include "head_source.hpp"
#include "headset_display.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/study/head_motion.hpp"
#include "sosvr/core/study/interactive_session.hpp"
#include "sosvr/core/study/rating_screen.hpp"
#include "sosvr/core/study/study_session.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {


// The study's keys: Escape stops; left/down and right/up move the rating, Enter or Space confirms it.
std::optional<SessionInput> sessionInput(platform::Key key) {
  switch (key) {
    case platform::Key::Escape: return SessionInput::Stop;
    case platform::Key::Left: case platform::Key::Down: return SessionInput::Lower;
    case platform::Key::Right: case platform::Key::Up: return SessionInput::Higher;
    case platform::Key::Enter: case platform::Key::Space: return SessionInput::Confirm;
    default: return std::nullopt;
  }
}

void writeSession(const SessionResult& result, const std::string& out) {
  StagingDirectory staging(out);
  writeTextFile((staging.path() / "ratings.csv").string(), formatStudyRatingsCsv(result.ratings));
  std::filesystem::create_directories(staging.path() / "trajectories");
  for (const auto& s : result.stimuli) {
    char name[96];
    std::snprintf(name, sizeof name, "subject%02d_trial%02d_%s_mode%d.csv", s.trial.subject, s.trial.trial, s.first ? "first" : "second", s.mode);
    writeTextFile((staging.path() / "trajectories" / name).string(), formatTrajectoryCsv(s.trajectory, false));
  }
  staging.commit();
}

// The rating panel 1.5 m ahead of the head, level, facing it (±34° wide): it stays put while the head moves.
gles::WorldPanel panelAhead(const Pose& head) {
  const glm::dvec3 forward = head.orientation * glm::dvec3(0, 0, -1);
  const glm::dvec3 level = glm::length(glm::dvec2(forward.x, forward.z)) > 1e-6 ? glm::normalize(glm::dvec3(forward.x, 0, forward.z))
                                                                               : glm::dvec3(0, 0, -1);
  const glm::dvec3 right = glm::normalize(glm::cross(level, glm::dvec3(0, 1, 0)));
  return {head.position + 1.5 * level, 1.0 * right, glm::dvec3(0, 0.5625, 0)};  // 2 m x 1.125 m: 16:9 like its image
}

}  // namespace

int runStudy(const StudyRunOptions& o) {
  const bool interactive = !o.headless;
  const std::string rater = !o.rater.empty() ? o.rater : interactive ? "keyboard" : "scripted";
  if (rater == "keyboard" && !interactive) throw Error("--rater keyboard answers on the rating screen in the headset: leave out --headless");
  if (rater == "stdin" && interactive) throw Error("--rater stdin is for --headless sessions; in the headset use --rater keyboard");
  if (interactive && o.sos.empty()) throw Error("an interactive session shows the stimuli: give --sos DIR");
  if (o.out.empty()) throw Error("--out DIR is required");
  const RenderSettings settings = o.knobs.settings();
  const gles::GpuDepthFormat depthFormat = o.knobs.gpuDepth == "float" ? gles::GpuDepthFormat::Float : gles::GpuDepthFormat::InverseU16;
  std::vector<StudyTrial> trials;
  for (const auto& t : parseStudyPlanCsv(readFileBytes(o.plan), o.plan))
    if (t.subject == o.subject) trials.push_back(t);
  if (trials.empty()) throw Error(o.plan + ": no trials for subject " + std::to_string(o.subject));
  int width = 0, height = 0;  // not a structured binding: lambdas below capture them (clang 14 cannot)
  std::tie(width, height) = parseSize(o.size);
  std::optional<hmd::ViewerProfile> viewer;
  if (!o.distort.empty()) viewer = hmd::readViewerProfile(o.distort);
  int windowWidth = 0, windowHeight = 0;
  std::tie(windowWidth, windowHeight) = parseSize(o.window);
  double sessionSeconds = 1.0;
  for (const auto& t : trials) sessionSeconds += 2 * t.timing.stimulusSeconds + t.timing.restSeconds;

  // Head poses: the seeded synthetic motion, a trajectory CSV, a HID capture, a live headset (HMD layer) or an
  // OpenXR runtime's head.
  std::unique_ptr<PoseSource> poses;
  std::function<double()> liveClock;  // a live device's or runtime's own clock
  if (o.poseSource == "synthetic") {
    poses = std::make_unique<TrajectoryPoseSource>(synthesizeHeadMotion(sessionSeconds, o.seed));
  } else if (isHeadSourceSpec(o.poseSource)) {
    HeadSource head = openHeadSource(o.poseSource);
    if (head.live()) std::printf("head poses: %s\n", head.description.c_str());
    liveClock = head.now;
    poses = std::move(head.poses);
  } else {
    poses = std::make_unique<TrajectoryPoseSource>(parseTrajectoryCsv(readFileBytes(o.poseSource), o.poseSource));
  }
  // Real time: a live headset's own clock, or a steady clock from the start (an interactive session).
  const auto start = std::chrono::steady_clock::now();
  std::function<double()> now;
  if (liveClock) now = liveClock;
  else if (interactive) now = [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  ScriptedRater scripted(o.seed);
  StudySessionHooks hooks;
  hooks.now = now;
  if (now)
    hooks.waitUntil = [now](double seconds) {
      const double wait = seconds - now();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    };
  hooks.rate = [&](const StudyTrial& t) {
    if (rater == "scripted") return scripted.rate(t.firstMode, t.secondMode);
    std::printf("trial %d: mode %d then mode %d. Rate the second relative to the first (-3 ... +3): ", t.trial, t.firstMode, t.secondMode);
    std::fflush(stdout);
    int r = 99;
    if (std::scanf("%d", &r) != 1) {
      int c;
      while ((c = std::getchar()) != '\n' && c != EOF) {}
      if (c == EOF) throw Error("standard input ended before the rating");
    }
    return r;
  };

  SessionResult result;
  int rendered = 0, dropped = 0;
  double renderMs = 0.0;
  if (!interactive) {
    // A dry run renders every n-th recorded frame offscreen to exercise the modes.
    std::unique_ptr<platform::HeadlessContext> context;
    std::unique_ptr<gles::GpuSosDataset> gpu;
    std::unique_ptr<gles::SosRenderer> renderer;
    gles::StereoLayout layout;
    layout.eyes.assign(2, gles::DisplayEye{defaultEyeFov(), width, height, {}, {}});
    std::unique_ptr<gles::StereoOutput> output;
    if (!o.sos.empty()) {
      const SosTexels dataset = readSosTexelsWarning(o.sos);
      context = std::make_unique<platform::HeadlessContext>(platform::HeadlessContext::create());
      gpu = std::make_unique<gles::GpuSosDataset>(dataset, depthFormat, gles::colorLevelsFor(settings));
      renderer = std::make_unique<gles::SosRenderer>(*gpu, settings);
      output = std::make_unique<gles::StereoOutput>(layout);
    }
    hooks.onFrame = [&](const StimulusRecord& record, int frame) {
      if (!renderer || frame % o.renderEvery != 0) return;
      renderMs += output->render(*renderer, record.trajectory.back().pose, static_cast<RenderMode>(record.mode), settings).frameMs();
      ++rendered;
    };
    runStudySession(trials, *poses, hooks, result);
  } else {
    HeadsetDisplayOptions display;
    display.window = {windowWidth, windowHeight, "sosvr study", o.monitor, o.display};
    display.viewer = viewer;
    display.vsync = o.vsync;
    const SosTexels dataset = readSosTexelsWarning(o.sos);  // a bad dataset fails before the window opens
    HeadsetDisplay headsetDisplay(display);
    const gles::GpuSosDataset gpu(dataset, depthFormat, gles::colorLevelsFor(settings));
    gles::SosRenderer stimulusRenderer(gpu, settings);
    auto title = [&](const StudyTrial& t, const char* what) {
      headsetDisplay.setTitle("sosvr study: subject " + std::to_string(o.subject) + ", trial " + std::to_string(t.trial) + " of " +
                              std::to_string(trials.size()) + ": " + what);
    };
    // The window's keys as session inputs; closing the window stops the session as Escape does.
    auto drainInputs = [&]() {
      std::vector<SessionInput> inputs;
      for (const auto& e : headsetDisplay.events()) {
        if (e.type == platform::WindowEvent::Type::CloseRequested) throw OperatorStop{};
        if (e.type != platform::WindowEvent::Type::KeyPressed) continue;
        if (const auto input = sessionInput(e.key)) inputs.push_back(*input);
      }
      return inputs;
    };
    StimulusSchedule schedule;
    const double frameSeconds = 1.0 / kTrajectoryRate;
    hooks.waitUntil = [&](double seconds) {
      for (;;) {
        for (SessionInput input : drainInputs())  // keys pressed during stimuli are not ratings
          if (input == SessionInput::Stop) throw OperatorStop{};
        const double t = now();
        if (t >= seconds) return;
        if (schedule.resting()) headsetDisplay.showBlank();
        const double wait = std::min(seconds - now(), frameSeconds);
        if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
      }
    };
    hooks.onFrame = [&](const StimulusRecord& record, int frame) {
      if (frame == 0) title(record.trial, record.first ? "first stimulus" : "second stimulus");
      schedule.frame(frame, static_cast<int>(std::lround(record.trial.timing.stimulusSeconds * kTrajectoryRate)), now());
      if (schedule.onTime())
        renderMs += headsetDisplay.showStimulus(stimulusRenderer, record.trajectory.back().pose, static_cast<RenderMode>(record.mode), settings);
      if (schedule.resting()) title(record.trial, "rest");  // the rest screen is up before the rating
    };
    hooks.rate = [&](const StudyTrial& t) {
      title(t, "rating");
      const gles::WorldPanel panel = panelAhead(poses->estimate(now()).pose);
      const RatingScreenText text{"Trial " + std::to_string(t.trial) + " of " + std::to_string(trials.size())};
      const bool keyboard = rater == "keyboard";
      RatingInteraction rating(keyboard ? RatingAnswerer::Keyboard : RatingAnswerer::Scripted,
                               keyboard ? 0 : scripted.rate(t.firstMode, t.secondMode), now());
      int drawn = 99;
      gles::Texture2D image{gles::NoCreate};
      for (;;) {
        for (SessionInput input : drainInputs()) rating.input(input);
        if (const auto answer = rating.answer(now())) return *answer;
        if (rating.selected() != drawn) {
          drawn = rating.selected();
          image = gles::uploadPanelImage(drawRatingScreen(text, drawn, 1024, 576));
        }
        headsetDisplay.showPanel(poses->estimate(now()).pose, panel, image);
        if (!o.vsync) std::this_thread::sleep_for(std::chrono::duration<double>(frameSeconds));
      }
    };
    try {
      runStudySession(trials, *poses, hooks, result);
      rendered = schedule.rendered();
      dropped = schedule.dropped();
    } catch (const OperatorStop&) {
      const SessionResult done = completedTrials(result);
      if (!done.ratings.empty()) writeSession(done, o.out);
      std::fprintf(stderr, "stopped by the operator after %zu of %zu trials%s\n", done.ratings.size(), trials.size(),
                   done.ratings.empty() ? "; nothing written" : ("; the completed trials are in " + o.out).c_str());
      return 1;
    }
  }
  writeSession(result, o.out);
  std::printf("subject %d: %zu trials rated, %zu trajectories of %zu samples at 90 Hz written to %s", o.subject, result.ratings.size(),
              result.stimuli.size(), result.stimuli.front().trajectory.size(), o.out.c_str());
  if (rendered > 0)
    std::printf("; %d frames rendered in both eyes, %.1f ms each%s", rendered, renderMs / rendered,
                interactive ? (", " + std::to_string(dropped) + " dropped (behind 90 Hz)").c_str() : "");
  std::printf("\n");
  return 0;
}

}  // namespace sosvr::app
