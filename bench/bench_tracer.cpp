// Rays per second of the ground-truth tracer on each built-in scene (one thread and all threads): what it costs to
// make a dataset. README quotes the medians.
#include <benchmark/benchmark.h>

#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"

namespace {

using namespace sosvr;

void BM_TracePanorama(benchmark::State& state, const char* sceneName) {
  const Scene scene = makeBuiltinScene(sceneName);
  TraceOptions options;
  options.samplesPerAxis = 1;
  options.threads = static_cast<int>(state.range(0));
  constexpr int kWidth = 512, kHeight = 256;
  for (auto _ : state) benchmark::DoNotOptimize(tracePanorama(scene, SosParams{}, kPanoramas[0], kWidth, kHeight, options));
  // Each pixel traces one primary ray (plus a shadow ray where it hits).
  state.counters["rays_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kWidth * kHeight, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_TracePanorama, study, "study")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TracePanorama, specular, "specular")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TracePanorama, room, "room")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TracePanorama, outdoor, "outdoor")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TracePanorama, corridor, "corridor")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_TracePanorama, thin, "thin")->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
