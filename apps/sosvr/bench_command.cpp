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

#include "cli_values.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/plot.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/render/knob_sweep.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_presets.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/sos_source.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/floor_pass.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/sos_renderer.hpp"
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

struct Run {
  std::string name;
  RenderSettings settings;
  double frameMs = 0.0, psnr = 0.0;
  double floorMs = 0.0;  ///< the mean of the floors measured just before and just after this run
  std::map<std::string, double> stagesMs;
  std::map<std::string, gles::StageWork> work;  ///< per stage, a stereo frame's (empty where the driver cannot count)
  std::size_t targetBytes = 0;  ///< render targets after this run's frames
  bool pareto = false;
  std::string preset;           ///< the preset this run measures, if any
};

std::vector<Run> sweep(bool quick) {
  std::vector<Run> runs;
  for (const KnobPoint& point : knobSweep(quick)) {
    Run run;
    run.name = point.name;
    run.settings = point.settings;
    run.preset = point.preset;
    runs.push_back(run);
  }
  return runs;
}

// The knobs as the knob table writes them: every row, by name.
nlohmann::json knobsJsonOf(const RenderSettings& s) { return nlohmann::json::parse(knobsJson(s)); }

nlohmann::json workJson(const std::map<std::string, gles::StageWork>& work) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [stage, w] : work)
    out[stage] = {{"fragments", w.fragments}, {"draws", w.draws}, {"vertices", w.vertices}, {"points", w.points}, {"bytes_written", w.bytesWritten},
                  {"bytes_read", w.bytesRead}};
  return out;
}

// One stereo frame with the renderer counting, summed over the eyes per stage.
std::map<std::string, gles::StageWork> countWork(gles::SosRenderer& renderer, const std::vector<EyeCamera>& eyes, const RenderSettings& s) {
  std::map<std::string, gles::StageWork> work;
  renderer.setCountWork(true);
  for (const auto& eye : eyes)
    for (const auto& [stage, w] : renderer.renderEye(eye, s).work) work[gles::stageName(stage)] += w;
  renderer.setCountWork(false);
  return work;
}

void plotRuns(const std::vector<Run>& runs, double floorMs, const std::string& renderer, const std::vector<std::string>& paths);

// Re-plots saved results (the JSON of an earlier run) without measuring again.
int replot(const BenchOptions& o) {
  if (o.plots.empty()) throw Error("--from-json needs --plot FILE");
  const auto bytes = readFileBytes(o.fromJson);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(reinterpret_cast<const char*>(bytes.data()), reinterpret_cast<const char*>(bytes.data()) + bytes.size());
    std::vector<Run> runs;
    for (const auto& r : doc.at("runs")) {
      Run run;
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

// The work table for the default and the presets: what a stereo frame shades and moves, and the memory traffic that
// is at 90 frames per second (to set against a headset SoC's bandwidth).
void printWork(const std::vector<Run>& runs) {
  std::printf("\nwork per stereo frame (counted; bytes at most, see EyeStats):\n");
  std::printf("| run | stage | fragments M | draws | vertices M | points M | written MB | read MB |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& run : runs) {
    if (run.name != "default" && run.preset.empty()) continue;
    gles::StageWork total;
    for (const gles::Stage s : gles::kStages) {
      const auto it = run.work.find(gles::stageName(s));
      if (it == run.work.end()) continue;
      const gles::StageWork& w = it->second;
      total += w;
      std::printf("| %s | %s | %.1f | %llu | %.2f | %.2f | %.0f | %.0f |\n", run.name.c_str(), gles::stageName(s), w.fragments / 1e6,
                  static_cast<unsigned long long>(w.draws), w.vertices / 1e6, w.points / 1e6, w.bytesWritten / 1e6, w.bytesRead / 1e6);
    }
    std::printf("| %s | all (at 90 Hz: %.1f GB/s) | %.1f | %llu | %.2f | %.2f | %.0f | %.0f |\n", run.name.c_str(),
                90.0 * static_cast<double>(total.bytesWritten + total.bytesRead) / 1e9, total.fragments / 1e6,
                static_cast<unsigned long long>(total.draws), total.vertices / 1e6, total.points / 1e6, total.bytesWritten / 1e6,
                total.bytesRead / 1e6);
  }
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
  Pose head;
  head.position = {0.05, 0.02, -0.03};
  head.orientation = glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
  const auto poses = eyePoses(head, RenderMode::Stereo6Dof);
  std::vector<EyeCamera> eyes;
  std::vector<ColorImage> truth;
  for (const Pose& p : poses) {
    eyes.push_back(EyeCamera{p, defaultEyeFov(), width, height});
    TraceOptions trace;
    trace.samplesPerAxis = 2;
    truth.push_back(traceEyeView(truthScene, eyes.back(), trace).color);
  }
  {
    const auto start = std::chrono::steady_clock::now();
    for (const auto& eye : eyes) renderer.renderEye(eye, RenderSettings{});
    startup.firstFrameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }

  std::vector<Run> runs = sweep(o.quick);
  // Footprint runs read a colour mip chain: a second upload and renderer for them, so that startup_ms and every other
  // run measure the paper default's textures.
  std::unique_ptr<gles::GpuSosDataset> gpuWithLevels;
  std::unique_ptr<gles::SosRenderer> rendererWithLevels;
  auto rendererFor = [&](const RenderSettings& s) -> gles::SosRenderer& {
    if (gles::colorLevelsFor(s) == gles::ColorLevels::Base) return renderer;
    if (!rendererWithLevels) {
      gpuWithLevels = std::make_unique<gles::GpuSosDataset>(dataset, gles::ColorLevels::MipChain);
      rendererWithLevels = std::make_unique<gles::SosRenderer>(*gpuWithLevels, s);
    }
    return *rendererWithLevels;
  };
  const bool counting = gles::FragmentCounter::supported();
  // The floor drifts with the machine's load over a sweep that takes minutes: it is measured before the first run and
  // after every run, and each run is set against the mean of the two floors either side of it.
  gles::FloorPass floor(gpu);
  auto measureFloor = [&] {
    std::vector<double> frames;
    for (int rep = 0; rep < o.repeats + 1; ++rep) {
      double f = 0.0;
      for (const auto& eye : eyes) f += floor.render(eye);
      if (rep > 0) frames.push_back(f);
    }
    return median(frames);
  };
  measureFloor();  // warm-up: the floor's program and the first touch of the textures
  std::vector<double> floors{measureFloor()};
  {
    ProgressBar bar("bench");
    for (size_t r = 0; r < runs.size(); ++r) {
      Run& run = runs[r];
      gles::SosRenderer& runRenderer = rendererFor(run.settings);
      std::vector<double> frames;
      std::map<std::string, std::vector<double>> stages;
      double psnrSum = 0.0;
      for (int rep = -1; rep < o.repeats; ++rep) {  // rep −1 warms up (compiles this run's shader variants)
        double frame = 0.0;
        std::map<std::string, double> perStage;
        for (size_t e = 0; e < eyes.size(); ++e) {
          const gles::EyeStats stats = runRenderer.renderEye(eyes[e], run.settings);
          for (const auto& [stage, ms] : stats.stageMs) perStage[gles::stageName(stage)] += ms;
          frame += stats.frameMs();
          if (rep == 0) psnrSum += psnr(runRenderer.readColor(), truth[e]);
        }
        if (rep < 0) continue;
        frames.push_back(frame);
        for (const auto& [name, ms] : perStage) stages[name].push_back(ms);
      }
      run.frameMs = median(frames);
      for (const auto& [name, values] : stages) run.stagesMs[name] = median(values);
      run.psnr = psnrSum / static_cast<double>(eyes.size());
      run.targetBytes = runRenderer.targetMemoryBytes();
      if (counting) run.work = countWork(runRenderer, eyes, run.settings);
      floors.push_back(measureFloor());
      run.floorMs = 0.5 * (floors[r] + floors[r + 1]);
      bar.update((r + 1.0) / runs.size());
    }
  }
  const double floorMs = median(floors);
  const auto [lowestFloor, highestFloor] = std::minmax_element(floors.begin(), floors.end());
  // The point floor at the default's splat: as many one-pixel points as it rasterizes, reading nothing.
  const std::uint64_t defaultPoints = counting ? runs[0].work["splat"].points : 0;
  std::vector<double> pointFloors;
  for (int rep = 0; defaultPoints > 0 && rep < o.repeats + 1; ++rep) {
    double f = 0.0;
    for (const auto& eye : eyes) f += floor.renderPoints(eye, defaultPoints / eyes.size());
    if (rep > 0) pointFloors.push_back(f);
  }
  const double pointFloorMs = pointFloors.empty() ? 0.0 : median(pointFloors);
  std::vector<TradeoffPoint> points;
  for (const auto& run : runs) points.push_back({run.frameMs, run.psnr});
  const std::vector<bool> front = paretoFront(points);
  for (size_t i = 0; i < runs.size(); ++i) runs[i].pareto = front[i];

  std::printf("%s; SOS %dx%d (%.0f MiB), stereo %dx%d per eye; median of %d frames after warm-up\n", caps.renderer.c_str(),
              dataset.colorWidth(), dataset.colorHeight(), gpu.memoryBytes() / 1048576.0, width, height, o.repeats);
  std::printf("| run | frame ms | x floor | PSNR dB | splat | closing | merge | holefill | resolve | targets MB | front |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& run : runs) {
    std::printf("| %s | %.0f | %.1f | %.2f |", run.name.c_str(), run.frameMs, run.frameMs / run.floorMs, run.psnr);
    for (const gles::Stage s : gles::kStages) {
      const auto it = run.stagesMs.find(gles::stageName(s));
      std::printf(" %.0f |", it == run.stagesMs.end() ? 0.0 : it->second);
    }
    std::printf(" %.0f | %s |\n", run.targetBytes / 1e6, run.pareto ? "yes" : "");
  }
  if (counting) printWork(runs);
  else std::printf("work not counted: this driver lacks GL_EXT_float_blend\n");
  std::printf("floor (one sampling pass per panorama per eye): %.1f ms per stereo frame, the median of %zu measured around the runs "
              "(%.1f to %.1f ms, a spread of %.0f%%: each run's x floor is against the two either side of it); stage times %s\n",
              floorMs, floors.size(), *lowestFloor, *highestFloor, 100.0 * (*highestFloor - *lowestFloor) / floorMs, renderer.timingMethod());
  if (defaultPoints > 0)
    std::printf("point floor (the default's %.2f M rasterized splat points, one pixel each, reading nothing): %.1f ms per stereo frame, %.0f%% "
                "of its splat, %.1fx the floor\n",
                defaultPoints / 1e6, pointFloorMs, 100.0 * pointFloorMs / runs[0].stagesMs["splat"], pointFloorMs / floorMs);
  std::printf("start-up from files: decode %.0f ms, convert %.0f ms, upload %.0f ms, compile %.0f ms, first stereo frame %.0f ms\n",
              startup.decodeMs, startup.convertMs, startup.uploadMs, startup.compileMs, startup.firstFrameMs);

  if (!o.json.empty()) {
    nlohmann::json doc;
    doc["floor_ms"] = floorMs;
    doc["floors_ms"] = floors;  // before the first run, then after each
    if (defaultPoints > 0) doc["point_floor"] = {{"ms", pointFloorMs}, {"points", defaultPoints}};
    doc["default"] = {{"frame_ms", runs[0].frameMs}, {"frame_over_floor", runs[0].frameMs / runs[0].floorMs}, {"psnr", runs[0].psnr},
                      {"target_bytes", runs[0].targetBytes}};
    doc["presets"] = nlohmann::json::array();
    for (const auto& run : runs) {
      doc["runs"].push_back({{"name", run.name}, {"knobs", knobsJsonOf(run.settings)}, {"frame_ms", run.frameMs},
                             {"floor_ms", run.floorMs}, {"frame_over_floor", run.frameMs / run.floorMs},
                             {"stages_ms", run.stagesMs}, {"psnr", run.psnr}, {"pareto", run.pareto},
                             {"target_bytes", run.targetBytes}, {"work", workJson(run.work)}});
      if (!run.preset.empty())
        doc["presets"].push_back({{"name", run.preset}, {"knobs", knobsJsonOf(run.settings)}, {"frame_ms", run.frameMs},
                                  {"frame_over_floor", run.frameMs / run.floorMs}, {"psnr", run.psnr}, {"target_bytes", run.targetBytes}});
    }
    doc["renderer"] = caps.renderer;
    doc["startup_ms"] = {{"decode", startup.decodeMs}, {"convert", startup.convertMs}, {"upload", startup.uploadMs},
                         {"compile", startup.compileMs}, {"first_frame", startup.firstFrameMs}};
    writeJsonFile(o.json, doc);
  }
  plotRuns(runs, floorMs, caps.renderer, o.plots);
  return 0;
}

void plotRuns(const std::vector<Run>& runs, double floorMs, const std::string& renderer, const std::vector<std::string>& paths) {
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
  sub->add_option("--from-json", o->fromJson, "Plot the results saved by an earlier --json instead of measuring")->check(CLI::ExistingFile);
  return {sub, [o] { return runBench(*o); }};
}

}  // namespace sosvr::app
