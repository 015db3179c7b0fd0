// Stereo frame time of the GLES renderer at 1344×1600 per eye from a 4096×2048 SOS (the paper's sizes), per knob
// setting, with per-stage GPU times as counters. The SOS is the `study` scene, traced once at start-up (about 20 s),
// or read from SOSVR_BENCH_SOS when that names a dataset folder.
#include <cstdlib>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/platform/headless_context.hpp"

namespace {

using namespace sosvr;

struct World {
  platform::HeadlessContext context = platform::HeadlessContext::create();
  std::unique_ptr<gles::GpuSosDataset> gpu;
  std::unique_ptr<gles::SosRenderer> renderer;
  World() {
    SosDataset dataset;
    if (const char* path = std::getenv("SOSVR_BENCH_SOS")) {
      dataset = readSosDataset(path);
    } else {
      TraceOptions trace;
      trace.samplesPerAxis = 1;
      dataset = traceSos(makeBuiltinScene("study"), SosParams{}, 4096, 2048, trace);
    }
    gpu = std::make_unique<gles::GpuSosDataset>(dataset);
    renderer = std::make_unique<gles::SosRenderer>(*gpu);
  }
};

World& world() {
  static World w;
  return w;
}

void stereoFrame(benchmark::State& state, RenderSettings settings) {
  World& w = world();
  Pose head;
  head.position = {0.05, 0.02, -0.03};
  head.orientation = glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
  const auto eyes = eyePoses(head, RenderMode::Stereo6Dof);
  auto renderBoth = [&] {
    std::map<std::string, double> stages;
    for (const Pose& e : eyes) {
      const auto stats = w.renderer->renderEye(EyeCamera{e, Fov::symmetricDegrees(100, 110), 1344, 1600}, settings);
      for (const auto& [stage, ms] : stats.stageMs) stages[gles::stageName(stage)] += ms;
    }
    return stages;
  };
  renderBoth();  // warm-up: shader variants compile on first use
  std::map<std::string, double> totals;
  for (auto _ : state) {
    const auto stages = renderBoth();
    double frame = 0.0;
    for (const auto& [name, ms] : stages) {
      totals[name] += ms;
      frame += ms;
    }
    state.SetIterationTime(frame / 1000.0);  // GPU time (timer queries, or glFinish-bounded)
  }
  for (const auto& [name, ms] : totals) state.counters[name + "_ms"] = ms / static_cast<double>(state.iterations());
  state.counters["gpu_MiB"] = static_cast<double>(w.gpu->memoryBytes()) / 1048576.0;
}

RenderSettings fastest() {
  RenderSettings s;
  s.binning = Binning::Integer;
  s.depthDownsample = 4;
  s.closingRadius = 1;
  s.filter = LookupFilter::Nearest;
  s.hypotheses = 1;
  s.eyeScale = 0.5;
  return s;
}

RenderSettings with(void (*change)(RenderSettings&)) {
  RenderSettings s;
  change(s);
  return s;
}

#define SOSVR_FRAME(name, settings)                                                                           \
  BENCHMARK_CAPTURE(stereoFrame, name, settings)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3)

SOSVR_FRAME(default, RenderSettings{});
SOSVR_FRAME(refine_1, with([](RenderSettings& s) { s.refineIterations = 1; }));
SOSVR_FRAME(integer_binning, with([](RenderSettings& s) { s.binning = Binning::Integer; }));
SOSVR_FRAME(depth_downsample_2, with([](RenderSettings& s) { s.depthDownsample = 2; }));
SOSVR_FRAME(bilinear, with([](RenderSettings& s) { s.filter = LookupFilter::Bilinear; }));
SOSVR_FRAME(hypotheses_2, with([](RenderSettings& s) { s.hypotheses = 2; }));
SOSVR_FRAME(eye_scale_0_5, with([](RenderSettings& s) { s.eyeScale = 0.5; }));
SOSVR_FRAME(fastest, fastest());

}  // namespace

BENCHMARK_MAIN();
