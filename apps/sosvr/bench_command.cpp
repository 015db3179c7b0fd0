// `sosvr bench`: the speed/accuracy trade. Sweeps the knobs at a fixed stereo pose on a 4096×2048 SOS at 1344×1600 per
// eye; per run the median frame and stage GPU times after warm-up and the PSNR against ground truth; marks the Pareto
// front; measures the floor (one sampling pass per panorama) in the same run; counts each run's work per stage in one
// more, untimed frame.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "bench_headsets.hpp"
#include "cli_values.hpp"
#include "dataset_warnings.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/plot.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/gles/bench_sweep.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/hmd/optics/viewer_profile.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace sosvr::app {

namespace {

struct BenchOptions {
  std::string sos;
  std::string scene{kDefaultScene};
  std::string sosSize = "4096x2048";
  std::string size = "1344x1600";
  int repeats = 3;
  bool quick = false;
  std::string json;
  std::vector<std::string> plots;
  std::string fromJson;
  std::vector<std::string> profiles;  ///< viewer profiles: a headset row per profile and setting
  bool headsetsOnly = false;          ///< the headset rows without the sweep
};

// Launch to first frame, phase by phase (wall time, milliseconds).
struct Startup {
  double decodeMs = 0.0, convertMs = 0.0, uploadMs = 0.0, compileMs = 0.0, firstFrameMs = 0.0;
};

// A folder of its own under the system's temporary folder, removed with everything in it when it goes.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    path_ = std::filesystem::temp_directory_path() / ("sosvr-bench-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void plotRuns(const std::vector<gles::BenchRun>& runs, double floorMs, const std::string& renderer, const std::vector<std::string>& paths);

// Re-plots saved results (the JSON of an earlier run) without measuring again.
int replot(const BenchOptions& o) {
  if (o.plots.empty()) throw Error("--from-json needs --plot FILE");
  const auto bytes = readFileBytes(o.fromJson);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(reinterpret_cast<const char*>(bytes.data()), reinterpret_cast<const char*>(bytes.data()) + bytes.size());
    std::vector<gles::BenchRun> runs;
    for (const auto& r : doc.at("runs")) {
      gles::BenchRun run;
      run.name = r.at("name").get<std::string>();
      run.frameMs = r.at("frame_ms").get<double>();
      run.psnr = r.at("psnr").get<double>();
      run.pareto = r.at("pareto").get<bool>();
      run.stagesMs = r.at("stages_ms").get<std::map<std::string, double>>();
      runs.push_back(run);
    }
    if (runs.empty()) throw Error("no runs");
    plotRuns(runs, doc.at("floor_ms").get<double>(), doc.value("renderer", std::string("GL")), o.plots);
  } catch (const nlohmann::json::exception& e) {
    throw Error(o.fromJson + ": not a sosvr bench result (" + std::string(e.what()) + ")");
  }
  return 0;
}

int runBench(const BenchOptions& o) {
  for (const auto& plot : o.plots) {
    requirePlotFormat(plot);
    requireWritableOutput(plot);
  }
  if (!o.fromJson.empty()) return replot(o);
  if (!o.json.empty()) requireWritableOutput(o.json);
  const auto [width, height] = parseSize(o.size);
  if (o.sos.empty()) makeBuiltinScene(o.scene);  // an unknown name fails before any GL work
  if (o.headsetsOnly && o.profiles.empty()) throw Error("--headsets-only measures the headset rows: give --profile P");
  if (o.headsetsOnly && !o.plots.empty()) throw Error("--plot draws the sweep, which --headsets-only leaves out");
  std::vector<hmd::ViewerProfile> profiles;
  for (const std::string& path : o.profiles) profiles.push_back(hmd::readViewerProfile(path));
  const platform::HeadlessContext context = platform::HeadlessContext::create();
  const gles::CapabilityReport caps = gles::requireRendererCapabilities();
  // Start-up is measured as a launch sees it, from files: a traced SOS is written to a temporary folder first.
  std::optional<TemporaryFolder> written;
  std::filesystem::path source = o.sos;
  if (o.sos.empty()) {
    const auto [sosWidth, sosHeight] = parseSize(o.sosSize);
    ProgressBar bar("tracing " + o.scene);
    TraceOptions trace;
    trace.samplesPerAxis = 1;
    trace.progress = [&](double f) { bar.update(f); };
    written.emplace();
    source = written->path() / "sos";
    writeSosDataset(source, traceSos(makeBuiltinScene(o.scene), SosParams{}, sosWidth, sosHeight, trace));
  }
  Startup startup;
  SosReadTimes readTimes;
  SosSourceRequest request;
  request.folder = source;
  request.needTruthFor = "bench";
  request.times = &readTimes;
  const SosSource opened = openSosSource(request);
  warnImplausible(opened.texels.manifest.params, (source / "sos.json").string());
  const SosTexels& dataset = opened.texels;
  const Scene& truthScene = *opened.scene;
  const gles::GpuSosDataset gpu(dataset);
  const auto compileStart = std::chrono::steady_clock::now();
  gles::SosRenderer renderer(gpu);
  glFinish();
  startup.decodeMs = readTimes.decodeMs;
  startup.convertMs = readTimes.convertMs + gpu.uploadTimes().convertMs;
  startup.uploadMs = gpu.uploadTimes().uploadMs;
  startup.compileMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - compileStart).count();
  std::vector<HeadsetRun> headsets;
  if (!profiles.empty()) {
    ProgressBar bar("headsets");
    headsets = measureHeadsets(profiles, truthScene, dataset, gpu, width, height, o.repeats, [&](double f) { bar.update(f); });
  }
  if (o.headsetsOnly) {
    std::printf("%s; SOS %dx%d (%.0f MiB), stereo %dx%d per eye; median of %d frames after warm-up; the headset rows alone\n",
                caps.renderer.c_str(), dataset.colorWidth(), dataset.colorHeight(), gpu.memoryBytes() / 1048576.0, width, height, o.repeats);
    printHeadsets(headsets, width, height);
    if (!o.json.empty()) writeJsonFile(o.json, {{"renderer", caps.renderer}, {"headset", headsetsJson(headsets)}});
    return 0;
  }
  const gles::BenchEyes eyes = gles::benchEyes(truthScene, width, height);
  {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& eye : eyes.eyes) renderer.renderEye(eye, RenderSettings{});
    startup.firstFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  gles::BenchSweep sweep;
  {
    ProgressBar bar("bench");
    gles::BenchSweepOptions options;
    options.repeats = o.repeats;
    options.quick = o.quick;
    options.progress = [&](double f) { bar.update(f); };
    sweep = gles::measureBenchSweep(dataset, gpu, renderer, eyes, options);
  }
  std::printf("%s; SOS %dx%d (%.0f MiB), stereo %dx%d per eye; median of %d frames after warm-up\n", caps.renderer.c_str(),
              dataset.colorWidth(), dataset.colorHeight(), gpu.memoryBytes() / 1048576.0, width, height, o.repeats);
  gles::printBenchSweep(sweep, renderer.timingMethod());
  std::printf("start-up from files: decode %.0f ms, convert %.0f ms, upload %.0f ms, compile %.0f ms, first stereo frame %.0f ms\n",
              startup.decodeMs, startup.convertMs, startup.uploadMs, startup.compileMs, startup.firstFrameMs);
  if (!headsets.empty()) printHeadsets(headsets, width, height);

  if (!o.json.empty()) {
    nlohmann::json doc = gles::benchSweepJson(sweep);
    doc["renderer"] = caps.renderer;
    doc["startup_ms"] = {{"decode", startup.decodeMs}, {"convert", startup.convertMs}, {"upload", startup.uploadMs},
                         {"compile", startup.compileMs}, {"first_frame", startup.firstFrameMs}};
    if (!headsets.empty()) doc["headset"] = headsetsJson(headsets);
    writeJsonFile(o.json, doc);
  }
  plotRuns(sweep.runs, sweep.floorMs, caps.renderer, o.plots);
  return 0;
}

void plotRuns(const std::vector<gles::BenchRun>& runs, double floorMs, const std::string& renderer, const std::vector<std::string>& paths) {
  if (!paths.empty()) {
    PlotSeries all{"runs", {}, {}, "#1f77b4", false, true}, pareto{"Pareto front", {}, {}, "#d62728", true, true};
    std::vector<std::pair<double, double>> frontPoints;
    for (const auto& run : runs) {
      all.x.push_back(run.frameMs);
      all.y.push_back(run.psnr);
      if (run.pareto) frontPoints.emplace_back(run.frameMs, run.psnr);
    }
    std::sort(frontPoints.begin(), frontPoints.end());
    for (const auto& [x, y] : frontPoints) pareto.x.push_back(x), pareto.y.push_back(y);
    PlotSeries floorLine{"floor", {floorMs, floorMs}, {*std::min_element(all.y.begin(), all.y.end()), *std::max_element(all.y.begin(), all.y.end())}, "#999999", true, false};
    Figure fig;
    fig.panels.push_back({"PSNR against frame time (" + renderer.substr(0, renderer.find(' ')) + ")", "stereo frame time (ms, log)",
                          "PSNR vs ground truth (dB)", {all, pareto, floorLine}, {}, "#ff7f0e", true});
    PlotPanel bars{"Default settings: time per stage", "stage", "ms per stereo frame", {}, {}, "#ff7f0e", false};
    for (const gles::Stage stage : gles::kStages) {
      const char* s = gles::stageName(stage);
      bars.bars.push_back({s, runs[0].stagesMs.count(s) ? runs[0].stagesMs.at(s) : 0.0});
    }
    fig.panels.push_back(bars);
    for (const auto& path : paths) {
      writeFigure(path, fig);
      std::printf("wrote %s\n", path.c_str());
    }
  }
}

}  // namespace

Command addBenchCommand(CLI::App& parent) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = parent.add_subcommand("bench", "Sweep the speed/accuracy knobs: frame and stage times, PSNR, Pareto front, floor");
  auto* sos = sub->add_option("--sos", o->sos, "Benchmark this dataset (made by make-scene) instead of tracing one")->check(CLI::ExistingDirectory);
  sub->add_option("--scene", o->scene, "Built-in scene to trace")->capture_default_str()->excludes(sos);
  sub->add_option("--sos-size", o->sosSize, "Panorama size WxH to trace")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--size", o->size, "Eye size WxH")->capture_default_str()->check(validatorFrom(parseSize, "WxH"));
  sub->add_option("--repeats", o->repeats, "Frames per run after warm-up")->capture_default_str()->check(CLI::Range(1, 100));
  sub->add_flag("--quick", o->quick, "Only the main knobs");
  sub->add_option("--json", o->json, "Also write the results as JSON");
  sub->add_option("--plot", o->plots, "Also plot them (.svg or .png; may repeat)");
  sub->add_option("--profile", o->profiles, "Viewer profile JSON (profiles/; may repeat): also a headset row per profile at the default and each preset, scored on its panel")
      ->check(CLI::ExistingFile);
  sub->add_flag("--headsets-only", o->headsetsOnly, "With --profile: measure the headset rows alone, without the sweep");
  sub->add_option("--from-json", o->fromJson, "Plot the results saved by an earlier --json instead of measuring")->check(CLI::ExistingFile);
  return {sub, [o] { return runBench(*o); }};
}

}  // namespace sosvr::app
