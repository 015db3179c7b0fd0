// Cost of the SOS maps on the CPU: the double-precision reference renderer inverts one point per eye pixel and
// hypothesis, so this bounds how fast it can be.
#include <vector>

#include <benchmark/benchmark.h>

#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace {

using namespace sosvr;

std::vector<HomogeneousPoint> samplePoints(const SosParams& params) {
  const PanoramaGrid grid{256, 128};
  std::vector<HomogeneousPoint> points;
  for (int i = 0; i < grid.height; ++i)
    for (int j = 0; j < grid.width; ++j)
      points.push_back(forwardMap(params, {1, 1}, grid.azimuth(j + 0.5), grid.elevation(i + 0.5), 1.0 / (1.0 + (i + j) % 17)));
  return points;
}

void BM_ForwardMap(benchmark::State& state) {
  const SosParams params;
  const PanoramaGrid grid{4096, 2048};
  int j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forwardMap(params, {1, 1}, grid.azimuth(j + 0.5), grid.elevation(1000.5), 0.5));
    j = (j + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardMap);

void BM_InverseMap(benchmark::State& state) {
  SosParams params;
  params.profile = static_cast<RadiusProfile>(state.range(0));
  const auto points = samplePoints(params);
  size_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverseMap(params, {1, 1}, points[n]));
    n = (n + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(radiusProfileName(params.profile)));
}
BENCHMARK(BM_InverseMap)->Arg(0)->Arg(1)->Arg(2);

}  // namespace

BENCHMARK_MAIN();
