// `sosvr study plan | analyze | head-stats | head-synth`: the perceptual-study tools of the paper.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <chrono>
#include <memory>
#include <tuple>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/head_motion.hpp"
#include "sosvr/core/sos_dataset.hpp"
#include "sosvr/core/staging_directory.hpp"
#include "sosvr/core/study_session.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/hmd/hmd_pose_source.hpp"
#include "sosvr/platform/egl_context.hpp"
#include "sosvr/core/image_io.hpp"
#include "sosvr/core/plot.hpp"
#include "sosvr/core/render_mode.hpp"
#include "sosvr/core/study.hpp"
#include "sosvr/core/trajectory.hpp"

namespace sosvr::app {

namespace {

struct StudyOptions {
  int subjects = 17;  // the paper's
  std::uint64_t seed = 1;
  std::string out;
  std::string ratings;
  std::vector<std::string> trajectories;
  std::string json;
  std::string plot;
  double seconds = 600.0;
  double resetEvery = kStimulusSeconds;
  // study run
  std::string plan;
  int subject = 1;
  std::string sos;
  std::string poseSource = "synthetic";
  std::string rater = "scripted";
  bool headless = false;
  int renderEvery = 90;
  std::string size = "336x400";
};

int plan(const StudyOptions& o) {
  const std::string csv = formatStudyPlanCsv(makeStudyPlan(o.subjects, o.seed));
  if (o.out.empty()) std::fputs(csv.c_str(), stdout);
  else writeTextFile(o.out, csv), std::printf("wrote %s: %d subjects x 30 trials\n", o.out.c_str(), o.subjects);
  return 0;
}

int analyze(const StudyOptions& o) {
  const StudyAnalysis a = analyzeStudy(parseStudyRatingsCsv(readFileBytes(o.ratings), o.ratings));
  std::printf("%d ratings from %d subjects. Mean score of the column's mode relative to the row's (Fig. 3):\n\n|   |", a.ratings, a.subjects);
  for (int j = 1; j <= kStudyModes; ++j) std::printf(" %d |", j);
  std::printf("\n|---|");
  for (int j = 1; j <= kStudyModes; ++j) std::printf("---|");
  std::printf("\n");
  for (int i = 0; i < kStudyModes; ++i) {
    std::printf("| %d |", i + 1);
    for (int j = 0; j < kStudyModes; ++j) std::printf(" %.4f |", a.matrix[i][j]);
    std::printf("\n");
  }
  std::printf("\nMean opinion score (Fig. 2):\n");
  for (int k = 0; k < kStudyModes; ++k)
    std::printf("  %d %-12s %+.3f ± %.3f\n", k + 1, std::string(renderModeName(static_cast<RenderMode>(k + 1))).c_str(), a.mos[k], a.mosSe[k]);
  std::printf("\nFindings (95%% confidence intervals over subjects):\n");
  for (const auto& f : a.findings)
    std::printf("  %-68s %+.3f [%+.3f, %+.3f] %s\n", f.statement.c_str(), f.estimate, f.low, f.high, f.supported ? "supported" : "not supported");
  if (!o.json.empty()) {
    nlohmann::json findings = nlohmann::json::array();
    for (const auto& f : a.findings)
      findings.push_back({{"statement", f.statement}, {"estimate", f.estimate}, {"ci95", {f.low, f.high}}, {"supported", f.supported}});
    writeJsonFile(o.json, {{"matrix", a.matrix}, {"mos", a.mos}, {"mos_se", a.mosSe}, {"subjects", a.subjects}, {"ratings", a.ratings}, {"findings", findings}});
  }
  if (!o.plot.empty()) {
    PlotPanel bars{"Mean opinion score per render mode", "render mode (1 mono-3dof ... 6 stereo-6dof)", "MOS (± 1 SE)", {}, {}, "#1f77b4", false};
    for (int k = 0; k < kStudyModes; ++k) bars.bars.push_back({std::to_string(k + 1), a.mos[k], a.mosSe[k]});
    writeFigure(o.plot, Figure{{bars}, 620, 420});
    std::printf("wrote %s\n", o.plot.c_str());
  }
  return 0;
}

PlotPanel histogram(const std::string& title, const std::string& xLabel, const std::vector<double>& values, double lo, double hi,
                    int bins, double bound, const std::string& color) {
  std::vector<double> counts(static_cast<size_t>(bins), 0.0);
  for (double v : values) counts[static_cast<size_t>(std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1))] += 1.0;
  PlotPanel p{title, xLabel, "bin probability", {}, {}, color, false};
  char label[32];
  for (int b = 0; b < bins; ++b) {
    std::snprintf(label, sizeof label, "%.2f", lo + (b + 0.5) * (hi - lo) / bins);
    p.bars.push_back({label, counts[static_cast<size_t>(b)] / values.size(), 0.0});
  }
  p.title += " (90% within " + std::to_string(static_cast<int>(std::round(bound * 1000))) + " mm)";
  return p;
}

int headStatsCommand(const StudyOptions& o) {
  std::vector<std::vector<TrajectorySample>> all;
  for (const auto& f : o.trajectories) all.push_back(parseTrajectoryCsv(readFileBytes(f), f));
  const HeadStats s = headStats(all);
  std::printf("%d samples from %zu trajectories: 90%% of horizontal motion within %.3f m (paper: 0.30), 90%% of vertical "
              "within ±%.4f m (paper: 0.085)\n", s.samples, all.size(), s.horizontalP90, s.verticalP90);
  if (!o.json.empty()) writeJsonFile(o.json, {{"horizontal_p90_m", s.horizontalP90}, {"vertical_p90_m", s.verticalP90}, {"samples", s.samples}});
  if (!o.plot.empty()) {
    Figure f{{histogram("Horizontal displacement", "distance from the origin (m)", s.horizontal, 0.0, 0.6, 24, s.horizontalP90, "#1f77b4"),
              histogram("Vertical translation", "height (m, up positive)", s.vertical, -0.2, 0.2, 20, s.verticalP90, "#ff7f0e")},
             620, 420};
    writeFigure(o.plot, f);
    std::printf("wrote %s\n", o.plot.c_str());
  }
  return 0;
}

int run(const StudyOptions& o) {
  if (!o.headless)
    throw Error("interactive sessions need a headset display, which sosvr cannot open yet (EGL here is headless only); "
                "use --headless (a live --pose-source device runs in real time)");
  if (o.out.empty()) throw Error("--out DIR is required");
  std::vector<StudyTrial> trials;
  for (const auto& t : parseStudyPlanCsv(readFileBytes(o.plan), o.plan))
    if (t.subject == o.subject) trials.push_back(t);
  if (trials.empty()) throw Error(o.plan + ": no trials for subject " + std::to_string(o.subject));
  int width = 0, height = 0;  // not a structured binding: lambdas below capture them (clang 14 cannot)
  std::tie(width, height) = parseSize(o.size);
  const double sessionSeconds = trials.size() * (2 * kStimulusSeconds + kRestSeconds) + 1.0;
  // Head poses: the seeded synthetic motion, a trajectory CSV, a HID capture or a live headset (HMD layer).
  std::unique_ptr<PoseSource> poses;
  hmd::HmdPoseSource* headset = nullptr;
  if (o.poseSource == "synthetic") {
    poses = std::make_unique<TrajectoryPoseSource>(synthesizeHeadMotion(sessionSeconds, o.seed));
  } else if (o.poseSource.starts_with("replay:") || o.poseSource == "device" || o.poseSource.starts_with("device:")) {
    auto source = hmd::HmdPoseSource::open(o.poseSource);
    headset = source.get();
    poses = std::move(source);
  } else {
    poses = std::make_unique<TrajectoryPoseSource>(parseTrajectoryCsv(readFileBytes(o.poseSource), o.poseSource));
  }
  std::function<void(double)> waitUntil;
  if (headset && !o.poseSource.starts_with("replay:"))
    waitUntil = [headset](double seconds) {
      const double wait = seconds - headset->elapsedSeconds();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    };
  ScriptedRater scripted(o.seed);
  auto rate = [&](const StudyTrial& t) {
    if (o.rater == "scripted") return scripted.rate(t.firstMode, t.secondMode);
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
  // Rendering hooks in per recorded frame; a dry run renders every n-th one offscreen to exercise the modes.
  std::unique_ptr<platform::HeadlessContext> context;
  std::unique_ptr<gles::GpuSosDataset> gpu;
  std::unique_ptr<gles::SosRenderer> renderer;
  if (!o.sos.empty()) {
    const SosDataset dataset = readSosDataset(o.sos);
    context = std::make_unique<platform::HeadlessContext>(platform::HeadlessContext::create());
    gpu = std::make_unique<gles::GpuSosDataset>(dataset);
    renderer = std::make_unique<gles::SosRenderer>(*gpu);
  }
  int rendered = 0;
  double renderMs = 0.0;
  auto onFrame = [&](const StimulusRecord& record, int frame) {
    if (!renderer || frame % o.renderEvery != 0) return;
    for (const Pose& eye : eyePoses(record.trajectory.back().pose, static_cast<RenderMode>(record.mode)))
      renderMs += renderer->renderEye(EyeCamera{eye, Fov::symmetricDegrees(100, 110), width, height}, RenderSettings{}).totalMs();
    ++rendered;
  };
  const SessionResult result = runStudySession(trials, *poses, {rate, onFrame, waitUntil, {}});
  StagingDirectory staging(o.out);
  writeTextFile((staging.path() / "ratings.csv").string(), formatStudyRatingsCsv(result.ratings));
  std::filesystem::create_directories(staging.path() / "trajectories");
  for (const auto& s : result.stimuli) {
    char name[96];
    std::snprintf(name, sizeof name, "subject%02d_trial%02d_%s_mode%d.csv", s.trial.subject, s.trial.trial, s.first ? "first" : "second", s.mode);
    writeTextFile((staging.path() / "trajectories" / name).string(), formatTrajectoryCsv(s.trajectory, false));
  }
  staging.commit();
  std::printf("subject %d: %zu trials rated, %zu trajectories of %zu samples at 90 Hz written to %s", o.subject, result.ratings.size(),
              result.stimuli.size(), result.stimuli.front().trajectory.size(), o.out.c_str());
  if (rendered > 0) std::printf("; %d frames rendered in both eyes, %.1f ms each", rendered, renderMs / rendered);
  std::printf("\n");
  return 0;
}

int headSynth(const StudyOptions& o) {
  if (o.out.empty()) throw Error("--out FILE is required");
  const auto motion = synthesizeHeadMotion(o.seconds, o.seed, o.resetEvery);
  writeTextFile(o.out, formatTrajectoryCsv(motion, false));
  const HeadStats s = headStats({motion});
  std::printf("wrote %s: %zu samples at 90 Hz%s; 90%% bounds %.3f m horizontal, ±%.4f m vertical\n", o.out.c_str(), motion.size(),
              o.resetEvery > 0 ? (", position reset every " + std::to_string(static_cast<int>(o.resetEvery)) + " s").c_str() : ", continuous",
              s.horizontalP90, s.verticalP90);
  return 0;
}

}  // namespace

Command addStudyCommand(CLI::App& parent) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* study = parent.add_subcommand("study", "The perceptual-study tools: session plans, rating analysis, head-motion statistics");
  study->require_subcommand(1);
  CLI::App* p = study->add_subcommand("plan", "Per subject the 30 ordered mode pairs in random order, with the paper's timing (CSV)");
  p->add_option("--subjects", o->subjects, "Subjects")->capture_default_str()->check(CLI::Range(1, 100000));
  p->add_option("--seed", o->seed, "Shuffle seed")->capture_default_str();
  p->add_option("--out", o->out, "CSV file (stdout when absent)");
  CLI::App* a = study->add_subcommand("analyze", "Fig. 3 matrix, Fig. 2 mean opinion scores and the findings from a ratings CSV");
  a->add_option("ratings", o->ratings, "Ratings CSV: subject,trial,first_mode,second_mode,rating")->required()->check(CLI::ExistingFile);
  a->add_option("--json", o->json, "Also write the results as JSON");
  a->add_option("--plot", o->plot, "Bar chart of the mean opinion scores (.svg or .png)");
  CLI::App* h = study->add_subcommand("head-stats", "Histograms and 90% bounds of head translation (Fig. 4)");
  h->add_option("trajectories", o->trajectories, "Trajectory CSV files")->required()->check(CLI::ExistingFile);
  h->add_option("--json", o->json, "Also write the bounds as JSON");
  h->add_option("--plot", o->plot, "Histograms (.svg or .png)");
  CLI::App* s = study->add_subcommand("head-synth", "Synthetic seated head motion at 90 Hz, calibrated to the paper's bounds");
  s->add_option("--seconds", o->seconds, "Length")->capture_default_str()->check(CLI::Range(0.1, 1e6));
  s->add_option("--reset-every", o->resetEvery,
                "Reset the position to the origin every S seconds, as a session records stimuli (0: one continuous motion)")
      ->capture_default_str()->check(CLI::Range(0.0, 1e6));
  s->add_option("--seed", o->seed, "Seed")->capture_default_str();
  s->add_option("--out", o->out, "Trajectory CSV to write");
  CLI::App* r = study->add_subcommand("run", "Play a plan for one subject: stimuli, rests, ratings; record the head trajectories");
  r->add_option("--plan", o->plan, "Plan CSV from `study plan`")->required()->check(CLI::ExistingFile);
  r->add_option("--subject", o->subject, "Subject number")->required()->check(CLI::Range(1, 100000));
  r->add_option("--sos", o->sos, "SOS dataset to render the stimuli from")->check(CLI::ExistingDirectory);
  r->add_option("--pose-source", o->poseSource,
                "synthetic (seeded seated motion), a trajectory CSV, replay:CAPTURE (a recorded headset) or device[:PATH] (a live one)")
      ->capture_default_str();
  r->add_option("--rater", o->rater, "Who rates: scripted (deterministic dry run) or stdin")->capture_default_str()->check(CLI::IsMember({"scripted", "stdin"}));
  r->add_option("--seed", o->seed, "Seed of the synthetic motion and the scripted rater")->capture_default_str();
  r->add_flag("--headless", o->headless, "No display: run as fast as possible, rendering offscreen");
  r->add_option("--render-every", o->renderEvery, "Headless: render every n-th recorded frame")->capture_default_str()->check(CLI::Range(1, 100000));
  r->add_option("--size", o->size, "Headless eye size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  r->add_option("--out", o->out, "Folder for ratings.csv and trajectories/ (replaced only when complete)");
  return {study, [o, p, a, h, r] {
            if (r->parsed()) return run(*o);
            if (p->parsed()) return plan(*o);
            if (a->parsed()) return analyze(*o);
            if (h->parsed()) return headStatsCommand(*o);
            return headSynth(*o);
          }};
}

}  // namespace sosvr::app
