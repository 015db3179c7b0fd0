// `sosvr study plan | run | analyze | head-stats | head-synth`: the perceptual-study tools of the paper (`run` lives
// in study_run.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "command.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/plot.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/study/head_motion.hpp"
#include "sosvr/core/study/study.hpp"
#include "study_run.hpp"

namespace sosvr::app {

namespace {

struct StudyOptions {
  int subjects = 17;  // the paper's
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> ratings;
  std::vector<std::string> trajectories;
  std::string json;
  std::string plot;
  double seconds = 600.0;
  double resetEvery = kStimulusSeconds;
  StudyTiming timing;
  StudyRunOptions run;
};

// The outputs a study tool writes, checked before it reads or computes anything.
void requireOutputs(const StudyOptions& o) {
  if (!o.out.empty()) requireWritableOutput(o.out);
  if (!o.json.empty()) requireWritableOutput(o.json);
  if (!o.plot.empty()) {
    requirePlotFormat(o.plot);
    requireWritableOutput(o.plot);
  }
}

int plan(const StudyOptions& o) {
  requireOutputs(o);
  const std::string csv = formatStudyPlanCsv(makeStudyPlan(o.subjects, o.seed, o.timing));
  if (o.out.empty()) std::fputs(csv.c_str(), stdout);
  else writeTextFile(o.out, csv), std::printf("wrote %s: %d subjects x 30 trials\n", o.out.c_str(), o.subjects);
  return 0;
}

int analyze(const StudyOptions& o) {
  requireOutputs(o);
  std::vector<StudyRating> ratings;  // one file per subject's session, or one for all
  for (const auto& file : o.ratings) {
    const auto more = parseStudyRatingsCsv(readFileBytes(file), file);
    ratings.insert(ratings.end(), more.begin(), more.end());
  }
  const StudyAnalysis a = analyzeStudy(ratings);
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
  requireOutputs(o);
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

int headSynth(const StudyOptions& o) {
  if (o.out.empty()) throw Error("--out FILE is required");
  requireOutputs(o);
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
  a->add_option("ratings", o->ratings, "Ratings CSVs (subject,trial,first_mode,second_mode,rating): one per session, or one for all")->required()->check(CLI::ExistingFile);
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
  p->add_option("--stimulus-seconds", o->timing.stimulusSeconds, "Stimulus length (the paper's: 10 s)")->capture_default_str()->check(CLI::Range(0.1, 600.0));
  p->add_option("--rest-seconds", o->timing.restSeconds, "Rest between the two stimuli (the paper's: 1.5 s)")->capture_default_str()->check(CLI::Range(0.0, 600.0));
  CLI::App* r = study->add_subcommand("run", "Play a plan for one subject: stimuli, rests, ratings; record the head trajectories");
  StudyRunOptions& run = o->run;
  r->add_option("--plan", run.plan, "Plan CSV from `study plan`")->required()->check(CLI::ExistingFile);
  r->add_option("--subject", run.subject, "Subject number")->required()->check(CLI::Range(1, 100000));
  r->add_option("--sos", run.sos, "SOS dataset to render the stimuli from")->check(CLI::ExistingDirectory);
  r->add_option("--pose-source", run.poseSource,
                "synthetic (seeded seated motion), a trajectory CSV, replay:CAPTURE (a recorded headset), device[:PATH] (a live one) or openxr (the OpenXR runtime's head)")
      ->capture_default_str();
  r->add_option("--rater", run.rater,
                "Who rates: keyboard (the rating screen in the headset, the default with a display), scripted (a deterministic dry "
                "run, the default headless) or stdin (headless)")
      ->check(CLI::IsMember({"keyboard", "scripted", "stdin"}));
  r->add_option("--seed", run.seed, "Seed of the synthetic motion and the scripted rater")->capture_default_str();
  r->add_flag("--headless", run.headless, "No display: run as fast as possible, rendering offscreen");
  r->add_option("--render-every", run.renderEvery, "Headless: render every n-th recorded frame")->capture_default_str()->check(CLI::Range(1, 100000));
  r->add_option("--size", run.size, "Headless eye size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  r->add_option("--display", run.display, "X display for the session window (default: $DISPLAY)");
  r->add_option("--monitor", run.monitor, "Fullscreen on this monitor (the headset's, e.g. HDMI-1; `xrandr --listmonitors`)");
  r->add_option("--window", run.window, "Window size WxH without --monitor or --distort (each eye gets half)")
      ->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  r->add_option("--distort", run.distort, "Viewer profile JSON (profiles/): predistort for the headset's lenses")->check(CLI::ExistingFile);
  r->add_flag("!--no-vsync", run.vsync, "Do not wait for the display's refresh");
  r->add_option("--out", run.out, "Folder for ratings.csv and trajectories/ (replaced only when complete)");
  addRenderKnobs(*r, run.knobs);  // --eye-scale renders smaller eye buffers inside, shown at the window's size
  return {study, [o, p, a, h, r] {
            if (r->parsed()) return runStudy(o->run);
            if (p->parsed()) return plan(*o);
            if (a->parsed()) return analyze(*o);
            if (h->parsed()) return headStatsCommand(*o);
            return headSynth(*o);
          }};
}

}  // namespace sosvr::app
