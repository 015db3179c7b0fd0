#include "sosvr/gles/bench_sweep.hpp"

#include <algorithm>
#include <memory>

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/render/knob_sweep.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/gles/floor_pass.hpp"
#include "sosvr/gles/knob_measurement.hpp"

namespace sosvr::gles {

namespace {

// One stereo frame with the renderer counting, summed over the eyes per stage.
std::map<std::string, StageWork> countWork(SosRenderer& renderer, const std::vector<EyeCamera>& eyes, const RenderSettings& s) {
  std::map<std::string, StageWork> work;
  renderer.setCountWork(true);
  for (const auto& eye : eyes)
    for (const auto& [stage, w] : renderer.renderEye(eye, s).work) work[stageName(stage)] += w;
  renderer.setCountWork(false);
  return work;
}

// One run: a warm-up frame (it compiles the run's shader variants), then `repeats` timed stereo frames; PSNR from the
// first timed frame.
void measureRun(SosRenderer& renderer, const BenchEyes& eyes, int repeats, BenchRun& run) {
  std::vector<double> frames;
  std::map<std::string, std::vector<double>> stages;
  double psnrSum = 0.0;
  for (int rep = -1; rep < repeats; ++rep) {
    double frame = 0.0;
    std::map<std::string, double> perStage;
    for (size_t e = 0; e < eyes.eyes.size(); ++e) {
      const EyeStats stats = renderer.renderEye(eyes.eyes[e], run.settings);
      for (const auto& [stage, ms] : stats.stageMs) perStage[stageName(stage)] += ms;
      frame += stats.frameMs();
      if (rep == 0) psnrSum += psnr(renderer.readColor(), eyes.truth[e]);
    }
    if (rep < 0) continue;
    frames.push_back(frame);
    for (const auto& [name, ms] : perStage) stages[name].push_back(ms);
  }
  run.frameMs = median(frames);
  for (const auto& [name, values] : stages) run.stagesMs[name] = median(values);
  run.psnr = psnrSum / static_cast<double>(eyes.eyes.size());
  run.targetBytes = renderer.targetMemoryBytes();
}

}  // namespace

nlohmann::json stageWorkJson(const std::map<std::string, StageWork>& work) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [stage, w] : work)
    out[stage] = {{"fragments", w.fragments}, {"draws", w.draws}, {"vertices", w.vertices}, {"points", w.points}, {"bytes_written", w.bytesWritten},
                  {"bytes_read", w.bytesRead}};
  return out;
}

Pose benchHead() {
  Pose head;
  head.position = {0.05, 0.02, -0.03};
  head.orientation = glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
  return head;
}

BenchEyes benchEyes(const Scene& scene, int width, int height) {
  BenchEyes out;
  for (const Pose& p : eyePoses(benchHead(), RenderMode::Stereo6Dof)) {
    out.eyes.push_back(EyeCamera{p, defaultEyeFov(), width, height});
    TraceOptions trace;
    trace.samplesPerAxis = 2;
    out.truth.push_back(traceEyeView(scene, out.eyes.back(), trace).color);
  }
  return out;
}

BenchSweep measureBenchSweep(const SosTexels& dataset, const GpuSosDataset& gpu, SosRenderer& renderer, const BenchEyes& eyes,
                             const BenchSweepOptions& options) {
  BenchSweep out;
  for (const KnobPoint& point : knobSweep(options.quick)) {
    BenchRun run;
    run.name = point.name;
    run.settings = point.settings;
    run.preset = point.preset;
    out.runs.push_back(run);
  }
  // Footprint runs read a colour mip chain: a second upload and renderer for them, so that every other run measures
  // the paper default's textures.
  std::unique_ptr<GpuSosDataset> gpuWithLevels;
  std::unique_ptr<SosRenderer> rendererWithLevels;
  auto rendererFor = [&](const RenderSettings& s) -> SosRenderer& {
    if (colorLevelsFor(s) == ColorLevels::Base) return renderer;
    if (!rendererWithLevels) {
      gpuWithLevels = std::make_unique<GpuSosDataset>(dataset, ColorLevels::MipChain);
      rendererWithLevels = std::make_unique<SosRenderer>(*gpuWithLevels, s);
    }
    return *rendererWithLevels;
  };
  const bool counting = FragmentCounter::supported();
  // The floor drifts with the machine's load over a sweep that takes minutes: it is measured before the first run and
  // after every run, and each run is set against the mean of the two floors either side of it.
  FloorPass floor(gpu);
  auto measureFloor = [&] {
    std::vector<double> frames;
    for (int rep = 0; rep < options.repeats + 1; ++rep) {
      double f = 0.0;
      for (const auto& eye : eyes.eyes) f += floor.render(eye);
      if (rep > 0) frames.push_back(f);
    }
    return median(frames);
  };
  measureFloor();  // warm-up: the floor's program and the first touch of the textures
  out.floors.push_back(measureFloor());
  for (size_t r = 0; r < out.runs.size(); ++r) {
    BenchRun& run = out.runs[r];
    SosRenderer& runRenderer = rendererFor(run.settings);
    measureRun(runRenderer, eyes, options.repeats, run);
    if (counting) run.work = countWork(runRenderer, eyes.eyes, run.settings);
    out.floors.push_back(measureFloor());
    run.floorMs = 0.5 * (out.floors[r] + out.floors[r + 1]);
    if (options.progress) options.progress((r + 1.0) / static_cast<double>(out.runs.size()));
  }
  out.floorMs = median(out.floors);
  // The point floor at the default's splat: as many one-pixel points as it rasterizes, reading nothing.
  out.pointFloorPoints = counting ? out.runs[0].work["splat"].points : 0;
  std::vector<double> pointFloors;
  for (int rep = 0; out.pointFloorPoints > 0 && rep < options.repeats + 1; ++rep) {
    double f = 0.0;
    for (const auto& eye : eyes.eyes) f += floor.renderPoints(eye, out.pointFloorPoints / eyes.eyes.size());
    if (rep > 0) pointFloors.push_back(f);
  }
  out.pointFloorMs = pointFloors.empty() ? 0.0 : median(pointFloors);
  std::vector<TradeoffPoint> points;
  for (const auto& run : out.runs) points.push_back({run.frameMs, run.psnr});
  const std::vector<bool> front = paretoFront(points);
  for (size_t i = 0; i < out.runs.size(); ++i) out.runs[i].pareto = front[i];
  out.timing = renderer.usesTimerQueries() ? "queries" : "finish";
  return out;
}

nlohmann::json benchSweepJson(const BenchSweep& sweep) {
  nlohmann::json doc;
  doc["floor_ms"] = sweep.floorMs;
  doc["floors_ms"] = sweep.floors;  // before the first run, then after each
  if (sweep.pointFloorPoints > 0) doc["point_floor"] = {{"ms", sweep.pointFloorMs}, {"points", sweep.pointFloorPoints}};
  const BenchRun& first = sweep.runs.front();
  doc["default"] = {{"frame_ms", first.frameMs}, {"frame_over_floor", first.frameMs / first.floorMs}, {"psnr", first.psnr},
                    {"target_bytes", first.targetBytes}};
  doc["presets"] = nlohmann::json::array();
  doc["runs"] = nlohmann::json::array();
  for (const auto& run : sweep.runs) {
    const nlohmann::json knobs = nlohmann::json::parse(knobsJson(run.settings));
    doc["runs"].push_back({{"name", run.name}, {"knobs", knobs}, {"frame_ms", run.frameMs}, {"floor_ms", run.floorMs},
                           {"frame_over_floor", run.frameMs / run.floorMs}, {"stages_ms", run.stagesMs}, {"psnr", run.psnr},
                           {"pareto", run.pareto}, {"target_bytes", run.targetBytes}, {"work", stageWorkJson(run.work)}});
    if (!run.preset.empty())
      doc["presets"].push_back({{"name", run.preset}, {"knobs", knobs}, {"frame_ms", run.frameMs},
                                {"frame_over_floor", run.frameMs / run.floorMs}, {"psnr", run.psnr}, {"target_bytes", run.targetBytes}});
  }
  doc["timing"] = sweep.timing;
  return doc;
}

}  // namespace sosvr::gles
